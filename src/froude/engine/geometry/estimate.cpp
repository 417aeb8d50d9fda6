#include "froude/engine/geometry/estimate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "froude/core/error.hpp"

namespace froude::geometry {

namespace {


double segment_length(const Point2& a, const Point2& b) { return std::hypot(b[0] - a[0], b[1] - a[1]); }

// Length of the wall's line (the surface the fluid sees).
double wall_length(const WallBlock& w) {
  if (w.shape == ShapeKind::box) {
    const double wx = w.max[0] - w.min[0], wz = w.max[1] - w.min[1];
    return w.open_top ? wx + 2.0 * wz : 2.0 * (wx + wz);
  }
  double L = 0.0;
  for (std::size_t k = 1; k < w.points.size(); ++k) L += segment_length(w.points[k - 1], w.points[k]);
  if (w.shape == ShapeKind::polygon && w.points.size() > 2) L += segment_length(w.points.back(), w.points.front());
  return L;
}

// Area of the fluid block (the lattice covers it).
double fluid_area(const FluidBlock& b) {
  if (b.shape == ShapeKind::box) return (b.max[0] - b.min[0]) * (b.max[1] - b.min[1]);
  double twice = 0.0;  // shoelace formula
  for (std::size_t i = 0; i < b.vertices.size(); ++i) {
    const Point2& p = b.vertices[i];
    const Point2& q = b.vertices[(i + 1) % b.vertices.size()];
    twice += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * std::abs(twice);
}

std::string scene_wall_name(const WallBlock& w, const std::string& label) {
  return w.body.empty() ? fmt::format("a wall of {}", label) : fmt::format("{}'s {}", label, w.body);
}

}  // namespace

ParticleEstimate estimate_particles(const CaseSpec& spec, std::size_t user_fluid, std::size_t user_walls, double h,
                                    const std::string& label, const std::string& size_key, const std::string& size_detail) {
  ParticleEstimate e;
  if (!size_key.empty()) {
    e.size_key = size_key;
    e.size_detail = size_detail;
  }
  const double dx = spec.dx;
  // Dynamic walls: numerics.wall_layers, or enough to cover the kernel support 2h (as the builder).
  const double layers = spec.walls == WallKind::monaghan_kos ? 1.0
                        : spec.wall_layers > 0          ? spec.wall_layers
                                                        : std::ceil(2.0 * h / dx - 1e-9);
  for (std::size_t i = 0; i < spec.fluid.size(); ++i) {
    const FluidBlock& b = spec.fluid[i];
    const double per_cell = b.lattice == Lattice::staggered ? 2.0 : 1.0;  // particles per dx^2
    const double n = per_cell * fluid_area(b) / (dx * dx);
    e.fluid += n;
    e.parts.push_back({i < user_fluid ? fmt::format("fluid[{}]", i) : label + "'s water", n});
  }
  for (std::size_t i = 0; i < spec.walls_geom.size(); ++i) {
    const WallBlock& w = spec.walls_geom[i];
    const double n = layers * (wall_length(w) / dx + 1.0);  // each layer: one particle per dx, plus an end
    e.walls += n;
    e.parts.push_back({i < user_walls ? fmt::format("wall[{}]", i) : scene_wall_name(w, label), n});
  }
  return e;
}

void check_particle_budget(const CaseSpec& spec, const ParticleEstimate& e) {
  if (!(e.total() > spec.max_particles)) return;
  const auto largest = std::max_element(e.parts.begin(), e.parts.end(),
                                        [](const auto& a, const auto& b) { return a.count < b.count; });
  const std::string detail = fmt::format(
      "an estimated {:.3g} particles ({:.3g} fluid, {:.3g} wall; the largest part, {}, {:.3g}) is above "
      "numerics.max_particles = {:.3g}",
      e.total(), e.fluid, e.walls, largest == e.parts.end() ? "none" : largest->what,
      largest == e.parts.end() ? 0.0 : largest->count, spec.max_particles);
  // The fluid count goes as 1/dx^2: the spacing that fits the budget (walls, as 1/dx, fit then too).
  const double dx_fit = spec.dx * std::sqrt(e.total() / spec.max_particles);
  if (e.size_key != "numerics.dx")
    throw CaseError(e.size_key, fmt::format("{} gives {}; shorten it, or raise numerics.dx or numerics.max_particles",
                                            e.size_detail, detail));
  throw CaseError("numerics.dx", fmt::format("value {:.6g} m gives {}; allowed numerics.dx >= about {:.3g} m for this "
                                             "geometry, or raise numerics.max_particles",
                                             spec.dx, detail, dx_fit));
}

}  // namespace froude::geometry
