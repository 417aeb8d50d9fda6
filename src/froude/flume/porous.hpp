// The seed paper's porous obstacle: a staggered array of cylinders on the bed (2D: circles), with
// porosity phi = 1 - V_s / V_t (seed eq. 18; V_s the cylinders' area, V_t = L H the region's area).
// Pure geometry: it designs the layout, reports what it achieved, and gives circles as polygons; the
// builder turns them into wall particles. The seed's numbers are not self-consistent (phi = 0.68 in a
// 4 m x 1 m region needs ~64 cylinders of 0.16 m, which do not fit in 6 columns), so the layout is
// chosen here and the achieved porosity is reported; an unreachable target is an error, never a
// silent substitute.
//
// Layout (tube-bank terms): `rows` transverse rows counted along the flow, longitudinal pitch
// S_L = L / rows, row i centred at x0 + (i + 1/2) S_L. Transverse pitch S_T = H / n for an integer n:
// even rows (i = 0, 2, ...) hold n cylinders at z_bed + (k + 1/2) S_T, k = 0..n-1; odd rows are
// shifted by S_T / 2 and hold n - 1 at z_bed + k S_T, k = 1..n-1 (none cuts the bed or the top).
// So N = ceil(rows/2) n + floor(rows/2) (n - 1). That is layout "tube_bank" (the bed and the top are
// the bank's symmetry planes: their clearance is half the in-row gap). Layout "even_gaps" keeps the
// counts and the shift but spaces an even row so that the bed, the top and the in-row clearances are
// one gap g = (H - n D) / (n + 1): S_T = D + g, even rows at z_bed + g + D/2 + k S_T, odd rows between
// them; the first and last rows need only lie inside the region (its ends are not walls, so their
// clearance is not a gap to resolve). At the same porosity its smallest clearance is larger than the
// tube bank's (the bed clearance is the whole gap, not half of it), so the same array is resolved at a
// coarser dx. n is chosen to bring the porosity closest to the
// target; with rows = 0 the row count is searched too (1..kMaxAutoRows, the seed's 6 preferred on a
// tie, then the layout with the largest smallest gap).
//
// Resolution: every clearance -- between neighbours in a row (S_T - D), between cylinders of
// adjacent rows (|centre distance| - D), cylinder to bed or top, first / last row to the region's
// ends -- must be >= 3 dx (at least 3 particle spacings of fluid in every pore throat).
#pragma once
#include <string>
#include <vector>

#include "froude/case/case.hpp"
#include "froude/core/vec.hpp"
#include "froude/engine/geometry/polyline.hpp"

namespace froude::geometry {

inline constexpr int kSeedCylinderRows = 6;  // the seed's "six-row staggered cylinders"
inline constexpr int kMaxAutoRows = 50;      // row counts searched when rows = 0
inline constexpr double kMinGapInDx = 3.0;   // smallest allowed clearance, in particle spacings

struct CylinderArraySpec {
  double x0 = 0.0;       // upstream end of the region (m)
  double length = 0.0;   // L, along x (m)
  double z_bed = 0.0;    // bottom of the region (m)
  double height = 0.0;   // H (m)
  double diameter = 0.0; // D (m)
  int rows = 0;          // transverse rows along the flow; 0 = choose (see above)
  double porosity = 1.0; // target phi in (0, 1]; 1 = no cylinders; 0 (solid block) is refused
  double porosity_tolerance = 0.02;  // |achieved - target| allowed (absolute)
  PorousLayout layout = PorousLayout::tube_bank;  // across the flow (see below)
};

struct CylinderArray {
  std::vector<Vec2> centres;  // row by row (increasing x), bottom to top within a row
  double diameter = 0.0;
  int rows = 0;               // 0 for an empty array (phi = 1)
  int per_row = 0;            // n: cylinders in an even row (odd rows hold n - 1)
  double pitch_longitudinal = 0.0;  // S_L = L / rows (m)
  double pitch_transverse = 0.0;    // S_T = H / n (m)
  double porosity_target = 1.0;
  double porosity_achieved = 1.0;   // 1 - N pi D^2 / (4 L H)
  double min_gap = 0.0;       // smallest clearance achieved (m); +infinity for an empty array
  double required_gap = 0.0;  // 3 dx (m)
};

// Designs the array. Throws CaseError with keys `key_prefix` + ".porosity" (out of (0, 1], or not
// reachable within the tolerance with gaps >= 3 dx: the message gives the achievable range at this dx
// and, where some layout would reach the target, the largest dx that resolves it), ".diameter",
// ".length", ".height", ".rows", ".porosity_tolerance" (bad values), "numerics.dx" (dx <= 0).
CylinderArray design_cylinder_array(const CylinderArraySpec& spec, double dx, const std::string& key_prefix);

// One line for logs: rows, counts, pitches (also in D), achieved vs target porosity, smallest gap.
std::string describe(const CylinderArray& array);

// A circle as a closed counter-clockwise polygon, vertices on the circle, m = max(8, round(2 pi r /
// spacing)) of them (the first at angle 0). Throws froude::Error for radius or spacing <= 0.
Polyline circle_polygon(const Vec2& centre, double radius, double spacing);
// circle_polygon of every cylinder of the array.
std::vector<Polyline> cylinder_polygons(const CylinderArray& array, double spacing);

// Porosity counted on a particle lattice: the fraction of the square lattice's cell centres
// (x0 + (i + 1/2) dx, z_bed + (j + 1/2) dx, round(L / dx) x round(H / dx) of them) that lie outside
// every cylinder (a point exactly on a circle counts half), to compare with porosity_achieved.
double lattice_porosity(const CylinderArray& array, double x0, double length, double z_bed, double height,
                        double dx);

}  // namespace froude::geometry
