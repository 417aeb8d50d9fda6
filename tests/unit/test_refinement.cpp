// Variable resolution (numerics.refinement, engine/refinement/): the case keys' errors, the coupling's
// interpolation (exact for a linear field), and the bookkeeping of a coupled still tank over a few
// hundred steps. The verification against uniform fine runs: tests/verification/test_refinement.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <cstdio>
#include <string>
#include <vector>

#include "froude/case/parse.hpp"
#include "froude/core/error.hpp"
#include "froude/engine/refinement/coupling_domain.hpp"
#include "froude/engine/simulation.hpp"
#include "froude/io/binary_archive.hpp"
#include "froude/flume/flume_scene.hpp"
#include "froude/flume/jump.hpp"
#include "continue_bit_for_bit.hpp"

namespace froude {
namespace {

// A tank 2 m long, 0.4 m of water, dx = 0.02 (h = 1.3 dx).
const std::string kTank = R"(
[case]
name = "t"
[domain]
min = [-0.1, -0.1]
max = [2.1, 0.8]
[numerics]
dx = 0.02
[time]
end = 0.2
[[fluid]]
shape = "box"
min = [0.0, 0.0]
max = [2.0, 0.4]
[[wall]]
shape = "box"
min = [0.0, 0.0]
max = [2.0, 0.6]
open_top = true
)";

std::string case_error(const std::string& text, const std::vector<std::string>& overrides) {
  try {
    const CaseSpec s = parse_case_string(text, overrides, "test");
    Simulation sim = s.flume ? flume_simulation(s) : Simulation(s);
  } catch (const CaseError& e) {
    return e.key + " | " + e.what();
  }
  ADD_FAILURE() << "no CaseError";
  return {};
}

// A free jump between an inlet and an outlet, 4 m long (y1 = 0.1 m, F1 = 3.5; tailwater Belanger's).
const char* const kFlume = R"(
[case]
name = "t"
[numerics]
dx = 0.02
[time]
end = 0.1
[flume]
length = 4.0
wall_height = 0.6
jump_start = 1.5
[flume.inlet]
depth = 0.1
froude = 3.5
[flume.outlet]
depth = 0.0
)";

TEST(Refinement, ErrorsNameTheKey) {
  const std::string r = "numerics.refinement.";
  auto names = [&](const std::vector<std::string>& over, const std::string& key) {
    const std::string msg = case_error(kTank, over);
    EXPECT_EQ(msg.rfind(key, 0), 0u) << msg;
  };
  names({r + "coarse_ratio=5"}, r + "coarse_ratio");                    // [1, 4]
  names({r + "coarse_ratio=2"}, r + "x_min");                           // no window
  names({r + "x_min=0.5"}, r + "x_min");                                // a window at ratio 1
  names({r + "coarse_ratio=2", r + "x_min=0.5", r + "x_max=0.9"}, r + "x_max");  // < 8 coarse supports
  names({r + "coarse_ratio=2", r + "x_max=2.05"}, r + "x_max");         // an interface at the domain's end
  names({r + "coarse_ratio=2", r + "x_min=-5.0"}, r + "x_min");         // outside the domain
  names({r + "coarse_ratio=2", r + "x_max=1.0", "numerics.walls=\"monaghan_kos\""}, r + "coarse_ratio");
  // An interface within the coupling's buffers of the inlet's buffer, or through a wall body (here a
  // block on the bed at 2.0-2.3 m): each must lie wholly in one domain.
  std::string msg = case_error(kFlume, {r + "coarse_ratio=2", r + "x_min=0.05", r + "x_max=3.0"});
  EXPECT_EQ(msg.rfind(r + "x_min", 0), 0u) << msg;
  EXPECT_NE(msg.find("inlet buffer"), std::string::npos) << msg;
  // An inlet in the coarse reach with a depth (0.1 m) that is not a whole number of coarse spacings (0.04 m).
  msg = case_error(kFlume, {r + "coarse_ratio=2", r + "x_min=0.6", r + "x_max=3.0"});
  EXPECT_EQ(msg.rfind(r + "x_min", 0), 0u) << msg;
  EXPECT_NE(msg.find("whole number of coarse spacings"), std::string::npos) << msg;
  const std::vector<std::string> block = {"flume.obstacle.x=2.0", "flume.obstacle.thickness=0.3",
                                          "flume.obstacle.height=0.1"};
  std::vector<std::string> over = block;
  over.insert(over.end(), {r + "coarse_ratio=2", r + "x_min=1.0", r + "x_max=2.2"});
  msg = case_error(kFlume, over);
  EXPECT_EQ(msg.rfind(r + "x_max", 0), 0u) << msg;
  EXPECT_NE(msg.find("wall body \"obstacle\""), std::string::npos) << msg;
  // Clear of both, the same flume builds: the inlet and the block in the window, the outlet outside it.
  over = block;
  over.insert(over.end(), {r + "coarse_ratio=2", r + "x_max=3.0"});
  const CaseSpec s = parse_case_string(kFlume, over, "test");
  EXPECT_NO_THROW(flume_simulation(s));
}

// The buffers' interpolation (EngineBase::sample_fluid) on the hydrostatic start, p = rho0 g (H - z):
// a linear field, which the first-order consistent fit reproduces to round-off wherever it is used,
// up to a particle row below the free surface (a Shepard average would read low there: the kernel
// misses the water above).
TEST(Refinement, InterpolationIsExactForALinearField) {
  const CaseSpec s = parse_case_string(kTank, {}, "test");
  Simulation sim(s);
  const double g = sim.derived().g, H = 0.4, rho0 = s.rho0;
  std::vector<Vec2> at;
  for (double z : {0.1, 0.2, 0.3, 0.37, 0.39}) at.push_back(Vec2{{1.013, z}});
  at.push_back(Vec2{{1.0, 0.6}});  // above the water, out of reach
  std::vector<EngineBase<2>::FieldSample> out;
  sim.engine().sample_fluid(at, out);
  ASSERT_EQ(out.size(), at.size());
  for (std::size_t k = 0; k + 1 < at.size(); ++k) {
    const double ref = rho0 * g * (H - at[k][1]);
    EXPECT_NEAR(out[k].p, ref, 1e-6 * rho0 * g * H) << "z = " << at[k][1];
    EXPECT_NEAR(out[k].v[0], 0.0, 1e-12);
  }
  EXPECT_NEAR(out[0].shepard, 1.0, 0.02);   // inside the water: the kernel's sum on the lattice
  EXPECT_LT(out[4].shepard, 0.8);           // half a spacing below the surface: the kernel is cut
  EXPECT_EQ(out.back().shepard, 0.0);
  // The free surface above the point: the top particles (z = 0.39 m) plus half a spacing.
  EXPECT_NEAR(out[4].top, H, 1e-9);
  EXPECT_LT(out.back().top, 0.0);
}

// A coupled tank at rest for 300 steps: the held mass changes only by what the interface exchange
// records (to round-off), the view holds each domain's interior once (fine inside the window at
// dx, coarse outside at 2 dx), and its wall ids are 0..n-1.
TEST(Refinement, CoupledTankKeepsItsBooks) {
  const CaseSpec s = parse_case_string(
      kTank, {"numerics.refinement.coarse_ratio=2", "numerics.refinement.x_min=0.5", "numerics.refinement.x_max=1.5"},
      "test");
  Simulation sim(s);
  // The window's ends on the coarse lattice's cell boundaries (multiples of 0.04 m from the water's
  // edge at x = 0): 0.5 -> 0.52, 1.5 -> 1.52.
  ASSERT_TRUE(sim.derived().refinement);
  EXPECT_NEAR(sim.derived().refinement->x_min, 0.52, 1e-12);
  EXPECT_NEAR(sim.derived().refinement->x_max, 1.52, 1e-12);
  // 1 m x 0.4 m at dx = 0.02 (1000) and 1 m x 0.4 m at 0.04 (250).
  const auto& f0 = sim.engine().fluid();
  EXPECT_EQ(f0.size(), 1000u + 250u);
  EXPECT_EQ(sim.derived().refinement->n_fine, 1000u);
  EXPECT_EQ(sim.derived().refinement->n_coarse, 250u);
  const double m0 = sim.total_mass();
  for (int k = 0; k < 300; ++k) sim.step();
  const auto& e = sim.engine();
  // The particle count a run's particle-steps use, taken without merging the domains, is the merged
  // view's (asked first, before the view exists at this step).
  const std::size_t counted = e.fluid_count();
  EXPECT_EQ(counted, e.fluid().size());
  EXPECT_NEAR(sim.total_mass(), m0 + e.mass_interface(), 1e-9 * m0);
  EXPECT_LT(std::abs(e.mass_interface()), 1e-3 * m0);
  std::printf("kinetic energy after 300 steps: %.3g M g H\n", sim.kinetic_energy() / (m0 * sim.derived().g * 0.4));
  // At rest but for the start-up transient: measured 4.2e-6 M g H (the uniform tank 1.8e-6 at 0.1 s).
  EXPECT_LT(sim.kinetic_energy(), 2e-5 * m0 * sim.derived().g * 0.4);
  const auto& w = e.walls();
  std::vector<char> seen(w.size(), 0);
  for (auto id : w.id) {
    ASSERT_GE(id, 0);
    ASSERT_LT(static_cast<std::size_t>(id), w.size());
    seen[static_cast<std::size_t>(id)] = 1;
  }
  for (char c : seen) EXPECT_TRUE(c);
  // Fine particles only in the window, coarse only outside it.
  for (std::size_t i = 0; i < e.fluid().size(); ++i) {
    const double x = e.fluid().x[i][0];
    const bool fine = x >= 0.52 && x < 1.52;
    EXPECT_EQ(e.fluid().mass[i] < 0.5 * (1000.0 * 0.04 * 0.04), fine) << "x = " << x;
  }
}

// The flume's free surface where the spacing is coarse (flume/jump.hpp, SurfaceSpec::coarse_dx): 0.4 m
// of water on lattices of 0.02 m (x < 1) and 0.04 m (x >= 1), bins of 0.02 m. Every bin reads 0.4 m
// (the top particle plus half its own spacing); read at the fine spacing alone, half the coarse bins
// hold no particle and the others read 0.39 m.
TEST(Refinement, SurfaceOverTheCoarseReach) {
  std::vector<Vec2> x, v;
  for (double dx : {0.02, 0.04})
    for (double px = (dx < 0.03 ? 0.0 : 1.0) + 0.5 * dx; px < (dx < 0.03 ? 1.0 : 2.0); px += dx)
      for (double pz = 0.5 * dx; pz < 0.4; pz += dx) {
        x.push_back(Vec2{{px, pz}});
        v.push_back(Vec2{{1.0, 0.0}});
      }
  diagnostics::SurfaceSpec spec{0.02, diagnostics::Bed{}};
  const auto bins = diagnostics::Bins::cover(0.0, 2.0, 0.02);
  const auto plain = diagnostics::surface_profile(x, v, bins, spec);
  std::size_t missing = 0;
  for (double d : plain.depth) missing += std::isnan(d) ? 1 : 0;
  EXPECT_GT(missing, 10u);  // the coarse reach's empty bins
  spec.coarse_dx = 0.04;
  spec.fine_lo = -1e300;
  spec.fine_hi = 1.0;
  const auto p = diagnostics::surface_profile(x, v, bins, spec);
  for (std::size_t b = 0; b < bins.n; ++b) EXPECT_NEAR(p.depth[b], 0.4, 1e-9) << "x = " << p.x[b];
  EXPECT_NEAR(diagnostics::depth_gauge(x, v, 1.5, spec).depth, 0.4, 1e-9);
  EXPECT_NEAR(diagnostics::depth_gauge(x, v, 0.5, spec).depth, 0.4, 1e-9);
}

// The coarse reach of a flume holds a lattice whose rows came through the coupling's buffer as straight
// columns and were then stretched (accelerating water) and sheared (a velocity profile): a column one
// spacing wide, or one whose gap and top are the fine spacing's, misses rows and stops short of the
// surface (the refined free jump read 0.05-0.3 m over a 0.42 m tailwater, which moved its toe
// reference and so its toe). Rows stretched by 8 % and sheared by 0.05 dx per row must still give the
// lattice's depth everywhere in the coarse reach.
TEST(Refinement, SurfaceOverAShearedCoarseLattice) {
  std::vector<Vec2> x, v;
  const double dc = 0.04;
  for (double px = 0.01; px < 1.0; px += 0.02)
    for (double pz = 0.01; pz < 0.4; pz += 0.02) x.push_back(Vec2{{px, pz}}), v.push_back(Vec2{{1.0, 0.0}});
  for (int k = 0; k < 26; ++k)
    for (int row = 0; row < 10; ++row) {
      const double pz = (row + 0.5) * dc;
      x.push_back(Vec2{{1.0 + 0.5 * dc + 1.08 * dc * k + 0.05 * dc * row, pz}});
      v.push_back(Vec2{{1.0, 0.0}});
    }
  diagnostics::SurfaceSpec spec{0.02, diagnostics::Bed{}};
  spec.coarse_dx = dc;
  spec.fine_lo = -1e300;
  spec.fine_hi = 1.0;
  for (double width : {0.02, 0.04}) {  // the fine spacing, and a flume's bins (2 dx: the coarse spacing)
    const auto bins = diagnostics::Bins::cover(0.0, 2.0, width);
    const auto p = diagnostics::surface_profile(x, v, bins, spec);
    for (std::size_t b = 0; b < bins.n; ++b) {
      if (p.x[b] >= 2.0 - dc) continue;  // the lattice's last column
      EXPECT_NEAR(p.depth[b], 0.4, 1e-9) << "bins " << width << " m, x = " << p.x[b];
    }
  }
}

// The buffer's rows keep a particle they add clear of every particle near it (coupled_engine.cpp,
// refill_rows): one put within a fraction of a spacing of a fluid particle barely pushes it (the
// kernel's gradient vanishes at r = 0), and such pairs held at the seed's interface merged and blew up.
// Rows 0.02 m apart from z = 0.01 m: a neighbour in the same row, in the row above (binned there, but
// nearer than the rows' spacing) and outside the rows.
TEST(Refinement, RowNeighboursSeeEveryParticleWithinASpacing) {
  const double dx = 0.02;
  refinement::RowNeighbours near(5, 0.01, dx);
  near.add(Vec2{{1.0, 0.05}});             // row 2
  near.add(Vec2{{2.0, 0.05 + 0.6 * dx}});  // row 3 (0.062 m), 0.6 dx above row 2
  near.add(Vec2{{3.0, 0.5}});              // above the rows: not held
  EXPECT_EQ(near.row(0.05), 2);
  EXPECT_EQ(near.row(0.5), -1);
  EXPECT_EQ(near.row(-0.02), -1);
  // Same row: 0.4 dx away is too near at half a spacing, 0.6 dx is clear.
  EXPECT_FALSE(near.clear_of_all(Vec2{{1.0 + 0.4 * dx, 0.05}}, 0.5 * dx));
  EXPECT_TRUE(near.clear_of_all(Vec2{{1.0 + 0.6 * dx, 0.05}}, 0.5 * dx));
  // Across rows: the particle binned in row 3 stands 0.6 dx above a point of row 2.
  EXPECT_TRUE(near.clear_of_all(Vec2{{2.0, 0.05}}, 0.5 * dx));
  EXPECT_FALSE(near.clear_of_all(Vec2{{2.0, 0.05}}, 0.75 * dx));
  // Two rows away is beyond a spacing: never seen, never near.
  EXPECT_TRUE(near.clear_of_all(Vec2{{1.0, 0.09}}, dx));
  EXPECT_TRUE(near.clear_of_all(Vec2{{3.0, 0.09}}, 0.5 * dx));
}

// Buffer particles move with the other domain's flow, not by their own forces, so they can gather;
// refinement::crowded_buffer lists those within half a spacing of one nearer the interface (the
// reference: the distances of the points laid out here).
TEST(Refinement, CrowdedBufferParticlesAreListedFromTheInterfaceOut) {
  const double dx = 0.02, X = 1.0;
  refinement::Domain d;
  d.dx = dx;
  d.faces = {refinement::Interface{X, +1, 5 * dx}};  // interior x > 1, buffer [0.9, 1.0)
  d.rows.assign(1, std::vector<refinement::Row>(10));
  for (std::size_t k = 0; k < 10; ++k) d.rows[0][k].at = Vec2{{X - 0.5 * dx, 0.01 + dx * static_cast<double>(k)}};
  const std::int8_t B = kZoneCoupled, F = kZoneFluid;
  const double z = 0.05;
  std::vector<Vec2> x;
  std::vector<std::int8_t> zone;
  auto put = [&](double out, double zz, std::int8_t zn) {
    x.push_back(Vec2{{X - out, zz}});
    zone.push_back(zn);
    return x.size() - 1;
  };
  put(0.55 * dx, z, B);             // 0: 0.3 dx outside 1, nearer the interface: crowded
  put(0.25 * dx, z, B);             // 1: the innermost, kept (though listed after 0)
  put(1.5 * dx, z, B);              // 2: 0.95 dx from 0 (gone), 1.25 dx from 1: kept
  put(1.8 * dx, z, B);              // 3: 0.3 dx from 2: crowded
  put(1.0 * dx, z, F);              // 4: fluid, never listed
  put(2.5 * dx, z + 0.1 * dx, F);   // 5: fluid beside 6: not a buffer particle, 6 is kept
  put(2.5 * dx, z, B);              // 6: 0.7 dx from 3 (gone), 1.0 dx from 2: kept
  put(-0.2 * dx, z, B);             // 7: inside the interior (entering): not considered
  put(5.1 * dx, z, B);              // 8: past the buffer: not considered
  put(5.2 * dx, z, B);              // 9: past the buffer, 0.1 dx from 8: not considered
  put(4.0 * dx, 0.09, B);           // 10: two rows up, alone
  put(4.0 * dx, 0.09 + 0.2 * dx, B);  // 11: as far out as 10, 0.2 dx above it: crowded (ties by index)
  const auto c = refinement::crowded_buffer(d, x, zone, 0.5 * dx);
  EXPECT_EQ(c, (std::vector<std::size_t>{0, 3, 11}));
  // At a clearance of 0.25 dx nothing is crowded but 11 (0.2 dx from 10).
  EXPECT_EQ(refinement::crowded_buffer(d, x, zone, 0.25 * dx), (std::vector<std::size_t>{11}));
}

// A refined flume restored from a checkpoint continues as the uninterrupted run, bit for bit (the
// reference: that run, step for step): the two engines' states, the coupling rows' mass stores and
// the interface's books travel in the checkpoint (checkpoint_state of coupled_engine.cpp).
TEST(Refinement, CheckpointContinuesBitForBit) {
  const CaseSpec s = parse_case_string(kFlume, {"numerics.refinement.coarse_ratio=2", "numerics.refinement.x_max=3.0"},
                                       "test");
  Simulation a = flume_simulation(s);
  for (int k = 0; k < 60; ++k) a.step();
  Simulation b = flume_simulation(s);
  EXPECT_EQ(test::restore_and_count_differences(a, b, 60), 0u);
  const auto same = test::same_bits;
  EXPECT_TRUE(same(a.engine().mass_interface(), b.engine().mass_interface()));
  EXPECT_TRUE(same(a.total_mass(), b.total_mass()));
}

}  // namespace
}  // namespace froude
