// Cubic B-spline kernel (Monaghan & Lattanzio 1985), support 2h:
//   W(q) = alpha_D [1 - 1.5 q^2 + 0.75 q^3]   for 0 <= q < 1,
//          alpha_D [0.25 (2 - q)^3]           for 1 <= q < 2,
//   alpha_D = 10 / (7 pi h^2) in 2D, 1 / (pi h^3) in 3D.
//   dW/dr = (alpha_D / h) (-3 q + 2.25 q^2)  for q < 1,  (alpha_D / h)(-0.75 (2 - q)^2) for 1 <= q < 2.
// The tensile correction (Monaghan 2000) that SPHysics applies with this kernel is not implemented.
#pragma once
#include <numbers>

namespace froude {

template <int Dim>
struct CubicSpline {
  static constexpr double support_factor = 2.0;
  static constexpr const char* name = "cubic_spline";

  double h = 1.0, inv_h = 1.0, alpha = 0.0;

  explicit CubicSpline(double smoothing_length) : h(smoothing_length), inv_h(1.0 / smoothing_length) {
    const double pi = std::numbers::pi;
    alpha = Dim == 2 ? 10.0 / (7.0 * pi * h * h) : 1.0 / (pi * h * h * h);
  }
  double support() const { return support_factor * h; }

  // T: double, or float in the mixed-precision sweep (engine/mixed_pairs.hpp); written as selects so
  // that a vectorised loop keeps them branch-free.
  template <class T>
  T w(T r) const {
    const T q = r * static_cast<T>(inv_h);
    const T a = static_cast<T>(alpha);
    const T t = T(2) - q;
    const T inner = a * (T(1) - T(1.5) * q * q + T(0.75) * q * q * q);
    const T outer = a * T(0.25) * t * t * t;
    return q >= T(2) ? T(0) : (q < T(1) ? inner : outer);
  }
  // (1/r) dW/dr; finite at r = 0 (limit -3 alpha / h^2).
  template <class T>
  T grad_factor(T r) const {
    const T q = r * static_cast<T>(inv_h);
    const T c = static_cast<T>(alpha * inv_h * inv_h);
    const T t = T(2) - q;
    const T inner = c * (T(-3) + T(2.25) * q);
    const T outer = c * (T(-0.75) * t * t) / (q > T(0) ? q : T(1));
    return q >= T(2) ? T(0) : (q < T(1) ? inner : outer);
  }
  double dw_dr(double r) const { return grad_factor(r) * r; }
};

}  // namespace froude
