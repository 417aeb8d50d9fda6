// The SPH force sweep (engine/sph_system.cpp) on free fluid (no walls, no gravity):
//  - linear and angular momentum conservation of the pairwise-antisymmetric pressure + artificial
//    viscosity forces (Monaghan 1992, 2005: sum_i m_i dv_i/dt = 0 and sum_i m_i x_i x dv_i/dt = 0 for
//    central pair forces), and of the XSPH correction (Monaghan 1989: sum_i m_i (dx_i/dt - v_i) = 0);
//  - every rate against a brute-force O(N^2) evaluation of seed eqs. 4-6;
//  - a uniform lattice at rest feels no pressure force in its interior (partition of unity gradient).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "flat_bed.hpp"
#include "froude/engine/kernels/cubic_spline.hpp"
#include "froude/engine/kernels/wendland_c2.hpp"
#include "froude/engine/particles/particle_set.hpp"
#include "froude/engine/sph_system.hpp"

using namespace froude;

namespace {

constexpr double kDx = 0.01, kRho0 = 1000.0, kC0 = 20.0;

SphParams<2> make_params(double alpha, double xsph) {
  SphParams<2> p;
  p.dx = kDx;
  p.h = 1.3 * kDx;
  p.gravity = Vec2{{0.0, 0.0}};
  p.eos = TaitEos(kRho0, 7.0, kC0);
  p.alpha = alpha;
  p.xsph_eps = xsph;
  p.walls = WallKind::dynamic;
  p.cfl = 0.2;
  p.grid_lo = Vec2{{-0.1, -0.1}};
  p.grid_hi = Vec2{{0.35, 0.35}};
  p.domain_lo = p.grid_lo;
  p.domain_hi = p.grid_hi;
  return p;
}

// An nx x nz square lattice of spacing dx; `jitter` (fraction of dx) perturbs positions, `dv` and
// `drho_rel` give random velocities in [-dv, dv]^2 and densities rho0 (1 +- drho_rel); mass = rho dx^2.
FluidSet<2> make_lattice(int nx, int nz, double jitter, double dv, double drho_rel, double rho_uniform,
                         std::uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  FluidSet<2> f;
  f.resize(static_cast<std::size_t>(nx * nz));
  std::size_t i = 0;
  for (int iz = 0; iz < nz; ++iz)
    for (int ix = 0; ix < nx; ++ix, ++i) {
      f.x[i] = Vec2{{(ix + 0.5) * kDx + jitter * kDx * u(rng), (iz + 0.5) * kDx + jitter * kDx * u(rng)}};
      f.v[i] = Vec2{{dv * u(rng), dv * u(rng)}};
      f.vmove[i] = f.v[i];
      f.rho[i] = rho_uniform * (1.0 + drho_rel * u(rng));
      f.mass[i] = f.rho[i] * kDx * kDx;
      f.id[i] = static_cast<std::int64_t>(i);
    }
  return f;
}

double cross(const Vec2& a, const Vec2& b) { return a[0] * b[1] - a[1] * b[0]; }

template <class Kernel>
void check_conservation(double xsph) {
  const SphParams<2> prm = make_params(0.1, xsph);
  SphSystem<2, Kernel> sys(prm, make_lattice(20, 20, 0.1, 0.5, 0.01, kRho0, 7u), WallSet<2>{});
  sys.sweep();
  const auto& f = sys.fluid();
  Vec2 P{}, X{};
  double P_abs = 0.0, L = 0.0, L_abs = 0.0, X_abs = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    P += f.mass[i] * f.acc[i];
    P_abs += f.mass[i] * norm(f.acc[i]);
    L += f.mass[i] * cross(f.x[i], f.acc[i]);
    L_abs += f.mass[i] * norm(f.x[i]) * norm(f.acc[i]);
    X += f.mass[i] * (f.vmove[i] - f.v[i]);
    X_abs += f.mass[i] * norm(f.vmove[i] - f.v[i]);
  }
  ASSERT_GT(P_abs, 0.0);
  // Reference: exact conservation (pairwise equal and opposite forces); tolerance 1e-12 relative to the
  // sum of magnitudes (round-off of ~400 x 20 pair terms).
  EXPECT_LT(norm(P) / P_abs, 1e-12) << Kernel::name;
  // Pair forces along r_ij: no torque.
  EXPECT_LT(std::abs(L) / L_abs, 1e-12) << Kernel::name;
  if (xsph > 0.0) {
    ASSERT_GT(X_abs, 0.0);
    EXPECT_LT(norm(X) / X_abs, 1e-12) << Kernel::name;
  } else {
    EXPECT_EQ(X_abs, 0.0);
  }
}

// Brute-force reference of one sweep, written from seed eqs. 4-6 and 9 (Monaghan 1992, 1989):
//   dv_i/dt = -sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad_i W_ij,
//   Pi_ij = -alpha cbar mu / rhobar for v_ij.r_ij < 0, mu = h v_ij.r_ij / (r^2 + 0.01 h^2),
//   drho_i/dt = sum_j m_j v_ij . grad_i W_ij,  dx_i/dt = v_i + eps sum_j m_j / rhobar (v_j - v_i) W_ij,
// over all pairs j != i with r < 2h, grad_i W = (dW/dr) r_ij / r.
// mixed: the sweep in mixed precision (numerics.precision = "mixed", engine/mixed_pairs.hpp), whose pair
// arithmetic is in float: tolerance 5e-6 of the largest rate instead of 1e-10 (float's 6e-8 over the
// sums of about 25 pair terms with their cancellation; measured: below 4e-7).
template <class Kernel>
void check_against_brute_force(double xsph, bool mixed = false) {
  SphParams<2> prm = make_params(0.1, xsph);
  prm.mixed_precision = mixed;
  SphSystem<2, Kernel> sys(prm, make_lattice(16, 18, 0.15, 0.5, 0.01, kRho0, 9u), WallSet<2>{});
  sys.sweep();
  const auto& f = sys.fluid();
  const Kernel K(prm.h);
  const TaitEos& eos = prm.eos;
  const double h = prm.h, alpha = prm.alpha;
  const std::size_t n = f.size();
  double amax = 0.0, dmax = 0.0, xmax = 0.0;
  std::vector<Vec2> a(n), xs(n);
  std::vector<double> dr(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double Pi = eos.pressure(f.rho[i]), ci = eos.sound_speed(f.rho[i]);
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const Vec2 rij = f.x[i] - f.x[j];
      const double r = norm(rij);
      if (r >= 2.0 * h) continue;
      const Vec2 gradW = (K.dw_dr(r) / r) * rij;
      const Vec2 vij = f.v[i] - f.v[j];
      const double vr = dot(vij, rij);
      const double Pj = eos.pressure(f.rho[j]), cj = eos.sound_speed(f.rho[j]);
      double visc = 0.0;
      if (vr < 0.0) {
        const double mu = h * vr / (r * r + 0.01 * h * h);
        visc = -alpha * 0.5 * (ci + cj) * mu / (0.5 * (f.rho[i] + f.rho[j]));
      }
      const double s = Pi / (f.rho[i] * f.rho[i]) + Pj / (f.rho[j] * f.rho[j]) + visc;
      a[i] -= (f.mass[j] * s) * gradW;
      dr[i] += f.mass[j] * dot(vij, gradW);
      xs[i] += (xsph * f.mass[j] / (0.5 * (f.rho[i] + f.rho[j])) * K.w(r)) * (f.v[j] - f.v[i]);
    }
    amax = std::max(amax, norm(a[i]));
    dmax = std::max(dmax, std::abs(dr[i]));
    xmax = std::max(xmax, norm(xs[i]));
  }
  ASSERT_GT(amax, 0.0);
  ASSERT_GT(dmax, 0.0);
  // Tolerance 1e-10 of the largest rate (summation order and rounding differ).
  const double tol = mixed ? 5e-6 : 1e-10;
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_LT(norm(f.acc[i] - a[i]), tol * amax) << Kernel::name << " particle " << i;
    EXPECT_NEAR(f.drho[i], dr[i], tol * dmax) << Kernel::name << " particle " << i;
    EXPECT_LE(norm(f.vmove[i] - (f.v[i] + xs[i])), tol * std::max(xmax, 1e-300)) << Kernel::name << " particle " << i;
    worst = std::max({worst, norm(f.acc[i] - a[i]) / amax, std::abs(f.drho[i] - dr[i]) / dmax});
  }
  if (mixed) ::testing::Test::RecordProperty(std::string("worst_relative_") + Kernel::name, std::to_string(worst * 1e6) + "e-6");
  EXPECT_EQ(sys.sweeps(), 1);
}

template <class Kernel>
void check_uniform_lattice_interior() {
  // 21 x 21 square lattice at rest with uniform density 1005 (P = B (1.005^7 - 1) > 0).
  const SphParams<2> prm = make_params(0.1, 0.0);
  const double rho = 1005.0;
  SphSystem<2, Kernel> sys(prm, make_lattice(21, 21, 0.0, 0.0, 0.0, rho, 1u), WallSet<2>{});
  sys.sweep();
  const auto& f = sys.fluid();
  const double p = prm.eos.pressure(rho);
  const double scale = p / (rho * prm.h);  // pressure-gradient acceleration scale P / (rho h)
  ASSERT_GT(scale, 0.0);
  auto find = [&](int ix, int iz) {
    const Vec2 target{{(ix + 0.5) * kDx, (iz + 0.5) * kDx}};
    for (std::size_t i = 0; i < f.size(); ++i)
      if (norm(f.x[i] - target) < 1e-9) return i;
    ADD_FAILURE() << "no particle at " << ix << "," << iz;
    return std::size_t{0};
  };
  // Reference: for a particle whose whole support (2h = 2.6 dx) lies inside the lattice, the symmetric
  // neighbourhood gives sum_j m_j grad_i W_ij = 0 (discrete partition-of-unity gradient on a regular
  // lattice); tolerance 1e-3 of P / (rho h).
  for (auto [ix, iz] : {std::pair{10, 10}, std::pair{3, 3}, std::pair{4, 7}, std::pair{17, 12}}) {
    const std::size_t i = find(ix, iz);
    EXPECT_LT(norm(f.acc[i]) / scale, 1e-3) << Kernel::name << " at " << ix << "," << iz;
    EXPECT_EQ(f.drho[i], 0.0);  // at rest: v_ij = 0 exactly
  }
  // Control: a corner particle (missing neighbours outside the block) is pushed outward by O(P/(rho h)).
  const std::size_t c = find(0, 0);
  EXPECT_GT(norm(f.acc[c]) / scale, 0.1) << Kernel::name;
  EXPECT_LT(f.acc[c][0], 0.0);
  EXPECT_LT(f.acc[c][1], 0.0);
}

}  // namespace

TEST(Momentum, ConservedWendland) { check_conservation<WendlandC2<2>>(0.0); }
TEST(Momentum, ConservedCubicSpline) { check_conservation<CubicSpline<2>>(0.0); }
TEST(Momentum, ConservedWithXsph) {
  check_conservation<WendlandC2<2>>(0.5);
  check_conservation<CubicSpline<2>>(0.5);
}

TEST(Momentum, SweepMatchesBruteForce) {
  check_against_brute_force<WendlandC2<2>>(0.0);
  check_against_brute_force<CubicSpline<2>>(0.0);
  check_against_brute_force<WendlandC2<2>>(0.5);
}

TEST(Momentum, MixedPrecisionSweepMatchesBruteForce) {
  check_against_brute_force<WendlandC2<2>>(0.0, true);
  check_against_brute_force<CubicSpline<2>>(0.0, true);
  check_against_brute_force<WendlandC2<2>>(0.5, true);
}

// The mixed-precision sweep against the double one with every fluid-fluid term on (pressure, artificial
// and laminar viscosity, SPS stress and its velocity gradient, delta-SPH with the hydrostatic term, XSPH)
// and gravity, over a dynamic bed, on a disordered moving lattice: two sweeps (the second reads the SPS
// stress of the first). The double sweep is the reference (checked above against the brute force and
// the method of planes). Tolerance 5e-6 of the largest rate of each kind (float pair arithmetic; measured:
// below 4e-7).
TEST(Momentum, MixedPrecisionMatchesDoubleWithEveryTerm) {
  auto build = [](bool mixed) {
    SphParams<2> prm = make_params(0.1, 0.3);
    prm.gravity = Vec2{{0.0, -9.81}};
    prm.nu = 1e-3;
    prm.sps = true;
    prm.sps_model = SpsModel(kDx);
    prm.diffusion = DensityDiffusionTerm{2.0 * 0.1 * 1.3 * kDx * kC0, kRho0 / (kC0 * kC0)};
    prm.mixed_precision = mixed;
    // Monaghan-Kos coefficients that would push hard, so that dynamic walls routed to that branch fail.
    prm.mk.h = prm.h;
    prm.mk.c0 = kC0;
    prm.mk.h_swl = 0.2;
    prm.mk.nu_wall = 1e-3;
    return SphSystem<2, WendlandC2<2>>(prm, make_lattice(18, 16, 0.15, 0.5, 0.01, kRho0, 11u),
                                       test::flat_bed(-5, 23, 3, kDx, kRho0, kC0,
                                                      [](const Vec2& x) { return kRho0 * (1.0 + 0.01 * std::sin(40.0 * x[0])); }));
  };
  auto d = build(false), m = build(true);
  for (int k = 0; k < 2; ++k) {
    d.sweep();
    m.sweep();
  }
  const auto& fd = d.fluid();
  const auto& fm = m.fluid();
  ASSERT_EQ(fd.size(), fm.size());
  double amax = 0.0, dmax = 0.0, xmax = 0.0, tmax = 0.0;
  for (std::size_t i = 0; i < fd.size(); ++i) {
    amax = std::max(amax, norm(fd.acc[i]));
    dmax = std::max(dmax, std::abs(fd.drho[i]));
    xmax = std::max(xmax, norm(fd.vmove[i] - fd.v[i]));
    for (double t : fd.tau[i]) tmax = std::max(tmax, std::abs(t));
  }
  ASSERT_GT(amax * dmax * xmax * tmax, 0.0);
  double worst = 0.0;
  for (std::size_t i = 0; i < fd.size(); ++i) {
    ASSERT_EQ(fd.id[i], fm.id[i]);
    EXPECT_LT(norm(fd.acc[i] - fm.acc[i]), 5e-6 * amax) << "particle " << i;
    EXPECT_NEAR(fd.drho[i], fm.drho[i], 5e-6 * dmax) << "particle " << i;
    EXPECT_LT(norm(fd.vmove[i] - fm.vmove[i]), 5e-6 * xmax) << "particle " << i;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(fd.tau[i][c], fm.tau[i][c], 5e-6 * tmax) << "particle " << i;
    worst = std::max({worst, norm(fd.acc[i] - fm.acc[i]) / amax, std::abs(fd.drho[i] - fm.drho[i]) / dmax,
                      norm(fd.vmove[i] - fm.vmove[i]) / xmax});
  }
  ::testing::Test::RecordProperty("worst_relative", std::to_string(worst * 1e6) + "e-6");
}

TEST(Momentum, UniformLatticeInteriorFeelsNoPressureForce) {
  check_uniform_lattice_interior<WendlandC2<2>>();
  check_uniform_lattice_interior<CubicSpline<2>>();
}

// Method of planes (SphSystem::plane_stress_x): Newton's third law makes the force on a slab X_a < x <= X_b
// of fluid and wall particles exactly the flux difference through its two faces,
//   sum_slab-fluid m_i (dv_i/dt)_x + sum_slab-walls F_k,x = T(X_a) - T(X_b),
// T the pair force of the upstream particles on the downstream ones across a plane (fluid-fluid and
// fluid-wall pairs), F_k the fluid's force on wall particle k (wall_forces). Checked on a disordered,
// moving lattice over a three-layer dynamic bed whose density is off hydrostatic, with every momentum
// term on (pressure, artificial and laminar viscosity with the no-slip wall, SPS), against the sweep's own
// accelerations (no gravity: dv/dt is the pair forces' part). A plane upstream of all particles carries
// nothing. Reference: exact identity, tolerance 1e-10 of the largest flux (round-off).
TEST(Momentum, MethodOfPlanesFluxDifferenceIsTheSlabForce) {
  SphParams<2> prm = make_params(0.1, 0.0);
  prm.nu = 1e-3;
  prm.sps = true;
  prm.sps_model = SpsModel(kDx);
  std::mt19937_64 rng(5u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const WallSet<2> w = test::flat_bed(-2, 22, 3, kDx, kRho0, kC0, [&](const Vec2&) { return kRho0 * (1.0 + 0.01 * (1.0 + u(rng))); });
  SphSystem<2, WendlandC2<2>> sys(prm, make_lattice(20, 16, 0.15, 0.5, 0.01, kRho0, 11u), w);
  sys.sweep();  // the SPS stress the next sweep reads
  const double x0 = -0.045, wd = 0.023;
  const std::size_t np = 11;  // planes from -0.045 (upstream of fluid and bed) to 0.185 (inside the 0.2 m lattice)
  const auto T = sys.plane_stress_x(x0, wd, np);
  const auto Fw = sys.wall_forces();
  sys.sweep();  // the same state and stress: the accelerations the planes' pair forces add up to
  const auto& f = sys.fluid();
  const auto& ws = sys.walls();
  EXPECT_EQ(T[0], 0.0);
  double T_max = 0.0, Fw_abs = 0.0;
  for (double t : T) T_max = std::max(T_max, std::abs(t));
  for (const auto& v : Fw) Fw_abs += std::abs(v[0]);
  ASSERT_GT(T_max, 0.0);
  ASSERT_GT(Fw_abs, 0.0);
  for (std::size_t p = 0; p + 1 < np; ++p) {
    const double xa = x0 + static_cast<double>(p) * wd, xb = xa + wd;
    double F = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (f.x[i][0] > xa && f.x[i][0] <= xb) F += f.mass[i] * f.acc[i][0];
    for (std::size_t k = 0; k < ws.size(); ++k)
      if (ws.x[k][0] > xa && ws.x[k][0] <= xb) F += Fw[k][0];
    EXPECT_NEAR(F, T[p] - T[p + 1], 1e-10 * T_max) << "slab " << xa << ".." << xb;
  }
}
