// Smoothing kernels (kernels/wendland_c2.hpp, kernels/cubic_spline.hpp) against independent references:
// normalisation by numerical quadrature, the analytic derivative by central finite differences of w(r),
// compact support, continuity of the piecewise cubic spline, the analytic normalisation constants and the
// discrete partition of unity on a regular lattice.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "froude/engine/kernels/cubic_spline.hpp"
#include "froude/engine/kernels/wendland_c2.hpp"

using namespace froude;

namespace {

constexpr double kPi = std::numbers::pi;

// Composite Simpson rule of f over [a, b] with n (even) intervals.
template <class F>
double simpson(F&& f, double a, double b, int n) {
  const double step = (b - a) / n;
  double s = f(a) + f(b);
  for (int k = 1; k < n; ++k) s += (k % 2 == 1 ? 4.0 : 2.0) * f(a + k * step);
  return s * step / 3.0;
}

// Integral of W over the plane (Dim = 2) or space (Dim = 3) for a radial kernel, as a radial integral
// split at q = 1 (where the cubic spline changes branch) so each piece is a smooth polynomial.
template <int Dim, class K>
double radial_integral(const K& k) {
  auto f = [&](double r) { return (Dim == 2 ? 2.0 * kPi * r : 4.0 * kPi * r * r) * k.w(r); };
  return simpson(f, 0.0, k.h, 2000) + simpson(f, k.h, 2.0 * k.h, 2000);
}

// Integral of W over the plane by a 2D Cartesian midpoint rule on a fine grid (not using radial
// symmetry): a second, independent quadrature.
template <class K>
double cartesian_integral_2d(const K& k, int n_per_h) {
  const double d = k.h / n_per_h, R = 2.0 * k.h;
  const int n = static_cast<int>(std::ceil(R / d));
  double s = 0.0;
  for (int i = -n; i < n; ++i)
    for (int j = -n; j < n; ++j) {
      const double x = (i + 0.5) * d, y = (j + 0.5) * d;
      s += k.w(std::sqrt(x * x + y * y));
    }
  return s * d * d;
}

template <class K>
void check_fd_derivative(const K& k) {
  // Reference: central finite difference (w(r + e) - w(r - e)) / (2e), e = 1e-6 h; truncation error
  // O(e^2 w''') and round-off O(1e-16 w / e) are both below 1e-8 of the derivative scale alpha / h.
  // Tolerance: 1e-6 relative to max(|dW/dr|, alpha / h * 1e-3) (the floor handles r -> 0 where dW/dr -> 0).
  const double e = 1e-6 * k.h;
  const double scale = k.alpha / k.h;
  const int n = 397;  // r = 2h k / n: never exactly q = 1
  for (int i = 1; i < n; ++i) {
    const double r = 2.0 * k.h * i / n;
    const double fd = (k.w(r + e) - k.w(r - e)) / (2.0 * e);
    const double an = k.grad_factor(r) * r;
    EXPECT_NEAR(an, fd, 1e-6 * std::max(std::abs(fd), 1e-3 * scale)) << "r/h = " << r / k.h;
    EXPECT_DOUBLE_EQ(k.dw_dr(r), an);
  }
  // The r -> 0 limit of (1/r) dW/dr is W''(0). Reference: the second difference
  // D(e) = 2 (w(e) - w(0)) / e^2 (W is even in r) has an O(e) error (both kernels have a q^3 term),
  // removed by Richardson extrapolation 2 D(e/2) - D(e) at e = 1e-3 h: residual O(e^2) ~ 1e-6,
  // round-off ~ 1e-10; tolerance 1e-5 relative.
  const double e0 = 1e-3 * k.h;
  auto D = [&](double ee) { return 2.0 * (k.w(ee) - k.w(0.0)) / (ee * ee); };
  const double w2 = 2.0 * D(0.5 * e0) - D(e0);
  EXPECT_NEAR(k.grad_factor(0.0), w2, 1e-5 * std::abs(w2));
  EXPECT_TRUE(std::isfinite(k.grad_factor(0.0)));
}

template <class K>
void check_support(const K& k) {
  const double R = 2.0 * k.h;
  EXPECT_DOUBLE_EQ(k.support(), R);
  // At r = 2h, q = r * (1/h) may round to 2 - 1 ulp, leaving (2 - q)^3 ~ 1e-47: zero to that rounding
  // (|W| <= 1e-30 alpha). The force sweep cuts pairs at r^2 >= (2h)^2, so this never enters a sum.
  EXPECT_LE(std::abs(k.w(R)), 1e-30 * k.alpha);
  EXPECT_LE(std::abs(k.dw_dr(R)), 1e-30 * k.alpha / k.h);
  // Beyond the support: exactly zero.
  for (double f : {1.0 + 1e-12, 1.001, 1.5, 3.0, 100.0}) {
    EXPECT_EQ(k.w(f * R), 0.0) << f;
    EXPECT_EQ(k.grad_factor(f * R), 0.0) << f;
  }
  // Continuous at the support edge: both functions vanish like (2 - q)^3 or faster, so just inside
  // (q = 2 - 1e-4) they are below 1e-10 of their scale (analytic: W ~ alpha (1e-4)^3 ... ).
  const double r = (2.0 - 1e-4) * k.h;
  EXPECT_LT(k.w(r), 1e-10 * k.alpha);
  EXPECT_LT(std::abs(k.grad_factor(r)) * r, 1e-7 * k.alpha / k.h);
  EXPECT_GT(k.w(r), 0.0);
}

// Discrete partition of unity (Monaghan 2005, "Smoothed particle hydrodynamics", Rep. Prog. Phys.,
// section 2: sum_j V_j W(x - x_j) ~ 1 on a regular lattice with h ~ 1.3 dx): the lattice sum at a point
// x0 over a square lattice of spacing dx with V_j = dx^2.
template <class K>
double lattice_sum_2d(const K& k, double dx, double ox, double oy) {
  double s = 0.0;
  for (int i = -6; i <= 6; ++i)
    for (int j = -6; j <= 6; ++j) {
      const double x = i * dx - ox, y = j * dx - oy;
      s += dx * dx * k.w(std::sqrt(x * x + y * y));
    }
  return s;
}

}  // namespace

TEST(Kernel, WendlandNormalisation2D3D) {
  // Reference: integral of W over R^Dim = 1. Simpson on a degree <= 7 polynomial with 2000 intervals
  // per piece: quadrature error < 1e-13; tolerance 1e-9 relative.
  for (double h : {0.013, 1.0, 2.7}) {
    EXPECT_NEAR(radial_integral<2>(WendlandC2<2>(h)), 1.0, 1e-9) << h;
    EXPECT_NEAR(radial_integral<3>(WendlandC2<3>(h)), 1.0, 1e-9) << h;
  }
  // Cartesian midpoint rule, 40 points per h: error O(d^2) ~ 1e-5; tolerance 1e-4.
  EXPECT_NEAR(cartesian_integral_2d(WendlandC2<2>(0.05), 40), 1.0, 1e-4);
}

TEST(Kernel, CubicSplineNormalisation2D3D) {
  for (double h : {0.013, 1.0, 2.7}) {
    EXPECT_NEAR(radial_integral<2>(CubicSpline<2>(h)), 1.0, 1e-9) << h;
    EXPECT_NEAR(radial_integral<3>(CubicSpline<3>(h)), 1.0, 1e-9) << h;
  }
  EXPECT_NEAR(cartesian_integral_2d(CubicSpline<2>(0.05), 40), 1.0, 1e-4);
}

TEST(Kernel, GradientMatchesFiniteDifference) {
  for (double h : {0.013, 1.0}) {
    check_fd_derivative(WendlandC2<2>(h));
    check_fd_derivative(WendlandC2<3>(h));
    check_fd_derivative(CubicSpline<2>(h));
    check_fd_derivative(CubicSpline<3>(h));
  }
}

TEST(Kernel, VanishAtAndBeyondSupport) {
  check_support(WendlandC2<2>(0.013));
  check_support(WendlandC2<3>(0.5));
  check_support(CubicSpline<2>(0.013));
  check_support(CubicSpline<3>(0.5));
}

TEST(Kernel, CubicSplineContinuousAtQEqualsOne) {
  // Reference: both branches of the Monaghan-Lattanzio spline give W(1) = alpha / 4 and
  // dW/dr(1) = -0.75 alpha / h; approaching q = 1 from either side must converge to these
  // (tolerance 1e-9 relative at q = 1 -+ 1e-10).
  for (double h : {0.013, 1.0}) {
    const CubicSpline<2> k(h);
    const double below = h * (1.0 - 1e-10), above = h * (1.0 + 1e-10);
    EXPECT_NEAR(k.w(below), 0.25 * k.alpha, 1e-9 * k.alpha);
    EXPECT_NEAR(k.w(above), 0.25 * k.alpha, 1e-9 * k.alpha);
    EXPECT_NEAR(k.w(h), 0.25 * k.alpha, 1e-12 * k.alpha);
    const double g = -0.75 * k.alpha / h;
    EXPECT_NEAR(k.dw_dr(below), g, 1e-9 * std::abs(g));
    EXPECT_NEAR(k.dw_dr(above), g, 1e-9 * std::abs(g));
    EXPECT_NEAR(k.dw_dr(h), g, 1e-12 * std::abs(g));
  }
}

TEST(Kernel, NormalisationConstantsAtOrigin) {
  // Reference: alpha_D from Wendland (1995) / Monaghan & Lattanzio (1985), and W(0) = alpha_D for both
  // (Wendland: (1 - 0)^4 (0 + 1) = 1; spline: 1 - 0 + 0 = 1). Tolerance 1e-14 relative.
  for (double h : {0.013, 0.5, 1.0}) {
    const double w2 = 7.0 / (4.0 * kPi * h * h), w3 = 21.0 / (16.0 * kPi * h * h * h);
    const double c2 = 10.0 / (7.0 * kPi * h * h), c3 = 1.0 / (kPi * h * h * h);
    EXPECT_NEAR(WendlandC2<2>(h).w(0.0), w2, 1e-14 * w2);
    EXPECT_NEAR(WendlandC2<3>(h).w(0.0), w3, 1e-14 * w3);
    EXPECT_NEAR(CubicSpline<2>(h).w(0.0), c2, 1e-14 * c2);
    EXPECT_NEAR(CubicSpline<3>(h).w(0.0), c3, 1e-14 * c3);
    EXPECT_NEAR(WendlandC2<2>(h).alpha, w2, 1e-14 * w2);
    EXPECT_NEAR(CubicSpline<2>(h).alpha, c2, 1e-14 * c2);
  }
  // One interior value by hand: Wendland at q = 1: alpha (1/2)^4 * 3 = 3 alpha / 16; spline at
  // q = 0.5: alpha (1 - 0.375 + 0.09375) = 0.71875 alpha.
  const WendlandC2<2> w(0.2);
  EXPECT_NEAR(w.w(0.2), 3.0 / 16.0 * w.alpha, 1e-14 * w.alpha);
  const CubicSpline<2> c(0.2);
  EXPECT_NEAR(c.w(0.1), 0.71875 * c.alpha, 1e-14 * c.alpha);
}

TEST(Kernel, LatticePartitionOfUnity) {
  // Reference: SPH partition of unity on a regular lattice (see lattice_sum_2d): sum_j dx^2 W = 1 for
  // h = 1.3 dx, at a lattice node and at off-lattice points. Tolerance: 1 % for the cubic spline. The
  // Wendland C2 kernel at h = 1.3 dx sums to 1.0105 at a lattice node (checked independently with a
  // separate brute-force script; the deviation falls with h/dx: 1.038 at h = dx, 1.005 at h = 1.5 dx),
  // so its tolerance is 1.5 %, with the node value pinned to 1.0105 +- 0.0005.
  const double dx = 0.01, h = 1.3 * dx;
  const WendlandC2<2> wk(h);
  const CubicSpline<2> ck(h);
  for (double ox : {0.0, 0.25, 0.5})
    for (double oy : {0.0, 0.3, 0.5}) {
      EXPECT_NEAR(lattice_sum_2d(wk, dx, ox * dx, oy * dx), 1.0, 0.015) << ox << " " << oy;
      EXPECT_NEAR(lattice_sum_2d(ck, dx, ox * dx, oy * dx), 1.0, 0.01) << ox << " " << oy;
    }
  EXPECT_NEAR(lattice_sum_2d(wk, dx, 0.0, 0.0), 1.0105, 0.0005);
  // Finer relative resolution converges towards 1: at h = 2 dx within 0.5 % for both kernels.
  for (double ox : {0.0, 0.5}) {
    EXPECT_NEAR(lattice_sum_2d(WendlandC2<2>(2.0 * dx), dx, ox * dx, ox * dx), 1.0, 0.005) << ox;
    EXPECT_NEAR(lattice_sum_2d(CubicSpline<2>(2.0 * dx), dx, ox * dx, ox * dx), 1.0, 0.005) << ox;
  }
}
