// Cell-linked list on a uniform grid with cells no smaller than the kernel support, built by a
// counting sort (O(N), stable: within a cell, particles keep their storage order, so every neighbour
// loop visits neighbours in a fixed order whatever the thread count). Neighbours of a particle lie in
// its own and the adjacent cells (3^Dim cells). In 2D, the three cells of a row are consecutive in
// the sorted order, so each row is one contiguous range [row_begin, row_end). Axes may be periodic.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "froude/core/error.hpp"
#include "froude/core/vec.hpp"

namespace froude {

template <int Dim>
class CellList {
 public:
  using V = Vec<Dim>;
  static constexpr std::int64_t kMaxCells = 400'000'000;  // a grid's largest cell count
  CellList() = default;
  // Grid covering [lo, hi] with cells of at least `cell_size`. Periodic axes (periodic[d]) wrap:
  // their extent hi - lo is the period, and it must hold at least 3 cells.
  CellList(const V& lo, const V& hi, double cell_size, std::array<bool, Dim> periodic = {}) {
    configure(lo, hi, cell_size, periodic);
  }

  void configure(const V& lo, const V& hi, double cell_size, std::array<bool, Dim> periodic = {}) {
    lo_ = lo;
    ncells_ = 1;
    for (int d = 0; d < Dim; ++d) {
      const double extent = hi[d] - lo[d];
      extent_[d] = extent;
      periodic_[d] = periodic[static_cast<std::size_t>(d)];
      // In double first: a huge extent must not overflow the conversion to int.
      const double nd = std::floor(extent / cell_size);
      if (!(nd <= static_cast<double>(kMaxCells)))
        throw Error("cell grid too large: " + std::to_string(nd) + " cells along an axis");
      n_[d] = std::max(1, static_cast<int>(nd));
      if (periodic_[d] && n_[d] < 3)
        throw Error("a periodic axis must span at least 3 kernel supports (it spans " + std::to_string(n_[d]) + ")");
      inv_size_[d] = n_[d] / extent;  // cells are >= cell_size
      ncells_ *= n_[d];
    }
    if (ncells_ > kMaxCells) throw Error("cell grid too large: " + std::to_string(ncells_) + " cells");
  }

  int cell_coord(const V& x, int d) const {
    // Clamp in double before the conversion: far-away or non-finite positions go to the border cells.
    // For c >= 0 the conversion truncates, which is floor(c), and floor(c) >= n - 1 exactly when
    // c >= n - 1: std::floor's cell without its library call (which took half the cell list's
    // build, docs/performance.md).
    const double c = (x[d] - lo_[d]) * inv_size_[d];
    if (!(c >= 0.0)) return 0;
    return c >= n_[d] - 1 ? n_[d] - 1 : static_cast<int>(c);
  }
  std::int64_t cell_of(const V& x) const {
    std::int64_t c = 0;
    for (int d = Dim - 1; d >= 0; --d) c = c * n_[d] + cell_coord(x, d);
    return c;
  }

  // Sort particle indices by cell. Positions outside the grid are clamped to the border cells.
  void build(const std::vector<V>& x) {
    const std::size_t n = x.size();
    cell_.resize(n);
    start_.assign(static_cast<std::size_t>(ncells_) + 1, 0);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) cell_[i] = static_cast<std::uint32_t>(cell_of(x[i]));
    for (std::size_t i = 0; i < n; ++i) ++start_[cell_[i] + 1];
    for (std::int64_t c = 0; c < ncells_; ++c) start_[c + 1] += start_[c];
    order_.resize(n);
    fill_.assign(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order_[fill_[cell_[i]]++] = static_cast<std::uint32_t>(i);
  }

  // Ranges [begin, end) into order() that hold every particle of the cells adjacent to (and
  // including) the cell of x, one per row of cells (3^(Dim-1) rows), a row split in two where it
  // wraps round a periodic axis. A range's particles are seen at position + shift (the periodic image
  // nearest to x; zero shift on open axes). Returns the count.
  struct Range {
    std::uint32_t begin, end;
    V shift;
  };
  static constexpr int max_ranges = Dim == 2 ? 6 : 18;
  int neighbour_ranges(const V& x, Range* out) const {
    int ci[Dim];
    for (int d = 0; d < Dim; ++d) ci[d] = cell_coord(x, d);
    int nr = 0;
    constexpr int nrows = Dim == 2 ? 3 : 9;
    for (int r = 0; r < nrows; ++r) {
      // Row offsets on the axes other than x: d = 1 (and 2), each in {-1, 0, +1}.
      int off[Dim] = {};
      off[1] = r % 3 - 1;
      if constexpr (Dim == 3) off[2] = r / 3 - 1;
      V shift{};
      std::int64_t row = 0;
      bool skip = false;
      for (int d = Dim - 1; d >= 1; --d) {
        int c = ci[d] + off[d];
        if (c < 0 || c >= n_[d]) {
          if (!periodic_[d]) {
            skip = true;
            break;
          }
          shift[d] = c < 0 ? -extent_[d] : extent_[d];
          c = c < 0 ? c + n_[d] : c - n_[d];
        }
        row = row * n_[d] + c;
      }
      if (skip) continue;
      row *= n_[0];
      const int x0 = std::max(ci[0] - 1, 0), x1 = std::min(ci[0] + 1, n_[0] - 1);
      out[nr++] = Range{start_[row + x0], start_[row + x1 + 1], shift};
      if (periodic_[0]) {
        if (ci[0] - 1 < 0) {
          V s2 = shift;
          s2[0] -= extent_[0];
          out[nr++] = Range{start_[row + n_[0] - 1], start_[row + n_[0]], s2};
        }
        if (ci[0] + 1 >= n_[0]) {
          V s2 = shift;
          s2[0] += extent_[0];
          out[nr++] = Range{start_[row], start_[row + 1], s2};
        }
      }
    }
    return nr;
  }

  // Calls f(j) -- or f(j, shift), the periodic image shift of j -- for every particle j in the cells
  // adjacent to (and including) the cell of point x.
  template <class F>
  void for_each_candidate(const V& x, F&& f) const {
    Range ranges[max_ranges];
    const int nr = neighbour_ranges(x, ranges);
    for (int q = 0; q < nr; ++q)
      for (std::uint32_t k = ranges[q].begin; k < ranges[q].end; ++k) {
        if constexpr (std::is_invocable_v<F, std::uint32_t, const V&>) f(order_[k], ranges[q].shift);
        else f(order_[k]);
      }
  }
  bool periodic(int d) const { return periodic_[d]; }
  double extent(int d) const { return extent_[d]; }
  const V& lo() const { return lo_; }

  // The permutation that sorts storage by cell (order()[k] = old index of the k-th particle).
  const std::vector<std::uint32_t>& order() const { return order_; }
  std::int64_t num_cells() const { return ncells_; }
  // Cell c's particles are order()[cell_begin(c)] .. order()[cell_begin(c + 1) - 1] (c < num_cells()).
  std::uint32_t cell_begin(std::int64_t c) const { return start_[static_cast<std::size_t>(c)]; }
  // The first cell whose particles start at or after position k of order() (num_cells() if none):
  // splits the cell order into runs of cells by particle count.
  std::int64_t first_cell_from(std::size_t k) const {
    const auto it = std::lower_bound(start_.begin(), start_.begin() + ncells_, static_cast<std::uint32_t>(k));
    return static_cast<std::int64_t>(it - start_.begin());
  }
  int cells_along(int d) const { return n_[d]; }

 private:
  V lo_{}, extent_{};
  bool periodic_[Dim]{};
  int n_[Dim]{};
  double inv_size_[Dim]{};
  std::int64_t ncells_ = 0;
  std::vector<std::uint32_t> cell_, start_, fill_, order_;
};

}  // namespace froude
