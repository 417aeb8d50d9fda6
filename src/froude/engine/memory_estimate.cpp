#include "froude/engine/memory_estimate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include "froude/core/error.hpp"
#include "froude/engine/kernels/wendland_c2.hpp"
#include "froude/engine/neighbors/cell_list.hpp"
#include "froude/engine/particles/particle_set.hpp"
#include "froude/engine/sph_system.hpp"

namespace froude {

namespace {

// Bytes of one particle in every array a set lists (for_each_field), and the largest one (a re-sort
// permutes one array at a time through a scratch copy).
template <class Set>
std::size_t set_bytes(std::size_t* largest) {
  Set s;
  std::size_t sum = 0, big = 0;
  s.for_each_field([&](auto& a) {
    const std::size_t b = sizeof(typename std::decay_t<decltype(a)>::value_type);
    sum += b;
    big = std::max(big, b);
  });
  *largest = big;
  return sum;
}

// A frame's arrays (write_frame: 3 point coordinates in double, velocity, density, pressure, kind, id
// in 4 bytes each) and the writer's copy of them.
constexpr double kFrameBytes = 2.0 * (3 * 8 + 3 * 4 + 4 * 4);
// Cell-list indices per particle (its cell, the sorted order) and per cell (start, fill), 4 bytes each.
constexpr double kCellListPerParticle = 2 * 4, kCellListPerCell = 2 * 4;

}  // namespace

MemoryEstimate estimate_memory(const CaseSpec& spec, const geometry::ParticleEstimate& e, double support, double dx) {
  using System = SphSystem<2, WendlandC2<2>>;  // the per-particle records do not depend on the kernel
  MemoryEstimate m;
  m.support = support;
  std::size_t big_f = 0, big_w = 0;
  const std::size_t fluid_arrays = set_bytes<FluidSet<2>>(&big_f);
  const std::size_t wall_arrays = set_bytes<WallSet<2>>(&big_w);
  const bool mixed = spec.precision == Precision::mixed;
  m.per_fluid = static_cast<double>(fluid_arrays + big_f + System::kSweepBytesPerFluid +
                                    (mixed ? System::kMixedBytesPerFluid : 0)) +
                kCellListPerParticle + kFrameBytes;
  m.per_wall = static_cast<double>(wall_arrays + big_w + System::kSweepBytesPerWall +
                                   (mixed ? System::kMixedBytesPerWall : 0)) +
               kCellListPerParticle + kFrameBytes;
  // The run's grid box: the domain and every wall, with a margin of one support (as Simulation); the
  // builder's: the walls and the fluid blocks, with a margin of dx (engine/geometry/builder.cpp).
  constexpr double inf = std::numeric_limits<double>::infinity();
  double lo[2] = {inf, inf}, hi[2] = {-inf, -inf};
  auto cover = [&](const Point2& p) {
    for (int k = 0; k < 2; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  };
  for (const WallBlock& w : spec.walls_geom) {
    if (w.shape == ShapeKind::box) {
      cover(w.min);
      cover(w.max);
    }
    for (const Point2& p : w.points) cover(p);
  }
  for (const FluidBlock& b : spec.fluid) {
    if (b.shape == ShapeKind::box) {
      cover(b.min);
      cover(b.max);
    }
    for (const Point2& p : b.vertices) cover(p);
  }
  m.build_cells = 1.0;
  for (int k = 0; k < 2; ++k) m.build_cells *= std::max(1.0, std::floor((hi[k] - lo[k] + 2.0 * dx) / dx));
  cover(spec.domain_min);
  cover(spec.domain_max);
  m.cells = 1.0;
  for (int k = 0; k < 2; ++k) m.cells *= std::max(1.0, std::floor((hi[k] - lo[k] + 2.0 * support) / support));
  m.per_cell = 2.0 * kCellListPerCell;  // the fluid's grid and the walls'
  m.fluid = e.fluid * m.per_fluid;
  m.walls = e.walls * m.per_wall;
  m.grid = std::max(m.cells * m.per_cell, m.build_cells * kCellListPerCell);
  return m;
}

std::string memory_parts(const geometry::ParticleEstimate& e, const MemoryEstimate& m) {
  return fmt::format("{:.3g} fluid particles x {:.0f} B, {:.3g} wall particles x {:.0f} B, {:.3g} grid cells x {:.0f} B",
                     e.fluid, m.per_fluid, e.walls, m.per_wall, m.cells, m.per_cell);
}

void check_memory_budget(const CaseSpec& spec, const geometry::ParticleEstimate& e, const MemoryEstimate& m) {
  if (std::max(m.cells, m.build_cells) > static_cast<double>(CellList<2>::kMaxCells))
    throw CaseError(spec.domain_auto ? e.size_key.c_str() : "domain.max",
                    fmt::format("the neighbour grid over the domain [{:.6g}, {:.6g}] x [{:.6g}, {:.6g}] m and the "
                                "walls, with cells of one kernel support ({:.4g} m; of dx while the particles are built), "
                                "would have {:.3g} cells, above the {:.3g} a grid may hold; shrink the domain or the "
                                "shapes, or raise numerics.dx",
                                spec.domain_min[0], spec.domain_max[0], spec.domain_min[1], spec.domain_max[1], m.support,
                                std::max(m.cells, m.build_cells), static_cast<double>(CellList<2>::kMaxCells)));
  const double limit = spec.max_memory_gb * 1e9;
  if (!(m.total() > limit)) return;
  const std::string detail = fmt::format("an estimated {:.3g} GB ({}) is above numerics.max_memory_gb = {:.6g}",
                                         m.total() / 1e9, memory_parts(e, m), spec.max_memory_gb);
  if (m.grid > m.fluid + m.walls) {
    const char* key = spec.domain_auto ? e.size_key.c_str() : "domain.max";
    throw CaseError(key, fmt::format("the neighbour grid over the domain [{:.6g}, {:.6g}] x [{:.6g}, {:.6g}] m with "
                                     "cells of one kernel support gives {}; shrink the domain, or raise "
                                     "numerics.max_memory_gb",
                                     spec.domain_min[0], spec.domain_max[0], spec.domain_min[1], spec.domain_max[1],
                                     detail));
  }
  const char* key = e.size_key.c_str();
  // The fluid's bytes go as 1/dx^2: the spacing that fits.
  const double dx_fit = spec.dx * std::sqrt(m.total() / limit);
  if (std::string(key) == "numerics.dx")
    throw CaseError(key, fmt::format("value {:.6g} m gives {}; allowed numerics.dx >= about {:.3g} m for this geometry, "
                                     "or raise numerics.max_memory_gb",
                                     spec.dx, detail, dx_fit));
  throw CaseError(key, fmt::format("{} gives {}; shorten it, or raise numerics.dx or numerics.max_memory_gb",
                                   e.size_detail, detail));
}

}  // namespace froude
