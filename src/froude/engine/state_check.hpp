// The instability check of a state: the first fluid or wall particle whose position, velocity or
// density is not finite, or whose density is outside [1 - max_density_deviation, 1 + ...] rho0.
// Walls get the same check and the same diagnosis (kind, id, body, position, quantity) as fluid: a
// dynamic wall particle's density comes from its continuity equation and can blow up on its own.
// One exception: wall particles deeper inside an open-boundary buffer than the kernel support (x
// outside [felt_x_lo, felt_x_hi]) meet only buffer particles, which move kinematically, so the
// computed flow does not feel them; their density is reported (BufferWalls), not a stop.
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "froude/engine/particles/particle_set.hpp"

namespace froude {

// |rho / rho0 - 1| above this stops a run (a weakly compressible run stays within a few per cent).
inline constexpr double max_density_deviation = 0.5;

// The diagnosis of the worst particle ("non-finite ... of wall particle id 7 (body \"channel\") at
// (x, z) = (...) m", "density ... of fluid particle id 3 at ..."), or none. Non-finite values come
// first (fluid, then walls), then the largest density deviation (fluid, then walls); ties go to the
// lowest index, whatever the thread count. `bodies` names WallSet::body ("" = an unnamed wall).
// The worst density of the wall particles that only buffer particles meet.
struct BufferWalls {
  double deviation = 0.0;  // largest |rho / rho0 - 1|
  std::string where;       // its density and particle, as in a diagnosis
  double x = 0.0;          // its position along the flume, m
};

// True when every fluid particle but the coupling buffers' is finite and within the density bound
// (the check above finds nothing in this set); one parallel pass, no allocation.
bool fluid_is_sound(const FluidSet<2>& fluid, double rho0);

// True when find_unstable_particle would find nothing in the walls w with in(x) (their other checks
// apart) and would not raise a BufferWalls worst of unfelt_worst: each finite, within the bound where
// the flow feels it (felt_x_lo-felt_x_hi) and within max(bound, unfelt_worst) elsewhere. One parallel
// pass and no copy (a refined run's merged wall view, built each step, was serial).
template <class In>
bool walls_are_sound(const WallSet<2>& w, double rho0, double felt_x_lo, double felt_x_hi, double unfelt_worst,
                     In&& in) {
  const double unfelt_bound = std::max(max_density_deviation, unfelt_worst);
  const std::size_t n = w.size();
  int bad = 0;
#pragma omp parallel for schedule(static) reduction(| : bad)
  for (std::size_t k = 0; k < n; ++k) {
    const double x = w.x[k][0];
    if (!in(x)) continue;
    const bool finite = std::isfinite(x) && std::isfinite(w.x[k][1]) && std::isfinite(w.v[k][0]) &&
                        std::isfinite(w.v[k][1]) && std::isfinite(w.rho[k]);
    const bool felt = x >= felt_x_lo && x <= felt_x_hi;
    bad |= !finite || std::abs(w.rho[k] / rho0 - 1.0) > (felt ? max_density_deviation : unfelt_bound);
  }
  return bad == 0;
}

std::optional<std::string> find_unstable_particle(const FluidSet<2>& fluid, const WallSet<2>& walls, double rho0,
                                                  const std::vector<std::string>& bodies = {},
                                                  double felt_x_lo = -std::numeric_limits<double>::infinity(),
                                                  double felt_x_hi = std::numeric_limits<double>::infinity(),
                                                  BufferWalls* buffer_walls = nullptr);

}  // namespace froude
