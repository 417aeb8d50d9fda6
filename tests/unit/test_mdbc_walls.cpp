// mDBC walls (numerics.wall_density = "mdbc"; engine/mdbc_walls.cpp; English et al. 2022). The
// reference is the first-order consistency of the corrected interpolation (Liu & Liu 2006): it
// reproduces a linear field exactly, so over a fluid lattice whose density is linear in x and z each
// one-sided wall particle's density is that field extrapolated to the particle, to round-off, though
// the ghost's kernel support is cut by the wall. Shepard's zeroth order, the fallback, would miss the
// gradient by (z_g - z_w) drho/dz: 2 % of rho0 at the deepest layer here, so the tolerance (1e-9 rho0)
// separates the two.
#include <gtest/gtest.h>

#include <cmath>

#include "flat_bed.hpp"
#include "froude/engine/kernels/wendland_c2.hpp"
#include "froude/engine/sph_system.hpp"

using namespace froude;

namespace {

constexpr double kDx = 0.01, kRho0 = 1000.0, kC0 = 20.0;
constexpr double kGz = -8.0, kGx = 0.5;  // the field's slopes, kg/m^3 per m (z: about 40 m of head under c0 = 20)

double field(const Vec2& x) { return kRho0 + kGz * 100.0 * x[1] + kGx * 100.0 * x[0]; }

SphSystem<2, WendlandC2<2>> make_system(bool mdbc, double floor) {
  SphParams<2> p = test::bed_params(kDx, kRho0, kC0, floor, Vec2{{-0.1, -0.1}}, Vec2{{0.45, 0.35}});
  p.mdbc = mdbc;
  FluidSet<2> f;
  const int nx = 30, nz = 12;
  f.resize(nx * nz);
  for (int iz = 0, i = 0; iz < nz; ++iz)
    for (int ix = 0; ix < nx; ++ix, ++i) {
      f.x[i] = Vec2{{(ix + 0.5) * kDx, (iz + 0.5) * kDx}};
      f.rho[i] = field(f.x[i]);
      f.mass[i] = f.rho[i] * kDx * kDx;
      f.id[i] = i;
    }
  return SphSystem<2, WendlandC2<2>>(p, f, test::flat_bed(-4, 34, 3, kDx, kRho0, kC0, [](const Vec2&) { return kRho0; }));
}

// The bed's particles under the lattice's middle, clear of its side edges by more than a support.
bool middle(const Vec2& x) { return x[0] > 0.06 && x[0] < 0.24; }

TEST(MdbcWalls, ReproduceALinearDensityField) {
  auto sys = make_system(true, 0.9);
  sys.sweep();
  const auto& w = sys.walls();
  int checked = 0;
  double worst = 0.0;
  for (std::size_t k = 0; k < w.size(); ++k) {
    if (!middle(w.x[k])) continue;
    ++checked;
    worst = std::max(worst, std::abs(w.rho[k] - field(w.x[k])));
    // The pressure the fluid sees is the EoS's at that density.
    EXPECT_NEAR(w.p[k], std::max(TaitEos(kRho0, 7.0, kC0).pressure(w.rho[k]), 0.0), 1e-9 * kRho0 * kC0 * kC0);
  }
  EXPECT_EQ(checked, 3 * 18);
  EXPECT_LT(worst, 1e-9 * kRho0) << "worst |rho_w - field| " << worst;
}

TEST(MdbcWalls, AWallWithTooLittleFluidKeepsItsContinuity) {
  // Bed particles whose ghost has no fluid within a support (the bed runs 0.035 m past the lattice's
  // end at 0.30 m; 2h = 0.026 m) keep their own density (rho0 here) and get a continuity rate, as
  // plain dynamic walls; the same holds under a film thinner than half a support.
  auto sys = make_system(true, 0.9);
  sys.sweep();
  const auto& w = sys.walls();
  int dry = 0;
  for (std::size_t k = 0; k < w.size(); ++k)
    if (w.x[k][0] > 0.327) {
      ++dry;
      EXPECT_EQ(w.rho[k], kRho0);
    }
  EXPECT_EQ(dry, 3);
}

TEST(MdbcWalls, ContinuityWallsKeepTheirStart) {
  // Without mDBC the walls' density is their own (the start's rho0 here) until integrated: the
  // sweep leaves it, and gives a continuity rate instead.
  auto sys = make_system(false, 0.9);
  sys.sweep();
  const auto& w = sys.walls();
  for (std::size_t k = 0; k < w.size(); ++k)
    if (middle(w.x[k])) {
      EXPECT_EQ(w.rho[k], kRho0);
    }
}

}  // namespace
