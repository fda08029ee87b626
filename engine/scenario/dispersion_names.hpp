#pragma once
// The names of the dispersed parameters and of the values a scenario's dispersions draw, and
// which bodies and actuators an entry applies to: functions of the model alone, used by the
// loader's checks (scenario/read_dispersions.cpp) and by the draws (mc/dispersion.hpp).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scenario/dispersion_spec.hpp"
#include "scenario/scenario.hpp"

namespace mast {

/// "mass_kg", "moi_kgm2", ... (the scenario key of the parameter).
const char* dispersed_parameter_name(DispersedParameter p);
/// The parameter of a key, or nullopt.
std::optional<DispersedParameter> dispersed_parameter_from_name(const std::string& name);
/// All parameter keys, comma separated (for messages).
std::string dispersed_parameter_names();
/// Glob match of a name against a pattern where '*' matches any run of characters.
bool pattern_matches(const std::string& pattern, const std::string& name);

/// Smallest truncate_sigma the loader accepts: 8 % of the draws are kept at 0.1, so 10,000
/// draws in a row beyond it (mc/dispersion.hpp's kMaxRejections) have a probability of ~1e-362.
constexpr double kMinTruncateSigma = 0.1;

/// Body `body` of the dispersions' numbering: 0 the upper stage, then the payloads in order.
const BodySpec& dispersion_body(const Scenario& sc, int body);
/// The bodies whose names an entry's target matches, in that numbering.
std::vector<int> dispersion_matched_bodies(const Scenario& sc, const DispersionEntry& e);
/// Whether an actuator parameter (stroke_m, f_k_n: stroke actuators; f_max_n: cosine ones)
/// applies to the actuator.
bool dispersion_actuator_applies(DispersedParameter p, const ActuatorSpec& a);
/// The names of the values one entry draws for one body, in draw order; empty when the
/// parameter does not apply to the body (t_sep_s of the upper stage, stroke_m of a payload
/// without stroke actuators, ...).
std::vector<std::string> dispersion_value_names(const Scenario& sc, const DispersionEntry& e,
                                                int body);
/// A value's name made unique among those used so far: a second entry drawing the same value
/// gets "#entry" appended (entry = its index in /dispersions).
std::string dispersion_unique_name(std::map<std::string, int>& used, const std::string& name,
                                   size_t entry);
/// The names of every value the scenario's dispersions draw, in draw order (the columns of
/// runs.csv): entries in file order, matched bodies in scenario order, components in order.
std::vector<std::string> dispersion_value_names(const Scenario& sc);

}  // namespace mast
