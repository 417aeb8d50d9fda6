// delta-SPH density diffusion (physics/pair_terms.hpp, DensityDiffusionTerm) in the force sweep:
//  - Molteni & Colagrossi (2009): the term is a Brookshaw Laplacian, pairwise antisymmetric with the
//    volume weights, so sum_i V_i (drho_i/dt)_diffusion = 0 to round-off (it moves density, never
//    creates it), and it lowers the density of a particle denser than its neighbours;
//  - Fourtakas et al. (2019): for the hydrostatic density field rho = rho0 (1 + g.x / c0^2) (the
//    linearised Tait hydrostatic state) the corrected term vanishes, while the Molteni form does not;
//  - in dynamic walls' continuity (physics.wall_density_diffusion): a wall below the hydrostatic fluid whose
//    density continues the same hydrostatic field is an equilibrium of the term (round-off); a wall 2 %
//    denser is pulled down towards it (without the option the fluid at rest gives the wall no rate at all);
//    the fluid's own rates do not change (the term is one-sided).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flat_bed.hpp"
#include "froude/engine/kernels/wendland_c2.hpp"
#include "froude/engine/sph_system.hpp"

using namespace froude;

namespace {

constexpr double kDx = 0.01, kRho0 = 1000.0, kC0 = 20.0, kDelta = 0.1;

SphParams<2> params(bool on, bool fourtakas, Vec2 g) {
  SphParams<2> p;
  p.dx = kDx;
  p.h = 1.3 * kDx;
  p.gravity = g;
  p.eos = TaitEos(kRho0, 7.0, kC0);
  p.alpha = 0.0;
  p.walls = WallKind::dynamic;
  p.grid_lo = Vec2{{-0.1, -0.1}};
  p.grid_hi = Vec2{{0.35, 0.35}};
  p.domain_lo = p.grid_lo;
  p.domain_hi = p.grid_hi;
  if (on) {
    p.diffusion.coef = 2.0 * kDelta * p.h * kC0;
    p.diffusion.hydro_coef = fourtakas ? kRho0 / (kC0 * kC0) : 0.0;
  }
  return p;
}

// A 20 x 20 lattice at rest with density rho(x) (mass rho dx^2).
template <class F>
FluidSet<2> lattice(F&& rho_of) {
  FluidSet<2> f;
  f.resize(400);
  for (int iz = 0, i = 0; iz < 20; ++iz)
    for (int ix = 0; ix < 20; ++ix, ++i) {
      f.x[i] = Vec2{{(ix + 0.5) * kDx, (iz + 0.5) * kDx}};
      f.rho[i] = rho_of(f.x[i]);
      f.mass[i] = f.rho[i] * kDx * kDx;
      f.id[i] = i;
    }
  return f;
}

std::vector<double> drho(const SphParams<2>& p, const FluidSet<2>& f) {
  SphSystem<2, WendlandC2<2>> sys(p, f, WallSet<2>{});
  sys.sweep();
  std::vector<double> out(f.size());
  const auto& s = sys.fluid();
  for (std::size_t i = 0; i < s.size(); ++i) out[static_cast<std::size_t>(s.id[i])] = s.drho[i];
  return out;
}

TEST(DensityDiffusion, MolteniColagrossiConservesAndSmooths) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto f = lattice([&](const Vec2&) { return kRho0 * (1.0 + 0.01 * u(rng)); });
  f.rho[210] = kRho0 * 1.05;  // an interior particle denser than its neighbours
  f.mass[210] = f.rho[210] * kDx * kDx;
  const Vec2 g0{{0.0, 0.0}};
  const auto with = drho(params(true, false, g0), f), without = drho(params(false, false, g0), f);
  double sum = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double d = with[i] - without[i];
    sum += f.mass[i] / f.rho[i] * d;
    scale += f.mass[i] / f.rho[i] * std::abs(d);
  }
  ASSERT_GT(scale, 0.0);
  EXPECT_LT(std::abs(sum) / scale, 1e-12);      // conservation (antisymmetric pair sum)
  EXPECT_LT(with[210] - without[210], 0.0);     // the peak is lowered
}

TEST(DensityDiffusion, FourtakasVanishesForHydrostaticDensity) {
  const Vec2 g{{0.0, -9.81}};
  // rho = rho0 (1 + g.x / c0^2): differences equal the hydrostatic ones exactly.
  const auto f = lattice([&](const Vec2& x) { return kRho0 * (1.0 + dot(g, x) / (kC0 * kC0)); });
  const auto four = drho(params(true, true, g), f), molt = drho(params(true, false, g), f),
             none = drho(params(false, false, g), f);
  double max_four = 0.0, max_molt = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    max_four = std::max(max_four, std::abs(four[i] - none[i]));
    max_molt = std::max(max_molt, std::abs(molt[i] - none[i]));
  }
  EXPECT_GT(max_molt, 1e-3);                  // Molteni diffuses the hydrostatic gradient (kg/m^3/s)
  EXPECT_LT(max_four, 1e-9 * max_molt);       // Fourtakas leaves it alone (round-off only)
}

TEST(DensityDiffusion, WallTermRelaxesTheWallTowardsTheHydrostaticFluid) {
  const Vec2 g{{0.0, -9.81}};
  auto hydro = [&](const Vec2& x) { return kRho0 * (1.0 + dot(g, x) / (kC0 * kC0)); };
  const auto f = lattice(hydro);
  // Three wall layers below the lattice, at z = -(k + 1/2) dx, across its width.
  auto walls = [&](double excess) {
    return test::flat_bed(0, 20, 3, kDx, kRho0, kC0, [&](const Vec2& x) { return hydro(x) * (1.0 + excess); });
  };
  struct Rates {
    std::vector<double> wall, fluid;
  };
  auto rates = [&](bool wall_term, double excess) {
    SphParams<2> p = params(true, true, g);
    p.wall_diffusion = wall_term;
    SphSystem<2, WendlandC2<2>> sys(p, f, walls(excess));
    sys.sweep();
    Rates r;
    r.wall.resize(sys.walls().size());
    for (std::size_t k = 0; k < sys.walls().size(); ++k) r.wall[static_cast<std::size_t>(sys.walls().id[k])] = sys.walls().drho[k];
    r.fluid.resize(sys.fluid().size());
    for (std::size_t i = 0; i < sys.fluid().size(); ++i) r.fluid[static_cast<std::size_t>(sys.fluid().id[i])] = sys.fluid().drho[i];
    return r;
  };
  const Rates eq = rates(true, 0.0), dense = rates(true, 0.02), plain = rates(false, 0.02);
  double max_eq = 0.0, max_plain = 0.0;
  for (std::size_t k = 0; k < eq.wall.size(); ++k) {
    max_eq = std::max(max_eq, std::abs(eq.wall[k]));
    max_plain = std::max(max_plain, std::abs(plain.wall[k]));
  }
  // The top layer (ids 0-19, next to the fluid): the rate a 2 % excess gets is far above round-off.
  double min_pull = 1e300;
  for (std::size_t k = 2; k < 18; ++k) min_pull = std::min(min_pull, -dense.wall[k]);
  EXPECT_GT(min_pull, 1.0);                 // kg/m^3/s, pulled down (the excess is 20 kg/m^3)
  EXPECT_LT(max_eq, 1e-9 * min_pull);       // the hydrostatic wall is an equilibrium
  EXPECT_LT(max_plain, 1e-9 * min_pull);    // fluid at rest: no continuity rate without the term
  for (std::size_t i = 0; i < f.size(); ++i) EXPECT_EQ(dense.fluid[i], plain.fluid[i]) << i;  // one-sided
}

}  // namespace
