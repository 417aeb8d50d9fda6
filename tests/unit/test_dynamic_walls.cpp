// Dynamic walls' density floor (numerics.wall_density_floor; engine/sph_system.cpp, after_density_update).
// A dynamic wall particle's continuity, drho_w/dt = sum_f m_f (v_w - v_f).grad_w W_wf, is the time
// derivative of its fluid neighbours' kernel sum sum_f m_f W_wf, so a fluid that moves away and comes back
// to where it was leaves the wall's density where it was: an identity of the continuity equation (Crespo
// et al. 2007), the reference here. A block of fluid over a bed is lifted by 2 % of a spacing and put
// back (prescribed motion, 400 steps each way); the top layer's density dips by 0.9 % of rho0.
//  - Floor 0.98 (below the dip): the density comes back to its start within 0.1 % of the dip (the
//    explicit steps' error; measured 6e-5), and the wall's pressure stays >= 0 (a wall pulls on no fluid)
//    while its density is below rho0.
//  - Floor 1 (Hughes & Graham 2010, the default): the dip is cut and the rise kept, so the wall ends
//    denser than it started by at least 90 % of the dip (measured: all of it): the ratchet that, repeated by a turbulent stream,
//    drives a bed's pressure to many times hydrostatic (docs/study-results.md).
#include <gtest/gtest.h>

#include <algorithm>

#include "flat_bed.hpp"
#include "froude/engine/kernels/wendland_c2.hpp"
#include "froude/engine/sph_system.hpp"

using namespace froude;

namespace {

constexpr double kDx = 0.01, kRho0 = 1000.0, kC0 = 20.0;

struct Loop {
  double dip = 0.0;        // max over the loop of rho_start - rho (top layer, middle), kg/m^3
  double change = 0.0;     // min over those walls of rho_end - rho_start (floor 1: the smallest ratchet)
  double max_change = 0.0; // max over those walls of |rho_end - rho_start|
  double min_p = 1e300;    // the lowest wall pressure seen by a sweep, Pa
};

Loop lift_and_return(double floor) {
  const SphParams<2> p = test::bed_params(kDx, kRho0, kC0, floor, Vec2{{-0.1, -0.1}}, Vec2{{0.35, 0.35}});
  FluidSet<2> f;
  f.resize(120);
  for (int iz = 0, i = 0; iz < 6; ++iz)
    for (int ix = 0; ix < 20; ++ix, ++i) {
      f.x[i] = Vec2{{(ix + 0.5) * kDx, (iz + 0.5) * kDx}};
      f.rho[i] = kRho0;
      f.mass[i] = kRho0 * kDx * kDx;
      f.id[i] = i;
    }
  SphSystem<2, WendlandC2<2>> sys(p, f, test::flat_bed(-5, 25, 3, kDx, kRho0, kC0, [](const Vec2&) { return kRho0; }));
  auto& walls = sys.walls();
  // The top layer under the block's middle, by id (flat_bed: layer 0 first, ix = -5 .. 24).
  auto watched = [&](std::size_t k) { return walls.id[k] >= 8 && walls.id[k] <= 21; };
  std::vector<double> start(walls.size());
  for (std::size_t k = 0; k < walls.size(); ++k) start[k] = walls.rho[k];
  const int n = 400;
  const double dt = 1e-4, w = 0.02 * kDx / (n * dt);
  Loop out;
  for (int s = 0; s < 2 * n; ++s) {
    const double vz = s < n ? w : -w;
    for (std::size_t i = 0; i < sys.fluid().size(); ++i) sys.fluid().v[i] = Vec2{{0.0, vz}};
    sys.sweep();
    for (std::size_t k = 0; k < walls.size(); ++k) out.min_p = std::min(out.min_p, walls.p[k]);
    for (std::size_t k = 0; k < walls.size(); ++k) walls.rho[k] += dt * walls.drho[k];
    for (std::size_t i = 0; i < sys.fluid().size(); ++i) sys.fluid().x[i][1] += dt * vz;
    sys.after_density_update();
    for (std::size_t k = 0; k < walls.size(); ++k)
      if (watched(k)) out.dip = std::max(out.dip, start[k] - walls.rho[k]);
  }
  out.change = 1e300;
  for (std::size_t k = 0; k < walls.size(); ++k)
    if (watched(k)) {
      out.change = std::min(out.change, walls.rho[k] - start[k]);
      out.max_change = std::max(out.max_change, std::abs(walls.rho[k] - start[k]));
    }
  return out;
}

TEST(DynamicWalls, DensityFollowsTheFluidBackBelowTheFloor) {
  const Loop free = lift_and_return(0.98);
  EXPECT_GT(free.dip, 1e-4 * kRho0);   // the lift is felt ...
  EXPECT_LT(free.dip, 0.02 * kRho0);   // ... and stays above the floor
  EXPECT_LT(free.max_change, 1e-3 * free.dip) << "dip " << free.dip;
  EXPECT_GE(free.min_p, 0.0);
}

TEST(DynamicWalls, FloorAtRho0RatchetsTheDensityUp) {
  const Loop free = lift_and_return(0.98), cut = lift_and_return(1.0);
  EXPECT_GT(cut.change, 0.9 * free.dip) << "ratchet " << cut.change << ", dip " << free.dip;
}

}  // namespace
