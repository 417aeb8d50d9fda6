// One domain of a variable-resolution coupling as the coupled engine (coupled_engine.cpp) keeps it:
// its engine, its interfaces, the rows of each interface's buffer and the window it lies in or
// outside of.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "froude/engine/engine.hpp"

namespace froude::refinement {

using V = Vec<2>;

// One interface as a domain sees it: at x = X, the domain's interior on `side` (+1: x > X, -1: x < X),
// its buffer [X - side L, X) outside it.
struct Interface {
  double X = 0.0;
  int side = 1;
  double L = 0.0;
  // How far x lies outside the interior past this interface (< 0: inside), m.
  double outside(double x) const { return side * (X - x); }
};

struct Row {
  V at{};                                 // half a spacing outside the interface, at this height
  EngineBase<2>::FieldSample sample;      // the other domain there, after the last step
  double store = 0.0;                     // mass the other domain handed over, not yet entered, kg/m
};

// The particles near one interface, binned by its buffer's rows (a spacing apart from z0), so that a
// particle added to a row can be kept clear of every particle within a row of it.
class RowNeighbours {
 public:
  RowNeighbours(std::size_t rows, double z0, double dx) : z0_(z0), dx_(dx), bins_(rows) {}
  // The row holding height z (nearest), or -1 outside the rows.
  long row(double z) const {
    const double k = std::round((z - z0_) / dx_);
    return k < 0.0 || k >= static_cast<double>(bins_.size()) ? -1 : static_cast<long>(k);
  }
  void add(const V& x);
  // No particle closer to x than `distance` (at most a spacing: only the rows either side are seen).
  bool clear_of_all(const V& x, double distance) const;

 private:
  double z0_, dx_;
  std::vector<std::vector<V>> bins_;
};

struct Domain {
  std::unique_ptr<EngineBase<2>> engine;
  std::vector<std::vector<Row>> rows;  // per face
  std::vector<Interface> faces;
  double dx = 0.0;
  bool fine = false;
  double x_min = 0.0, x_max = 0.0;  // the window
  // Empty neighbour bins over the rows of face q.
  RowNeighbours row_bins(std::size_t q) const {
    return RowNeighbours(rows[q].size(), rows[q].empty() ? 0.0 : rows[q].front().at[1], dx);
  }
  bool interior(double x) const { return fine ? (x >= x_min && x < x_max) : (x < x_min || x >= x_max); }
  // The interface nearest to x (the one whose buffer x lies in or beyond).
  const Interface& nearest(double x) const {
    const Interface* best = &faces.front();
    for (const auto& f : faces)
      if (std::abs(f.X - x) < std::abs(best->X - x)) best = &f;
    return *best;
  }
  // Mass m of a particle at height z (its cell dz high) from the other domain, into this domain's rows
  // of face q, by their overlap with the cell (the rest to the nearest row).
  void hand_over(std::size_t q, double z, double dz, double m) {
    auto& rs = rows[q];
    if (rs.empty()) return;
    const double lo = z - 0.5 * dz, hi = z + 0.5 * dz;
    double given = 0.0;
    std::size_t nearest_row = 0;
    for (std::size_t r = 0; r < rs.size(); ++r) {
      const double a = rs[r].at[1] - 0.5 * dx, b = rs[r].at[1] + 0.5 * dx;
      const double overlap = std::min(hi, b) - std::max(lo, a);
      if (overlap > 0.0) {
        rs[r].store += m * overlap / dz;
        given += m * overlap / dz;
      }
      if (std::abs(rs[r].at[1] - z) < std::abs(rs[nearest_row].at[1] - z)) nearest_row = r;
    }
    rs[nearest_row].store += m - given;
  }
};

// The buffer particles of d (indices into x, zone) that stand within `distance` (at most a spacing)
// of another buffer particle: taken from the innermost outwards (by how far each lies outside its
// interface, ties by index), one within `distance` of a particle kept is listed, so that the kept
// ones stand at least `distance` apart and an inflow row's innermost (its mass-delivery particle)
// stays, unless a particle of the row below or above stands nearer the interface within `distance`.
// Only particles inside a buffer (0 <= outside < L) are considered. Buffer particles move with the
// other domain's flow, not by their own forces, so where that flow converges they gather
// (17 within a spacing at the seed's interface under its surface, where one entered as fluid 0.2 dx
// from another and blew up).
std::vector<std::size_t> crowded_buffer(const Domain& d, const std::vector<V>& x, const std::vector<std::int8_t>& zone,
                                        double distance);

// The interface's rows of d (a spacing apart, from the start's lowest buffer particle up to the
// domain's top z_top), each sampled half a spacing outside its interface.
void make_rows(Domain& d, double z_top);
// The buffer's columns (its particles at the start, by x) continue upwards a spacing apart to z_top,
// dry (mass 0, density rho0) until the water reaches them.
void extend_columns(Domain& d, double z_top, double rho0);

}  // namespace froude::refinement
