// Wendland C2 kernel, the seed's "quintic" kernel (seed eq. 8; Wendland 1995):
//   W(q) = alpha_D (1 - q/2)^4 (2q + 1),  0 <= q = r/h <= 2,
//   alpha_D = 7 / (4 pi h^2) in 2D, 21 / (16 pi h^3) in 3D.
//   dW/dr = -(5 alpha_D / h) q (1 - q/2)^3.
// Support radius 2h. Pure: coefficients as plain data, no memory, no threads.
#pragma once
#include <numbers>

namespace froude {

template <int Dim>
struct WendlandC2 {
  static constexpr double support_factor = 2.0;  // support radius / h
  static constexpr const char* name = "wendland_c2";

  double h = 1.0, inv_h = 1.0, alpha = 0.0, grad_coef = 0.0;

  explicit WendlandC2(double smoothing_length) : h(smoothing_length), inv_h(1.0 / smoothing_length) {
    const double pi = std::numbers::pi;
    alpha = Dim == 2 ? 7.0 / (4.0 * pi * h * h) : 21.0 / (16.0 * pi * h * h * h);
    grad_coef = -5.0 * alpha * inv_h * inv_h;  // (1/r) dW/dr = grad_coef (1 - q/2)^3
  }
  double support() const { return support_factor * h; }

  // T: double, or float in the mixed-precision sweep (engine/mixed_pairs.hpp); written without early
  // returns so that a vectorised loop keeps them branch-free.
  template <class T>
  T w(T r) const {
    const T q = r * static_cast<T>(inv_h);
    const T t = T(1) - T(0.5) * q;
    const T t2 = t * t;
    return q >= T(2) ? T(0) : static_cast<T>(alpha) * t2 * t2 * (T(2) * q + T(1));
  }
  // (1/r) dW/dr, so that grad_i W_ij = grad_factor(r_ij) * (x_i - x_j). Finite at r = 0.
  template <class T>
  T grad_factor(T r) const {
    const T q = r * static_cast<T>(inv_h);
    const T t = T(1) - T(0.5) * q;
    return q >= T(2) ? T(0) : static_cast<T>(grad_coef) * t * t * t;
  }
  double dw_dr(double r) const { return grad_factor(r) * r; }
};

}  // namespace froude
