// Set-up checks that keep fluid from being lost or added without a word, and keep the set-up
// bounded (issue 18): intervals against the time step's floor, dx against a flume's scales, the
// particle budget estimated before anything is built, fluid blocks that overlap, walls outside the
// domain or through the fluid, probes and jump sections outside the flume, named warnings.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "froude/case/parse.hpp"
#include "froude/core/error.hpp"
#include "froude/engine/geometry/estimate.hpp"
#include "froude/engine/simulation.hpp"
#include "froude/flume/flume_run.hpp"
#include "froude/flume/flume_scene.hpp"

using namespace froude;

namespace {

// A tank with a water column (the dam break's shape, coarse).
const std::string kTank = R"(
[domain]
min = [-0.2, -0.2]
max = [2.2, 2.0]
[numerics]
dx = 0.05
[time]
end = 0.1
[[fluid]]
min = [0.0, 0.0]
max = [0.5, 1.0]
[[wall]]
shape = "box"
min = [0.0, 0.0]
max = [2.0, 1.5]
open_top = true
)";

// A sluice-gate flume (reservoir 1 m long, 0.4 m deep, gate opening 0.1 m).
const std::string kGateFlume = R"(
[numerics]
dx = 0.02
[time]
end = 0.1
[flume]
length = 2.0
wall_height = 0.6
end = "open"
[flume.reservoir]
length = 1.0
depth = 0.4
[flume.sluice_gate]
opening = 0.1
)";

// The CaseError of parsing and building the case ("key | message"), or "" when there is none.
std::string case_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    const CaseSpec s = parse_case_string(text, overrides, "test");
    Simulation sim = flume_simulation(s);
  } catch (const CaseError& e) {
    return e.key + " | " + e.what();
  }
  return "";
}

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

std::vector<std::string> warnings_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  const Simulation sim = flume_simulation(parse_case_string(text, overrides, "test"));
  return sim.derived().warnings;
}

}  // namespace

// The hang of issue 18: series_interval = 1e-20 was accepted and the output schedule never advanced.
// The engine builds a [flume] only as the Scene the flume layer expands it into: a bare Simulation of
// a flume case is refused before anything is built, and the flume layer's builds it.
TEST(CaseChecks, FlumeCaseIsBuiltThroughTheFlumeLayer) {
  const CaseSpec s = parse_case_string(kGateFlume, {}, "test");
  try {
    const Simulation bare(s);
    ADD_FAILURE() << "expected froude::Error";
  } catch (const CaseError&) {
    ADD_FAILURE() << "expected froude::Error, not a CaseError";
  } catch (const Error& e) {
    EXPECT_TRUE(has(e.what(), "flume_simulation")) << e.what();
  }
  const Simulation sim = flume_simulation(s);
  const FlumeScene scene = flume_scene(s);
  ASSERT_TRUE(scene.layout.has_value());
  EXPECT_EQ(sim.spec().walls_geom.size(), s.walls_geom.size() + scene.layout->walls.size());
  EXPECT_EQ(sim.spec().fluid.size(), s.fluid.size() + scene.layout->fluid.size());
}

TEST(CaseChecks, IntervalBelowTheTimeStepFloorIsAnError) {
  const std::string e = case_error(kTank, {"time.series_interval=1e-20"});
  EXPECT_TRUE(has(e, "time.series_interval | ")) << e;
  EXPECT_TRUE(has(e, "1e-20") && has(e, "floor") && has(e, "numerics.dt_min")) << e;
  EXPECT_TRUE(has(case_error(kTank, {"time.output_interval=1e-12"}), "time.output_interval | "));
  // The floor is the larger of dt_min and 1e-9 end: 1e-10 is below 1e-9 (dt_min's default).
  EXPECT_TRUE(has(case_error(kTank, {"time.series_interval=1e-10"}), "time.series_interval"));
  EXPECT_EQ(case_error(kTank, {"time.series_interval=1e-9", "time.output_interval=0"}), "");
  EXPECT_TRUE(has(case_error(kGateFlume, {"numerics.dt_min=0.01", "numerics.dt_max=0.1", "time.series_interval=0.001"}),
                  "time.series_interval"));
}

TEST(CaseChecks, FlumeDxAgainstItsLengthAndDepths) {
  // The 1 mm basin of issue 18.
  const std::string e = case_error(kGateFlume, {"flume.length=0.001"});
  EXPECT_TRUE(has(e, "numerics.dx | ") && has(e, "flume.length") && has(e, "10 particle spacings")) << e;
  const std::string d = case_error(kGateFlume, {"flume.reservoir.depth=0.04"});
  EXPECT_TRUE(has(d, "numerics.dx | ") && has(d, "flume.reservoir.depth")) << d;
  EXPECT_EQ(case_error(kGateFlume), "");
}

// dx = 1e-4 on a 0.5 m x 1 m column is 5e7 particles (the domain allows that dx): refused at once,
// before any allocation (it used to build them all, or end in std::bad_alloc or the OOM killer).
TEST(CaseChecks, ParticleBudgetIsCheckedBeforeBuilding) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string e = case_error(kTank, {"numerics.dx=1e-4"});
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  EXPECT_TRUE(has(e, "numerics.dx | ") && has(e, "an estimated 5.0") && has(e, "numerics.max_particles = 5e+06")) << e;
  // The limit is a key; the estimate is close to the count built.
  EXPECT_TRUE(has(case_error(kTank, {"numerics.max_particles=100"}), "numerics.dx"));
  EXPECT_TRUE(has(case_error(kTank, {"numerics.max_particles=0"}), "numerics.max_particles"));
  const Simulation sim = flume_simulation(parse_case_string(kTank));
  const double built = static_cast<double>(sim.derived().n_fluid + sim.derived().n_wall);
  EXPECT_NEAR(sim.derived().particles_estimated / built, 1.0, 0.1);
  // A flume 1e5 wall heights long: the key is the length.
  const std::string f = case_error(kGateFlume, {"flume.length=6e4"});
  EXPECT_TRUE(has(f, "flume.length | ") && has(f, "wall heights")) << f;
}

TEST(CaseChecks, MaxFluidLossRange) {
  const std::string e = case_error(kTank, {"numerics.max_fluid_loss=1.5"});
  EXPECT_TRUE(has(e, "numerics.max_fluid_loss | ") && has(e, "[0, 1]")) << e;
  EXPECT_EQ(parse_case_string(kTank).max_fluid_loss, 0.01);
}

TEST(CaseChecks, DensityOutNamesItsChoices) {
  const std::string e = case_error(kTank, {"numerics.density_out=\"delete\""});
  EXPECT_TRUE(has(e, "numerics.density_out | ") && has(e, "\"stop\"") && has(e, "\"remove\"")) << e;
  EXPECT_EQ(parse_case_string(kTank).density_out, DensityOut::stop);
  EXPECT_EQ(parse_case_string(kTank, {"numerics.density_out=\"remove\""}).density_out, DensityOut::remove);
}

TEST(CaseChecks, WallDensityFloorRangeAndWalls) {
  const std::string e = case_error(kTank, {"numerics.wall_density_floor=0.5"});
  EXPECT_TRUE(has(e, "numerics.wall_density_floor | ") && has(e, "[0.9, 1]")) << e;
  const std::string mk = case_error(kTank, {"numerics.walls=\"monaghan_kos\"", "numerics.wall_density_floor=0.98"});
  EXPECT_TRUE(has(mk, "numerics.wall_density_floor | ") && has(mk, "dynamic walls only")) << mk;
  EXPECT_EQ(parse_case_string(kTank).wall_density_floor, 1.0);
}

TEST(CaseChecks, WallDensityNamesItsChoicesAndWalls) {
  const std::string e = case_error(kTank, {"numerics.wall_density=\"ghost\""});
  EXPECT_TRUE(has(e, "numerics.wall_density | ") && has(e, "\"continuity\"") && has(e, "\"mdbc\"")) << e;
  const std::string mk = case_error(kTank, {"numerics.walls=\"monaghan_kos\"", "numerics.wall_density=\"mdbc\""});
  EXPECT_TRUE(has(mk, "numerics.wall_density | ") && has(mk, "dynamic walls only")) << mk;
  EXPECT_EQ(parse_case_string(kTank).wall_density, WallDensity::continuity);
  EXPECT_EQ(parse_case_string(kTank, {"numerics.wall_density=\"mdbc\""}).wall_density, WallDensity::mdbc);
}

// Two overlapping blocks gave coincident particle pairs and extra mass (issue 18).
TEST(CaseChecks, OverlappingFluidBlocksAreAnError) {
  const std::string two = kTank + "\n[[fluid]]\nmin = [0.25, 0.0]\nmax = [1.0, 0.5]\n";
  const std::string e = case_error(two);
  EXPECT_TRUE(has(e, "fluid[1] | fluid[1]: overlaps fluid[0]")) << e;
  // Blocks that only touch are fine, on either lattice.
  const std::string touching = kTank + "\n[[fluid]]\nmin = [0.5, 0.0]\nmax = [1.0, 0.5]\nlattice = \"staggered\"\n";
  EXPECT_EQ(case_error(touching), "");
}

// A tank wall moved past the domain deleted the water that reached it (issue 18).
TEST(CaseChecks, WallOutsideTheDomainIsAnError) {
  const std::string e = case_error(kTank, {"wall[0].max=[40,1.5]"});
  EXPECT_TRUE(has(e, "wall[0].max | ") && has(e, "outside the domain")) << e;
  // Along a periodic axis the domain is the period: walls may span it.
  EXPECT_EQ(case_error(kTank, {"domain.periodic=\"x\"", "wall[0].max=[2.2,1.5]"}).find("outside the domain"),
            std::string::npos);
}

// Fluid started partly outside its tank (issue 18): the tank's wall runs through the block.
TEST(CaseChecks, WallThroughTheFluidIsAnError) {
  const std::string e = case_error(kTank, {"fluid[0].min=[-0.15,0.0]"});
  EXPECT_TRUE(has(e, "fluid[0] | fluid[0]: wall[0] runs through")) << e;
}

TEST(CaseChecks, ProbesAndJumpSectionsOutsideAreErrors) {
  const std::string probe = kTank + "\n[[probe]]\nkind = \"pressure\"\nname = \"p\"\nat = [5.0, 0.1]\n";
  EXPECT_TRUE(has(case_error(probe), "probe[0].at | probe[0].at: pressure probe \"p\""));
  const std::string depth = kTank + "\n[[probe]]\nkind = \"depth\"\nname = \"d\"\nat = [1.0, -1.0]\n";
  EXPECT_EQ(case_error(depth), "");  // a depth gauge's at[1] is its bed level, not a point
  const std::string g = case_error(kGateFlume + "\n[jump]\ngauges = [0.5, 30.0]\n");
  EXPECT_TRUE(has(g, "jump.gauges[1] | jump.gauges[1]: x = 30 m is outside the flume")) << g;
  const std::string y = case_error(kGateFlume + "\n[jump]\ny2_section = [1.0, 9.0]\n");
  EXPECT_TRUE(has(y, "jump.y2_section[1]")) << y;
}

// The sluice gate at x = 100 in a 2 m flume lost all its water in 3 steps (issue 18).
TEST(CaseChecks, GateOutsideTheFlumeIsAnError) {
  const std::string e = case_error(kGateFlume, {"flume.sluice_gate.x=100"});
  EXPECT_TRUE(has(e, "flume.sluice_gate.x | ") && has(e, "basin's end")) << e;
}

TEST(CaseChecks, NamedWarnings) {
  EXPECT_TRUE(warnings_of(kGateFlume).empty());
  const auto g = warnings_of(kGateFlume, {"flume.sluice_gate.opening=0.5"});
  ASSERT_EQ(g.size(), 1u);
  EXPECT_TRUE(has(g[0], "flume.sluice_gate.opening: ") && has(g[0], "holds nothing back")) << g[0];
  EXPECT_TRUE(warnings_of(kTank).empty());
  const auto f = warnings_of(kTank + "\n[[fluid]]\nmin = [-0.15, 1.6]\nmax = [-0.05, 1.8]\n");
  ASSERT_EQ(f.size(), 1u);
  EXPECT_TRUE(has(f[0], "fluid[1]: ") && has(f[0], "outside every container")) << f[0];
}

// The inlet flume of the two warnings below: y1 = 0.1 m at F1 = 3.5, dx = 0.02 m (y1/dx = 5), the toe
// held at 1.5 m, a 6 m basin, the outlet at 0.42 m; and the warnings of a case that start with `start`.
namespace {
const std::string kInletFlumeCase = R"(
[numerics]
dx = 0.02
[time]
end = 0.1
[flume]
length = 6.0
wall_height = 0.8
jump_start = 1.5
[flume.inlet]
depth = 0.1
froude = 3.5
hold_toe_at = 1.5
[flume.outlet]
depth = 0.42
)";
std::vector<std::string> warnings_starting(const std::string& start, const std::string& text,
                                           const std::vector<std::string>& overrides = {}) {
  std::vector<std::string> out;
  for (const auto& s : warnings_of(text, overrides))
    if (has(s, start)) out.push_back(s);
  return out;
}
}  // namespace

// An inlet's stream fewer than 5 spacings deep is warned of, by key, with the dx that gives 5
// (src/froude/flume/flume_checks.cpp: at y1/dx = 3 the free jump's y2/y1 scatters over -2.6 to -10.7 %).
TEST(CaseChecks, ShallowInflowIsWarnedOf) {
  EXPECT_TRUE(warnings_starting("flume.inlet.depth = ", kInletFlumeCase).empty());  // y1/dx = 5
  const auto w = warnings_starting("flume.inlet.depth = ", kInletFlumeCase, {"numerics.dx=0.0333333333333"});  // 3
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(has(w[0], "3 particle spacings deep")) << w[0];
  EXPECT_TRUE(has(w[0], "numerics.dx <= 0.02 m")) << w[0];
}

// An inlet flume whose outlet lies within about 9 conjugate depths of the toe is warned of (the basin
// study, docs/validation.md): y1 = 0.1 m at F1 = 3.5 gives Belanger's y2 = 0.4475 m (y2/y1 = 4.475),
// so a toe held at 1.5 m needs the basin to reach past 1.5 + 9 x 0.4475 = 5.53 m.
TEST(CaseChecks, ShortBasinIsWarnedOf) {
  const std::string& flume = kInletFlumeCase;
  EXPECT_TRUE(warnings_starting("flume.length = ", flume).empty());  // 4.5 m = 10.1 y2
  const auto w = warnings_starting("flume.length = ", flume, {"flume.length=5.0"});  // 3.5 m = 7.8 y2
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(has(w[0], "= 7.8 y2 from the toe's target (flume.inlet.hold_toe_at = 1.5 m)") &&
              has(w[0], "Belanger's y2 = 0.447 m") && has(w[0], "set flume.length >= 5.53 m (9 y2)"))
      << w[0];
  EXPECT_EQ(warnings_starting("flume.length = ", flume, {"flume.length=5.6"}).size(), 0u);  // 4.1 m = 9.2 y2
  // Without a toe target the initial step stands for the toe.
  std::string no_target = flume;
  no_target.erase(no_target.find("hold_toe_at = 1.5\n"), std::string("hold_toe_at = 1.5\n").size());
  const auto s = warnings_starting("flume.length = ", no_target, {"flume.length=5.0"});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(has(s[0], "(flume.jump_start = 1.5 m)")) << s[0];
  // Without jump_start either, its default (0.3 x 5.0 = 1.5 m) stands for the toe.
  std::string no_step = no_target;
  no_step.erase(no_step.find("jump_start = 1.5\n"), std::string("jump_start = 1.5\n").size());
  const auto d = warnings_starting("flume.length = ", no_step, {"flume.length=5.0"});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_TRUE(has(d[0], "(flume.jump_start's default, 0.3 flume.length = 1.5 m)")) << d[0];
}

// The memory estimate (engine/memory_estimate.hpp): the particle counts times the bytes of every array a
// particle carries, plus the neighbour grids. Above numerics.max_memory_gb the case is refused with the
// key that drives it: dx for the particles, domain.max for a grid over a huge, nearly empty domain.
TEST(CaseChecks, MemoryBudgetIsCheckedBeforeBuilding) {
  const Simulation sim = flume_simulation(parse_case_string(kTank));
  const DerivedValues& d = sim.derived();
  // The per-particle bytes are at least the FluidSet's own arrays (21 arrays: 9 vectors of 2 doubles,
  // 8 doubles, an int64, an int8, 3 doubles of SPS stress, a double: 249 B) and the whole is the parts.
  EXPECT_TRUE(has(d.memory_detail, "fluid particles x ")) << d.memory_detail;
  EXPECT_GT(d.memory_estimated, d.particles_estimated * 249.0 * 0.5);
  EXPECT_LT(d.memory_estimated, 0.01e9);
  // At dx = 0.01 m: 5000 fluid particles, about 3 MB.
  const std::string e = case_error(kTank, {"numerics.dx=0.01", "numerics.max_memory_gb=0.001"});
  EXPECT_TRUE(has(e, "numerics.dx | ") && has(e, "numerics.max_memory_gb = 0.001") && has(e, "GB")) << e;
  // A 2 km square domain at dx = 0.05 m: 2.4e8 cells of one support, 3.8 GB of grid for 400 particles.
  const std::string g = case_error(kTank, {"domain.max=[2000.0, 2000.0]", "numerics.max_memory_gb=1"});
  EXPECT_TRUE(has(g, "domain.max | ") && has(g, "grid")) << g;
  EXPECT_TRUE(has(case_error(kTank, {"numerics.max_memory_gb=0"}), "numerics.max_memory_gb | "));
  EXPECT_EQ(case_error(kTank, {"numerics.dx=0.01", "numerics.max_memory_gb=0.01"}), "");
}

// Intervals and lengths against the case's own scales: a step bound below the time step's floor, a
// jump bin narrower than half a particle spacing or longer than the basin.
TEST(CaseChecks, StepBoundAndBinAgainstTheCaseScales) {
  const std::string e = case_error(kTank, {"numerics.dt_min=1e-13", "numerics.dt_max=1e-12"});
  EXPECT_TRUE(has(e, "numerics.dt_max | ") && has(e, "floor")) << e;
  EXPECT_EQ(case_error(kTank, {"numerics.dt_max=1e-3"}), "");
  const std::string b = case_error(kGateFlume, {"jump.bin=1e-6"});
  EXPECT_TRUE(has(b, "jump.bin | ") && has(b, "0.01")) << b;  // allowed from dx / 2 = 0.01 m
  EXPECT_TRUE(has(case_error(kGateFlume, {"jump.bin=5"}), "jump.bin | "));
  EXPECT_EQ(case_error(kGateFlume, {"jump.bin=0.04"}), "");
}
