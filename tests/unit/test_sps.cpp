// SPS turbulence (physics/sps_turbulence.hpp, Dalrymple & Rogers 2006; seed-methods 5.2):
//  - the model on a given velocity gradient, by hand: nu_t = (C_s dl)^2 |S|, tau/rho components;
//  - in the sweep, a uniform shear flow u = gamma z: interior particles get du/dz = gamma within the
//    lattice first-moment error of the kernel (sum_j V_j F z^2 = -0.974 at h = 1.3 dx, so 3 %),
//    and nu_t equals (C_s dl)^2 |S| of the computed gradient to round-off;
//  - the stress is lagged: it is zero in the first sweep's momentum and enters the second.
#include <gtest/gtest.h>

#include <cmath>

#include "froude/engine/kernels/wendland_c2.hpp"
#include "froude/engine/sph_system.hpp"

using namespace froude;

namespace {

TEST(Sps, ModelByHand) {
  const double dl = 0.01 / std::sqrt(2.0);
  const SpsModel m(dl);
  double nu_t = 0.0;
  const std::array<double, 4> grad = {0.3, 2.0, 0.0, -0.3};  // du/dx, du/dz, dw/dx, dw/dz
  const auto t = m.stress(grad, nu_t);
  const double sxx = 0.3, szz = -0.3, sxz = 1.0;
  const double S = std::sqrt(2 * (sxx * sxx + szz * szz + 2 * sxz * sxz));
  EXPECT_NEAR(nu_t, 0.12 * 0.12 * dl * dl * S, 1e-15);
  const double iso = 2.0 / 3.0 * 0.0066 * dl * dl * S * S;  // S_kk = 0 here
  EXPECT_NEAR(t[0], 2 * nu_t * sxx - iso, 1e-15);
  EXPECT_NEAR(t[1], 2 * nu_t * szz - iso, 1e-15);
  EXPECT_NEAR(t[2], 2 * nu_t * sxz, 1e-15);
}

TEST(Sps, UniformShearInTheSweep) {
  const double dx = 0.01, gamma = 2.0, rho0 = 1000.0;
  SphParams<2> p;
  p.dx = dx;
  p.h = 1.3 * dx;
  p.eos = TaitEos(rho0, 7.0, 20.0);
  p.walls = WallKind::dynamic;
  p.sps = true;
  p.sps_model = SpsModel(dx / std::sqrt(2.0));
  p.grid_lo = Vec2{{-0.1, -0.1}};
  p.grid_hi = Vec2{{0.4, 0.4}};
  p.domain_lo = p.grid_lo;
  p.domain_hi = p.grid_hi;
  FluidSet<2> f;
  const int n = 30;
  f.resize(n * n);
  for (int iz = 0, i = 0; iz < n; ++iz)
    for (int ix = 0; ix < n; ++ix, ++i) {
      f.x[i] = Vec2{{(ix + 0.5) * dx, (iz + 0.5) * dx}};
      f.v[i] = Vec2{{gamma * f.x[i][1], 0.0}};
      f.rho[i] = rho0;
      f.mass[i] = rho0 * dx * dx;
      f.id[i] = i;
    }
  SphSystem<2, WendlandC2<2>> sys(p, f, WallSet<2>{});
  sys.sweep();
  const auto& s = sys.fluid();
  const double cs_dl2 = 0.12 * 0.12 * dx * dx / 2.0;
  int checked = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec2 x = s.x[i];
    if (x[0] < 0.1 || x[0] > 0.2 || x[1] < 0.1 || x[1] > 0.2) continue;  // interior
    const double sxz = s.tau[i][2] / (2.0 * s.nu_t[i]);                   // = (du/dz + dw/dx) / 2
    EXPECT_NEAR(2.0 * sxz, gamma, 0.03 * gamma);                          // lattice moment, 3 %
    const double S = 2.0 * std::abs(sxz);                                 // |S| for pure shear
    EXPECT_NEAR(s.nu_t[i], cs_dl2 * S, 1e-14 * cs_dl2 * S);
    ++checked;
  }
  EXPECT_GT(checked, 50);
  // Lag: the first sweep used tau = 0, so its interior acceleration has no SPS part; a uniform stress
  // has zero divergence in the interior, so the second sweep's interior acceleration is ~0 too, while
  // near the free edge the stress divergence appears.
  const auto acc1 = s.acc;
  sys.sweep();
  double edge = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.x[i][1] < dx) edge = std::max(edge, std::abs(s.acc[i][0] - acc1[i][0]));
  EXPECT_GT(edge, 0.0);
}

}  // namespace
