#pragma once
// Seeded draws of a scenario's dispersions. The draws of run i depend only on (campaign seed,
// i): a per-run seed mixed from both seeds a generator of our own (splitmix64), normals come
// from the Marsaglia polar method on top of it, so the draws are the same with every standard
// library, thread count and shard.

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/draw_engine.hpp"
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

/// The names of the values one entry draws for one body, in draw order; empty when the
/// parameter does not apply to the body (t_sep_s of the upper stage, stroke_m of a payload
/// without stroke actuators, ...). body 0 is the upper stage, then the payloads.
std::vector<std::string> dispersion_value_names(const Scenario& sc, const DispersionEntry& e,
                                                int body);
/// The names of every value the scenario's dispersions draw, in draw order (the columns of
/// runs.csv): entries in file order, matched bodies in scenario order, components in order.
std::vector<std::string> dispersion_value_names(const Scenario& sc);

/// The seed of run `run` of a campaign.
std::uint64_t run_seed(std::uint64_t campaign_seed, std::int64_t run);
/// The seed of a run's AOCS sensing noise (/aocs/sensing/seed of the drawn scenario), from
/// the run's seed.
std::uint64_t aocs_noise_seed(std::uint64_t run_seed);

/// What one run drew.
struct DrawRecord {
  /// The run's seed.
  std::uint64_t seed = 0;
  /// The dispersed values (after resampling), named "body.parameter[component]", in draw order.
  std::vector<std::pair<std::string, double>> values;
  /// Draws rejected because the inertia tensor was not physical (the tensor was redrawn).
  std::int64_t inertia_rejections = 0;
  /// Draws rejected by the other rules (mass, forces, stroke > 0; times >= 0, release before
  /// the end; F_k - k L_f >= 0), and whole drawn scenarios drawn again because they broke a
  /// rule of validate() across values (the separation step resolving a drawn stroke).
  std::int64_t other_rejections = 0;
};

/// A draw that cannot satisfy its rules (too many rejections in a row).
class DispersionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Most rejections of one draw before DispersionError.
constexpr int kMaxRejections = 10000;
/// Smallest truncate_sigma the loader accepts: 8 % of the draws are kept at 0.1, so
/// kMaxRejections draws in a row beyond it have a probability of ~1e-362.
constexpr double kMinTruncateSigma = 0.1;

/// The scenario of run `run`: a copy of sc with every dispersion drawn and applied. Records the
/// drawn values in out (cleared first); the AOCS sensing noise is seeded from the run's seed
/// (aocs_noise_seed). Each drawn value is re-drawn until the rules of scenario/validate.hpp
/// hold for it; throws DispersionError if a draw keeps breaking them.
std::shared_ptr<Scenario> apply_dispersions(const Scenario& sc, std::uint64_t campaign_seed,
                                            std::int64_t run, DrawRecord& out);

}  // namespace mast
