#pragma once
// The rules about a scenario's values, in one place. The loader reports them with the JSON
// path of the offending value; the dispersions re-draw a value until its rules hold; a run's
// overrides (mast run --t-end) and the C ABI's draws go through them; a Simulation asserts
// them. Each part below is one section's rules; validate() applies every part.

#include <cstddef>
#include <string>
#include <vector>

#include "scenario/diagnostics.hpp"
#include "scenario/scenario.hpp"

namespace mast {

/// Bounds of the rules (far beyond any launcher: they keep every sum of masses, inertias and
/// parallel-axis terms finite, and every run bounded in steps and samples).
namespace limits {
/// Shortest run, s (the smallest coast step; 1e-200 s sent a step ODE cannot take).
constexpr double kMinEndTime_s = 1e-6;
constexpr double kMaxEndTime_s = 1e7;
constexpr double kMaxSamples = 1e7;
constexpr double kMaxSteps = 1e8;
constexpr double kMaxMass_kg = 1e9;
constexpr double kMaxInertia_kgm2 = 1e12;
constexpr double kMaxBodyLength_m = 1e3;
constexpr double kMaxImpulseDuration_s = 60.0;
}  // namespace limits

/// Every rule about the scenario's values; empty when it can be simulated. (The timeline
/// rules of validate_timeline() are not among them: a run may end before a separation.)
std::vector<Diagnostic> validate(const Scenario& sc);

/// /simulation: the end time, the output interval and the step sizes (a run ends in a
/// bounded number of steps and samples).
void validate_simulation(const SimulationSpec& sim, Diagnostics& diag);
/// A body's mass properties (path: the body's object, e.g. "/payloads/3"): mass > 0 and
/// bounded, CoG near the body, inertia bounded and physical.
void validate_mass(const MassProperties& mp, const std::string& path, Diagnostics& diag);
/// One separation actuator (path: "/payloads/i/separation/actuators/k").
void validate_actuator(const ActuatorSpec& a, const std::string& path, Diagnostics& diag);
/// A payload's separation: times >= 0 and its actuators.
void validate_separation(const Scenario& sc, std::size_t payload, Diagnostics& diag);
/// A dispenser slot holds one CubeSat (two without shapes would pass the overlap check).
void validate_slots(const Scenario& sc, Diagnostics& diag);
/// The AOCS's controller, engine and sensing values (when enabled).
void validate_aocs(const AocsSpec& a, Diagnostics& diag);
/// The scenario file's timeline: the payload's release before the end time (a separation
/// that never happens is a mistake in a file; the loader and the dispersions check it, a
/// run shortened on purpose does not).
void validate_release_before_end(const Scenario& sc, std::size_t payload, Diagnostics& diag);

namespace detail {
/// Time a stroke spring (force F_k - k x) takes to push mass_kg from rest over stroke_m, s.
double stroke_duration_s(double f_k_n, double k_npm, double stroke_m, double mass_kg);
/// /simulation/step/separation_dt_s resolves every cosine impulse and every stroke in at
/// least 10 steps (check_actuation.cpp).
void check_step_resolves_actuators(const Scenario& sc, Diagnostics& diag);
/// Most pairs of shapes the monitored pairs of bodies may compare (check_work.cpp).
constexpr double kMaxMonitoredShapePairs = 1e6;
/// Pairs of shapes over every monitored pair of bodies: the upper stage's structure against
/// every payload, and every two payloads (a body without shapes counts one).
double monitored_shape_pairs(const Scenario& sc);
/// The work the scenario asks for stays bounded (monitored_shape_pairs).
void check_work_bounds(const Scenario& sc, Diagnostics& diag);
}  // namespace detail

/// "path: message" lines of a validation, "; "-joined (for exceptions and asserts).
std::string diagnostics_text(const std::vector<Diagnostic>& diagnostics);

}  // namespace mast
