// Fluid removed because it left the domain box (not through an outlet): by the side it crossed and
// where, for the fluid-loss stop (numerics.max_fluid_loss) and the summary.
#pragma once
#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "froude/core/vec.hpp"

namespace froude {

// Index 2 d is the lower end of axis d, 2 d + 1 its upper end (2D: x min, x max, z min, z max). A
// particle outside two sides at once counts for the one it is furthest past. The last slot, 2 Dim,
// holds the fluid removed inside the box for a density out of bounds (numerics.density_out = "remove").
template <int Dim>
struct DomainLoss {
  static constexpr std::size_t kDensity = 2 * Dim;
  std::array<double, 2 * Dim + 1> mass{};        // kg/m (2D) per side
  std::array<std::size_t, 2 * Dim + 1> count{};  // particles per side
  Vec<Dim> lo{}, hi{};                           // box of the positions they were removed at (when any)
  std::size_t total_count() const {
    std::size_t n = 0;
    for (auto c : count) n += c;
    return n;
  }
};

// One removed particle of `mass` at x, in slot `side`, and the box of the removal positions.
template <int Dim>
void add_loss(DomainLoss<Dim>& loss, std::size_t side, const Vec<Dim>& x, double mass) {
  const bool first = loss.total_count() == 0;
  loss.mass[side] += mass;
  ++loss.count[side];
  for (int d = 0; d < Dim; ++d) {
    loss.lo[d] = first ? x[d] : std::min(loss.lo[d], x[d]);
    loss.hi[d] = first ? x[d] : std::max(loss.hi[d], x[d]);
  }
}

// Adds the particles with keep[i] == 0 (outside the box [lo, hi] along a non-periodic axis) to
// `loss`: a serial pass in index order, so the sums do not depend on the thread count.
template <int Dim>
void record_domain_loss(const std::vector<Vec<Dim>>& x, const std::vector<double>& mass, const std::vector<char>& keep,
                        const Vec<Dim>& lo, const Vec<Dim>& hi, const std::array<bool, Dim>& periodic,
                        DomainLoss<Dim>& loss) {
  for (std::size_t i = 0; i < keep.size(); ++i) {
    if (keep[i]) continue;
    int side = -1;       // 2 d (below the box along axis d) or 2 d + 1 (above it)
    double worst = 0.0;  // how far past that side, m
    for (int d = 0; d < Dim; ++d) {
      if (periodic[static_cast<std::size_t>(d)]) continue;
      const double below = lo[d] - x[i][d], above = x[i][d] - hi[d];  // > 0: outside
      if (below > worst) worst = below, side = 2 * d;
      if (above > worst) worst = above, side = 2 * d + 1;
    }
    if (side < 0) continue;
    add_loss(loss, static_cast<std::size_t>(side), x[i], mass[i]);
  }
}

}  // namespace froude
