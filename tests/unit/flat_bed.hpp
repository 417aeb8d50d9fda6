// A flat bed of dynamic wall particles for the unit tests: `layers` rows at z = -(k + 1/2) dx, columns
// ix_lo <= ix < ix_hi at x = (ix + 1/2) dx, upward normal, mass rho0 dx^2, density rho(x) from the caller.
#pragma once
#include <cstdint>

#include "froude/engine/particles/particle_set.hpp"
#include "froude/engine/sph_system.hpp"

namespace froude::test {

template <class Rho>
WallSet<2> flat_bed(int ix_lo, int ix_hi, int layers, double dx, double rho0, double c0, Rho&& rho) {
  WallSet<2> w;
  for (int k = 0; k < layers; ++k)
    for (int ix = ix_lo; ix < ix_hi; ++ix) {
      const Vec2 x{{(ix + 0.5) * dx, -(k + 0.5) * dx}};
      w.x.push_back(x);
      w.v.push_back(Vec2{});
      w.rho.push_back(rho(x));
      w.mass.push_back(rho0 * dx * dx);
      w.normal.push_back(Vec2{{0.0, 1.0}});
      w.db_minus.push_back((k + 0.5) * dx);
      w.db_plus.push_back(0.0);
      w.two_sided.push_back(0);
      w.id.push_back(static_cast<std::int64_t>(w.id.size()));
      w.body.push_back(0);
    }
  const std::size_t n = w.x.size();
  w.p.assign(n, 0.0);
  w.c.assign(n, c0);
  w.drho.assign(n, 0.0);
  w.rho_n = w.rho;
  w.drho_n.assign(n, 0.0);
  w.drho_prev.assign(n, 0.0);
  return w;
}

// The parameters of a fluid block over such a bed: dynamic walls, h = 1.3 dx, Tait with gamma 7, the
// grid and domain box [lo, hi], the walls' density floor.
inline SphParams<2> bed_params(double dx, double rho0, double c0, double floor, const Vec2& lo, const Vec2& hi) {
  SphParams<2> p;
  p.dx = dx;
  p.h = 1.3 * dx;
  p.eos = TaitEos(rho0, 7.0, c0);
  p.walls = WallKind::dynamic;
  p.wall_density_floor = floor;
  p.grid_lo = lo;
  p.grid_hi = hi;
  p.domain_lo = lo;
  p.domain_hi = hi;
  return p;
}

}  // namespace froude::test
