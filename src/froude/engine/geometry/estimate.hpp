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
  // The key that drives the particle count: numerics.dx, or a length the layer above found out of
  // proportion (Scene::size_key, with its value in size_detail).
  std::string size_key = "numerics.dx", size_detail;
  double total() const { return fluid + walls; }
};

// `spec` with its scene appended (Simulation's spec): its first `user_fluid` fluid blocks and
// `user_walls` walls are the case file's [[fluid]] and [[wall]], the rest the scene's, named after
// `label` ("the flume"). `h` is the smoothing length (the default dynamic-wall layers cover 2h).
// size_key / size_detail: Scene's (empty: numerics.dx).
ParticleEstimate estimate_particles(const CaseSpec& spec, std::size_t user_fluid, std::size_t user_walls, double h,
                                    const std::string& label = "the scene", const std::string& size_key = "",
                                    const std::string& size_detail = "");

// Throws CaseError when the estimate is above spec.max_particles, naming the estimate's size_key.
void check_particle_budget(const CaseSpec& spec, const ParticleEstimate& estimate);

}  // namespace froude::geometry
