// The project's portable random numbers (core/draw_engine.cpp).

#include "core/draw_engine.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>

using namespace mast;

TEST_CASE("draw engine: splitmix64's published first outputs for seed 0") {
  // reference values of splitmix64 (Vigna's splitmix64.c) from state 0
  DrawEngine rng(0);
  CHECK(rng.next_u64() == 0xE220A8397B1DCDAFull);
  CHECK(rng.next_u64() == 0x6E789E6AA1B965F4ull);
  CHECK(rng.next_u64() == 0x06C45D188009454Full);
}

TEST_CASE("draw engine: the state is one word: a copy continues the same stream") {
  DrawEngine a(42);
  for (int i = 0; i < 5; ++i) a.normal();
  DrawEngine b = a;
  for (int i = 0; i < 100; ++i) CHECK(a.normal() == b.normal());
  DrawEngine c(43);
  CHECK(c.normal() != DrawEngine(42).normal());
}

TEST_CASE("draw engine: uniforms lie in (0, 1) with mean 1/2 and variance 1/12") {
  DrawEngine rng(7);
  constexpr int n = 100000;
  double s1 = 0.0, s2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    REQUIRE(u > 0.0);
    REQUIRE(u < 1.0);
    s1 += u;
    s2 += u * u;
  }
  const double mean = s1 / n;
  // standard error of the mean: sqrt(1/12 / n) = 9.1e-4
  CHECK(std::abs(mean - 0.5) < 4.0 * 9.2e-4);
  CHECK(s2 / n - mean * mean == doctest::Approx(1.0 / 12.0).epsilon(0.02));
}

TEST_CASE("draw engine: the normals (polar method) are standard") {
  DrawEngine rng(12345);
  constexpr int n = 200000;
  double s1 = 0, s2 = 0, s4 = 0;
  int beyond3 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = rng.normal();
    s1 += z;
    s2 += z * z;
    s4 += z * z * z * z;
    beyond3 += std::abs(z) > 3.0;
  }
  CHECK(std::abs(s1 / n) < 4.0 / std::sqrt(double(n)));
  CHECK(s2 / n == doctest::Approx(1.0).epsilon(0.01));
  CHECK(s4 / n == doctest::Approx(3.0).epsilon(0.03));
  // P(|z| > 3) = 0.0026998
  CHECK(double(beyond3) / n == doctest::Approx(0.0027).epsilon(0.15));
}
