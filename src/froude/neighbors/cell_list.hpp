// Cell-linked list on a uniform grid with cells no smaller than the kernel support, built by a
// counting sort (O(N), stable: within a cell, particles keep their storage order, so every neighbour
// loop visits neighbours in a fixed order whatever the thread count). Neighbours of a particle lie in
// its own and the adjacent cells (3^Dim cells). In 2D, the three cells of a row are consecutive in
// the sorted order, so each row is one contiguous range [row_begin, row_end).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "froude/core/error.hpp"
#include "froude/core/vec.hpp"

namespace froude {

template <int Dim>
class CellList {
 public:
  using V = Vec<Dim>;
  CellList() = default;
  // Grid covering [lo, hi] with cells of at least `cell_size`.
  CellList(const V& lo, const V& hi, double cell_size) { configure(lo, hi, cell_size); }

  void configure(const V& lo, const V& hi, double cell_size) {
    lo_ = lo;
    ncells_ = 1;
    for (int d = 0; d < Dim; ++d) {
      const double extent = hi[d] - lo[d];
      n_[d] = std::max(1, static_cast<int>(std::floor(extent / cell_size)));
      inv_size_[d] = n_[d] / extent;  // cells are >= cell_size
      ncells_ *= n_[d];
    }
    if (ncells_ > 400'000'000LL) throw Error("cell grid too large: " + std::to_string(ncells_) + " cells");
  }

  int cell_coord(const V& x, int d) const {
    // Clamp in double before the conversion: far-away or non-finite positions go to the border cells.
    const double c = std::floor((x[d] - lo_[d]) * inv_size_[d]);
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
  // including) the cell of x: one range per row of cells, 3^(Dim-1) at most. Returns the count.
  struct Range {
    std::uint32_t begin, end;
  };
  static constexpr int max_ranges = Dim == 2 ? 3 : 9;
  int neighbour_ranges(const V& x, Range* out) const {
    int ci[Dim];
    for (int d = 0; d < Dim; ++d) ci[d] = cell_coord(x, d);
    const int x0 = std::max(ci[0] - 1, 0), x1 = std::min(ci[0] + 1, n_[0] - 1);
    int nr = 0;
    if constexpr (Dim == 2) {
      for (int iz = std::max(ci[1] - 1, 0); iz <= std::min(ci[1] + 1, n_[1] - 1); ++iz) {
        const std::int64_t row = static_cast<std::int64_t>(iz) * n_[0];
        out[nr++] = Range{start_[row + x0], start_[row + x1 + 1]};
      }
    } else {
      for (int iz = std::max(ci[2] - 1, 0); iz <= std::min(ci[2] + 1, n_[2] - 1); ++iz)
        for (int iy = std::max(ci[1] - 1, 0); iy <= std::min(ci[1] + 1, n_[1] - 1); ++iy) {
          const std::int64_t row = (static_cast<std::int64_t>(iz) * n_[1] + iy) * n_[0];
          out[nr++] = Range{start_[row + x0], start_[row + x1 + 1]};
        }
    }
    return nr;
  }

  // Calls f(j) for every particle j in the cells adjacent to (and including) the cell of point x.
  template <class F>
  void for_each_candidate(const V& x, F&& f) const {
    int ci[Dim];
    for (int d = 0; d < Dim; ++d) ci[d] = cell_coord(x, d);
    if constexpr (Dim == 2) {
      const int x0 = std::max(ci[0] - 1, 0), x1 = std::min(ci[0] + 1, n_[0] - 1);
      for (int iz = std::max(ci[1] - 1, 0); iz <= std::min(ci[1] + 1, n_[1] - 1); ++iz) {
        const std::int64_t row = static_cast<std::int64_t>(iz) * n_[0];
        const std::uint32_t b = start_[row + x0], e = start_[row + x1 + 1];
        for (std::uint32_t k = b; k < e; ++k) f(order_[k]);
      }
    } else {
      const int x0 = std::max(ci[0] - 1, 0), x1 = std::min(ci[0] + 1, n_[0] - 1);
      for (int iz = std::max(ci[2] - 1, 0); iz <= std::min(ci[2] + 1, n_[2] - 1); ++iz)
        for (int iy = std::max(ci[1] - 1, 0); iy <= std::min(ci[1] + 1, n_[1] - 1); ++iy) {
          const std::int64_t row = (static_cast<std::int64_t>(iz) * n_[1] + iy) * n_[0];
          const std::uint32_t b = start_[row + x0], e = start_[row + x1 + 1];
          for (std::uint32_t k = b; k < e; ++k) f(order_[k]);
        }
    }
  }

  // The permutation that sorts storage by cell (order()[k] = old index of the k-th particle).
  const std::vector<std::uint32_t>& order() const { return order_; }
  std::int64_t num_cells() const { return ncells_; }
  int cells_along(int d) const { return n_[d]; }

 private:
  V lo_{};
  int n_[Dim]{};
  double inv_size_[Dim]{};
  std::int64_t ncells_ = 0;
  std::vector<std::uint32_t> cell_, start_, fill_, order_;
};

}  // namespace froude
