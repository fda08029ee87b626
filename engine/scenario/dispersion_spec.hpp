#pragma once
// The dispersions of a Monte Carlo campaign (paper §4.3, Table 3): plain data, part of the
// Scenario. mc/dispersion.hpp (the campaigns layer) draws and applies them.

#include <string>
#include <vector>

namespace mast {

/// A dispersed scenario parameter. Vector parameters (MoI, PoI, CoG) are drawn per component;
/// actuator parameters per actuator.
enum class DispersedParameter {
  /// Body mass, kg.
  kMassKg,
  /// Principal-axis moments Ixx, Iyy, Izz about the CoG, kg m^2.
  kMoiKgm2,
  /// Tensor off-diagonals Ixy, Ixz, Iyz, kg m^2.
  kPoiKgm2,
  /// CoG in the body frame (x, y, z), m.
  kCogBodyM,
  /// Separation command time, s.
  kTSepS,
  /// Delay from the command to the release, s.
  kTActS,
  /// Final stroke L_f of a stroke actuator, m.
  kStrokeM,
  /// Force at zero extension F_k of a stroke actuator, N.
  kFkN,
  /// Peak force F_max of a cosine actuator, N.
  kFMaxN,
  /// Initial attitude: a small rotation vector in the body axes (x, y, z), deg, applied after
  /// the nominal orientation (q = q_nominal * exp(rotation)). Upper stage and free payloads.
  kAttitudeDeg,
  /// Initial body rate (x, y, z), deg/s. Upper stage and free payloads.
  kRateBodyDps,
  /// AOCS gains of the upper stage: natural frequency of the attitude hold loop, rad/s ...
  kAocsNaturalFrequencyRadps,
  /// ... its damping ratio ...
  kAocsDampingRatio,
  /// ... the time constant of the rate loop, s ...
  kAocsRateTimeConstantS,
  /// ... and the torque limit per body axis (x, y, z), N m.
  kAocsTorqueLimitNm,
};

/// One line of the dispersions section.
struct DispersionEntry {
  /// Pattern over body names ('*' matches any run of characters): "nano_*", "upper_stage", "*".
  std::string target;
  DispersedParameter parameter = DispersedParameter::kMassKg;
  /// 1-sigma, in the parameter's unit, or as a fraction of the nominal when relative.
  double sigma = 0.0;
  bool relative = false;
  /// Resample draws beyond this many sigma (0: no truncation).
  double truncate_sigma = 0.0;
};

/// The dispersions, in file order (the order of the draws).
struct DispersionSpec {
  std::vector<DispersionEntry> entries;
};

}  // namespace mast
