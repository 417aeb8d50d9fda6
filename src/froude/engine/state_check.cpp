#include "froude/engine/state_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace froude {

namespace {

// Particle i's position, velocity and density are all finite.
template <class Set>
bool finite_state(const Set& s, std::size_t i) {
  return std::isfinite(s.x[i][0]) && std::isfinite(s.x[i][1]) && std::isfinite(s.v[i][0]) &&
         std::isfinite(s.v[i][1]) && std::isfinite(s.rho[i]);
}

// One parallel pass over a particle set: the first non-finite particle (`bad`, n when none) and the
// largest density deviation with its lowest index (`worst`).
// (the density deviation of particles with x outside [felt_lo, felt_hi] goes to `unfelt_dev` and
// `unfelt` instead).
template <class Set>
void scan(const Set& s, double rho0, double felt_lo, double felt_hi, std::size_t& bad, double& worst_dev,
          std::size_t& worst, double& unfelt_dev, std::size_t& unfelt) {
  const std::size_t n = s.x.size();
  double dev = -1.0, dev_out = -1.0;
  std::size_t first_bad = n;
  auto felt = [&](std::size_t i) { return s.x[i][0] >= felt_lo && s.x[i][0] <= felt_hi; };
#pragma omp parallel for schedule(static) reduction(max : dev, dev_out) reduction(min : first_bad)
  for (std::size_t i = 0; i < n; ++i) {
    if (!finite_state(s, i)) first_bad = std::min(first_bad, i);
    const double d = std::abs(s.rho[i] / rho0 - 1.0);
    if (felt(i))
      dev = std::max(dev, d);
    else
      dev_out = std::max(dev_out, d);
  }
  bad = first_bad;
  worst_dev = dev;
  unfelt_dev = dev_out;
  auto first_with = [&](double value, bool want_felt) {
    for (std::size_t i = 0; i < n; ++i)
      if (felt(i) == want_felt && std::abs(s.rho[i] / rho0 - 1.0) == value) return i;
    return n;
  };
  worst = dev > max_density_deviation ? first_with(dev, true) : n;
  unfelt = dev_out > max_density_deviation ? first_with(dev_out, false) : n;
}

std::string where_fluid(const FluidSet<2>& f, std::size_t i) {
  return fmt::format("fluid particle id {} at (x, z) = ({:.4g}, {:.4g}) m", f.id[i], f.x[i][0], f.x[i][1]);
}

std::string where_wall(const WallSet<2>& w, std::size_t i, const std::vector<std::string>& bodies) {
  const auto b = static_cast<std::size_t>(w.body[i]);
  const std::string body = b < bodies.size() && !bodies[b].empty() ? fmt::format(" (body \"{}\")", bodies[b]) : "";
  return fmt::format("wall particle id {}{} at (x, z) = ({:.4g}, {:.4g}) m", w.id[i], body, w.x[i][0], w.x[i][1]);
}

std::string density_text(double rho, double rho0, const std::string& where) {
  return fmt::format("density {:.5g} kg/m^3 ({:.3g} rho0) of {}; allowed {:.2g}-{:.2g} rho0 (a weakly compressible "
                     "run keeps it within a few per cent: raise physics.coef_sound or lower numerics.cfl)",
                     rho, rho / rho0, where, 1.0 - max_density_deviation, 1.0 + max_density_deviation);
}

}  // namespace

bool fluid_is_sound(const FluidSet<2>& f, double rho0) {
  const std::size_t n = f.size();
  int bad = 0;
#pragma omp parallel for schedule(static) reduction(| : bad)
  for (std::size_t i = 0; i < n; ++i) {
    if (is_coupling_buffer(f.zone[i])) continue;
    bad |= !finite_state(f, i) || std::abs(f.rho[i] / rho0 - 1.0) > max_density_deviation;
  }
  return bad == 0;
}

std::optional<std::string> find_unstable_particle(const FluidSet<2>& f, const WallSet<2>& w, double rho0,
                                                  const std::vector<std::string>& bodies, double felt_x_lo,
                                                  double felt_x_hi, BufferWalls* buffer_walls) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::size_t fbad = 0, fworst = 0, wbad = 0, wworst = 0, none = 0, wunfelt = 0;
  double fdev = 0.0, wdev = 0.0, unused = 0.0, wunfelt_dev = 0.0;
  scan(f, rho0, -inf, inf, fbad, fdev, fworst, unused, none);
  scan(w, rho0, felt_x_lo, felt_x_hi, wbad, wdev, wworst, wunfelt_dev, wunfelt);
  if (buffer_walls && wunfelt < w.size() && wunfelt_dev > buffer_walls->deviation) {
    buffer_walls->deviation = wunfelt_dev;
    buffer_walls->x = w.x[wunfelt][0];
    buffer_walls->where = fmt::format("density {:.5g} kg/m^3 ({:.3g} rho0) of {}", w.rho[wunfelt], w.rho[wunfelt] / rho0,
                                      where_wall(w, wunfelt, bodies));
  }
  const std::string nonfinite = "non-finite position, velocity or density of ";
  if (fbad < f.size()) return nonfinite + where_fluid(f, fbad);
  if (wbad < w.size()) return nonfinite + where_wall(w, wbad, bodies);
  if (fworst < f.size()) return density_text(f.rho[fworst], rho0, where_fluid(f, fworst));
  if (wworst < w.size()) return density_text(w.rho[wworst], rho0, where_wall(w, wworst, bodies));
  return std::nullopt;
}

}  // namespace froude
