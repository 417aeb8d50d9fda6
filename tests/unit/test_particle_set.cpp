// Particle storage (particles/particle_set.hpp): removing particles by filling each removed place
// with the last kept particle keeps exactly the kept particles, each with all its fields, and moves
// no more particles than were removed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "froude/engine/particles/particle_set.hpp"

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
