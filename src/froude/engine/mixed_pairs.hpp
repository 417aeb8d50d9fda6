// The fluid's pair sums of the force sweep in mixed precision (numerics.precision = "mixed", 2D), with
// fluid neighbours and with dynamic wall particles:
// positions stay double and each pair's relative position is taken in double, then the pair's
// arithmetic (kernel, pressure, artificial and laminar viscosity, SPS stress, continuity, delta-SPH,
// XSPH) runs in float, vectorised. The particles of one cell share their candidates (the cells of
// the rows around it, contiguous in cell order), so the loop runs over the candidates two at a time
// and, for each pair of them, over the cell's particles (8 at a time) as one 16-lane vector: the
// neighbours' fields are read once and broadcast, and each particle keeps its sums in two vector lanes
// (no gather), added once at the end. A
// candidate outside the support gets F = W = 0, so its terms vanish without a branch. The terms are
// physics/pair_terms.hpp's and the kernels' own, instantiated in float. Each particle's sums are its
// own and in a fixed order, so the result does not depend on the thread count; the loop is compiled
// for AVX-512, AVX2 and the x86-64 baseline, picked at run time.
#pragma once
#include <cstdint>
#include <vector>

#include "froude/engine/neighbors/cell_list.hpp"
#include "froude/engine/particles/particle_set.hpp"

namespace froude {

// The neighbours' fields in cell order (structure of arrays). rho_off = rho - rho0 keeps the density
// differences of delta-SPH exact to float's precision of the difference, not of rho.
struct MixedNeighbours2D {
  std::vector<double> x, z;
  std::vector<float> vx, vz, m, p_rho2, c, rho, rho_off, t0, t1, t2;  // t*: SPS tau/rho^2 (xx, zz, xz)
  void resize(std::size_t n);
};

// Dynamic wall particles (stored in cell order, fixed), for their pairs with the fluid: the same
// pressure, artificial viscosity (physics.wall_artificial_viscosity), laminar viscosity with the
// no-slip factor and continuity terms as in the double sweep.
struct MixedWalls2D {
  std::vector<double> x, z;
  std::vector<float> vx, vz, m, p_rho2, c, rho, nx, nz, d_w;  // n: unit normal (0: two-sided); d_w: depth behind the surface
  void resize(std::size_t n);
  // From the walls' state (their order) and their P / rho^2.
  void fill(const WallSet<2>& walls, const std::vector<double>& p_rho2);
};

// The sweep's constants.
struct MixedPairParams {
  enum class KernelShape { wendland_c2, cubic_spline } kernel = KernelShape::wendland_c2;
  double h = 0.0, support2 = 0.0, eta2 = 0.0;
  double alpha = 0.0;               // artificial viscosity (seed eq. 6)
  double four_nu = 0.0;             // laminar viscosity, 4 nu (0: off)
  bool sps = false;
  double diff_coef = 0.0, diff_hydro = 0.0;  // delta-SPH (0: off)
  double xsph_eps = 0.0;            // XSPH (0: off)
  double gx = 0.0, gz = 0.0;
  bool wall_av = true;              // artificial viscosity in fluid-wall pairs
};

// Each particle's sums over its fluid neighbours, in cell order.
struct MixedSums2D {
  std::vector<float> ax, az, dr, xsx, xsz, mu, g0, g1, g2, g3;  // g*: SPS du/dx, du/dz, dw/dx, dw/dz
  void resize(std::size_t n);
};

// The sums of the particles [first, first + count) (cell order; one cell's, so that they share the
// candidate ranges), written to out at their indices; with walls (dynamic walls; else null), their
// fluid-wall pairs too, over the wall candidates wranges.
void mixed_fluid_pairs_2d(const MixedPairParams& p, const MixedNeighbours2D& nb, std::uint32_t first,
                          std::uint32_t count, const CellList<2>::Range* ranges, int nr, const MixedWalls2D* walls,
                          const CellList<2>::Range* wranges, int nwr, MixedSums2D& out);

}  // namespace froude
