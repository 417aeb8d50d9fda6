// Volume correction: relaxes the continuity density of fully supported fluid particles towards the
// density their spacing gives, so that the water's volume sum_i m_i / rho_i stays the volume the
// particles fill (numerics.volume_correction = "summation"; docs/models.md, docs/validation.md
// "Where the volume error comes from").
//
// Why. With drho_i/dt = sum_j m_j v_ij . grad_i W_ij (seed eq. 4) the continuity density follows
// d/dt sum_j m_j W_ij exactly, so each particle keeps its offset e_i = rho_i - sum_j m_j W_ij for
// good. At a free surface the kernel sum lacks up to a fifth of its support while rho_i is the
// hydrostatic density: surface particles carry e_i of up to 0.2 rho0. Where a jump's roller draws
// them into the water they keep it, so they stand as far apart as a density that much lower would,
// and the tailwater column stands taller than its water (froude's free jump: 4-11 % at y1/dx = 5-3).
//
// What. For particle a, the kernel sum over fluid and (dynamic) wall neighbours, self included,
//   s_a = sum_b m_b W_ab,                                                 (summation density,
//                                                                          Monaghan 1992 eq. 2.6)
// over the lattice sum kappa = V_cell sum_lattice W (the kernel's sum on the start lattice, 1.0105
// for the Wendland kernel at h = 1.3 dx), is the density of a particle whose support is full. A
// particle's support is full when no free-surface particle lies within it; a free-surface particle is
// one whose kernel-weighted neighbour centroid lies off itself by more than `surface_offset` h:
//   |sum_b V_b W_ab x_ba| > surface_offset h sum_b V_b W_ab,   V_b = m_b / rho_b
// (on a square lattice: 0.21 h in the top row, below 0.01 h one row down; a free-surface detector in
// the spirit of Marrone et al. 2010, who use the eigenvalues of the renormalisation matrix). The
// correction of the fully supported particles of the fluid zone (not the open-boundary buffers) is
//   rho_a <- rho_a + blend (s_a / kappa - rho_a),
// applied every numerics.volume_correction_every steps; blend is small (0.01 by default) because
// a 1 % change of density is a pressure change of c0^2 rho0 / 100, the hydrostatic pressure at a depth
// of coef_sound^2 / 100 reference depths: the correction must let the pressure drive the particles
// together, not kick them. Particles near the surface are left to the continuity equation.
//
// Preconditions as the density filters (density_filter.hpp): `cells` built on the fluid's current
// positions and storage order; `wall_cells` built on the walls' positions with the walls stored in its
// order (SphSystem keeps them so). Walls are included only when `walls` is non-null: dynamic boundary
// particles, which fill the support by the bed and enter continuity.
#pragma once
#include <cstddef>
#include <vector>

#include "froude/engine/neighbors/cell_list.hpp"
#include "froude/engine/particles/particle_set.hpp"

namespace froude {

struct VolumeCorrectionParams {
  double blend = 0.01;           // fraction of the gap s/kappa - rho closed per application, (0, 1]
  double kappa = 1.0;            // the kernel's lattice sum (lattice_kernel_sum)
  double surface_offset = 0.15;  // centroid offset over h above which a particle is at a free surface
};

struct VolumeCorrectionStats {
  std::size_t corrected = 0;  // fully supported fluid particles whose density was relaxed
  std::size_t surface = 0;    // particles found at a free surface
  double mean_gap = 0.0;      // mean of (s/kappa - rho) / rho over the corrected particles, before the correction
};

template <int Dim, class Kernel>
VolumeCorrectionStats correct_volume(FluidSet<Dim>& fluid, const CellList<Dim>& cells, const WallSet<Dim>* walls,
                                     const CellList<Dim>* wall_cells, const Kernel& kernel,
                                     const VolumeCorrectionParams& par);

// The kernel's sum V_cell sum_p W(|p|) over the lattice points p of spacing dx around a point of it
// (the point itself included): square (V_cell = dx^Dim) or staggered = body-centred (a second point at
// the cell's centre, V_cell = dx^Dim / 2). 1 in the continuum limit h / dx -> infinity.
template <int Dim, class Kernel>
double lattice_kernel_sum(const Kernel& kernel, double dx, bool staggered);

}  // namespace froude
