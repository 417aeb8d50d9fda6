// Volume correction (filters/volume_correction.hpp), each against an independent reference:
//  - the kernel's lattice sum: the brute-force sum of the Wendland kernel over the square lattice at
//    h = 1.3 dx (1.0104732, summed separately in Python), and the continuum limit 1 (the kernel's
//    normalisation) at wide kernels, square and staggered, 2D and 3D;
//  - on a uniform lattice the summation density of a fully supported particle is exactly rho0, so the
//    correction leaves it alone, and the particles it corrects are those at least 3 rows from every
//    free edge (a support of 2.6 dx reaches the edge row from 2 rows in): counted geometrically;
//  - a lattice stretched by 5 % while the densities stay rho0 (the inflated tailwater of a jump) has
//    the summation density rho0 / 1.05^2, and one correction with blend b closes the fraction b of it;
//  - dynamic wall layers under the block fill the support: the rows by the bed are corrected;
//  - a periodic axis has no edges.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "froude/case/parse.hpp"
#include "froude/core/error.hpp"
#include "froude/engine/filters/volume_correction.hpp"
#include "froude/engine/simulation.hpp"
#include "froude/engine/kernels/cubic_spline.hpp"
#include "froude/engine/kernels/wendland_c2.hpp"

using namespace froude;

namespace {

constexpr double kDx = 0.02, kRho0 = 1000.0;

// nx x nz lattice of spacing `spacing` from (x0, z0) (cell centres), densities kRho0, masses kRho0 kDx^2.
FluidSet<2> block(int nx, int nz, double spacing, double x0 = 0.0, double z0 = 0.0) {
  FluidSet<2> f;
  f.resize(static_cast<std::size_t>(nx * nz));
  std::size_t k = 0;
  for (int j = 0; j < nz; ++j)
    for (int i = 0; i < nx; ++i, ++k) {
      f.x[k] = Vec2{{x0 + (i + 0.5) * spacing, z0 + (j + 0.5) * spacing}};
      f.mass[k] = kRho0 * kDx * kDx;
      f.rho[k] = kRho0;
    }
  return f;
}

CellList<2> cells_over(const std::vector<Vec2>& x, double support, bool periodic_x = false, double period = 0.0) {
  Vec2 lo = x[0], hi = x[0];
  for (const auto& p : x)
    for (int d = 0; d < 2; ++d) lo[d] = std::min(lo[d], p[d]), hi[d] = std::max(hi[d], p[d]);
  lo = lo - Vec2{{support, support}};
  hi = hi + Vec2{{support, support}};
  std::array<bool, 2> per{};
  if (periodic_x) lo[0] = 0.0, hi[0] = period, per[0] = true;
  CellList<2> c(lo, hi, support, per);
  c.build(x);
  return c;
}

VolumeCorrectionParams params(const WendlandC2<2>& k, double blend) {
  VolumeCorrectionParams p;
  p.blend = blend;
  p.kappa = lattice_kernel_sum<2>(k, kDx, false);
  return p;
}

}  // namespace

TEST(VolumeCorrection, LatticeSumAgainstBruteForceAndContinuum) {
  const WendlandC2<2> w(1.3 * kDx);
  EXPECT_NEAR(lattice_kernel_sum<2>(w, kDx, false), 1.0104732, 1e-6);  // Python brute force
  // Continuum limit: the kernel integrates to one, and a wide kernel sums like its integral.
  for (bool stag : {false, true}) {
    EXPECT_NEAR(lattice_kernel_sum<2>(WendlandC2<2>(3.0 * kDx), kDx, stag), 1.0, 1e-3) << stag;
    EXPECT_NEAR(lattice_kernel_sum<2>(CubicSpline<2>(3.0 * kDx), kDx, stag), 1.0, 1e-3) << stag;
    EXPECT_NEAR(lattice_kernel_sum<3>(WendlandC2<3>(2.5 * kDx), kDx, stag), 1.0, 2e-3) << stag;
  }
}

TEST(VolumeCorrection, UniformLatticeIsAFixedPointAndEdgesAreLeft) {
  const WendlandC2<2> w(1.3 * kDx);
  const int nx = 20, nz = 14;
  FluidSet<2> f = block(nx, nz, kDx);
  const CellList<2> c = cells_over(f.x, w.support());
  const VolumeCorrectionStats st = correct_volume<2>(f, c, nullptr, nullptr, w, params(w, 1.0));
  EXPECT_EQ(st.corrected, static_cast<std::size_t>((nx - 6) * (nz - 6)));
  EXPECT_NEAR(st.mean_gap, 0.0, 1e-12);
  for (double r : f.rho) EXPECT_NEAR(r, kRho0, 1e-9);
  // The outer row of a block is at a free surface (centroid offset 0.21 h), the next one is not.
  EXPECT_GE(st.surface, static_cast<std::size_t>(2 * nx + 2 * nz - 4));
  EXPECT_LT(st.surface, static_cast<std::size_t>(2 * (nx - 2) + 2 * (nz - 2) - 4 + 2 * nx + 2 * nz - 4));
}

TEST(VolumeCorrection, StretchedLatticeRelaxesTowardsItsSummationDensity) {
  const WendlandC2<2> w(1.3 * kDx);
  const int nx = 20, nz = 16;
  const double stretch = 1.05, blend = 0.3;
  FluidSet<2> f = block(nx, nz, stretch * kDx);
  const CellList<2> c = cells_over(f.x, w.support());
  // The summation density of a fully supported particle on the stretched lattice, by brute force.
  const std::size_t centre = static_cast<std::size_t>((nz / 2) * nx + nx / 2);
  double s = 0.0;
  for (const auto& x : f.x) {
    const double r = std::sqrt(norm2(x - f.x[centre]));
    if (r < w.support()) s += kRho0 * kDx * kDx * w.w(r);
  }
  const double kappa = lattice_kernel_sum<2>(w, kDx, false);
  // The lattice's number density, to the lattice sum's own dependence on h / spacing (1.0105 at 1.3,
  // 0.42 % more at 1.3 / 1.05).
  EXPECT_NEAR(s / kappa, kRho0 / (stretch * stretch), 6e-3 * kRho0);
  const VolumeCorrectionStats st = correct_volume<2>(f, c, nullptr, nullptr, w, params(w, blend));
  EXPECT_EQ(st.corrected, static_cast<std::size_t>((nx - 6) * (nz - 6)));
  EXPECT_NEAR(st.mean_gap, s / kappa / kRho0 - 1.0, 1e-9);
  EXPECT_NEAR(f.rho[centre], kRho0 + blend * (s / kappa - kRho0), 1e-9);
  EXPECT_DOUBLE_EQ(f.rho[0], kRho0);  // a corner: at the surface, left to continuity
}

TEST(VolumeCorrection, DynamicWallLayersFillTheSupportAndPeriodicAxesHaveNoEdges) {
  const WendlandC2<2> w(1.3 * kDx);
  const int nx = 20, nz = 12, layers = 3;
  FluidSet<2> f = block(nx, nz, kDx);
  WallSet<2> walls;
  const int wx = nx + 8;
  walls.resize(static_cast<std::size_t>(wx * layers));
  std::size_t k = 0;
  for (int j = 0; j < layers; ++j)
    for (int i = 0; i < wx; ++i, ++k) {
      walls.x[k] = Vec2{{(i - 4 + 0.5) * kDx, -(j + 0.5) * kDx}};
      walls.mass[k] = kRho0 * kDx * kDx;
      walls.rho[k] = kRho0;
    }
  // One grid for fluid and walls; the walls stored in their cell list's order (as SphSystem keeps them).
  std::vector<Vec2> all = f.x;
  all.insert(all.end(), walls.x.begin(), walls.x.end());
  CellList<2> cw = cells_over(all, w.support());
  CellList<2> cf = cw;
  cw.build(walls.x);
  walls.permute(cw.order());
  cw.build(walls.x);
  cf.build(f.x);
  const VolumeCorrectionStats st = correct_volume<2>(f, cf, &walls, &cw, w, params(w, 1.0));
  EXPECT_EQ(st.corrected, static_cast<std::size_t>((nx - 6) * (nz - 3)));  // the bed's rows too
  for (double r : f.rho) EXPECT_NEAR(r, kRho0, 1e-9);

  // Periodic in x over the block's length: only the top and bottom rows' neighbourhoods are left.
  FluidSet<2> p = block(nx, nz, kDx);
  const CellList<2> cp = cells_over(p.x, w.support(), true, nx * kDx);
  const VolumeCorrectionStats sp = correct_volume<2>(p, cp, nullptr, nullptr, w, params(w, 1.0));
  EXPECT_EQ(sp.corrected, static_cast<std::size_t>(nx * (nz - 6)));
}

TEST(VolumeCorrection, NeedsOneStartLattice) {
  // kappa is the start lattice's kernel sum: blocks of two lattices are refused, naming the key.
  const std::string text = R"(
[domain]
min = [0, 0]
max = [2, 1]
[numerics]
dx = 0.02
volume_correction = "summation"
[time]
end = 0.01
output_interval = 0
[[fluid]]
min = [0, 0]
max = [0.5, 0.5]
[[fluid]]
min = [1, 0]
max = [1.5, 0.5]
lattice = "staggered"
)";
  const CaseSpec s = parse_case_string(text);
  try {
    Simulation sim(s);
    ADD_FAILURE() << "expected a CaseError";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.key, "numerics.volume_correction");
    EXPECT_NE(std::string(e.what()).find("one lattice"), std::string::npos) << e.what();
  }
  // One lattice: kappa of the staggered lattice, which is what the summary reports.
  const CaseSpec t = parse_case_string(text, {"fluid[0].lattice=\"staggered\""});
  Simulation sim(t);
  EXPECT_NEAR(sim.engine().params().volume.kappa, lattice_kernel_sum<2>(WendlandC2<2>(1.3 * 0.02), 0.02, true), 1e-12);
}
