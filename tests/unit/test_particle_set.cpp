// Particle storage (particles/particle_set.hpp): removing particles by filling each removed place
// with the last kept particle keeps exactly the kept particles, each with all its fields, and moves
// no more particles than were removed; select_indices picks the same particles on any thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "froude/engine/particles/particle_set.hpp"
#include "froude/engine/particles/select_indices.hpp"

using namespace froude;

namespace {

FluidSet<2> numbered(std::size_t n) {
  FluidSet<2> f;
  f.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(i);
    f.id[i] = static_cast<std::int64_t>(i);
    f.x[i] = Vec<2>{{s, -s}};
    f.rho[i] = 1000.0 + s;
    f.zone[i] = static_cast<std::int8_t>(i % 3);
  }
  return f;
}

void check_removal(const std::vector<char>& keep, const char* what) {
  FluidSet<2> f = numbered(keep.size());
  f.remove_unordered(keep);
  std::vector<std::int64_t> want, got(f.id);
  for (std::size_t i = 0; i < keep.size(); ++i)
    if (keep[i]) want.push_back(static_cast<std::int64_t>(i));
  ASSERT_EQ(f.size(), want.size()) << what;
  ASSERT_EQ(f.x.size(), want.size()) << what;
  std::sort(got.begin(), got.end());
  ASSERT_EQ(got, want) << what;
  for (std::size_t k = 0; k < f.size(); ++k) {  // every field moved with its particle
    const double s = static_cast<double>(f.id[k]);
    ASSERT_EQ(f.x[k][0], s) << what;
    ASSERT_EQ(f.x[k][1], -s) << what;
    ASSERT_EQ(f.rho[k], 1000.0 + s) << what;
    ASSERT_EQ(f.zone[k], static_cast<std::int8_t>(f.id[k] % 3)) << what;
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> moves;
  const std::size_t n = detail::fill_holes_plan(keep, moves);
  const auto removed = static_cast<std::size_t>(std::count(keep.begin(), keep.end(), 0));
  EXPECT_EQ(n, keep.size() - removed) << what;
  EXPECT_LE(moves.size(), removed) << what;
}

}  // namespace

TEST(ParticleSet, RemoveUnorderedKeepsExactlyTheKept) {
  std::mt19937_64 rng(7u);
  std::bernoulli_distribution drop(0.02);
  std::vector<char> keep(5000);
  for (auto& k : keep) k = drop(rng) ? 0 : 1;
  check_removal(keep, "2 % at random");
  check_removal(std::vector<char>(100, 1), "none removed");
  check_removal(std::vector<char>(100, 0), "all removed");
  std::vector<char> tail(100, 1);
  std::fill(tail.begin() + 90, tail.end(), 0);
  check_removal(tail, "the last ten");
  std::vector<char> head(100, 1);
  std::fill(head.begin(), head.begin() + 10, 0);
  check_removal(head, "the first ten");
  std::vector<char> alternate(101);
  for (std::size_t i = 0; i < alternate.size(); ++i) alternate[i] = i % 2 ? 1 : 0;
  check_removal(alternate, "every other");
  check_removal({}, "an empty set");
}

// select_indices: the indices that pass, in increasing order, the same on 1 and 2 threads and for
// sets below and above its parallel threshold (4096).
TEST(ParticleSet, SelectIndicesIsTheSerialListOnAnyThreadCount) {
  std::mt19937_64 rng(11u);
  std::bernoulli_distribution pick(0.03);
  for (std::size_t n : {std::size_t{0}, std::size_t{100}, std::size_t{4095}, std::size_t{50001}}) {
    std::vector<char> pass(n);
    std::vector<std::size_t> serial;
    for (std::size_t i = 0; i < n; ++i)
      if ((pass[i] = pick(rng) ? 1 : 0)) serial.push_back(i);
    const int before = omp_get_max_threads();
    for (int t : {1, 2}) {
      omp_set_num_threads(t);
      EXPECT_EQ(select_indices(n, [&](std::size_t i) { return pass[i] != 0; }), serial) << n << " on " << t;
    }
    omp_set_num_threads(before);
  }
}
