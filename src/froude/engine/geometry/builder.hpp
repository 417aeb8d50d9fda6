// Case-file shapes -> particles. Fluid blocks become lattices (square, or staggered = BCC) with a
// hydrostatic start; wall shapes become Monaghan-Kos chains (one line of particles on the shape,
// normals towards the fluid) or dynamic-boundary layers (parallel offset curves on the dry side).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "froude/case/case.hpp"
#include "froude/engine/particles/particle_set.hpp"
#include "froude/engine/physics/tait_eos.hpp"

namespace froude::geometry {

struct BuiltParticles {
  FluidSet<2> fluid;
  WallSet<2> walls;
  std::size_t fluid_removed_overlap = 0;  // fluid lattice points dropped for lying on a wall
  int wall_layers = 0;                    // dynamic walls: layers generated
  std::vector<std::string> bodies;        // body names; WallSet::body indexes this ("" = unnamed walls)
};

// Reference depth H for c0 and the Monaghan-Kos depth factor: the case's h_swl, else the largest
// (free-surface level - block bottom) over the fluid blocks.
double reference_depth(const CaseSpec& spec);

// Hydrostatic start (seed-methods 7.3): rho = rho0 [1 + rho0 g (z_s - z) / B]^(1/gamma), so that
// P = rho0 g (z_s - z) exactly; mass = rho * (cell volume / particles per cell) (7.4).
BuiltParticles build_particles(const CaseSpec& spec, const TaitEos& eos, double h);

}  // namespace froude::geometry
