// The memory a run needs, estimated before anything is built: the estimated particle counts
// (engine/geometry/estimate.hpp) times the bytes each particle carries (every array of FluidSet / WallSet,
// the sweep's per-particle records, the cell lists' per-particle indices, a re-sort's scratch array
// and a frame's output arrays), plus the two neighbour grids' per-cell arrays over the grid box. A case
// above numerics.max_memory_gb is refused with the key that drives the estimate.
#pragma once
#include <cstddef>
#include <string>

#include "froude/case/case.hpp"
#include "froude/engine/geometry/estimate.hpp"

namespace froude {

struct MemoryEstimate {
  double per_fluid = 0.0, per_wall = 0.0, per_cell = 0.0;  // bytes
  double cells = 0.0;        // neighbour-grid cells (each of the two grids, cells of one support)
  double build_cells = 0.0;  // the builder's grid (cells of dx, over the particles; freed before the run's)
  double fluid = 0.0, walls = 0.0, grid = 0.0;              // bytes
  double support = 0.0;                                     // the run's cell size, m
  double total() const { return fluid + walls + grid; }
};

// `spec` with its flume expanded (Simulation's spec, domain set); `support` the kernel support radius
// (the grid's cell size).
MemoryEstimate estimate_memory(const CaseSpec& spec, const geometry::ParticleEstimate& particles, double support,
                               double dx);

// "1.2e+05 fluid particles x 418 B, 3e+03 wall particles x 250 B, 4e+04 grid cells x 16 B".
std::string memory_parts(const geometry::ParticleEstimate& particles, const MemoryEstimate& m);

// Throws CaseError when the estimate is above spec.max_memory_gb: the key is the one of the particle
// budget (numerics.dx, or a flume's length) when the particles dominate, domain.max when the grid does.
void check_memory_budget(const CaseSpec& spec, const geometry::ParticleEstimate& particles, const MemoryEstimate& m);

}  // namespace froude
