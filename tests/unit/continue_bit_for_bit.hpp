// The checkpoint tests' common check (test_checkpoint.cpp, test_refinement.cpp): a run restored from a
// checkpoint continues as the uninterrupted run, bit for bit.
#pragma once
#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>

#include "froude/engine/simulation.hpp"
#include "froude/io/binary_archive.hpp"

namespace froude::test {

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// `a` has run some steps; `b`, built from the same case, takes a's saved state; both run `steps` more.
// Returns how many fluid particles differ in any bit of id, position, velocity, density or mass (the
// reference is `a` itself: 0 means bit for bit); the step count and the time must agree too.
inline std::size_t restore_and_count_differences(Simulation& a, Simulation& b, int steps) {
  io::BinaryWriter w;
  a.save_state(w);
  io::BinaryReader r(w.bytes());
  b.load_state(r);
  EXPECT_TRUE(r.at_end());
  for (int k = 0; k < steps; ++k) {
    a.step();
    b.step();
  }
  EXPECT_EQ(a.steps(), b.steps());
  EXPECT_TRUE(same_bits(a.time(), b.time()));
  const auto& fa = a.engine().fluid();
  const auto& fb = b.engine().fluid();
  if (fa.size() != fb.size()) return fa.size() > fb.size() ? fa.size() : fb.size();
  std::size_t differ = 0;
  for (std::size_t i = 0; i < fa.size(); ++i)
    differ += fa.id[i] != fb.id[i] || !same_bits(fa.x[i][0], fb.x[i][0]) || !same_bits(fa.x[i][1], fb.x[i][1]) ||
              !same_bits(fa.v[i][0], fb.v[i][0]) || !same_bits(fa.v[i][1], fb.v[i][1]) ||
              !same_bits(fa.rho[i], fb.rho[i]) || !same_bits(fa.mass[i], fb.mass[i]);
  return differ;
}

}  // namespace froude::test
