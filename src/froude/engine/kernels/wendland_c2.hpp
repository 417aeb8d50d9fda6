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

  double w(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    const double t2 = t * t;
    return alpha * t2 * t2 * (2.0 * q + 1.0);
  }
  // (1/r) dW/dr, so that grad_i W_ij = grad_factor(r_ij) * (x_i - x_j). Finite at r = 0.
  double grad_factor(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return grad_coef * t * t * t;
  }
  double dw_dr(double r) const { return grad_factor(r) * r; }
};

}  // namespace froude
