// Variable resolution by independent domains coupled through buffer layers (the scheme DualSPHysics
// 5.4 names "variable resolution"; the method: Tafuni, Domínguez, Vacondio & Crespo 2018 for the
// buffers of open boundaries, applied between two resolutions). A fine domain at numerics.dx covers
// the window [x_min, x_max] of numerics.refinement, a coarse domain at coarse_ratio x dx the rest;
// each is an ordinary single-resolution engine with its own particles, walls, neighbour grid and
// integrator. Beyond each interface a domain carries a buffer of whole spacings one kernel support
// deep (zone kZoneCoupled) whose particles, between steps, take the other domain's velocity and
// pressure by a first-order consistent interpolation (EngineBase::sample_fluid), their density from
// the pressure by the equation of state and the mass rho dx^2 of their lattice cell. They move with
// that velocity where it crosses the interface (a standing buffer is an obstacle an outflow piles up
// against: +54 % pressure before the interface of a uniform stream) and stand where the water is at
// rest (a moving one drifts into disorder and a current grows at a still tank's interface). Mass
// crosses exactly: fluid that crosses an interface outwards leaves the fluid and its mass goes to the
// other domain's rows at that height; where the buffer flows outwards the particle stays as a buffer
// particle (as fluid entering an outlet's buffer does), elsewhere it is removed. A buffer particle
// that crosses inwards enters as fluid where its row holds its mass (a flowing inflow may run a debt
// of one particle), else it is removed. An inflow's rows are refilled beyond their outermost
// particle, never within half a spacing of another particle: one put onto a fluid particle barely
// pushes it (the kernel's gradient vanishes at r = 0), and such pairs merged at the seed's interface
// when outflow rows were refilled behind their innermost particle. Both domains take the same time
// step (the smaller of their estimates). Each buffer column reaches from the start's water up to the domain's top: a buffer
// particle above the other domain's free surface (the highest donor within a spacing of its vertical,
// plus half that spacing) is dry, with mass 0, so that no sum sees it.
//
// What the rest of the program sees is one domain: fluid() holds every fluid particle of both that is
// not a coupling buffer (coarse particles' ids offset by kCoarseIdOffset), walls() the fine domain's
// walls inside the window and the coarse domain's outside it (ids renumbered 0..n-1, fine first); the mass that the exchange created or
// destroyed is mass_interface(), so held = initial + in - out - lost + mass_interface() exactly.
#pragma once
#include <cstdint>
#include <limits>
#include <memory>

#include "froude/engine/engine.hpp"

namespace froude {

struct CouplingLayout {
  double x_min = -std::numeric_limits<double>::infinity();  // the fine window, m
  double x_max = std::numeric_limits<double>::infinity();
  double dx_fine = 0.0, dx_coarse = 0.0;
  double buffer_fine = 0.0, buffer_coarse = 0.0;  // buffer depths, m (whole spacings, >= the kernel support)
  TaitEos eos;                                    // pressure -> density in the buffers (one EoS for both)
  double z_top = 0.0;        // the buffers' columns reach up to here (the domain's top), m
  double min_shepard = 0.2;  // a buffer particle whose donors' sum V W is below this is dry (too few donors)
};

inline constexpr std::int64_t kCoarseIdOffset = 1'000'000'000;  // coarse fluid ids in the merged view (int32 in VTK)

// Buffer depth for a domain: the whole number of spacings that covers its kernel support.
double coupling_buffer_depth(double dx, double support);

std::unique_ptr<EngineBase<2>> make_coupled_engine(std::unique_ptr<EngineBase<2>> fine,
                                                   std::unique_ptr<EngineBase<2>> coarse, const CouplingLayout& layout);

}  // namespace froude
