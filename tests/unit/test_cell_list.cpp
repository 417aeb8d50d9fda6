// Cell-linked list (neighbors/cell_list.hpp) against a brute-force all-pairs search: the neighbours within
// the cell size R found through neighbour_ranges()/order() and through for_each_candidate must be exactly
// the brute-force set, for particles spread at random, clustered, on cell and grid borders and outside
// the grid box (clamped to the border cells). Also: build() is a stable counting sort, the same on
// any thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "froude/engine/neighbors/cell_list.hpp"

using namespace froude;

namespace {

template <int Dim>
Vec<Dim> splat(double s) {
  Vec<Dim> v;
  for (int d = 0; d < Dim; ++d) v[d] = s;
  return v;
}

// A particle cloud for the grid [lo, hi]^Dim with cell size >= R.
template <int Dim>
std::vector<Vec<Dim>> make_cloud(double lo, double hi, double R, int n_uniform, std::uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> wide(lo - 0.3 * (hi - lo), hi + 0.3 * (hi - lo));  // ~40 % outside
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> tight(0.0, 0.05 * R);
  std::vector<Vec<Dim>> x;
  for (int i = 0; i < n_uniform; ++i) {
    Vec<Dim> p;
    for (int d = 0; d < Dim; ++d) p[d] = wide(rng);
    x.push_back(p);
  }
  // Clusters: many particles within a fraction of R of a centre (one inside, one at a grid corner,
  // one far outside the grid).
  const Vec<Dim> centres[3] = {splat<Dim>(0.5 * (lo + hi)), splat<Dim>(lo), splat<Dim>(hi + 2.0 * R)};
  for (const auto& c : centres)
    for (int i = 0; i < 60; ++i) {
      Vec<Dim> p = c;
      for (int d = 0; d < Dim; ++d) p[d] += tight(rng);
      x.push_back(p);
    }
  // Exactly on the grid borders and on interior cell boundaries (cell size = (hi - lo) / n).
  const int ncell = std::max(1, static_cast<int>(std::floor((hi - lo) / R)));
  const double cs = (hi - lo) / ncell;
  for (int i = 0; i < 80; ++i) {
    Vec<Dim> p;
    for (int d = 0; d < Dim; ++d) {
      const int k = static_cast<int>(unit(rng) * (ncell + 1));  // 0..ncell: lo, boundaries, hi
      p[d] = unit(rng) < 0.5 ? lo + k * cs : lo + unit(rng) * (hi - lo);
    }
    x.push_back(p);
  }
  // Pairs straddling a cell boundary at a distance just below R (along axis 0).
  for (int i = 0; i < 40; ++i) {
    Vec<Dim> p;
    for (int d = 0; d < Dim; ++d) p[d] = lo + unit(rng) * (hi - lo);
    const int k = 1 + static_cast<int>(unit(rng) * (ncell - 1));
    p[0] = lo + k * cs - unit(rng) * 0.5 * R;
    Vec<Dim> q = p;
    q[0] = p[0] + R * (1.0 - 1e-12);
    x.push_back(p);
    x.push_back(q);
  }
  return x;
}

template <int Dim>
std::vector<std::vector<std::uint32_t>> brute_force(const std::vector<Vec<Dim>>& x, double R) {
  std::vector<std::vector<std::uint32_t>> nb(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < x.size(); ++j)
      if (norm2(x[i] - x[j]) < R * R) nb[i].push_back(static_cast<std::uint32_t>(j));
  return nb;
}

template <int Dim>
void check_against_brute_force(double lo, double hi, double R, std::uint32_t seed) {
  const auto x = make_cloud<Dim>(lo, hi, R, 700, seed);
  CellList<Dim> cl(splat<Dim>(lo), splat<Dim>(hi), R);
  cl.build(x);
  const auto ref = brute_force(x, R);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    // Through neighbour_ranges()/order().
    std::vector<std::uint32_t> via_ranges, cand_ranges;
    typename CellList<Dim>::Range r[CellList<Dim>::max_ranges];
    const int nr = cl.neighbour_ranges(x[i], r);
    ASSERT_GE(nr, 1);
    ASSERT_LE(nr, CellList<Dim>::max_ranges);
    for (int q = 0; q < nr; ++q) {
      ASSERT_LE(r[q].begin, r[q].end);
      ASSERT_LE(r[q].end, x.size());
      for (std::uint32_t k = r[q].begin; k < r[q].end; ++k) {
        const std::uint32_t j = cl.order()[k];
        cand_ranges.push_back(j);
        if (norm2(x[i] - x[j]) < R * R) via_ranges.push_back(j);
      }
    }
    // Through for_each_candidate.
    std::vector<std::uint32_t> via_cb, cand_cb;
    cl.for_each_candidate(x[i], [&](std::uint32_t j) {
      cand_cb.push_back(j);
      if (norm2(x[i] - x[j]) < R * R) via_cb.push_back(j);
    });
    // Both visit the same candidates in the same order (the force sweep and the wall sweep must agree).
    ASSERT_EQ(cand_ranges, cand_cb) << "particle " << i;
    // No candidate twice (a duplicate would double-count a pair in every SPH sum).
    std::sort(cand_cb.begin(), cand_cb.end());
    ASSERT_EQ(std::adjacent_find(cand_cb.begin(), cand_cb.end()), cand_cb.end()) << "particle " << i;
    std::sort(via_ranges.begin(), via_ranges.end());
    std::sort(via_cb.begin(), via_cb.end());
    ASSERT_EQ(via_ranges, ref[i]) << "particle " << i;
    ASSERT_EQ(via_cb, ref[i]) << "particle " << i;
    pairs += ref[i].size();
  }
  // The cloud is not trivially sparse: on average several neighbours per particle.
  EXPECT_GT(pairs, 3 * x.size());
}

template <int Dim>
void check_stable_sort(std::uint32_t seed) {
  const double lo = 0.0, hi = 1.0, R = 0.07;
  const auto x = make_cloud<Dim>(lo, hi, R, 900, seed);
  CellList<Dim> cl(splat<Dim>(lo), splat<Dim>(hi), R);
  cl.build(x);
  const auto& ord = cl.order();
  ASSERT_EQ(ord.size(), x.size());
  // A permutation of 0..n-1.
  std::vector<std::uint32_t> sorted(ord.begin(), ord.end());
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], k);
  // Reference: a stable counting sort by cell = ordering by (cell, index) lexicographically.
  for (std::size_t k = 0; k + 1 < ord.size(); ++k) {
    const auto ca = cl.cell_of(x[ord[k]]), cb = cl.cell_of(x[ord[k + 1]]);
    ASSERT_LE(ca, cb) << k;
    if (ca == cb) {
      ASSERT_LT(ord[k], ord[k + 1]) << "cell " << ca;
    }
  }
  // Cells along each axis: floor(extent / R) (so cells are no smaller than R).
  for (int d = 0; d < Dim; ++d) EXPECT_EQ(cl.cells_along(d), static_cast<int>(std::floor(1.0 / R)));
}

}  // namespace

TEST(CellList, MatchesBruteForce2D) {
  check_against_brute_force<2>(0.0, 1.0, 0.1, 11u);    // extent an exact multiple of R
  check_against_brute_force<2>(-0.37, 1.21, 0.13, 12u);  // cells larger than R (1.58 / 0.13 = 12.15)
  check_against_brute_force<2>(0.0, 0.25, 0.1, 13u);   // only 2 cells per axis
  check_against_brute_force<2>(0.0, 0.05, 0.1, 14u);   // extent < R: a single clamped cell
}

TEST(CellList, MatchesBruteForce3D) {
  check_against_brute_force<3>(0.0, 1.0, 0.2, 21u);
  check_against_brute_force<3>(-0.3, 0.83, 0.17, 22u);
}

TEST(CellList, BuildIsStableSortByCell) {
  check_stable_sort<2>(31u);
  check_stable_sort<3>(32u);
}

TEST(CellList, RebuildAfterMotionMatchesBruteForce) {
  // A second build() with moved particles (and a different count) must not keep stale cell data.
  const double R = 0.1;
  auto x = make_cloud<2>(0.0, 1.0, R, 500, 41u);
  CellList<2> cl(splat<2>(0.0), splat<2>(1.0), R);
  cl.build(x);
  std::mt19937_64 rng(42u);
  std::uniform_real_distribution<double> jig(-0.05, 0.05);
  for (auto& p : x) {
    p[0] += jig(rng);
    p[1] += jig(rng);
  }
  x.resize(x.size() - 77);
  cl.build(x);
  const auto ref = brute_force(x, R);
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::vector<std::uint32_t> got;
    cl.for_each_candidate(x[i], [&](std::uint32_t j) {
      if (norm2(x[i] - x[j]) < R * R) got.push_back(j);
    });
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got, ref[i]) << i;
  }
}

namespace {

// The stable sort by cell, done the plain way: the reference for build() on any thread count.
std::vector<std::uint32_t> stable_by_cell(const CellList<2>& cl, const std::vector<Vec<2>>& x) {
  std::vector<std::uint32_t> ord(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) ord[i] = static_cast<std::uint32_t>(i);
  std::stable_sort(ord.begin(), ord.end(), [&](std::uint32_t a, std::uint32_t b) { return cl.cell_of(x[a]) < cl.cell_of(x[b]); });
  return ord;
}

void check_build_on_threads(const std::vector<Vec<2>>& x, const char* what) {
  CellList<2> cl(splat<2>(0.0), splat<2>(1.0), 0.01);
  const auto ref = stable_by_cell(cl, x);
  const int saved = omp_get_max_threads();
  for (int threads : {1, 2, 3, 5}) {
    omp_set_num_threads(threads);
    cl.build(x);
    ASSERT_EQ(cl.order(), ref) << what << ", " << threads << " threads";
    std::uint32_t k = 0;
    for (std::int64_t c = 0; c < cl.num_cells(); ++c) {
      ASSERT_EQ(cl.cell_begin(c), k) << what << ", cell " << c << ", " << threads << " threads";
      while (k < ref.size() && cl.cell_of(x[ref[k]]) == c) ++k;
    }
    ASSERT_EQ(cl.cell_begin(cl.num_cells()), x.size()) << what;
  }
  omp_set_num_threads(saved);
}

}  // namespace

TEST(CellList, BuildIsTheStableSortOnAnyThreadCount) {
  // 20,000 particles: the cells are computed in parallel, the sort is the plain stable one.
  std::mt19937_64 rng(51u);
  std::uniform_real_distribution<double> wide(-0.2, 1.2);  // some outside the grid: border cells
  std::vector<Vec<2>> x(20'000);
  for (auto& p : x) p = Vec<2>{{wide(rng), wide(rng)}};
  check_build_on_threads(x, "random order");
  CellList<2> cl(splat<2>(0.0), splat<2>(1.0), 0.01);
  const auto ord = stable_by_cell(cl, x);
  std::vector<Vec<2>> sorted(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) sorted[k] = x[ord[k]];
  check_build_on_threads(sorted, "cell order");  // as storage is kept
  std::vector<Vec<2>> one(9'000, Vec<2>{{0.555, 0.555}});
  for (std::size_t k = 0; k < one.size(); k += 7) one[k] = Vec<2>{{0.1, 0.9}};
  check_build_on_threads(one, "two cells");
}
