#pragma once
// The project's portable random numbers: a splitmix64 stream, uniforms in (0, 1) and standard
// normals from the Marsaglia polar method on top of it, so that every draw is the same with
// every standard library (std::normal_distribution is not), thread count and shard.

#include <cstdint>

namespace mast {

/// The 64-bit splitmix64 finaliser (a bijective mixer).
std::uint64_t mix64(std::uint64_t z);

/// A seeded generator: splitmix64 stream, uniforms in (0, 1), standard normals (Marsaglia polar
/// method; one normal per accepted pair, the second is discarded so every draw starts fresh).
/// Its whole state is one 64-bit word: copying it saves it.
class DrawEngine {
 public:
  DrawEngine() = default;
  explicit DrawEngine(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next_u64();
  /// Uniform in the open interval (0, 1), 53 bits.
  double uniform();
  /// Standard normal.
  double normal();

 private:
  std::uint64_t state_ = 0;
};

}  // namespace mast
