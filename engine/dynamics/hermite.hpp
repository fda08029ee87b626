#pragma once
// Hermite interpolation on [0, h] at s = t / h in [0, 1]: quintic from value, first and second
// derivative at both ends (the reference orbit's nodes, a free body's nodes), cubic from value
// and first derivative.

namespace mast {

/// Quintic Hermite: x(s h) from x, x', x'' at s = 0 (x0, d0, a0) and s = 1 (x1, d1, a1).
template <class V>
V quintic_hermite(const V& x0, const V& d0, const V& a0, const V& x1, const V& d1, const V& a1,
                  double h, double s) {
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  const double h0 = 1.0 - 10.0 * s3 + 15.0 * s4 - 6.0 * s5;
  const double h1 = s - 6.0 * s3 + 8.0 * s4 - 3.0 * s5;
  const double h2 = 0.5 * s2 - 1.5 * s3 + 1.5 * s4 - 0.5 * s5;
  const double h3 = 10.0 * s3 - 15.0 * s4 + 6.0 * s5;
  const double h4 = -4.0 * s3 + 7.0 * s4 - 3.0 * s5;
  const double h5 = 0.5 * s3 - s4 + 0.5 * s5;
  return h0 * x0 + h1 * h * d0 + h2 * h * h * a0 + h3 * x1 + h4 * h * d1 + h5 * h * h * a1;
}

/// The derivative d/dt of quintic_hermite at s (t = s h).
template <class V>
V quintic_hermite_rate(const V& x0, const V& d0, const V& a0, const V& x1, const V& d1,
                       const V& a1, double h, double s) {
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s;
  const double h0 = -30.0 * s2 + 60.0 * s3 - 30.0 * s4;
  const double h1 = 1.0 - 18.0 * s2 + 32.0 * s3 - 15.0 * s4;
  const double h2 = s - 4.5 * s2 + 6.0 * s3 - 2.5 * s4;
  const double h3 = 30.0 * s2 - 60.0 * s3 + 30.0 * s4;
  const double h4 = -12.0 * s2 + 28.0 * s3 - 15.0 * s4;
  const double h5 = 1.5 * s2 - 4.0 * s3 + 2.5 * s4;
  return (h0 / h) * x0 + h1 * d0 + h2 * h * a0 + (h3 / h) * x1 + h4 * d1 + h5 * h * a1;
}

/// Cubic Hermite: x(s h) from x, x' at s = 0 (x0, d0) and s = 1 (x1, d1).
template <class V>
V cubic_hermite(const V& x0, const V& d0, const V& x1, const V& d1, double h, double s) {
  const double s2 = s * s, s3 = s2 * s;
  return (2.0 * s3 - 3.0 * s2 + 1.0) * x0 + (s3 - 2.0 * s2 + s) * h * d0 +
         (-2.0 * s3 + 3.0 * s2) * x1 + (s3 - s2) * h * d1;
}

}  // namespace mast
