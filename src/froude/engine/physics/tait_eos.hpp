// Tait equation of state (seed eq. 10; Monaghan 1994; Batchelor 1967):
//   P = B [ (rho / rho0)^gamma - 1 ],   B = c0^2 rho0 / gamma,
//   c  = c0 (rho / rho0)^((gamma - 1) / 2)   (the sound speed dP/drho; c0 (rho/rho0)^3 for gamma = 7),
// inverted for the hydrostatic start:  rho = rho0 (1 + P / B)^(1/gamma).
// c0 = coef_sound sqrt(g H) (seed-methods 7.1), so that c0 >= 10 v_max keeps density changes near 1 %.
#pragma once
#include <cmath>

namespace froude {

struct TaitEos {
  double rho0 = 1000.0, gamma = 7.0, c0 = 1.0, B = 0.0;
  bool gamma_is_7 = true;

  TaitEos() = default;
  TaitEos(double rho0_, double gamma_, double c0_)
      : rho0(rho0_), gamma(gamma_), c0(c0_), B(c0_ * c0_ * rho0_ / gamma_), gamma_is_7(gamma_ == 7.0) {}

  double pressure(double rho) const {
    const double x = rho / rho0;
    if (gamma_is_7) {
      const double x2 = x * x, x3 = x2 * x;
      return B * (x3 * x3 * x - 1.0);
    }
    return B * (std::pow(x, gamma) - 1.0);
  }
  double sound_speed(double rho) const {
    const double x = rho / rho0;
    if (gamma_is_7) return c0 * x * x * x;
    return c0 * std::pow(x, 0.5 * (gamma - 1.0));
  }
  double density(double p) const { return rho0 * std::pow(1.0 + p / B, 1.0 / gamma); }
};

}  // namespace froude
