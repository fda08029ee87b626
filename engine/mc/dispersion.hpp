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
#include "scenario/dispersion_names.hpp"
#include "scenario/dispersion_spec.hpp"
#include "scenario/scenario.hpp"

namespace mast {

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
/// The scenario of run `run`: a copy of sc with every dispersion drawn and applied. Records the
/// drawn values in out (cleared first); the AOCS sensing noise is seeded from the run's seed
/// (aocs_noise_seed). Each drawn value is re-drawn until the rules of scenario/validate.hpp
/// hold for it; throws DispersionError if a draw keeps breaking them.
std::shared_ptr<Scenario> apply_dispersions(const Scenario& sc, std::uint64_t campaign_seed,
                                            std::int64_t run, DrawRecord& out);

}  // namespace mast
