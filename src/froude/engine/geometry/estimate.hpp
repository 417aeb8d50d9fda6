// The particle count of a case, estimated from its geometry before any particle is built: fluid
// block areas / dx^2 (twice that on a staggered lattice), wall line lengths / dx times the layers
// (dynamic walls) or one chain (Monaghan-Kos). A case above numerics.max_particles is refused with
// the key that drives the count, so that a typo ends in a message and not in an allocation failure.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "froude/case/case.hpp"

namespace froude::geometry {

struct ParticleEstimate {
  struct Part {
    std::string what;   // "fluid[0]", "wall[2]", "the flume's channel", ...
    double count = 0.0;
  };
  double fluid = 0.0, walls = 0.0;  // particles
  std::vector<Part> parts;          // every block and wall, in case order
  double total() const { return fluid + walls; }
};

// `spec` with its flume expanded (Simulation's spec): its first `user_fluid` fluid blocks and
// `user_walls` walls are the case file's [[fluid]] and [[wall]], the rest the flume's. `h` is the
// smoothing length (the default dynamic-wall layers cover 2h).
ParticleEstimate estimate_particles(const CaseSpec& spec, std::size_t user_fluid, std::size_t user_walls, double h);

// Throws CaseError when the estimate is above spec.max_particles. The key is numerics.dx, or for a
// flume more than 1000 wall heights long, the length key (flume.length, flume.reservoir.length).
void check_particle_budget(const CaseSpec& spec, const ParticleEstimate& estimate);

// The key that drives the particle count: a flume length above 1000 wall heights (flume.length, then
// flume.reservoir.length), else numerics.dx.
const char* particle_count_key(const CaseSpec& spec);

}  // namespace froude::geometry
