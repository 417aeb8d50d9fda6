// Checkpoints (engine/checkpoint.hpp): the binary archive returns every value bit for bit and refuses a
// short buffer; a Simulation restored from a checkpoint continues exactly as the original (the
// reference: the uninterrupted Simulation, step for step, compared bit for bit); a CSV series
// continued from a checkpoint is cut back to its length then.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "froude/case/parse.hpp"
#include "froude/core/error.hpp"
#include "froude/io/binary_archive.hpp"
#include "froude/io/csv.hpp"
#include "froude/engine/checkpoint.hpp"
#include "froude/engine/simulation.hpp"
#include "continue_bit_for_bit.hpp"

namespace fs = std::filesystem;
using namespace froude;

namespace {

struct Inner {
  std::vector<double> a;
  std::string s;
  template <class Ar>
  void checkpoint_state(Ar& ar) {
    ar(a, s);
  }
};

using test::same_bits;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A small dam break: 0.1 m spacing, a column of 0.5 m x 1 m in a 2 m tank.
CaseSpec small_case() {
  const fs::path f = fs::temp_directory_path() / ("froude_ck_case_" + std::to_string(::getpid()) + ".toml");
  std::ofstream(f) << "[case]\nname = \"ck\"\n[domain]\nmin = [-0.3, -0.3]\nmax = [2.3, 2.0]\n"
                      "[physics]\ngravity = [0.0, -9.81]\n[numerics]\ndx = 0.05\n[time]\nend = 1.0\n"
                      "[[fluid]]\nshape = \"box\"\nmin = [0.0, 0.0]\nmax = [0.5, 1.0]\n"
                      "[[wall]]\nshape = \"box\"\nmin = [0.0, 0.0]\nmax = [2.0, 1.5]\n";
  CaseSpec s = parse_case_file(f.string());
  fs::remove(f);
  return s;
}

}  // namespace

TEST(Checkpoint, ArchiveRoundTripsBitForBit) {
  double x = std::nextafter(0.1, 1.0), nan = std::numeric_limits<double>::quiet_NaN();
  std::int64_t n = -7;
  std::vector<Vec<2>> v = {Vec<2>{{1e-300, -0.0}}, Vec<2>{{3.5, 2.0 / 3.0}}};
  std::vector<char> flags = {0, 1, 1};
  std::vector<Inner> inner = {{{1.0, 2.0}, "a"}, {{}, ""}};
  io::BinaryWriter w;
  w(x, nan, n, v, flags, inner);
  double x2 = 0, nan2 = 0;
  std::int64_t n2 = 0;
  std::vector<Vec<2>> v2;
  std::vector<char> flags2;
  std::vector<Inner> inner2;
  io::BinaryReader r(w.bytes());
  r(x2, nan2, n2, v2, flags2, inner2);
  EXPECT_TRUE(r.at_end());
  EXPECT_TRUE(same_bits(x, x2));
  EXPECT_TRUE(std::isnan(nan2));
  EXPECT_EQ(n2, n);
  ASSERT_EQ(v2.size(), 2u);
  EXPECT_TRUE(same_bits(v2[0][1], -0.0) && v2[0][0] == 1e-300 && same_bits(v2[1][1], 2.0 / 3.0));
  EXPECT_EQ(flags2, flags);
  ASSERT_EQ(inner2.size(), 2u);
  EXPECT_EQ(inner2[0].a, inner[0].a);
  EXPECT_EQ(inner2[0].s, "a");
  // A short buffer (a truncated file) throws instead of reading past its end.
  io::BinaryReader shortr(std::string_view(w.bytes()).substr(0, w.bytes().size() - 3));
  EXPECT_THROW(shortr(x2, nan2, n2, v2, flags2, inner2), Error);
}

// Reference: the same Simulation run on without interruption. The copy, built from the case and
// restored from the state after 40 steps, must match it bit for bit over the next 40 steps (with a
// re-sort by cell every 20 steps in between).
TEST(Checkpoint, RestoredSimulationContinuesBitForBit) {
  const CaseSpec spec = small_case();
  Simulation a(spec);
  for (int k = 0; k < 40; ++k) a.step();
  io::BinaryWriter w;
  a.save_state(w);
  Simulation b(spec);
  EXPECT_EQ(test::restore_and_count_differences(a, b, 40), 0u);
  EXPECT_TRUE(same_bits(a.dt(), b.dt()));
  EXPECT_TRUE(same_bits(a.kinetic_energy(), b.kinetic_energy()));
  // A state of another case does not fit: a clear error, not a crash.
  CaseSpec other = spec;
  other.dx = 0.1;
  Simulation c(other);
  io::BinaryReader r2(w.bytes());
  EXPECT_THROW(c.load_state(r2), Error);
}

TEST(Checkpoint, CsvSeriesContinuesFromTheCheckpointLength) {
  const fs::path f = fs::temp_directory_path() / ("froude_ck_" + std::to_string(::getpid()) + ".csv");
  long long at = 0;
  {
    io::CsvSeries s(f, {"t", "y"});
    s.row({0.0, 1.0});
    at = s.bytes();
    s.row({1.0, 2.0});  // written after the checkpoint: cut
  }
  {
    io::CsvSeries s(f, {"t", "y"}, at);
    EXPECT_EQ(s.rows(), 1u);
    s.row({1.0, 3.0});
  }
  EXPECT_EQ(read_text(f), "t,y\n0,1\n1,3\n");
  EXPECT_THROW(io::CsvSeries(f, {"t", "z"}, at), Error);      // another header
  EXPECT_THROW(io::CsvSeries(f, {"t", "y"}, 1000), Error);   // shorter than the checkpoint says
  fs::remove(f);
  EXPECT_EQ(case_hash("a"), case_hash("a"));
  EXPECT_NE(case_hash("a = 1.0\n"), case_hash("a = 1.1\n"));
}
