// Tait equation of state (physics/tait_eos.hpp) against its analytic form (Monaghan 1994; Batchelor 1967):
// P = B [(rho/rho0)^gamma - 1], B = c0^2 rho0 / gamma, c = sqrt(dP/drho), rho = rho0 (1 + P/B)^(1/gamma).
#include <gtest/gtest.h>

#include <cmath>

#include "froude/engine/physics/tait_eos.hpp"

using namespace froude;

TEST(Eos, CoefficientB) {
  // Reference: B = c0^2 rho0 / gamma (seed eq. 10), tolerance 1e-15 relative.
  for (double gamma : {7.0, 1.4, 3.0}) {
    const TaitEos e(1000.0, gamma, 14.0);
    const double B = 14.0 * 14.0 * 1000.0 / gamma;
    EXPECT_NEAR(e.B, B, 1e-15 * B) << gamma;
    EXPECT_EQ(e.gamma_is_7, gamma == 7.0);
    // At the reference density: P = 0 and c = c0 exactly.
    EXPECT_EQ(e.pressure(1000.0), 0.0);
    EXPECT_DOUBLE_EQ(e.sound_speed(1000.0), 14.0);
  }
}

TEST(Eos, DensityInvertsPressure) {
  // Reference: density(pressure(rho)) = rho (exact inverse), tolerance 1e-12 relative,
  // for rho in [980, 1030] on both code paths (gamma = 7 fast path and the std::pow path).
  for (double gamma : {7.0, 1.4, 3.0}) {
    const TaitEos e(1000.0, gamma, 44.3);
    for (int k = 0; k <= 500; ++k) {
      const double rho = 980.0 + 50.0 * k / 500.0;
      EXPECT_NEAR(e.density(e.pressure(rho)), rho, 1e-12 * rho) << "gamma " << gamma << " rho " << rho;
    }
  }
}

TEST(Eos, Gamma7FastPathEqualsPowForm) {
  // Reference: B ((rho/rho0)^7 - 1) with std::pow, and the same object with the fast path switched off.
  // Tolerance: 1e-14 B (a few ulp of B (rho/rho0)^7; the subtraction of 1 makes a relative test on P
  // near rho0 meaningless).
  const double rho0 = 1000.0, c0 = 30.0;
  const TaitEos fast(rho0, 7.0, c0);
  ASSERT_TRUE(fast.gamma_is_7);
  TaitEos slow = fast;
  slow.gamma_is_7 = false;
  const double B = c0 * c0 * rho0 / 7.0;
  for (int k = 0; k <= 400; ++k) {
    const double rho = 950.0 + 100.0 * k / 400.0;
    const double ref = B * (std::pow(rho / rho0, 7.0) - 1.0);
    EXPECT_NEAR(fast.pressure(rho), ref, 1e-14 * B) << rho;
    EXPECT_NEAR(slow.pressure(rho), ref, 1e-14 * B) << rho;
    // c = c0 x^3 for gamma = 7, against pow(x, (gamma - 1) / 2).
    const double cref = c0 * std::pow(rho / rho0, 3.0);
    EXPECT_NEAR(fast.sound_speed(rho), cref, 1e-14 * cref) << rho;
    EXPECT_NEAR(slow.sound_speed(rho), cref, 1e-14 * cref) << rho;
  }
}

TEST(Eos, SoundSpeedIsSqrtDpDrho) {
  // Reference: central finite difference dP/drho ~ (P(rho + d) - P(rho - d)) / (2 d), d = 1e-3 kg/m^3:
  // truncation ~ d^2 P''' / 6 ~ 1e-11 relative, round-off ~ 1e-16 B / d ~ 1e-10 relative;
  // tolerance 1e-7 relative on c^2.
  for (double gamma : {7.0, 1.4, 3.0}) {
    const TaitEos e(1000.0, gamma, 25.0);
    for (int k = 0; k <= 50; ++k) {
      const double rho = 980.0 + k;
      const double d = 1e-3;
      const double dpdrho = (e.pressure(rho + d) - e.pressure(rho - d)) / (2.0 * d);
      const double c = e.sound_speed(rho);
      EXPECT_NEAR(c * c, dpdrho, 1e-7 * dpdrho) << "gamma " << gamma << " rho " << rho;
    }
  }
}
