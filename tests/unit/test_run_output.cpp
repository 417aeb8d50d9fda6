// Output a user can trust, and nothing lost without a word (issue 18): the output folder (a previous
// run refused or replaced, a killed run's temporaries removed), summary.json (written "running" at
// the start, the version with the commit, a unit for every number, the mass that left the domain by
// side), fluid leaving the domain stopping the run, and the instability check of wall particles.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "froude/case/parse.hpp"
#include "froude/core/error.hpp"
#include "froude/core/version.hpp"
#include "froude/engine/output_folder.hpp"
#include "froude/engine/run.hpp"
#include "froude/engine/run_summary.hpp"
#include "froude/engine/simulation.hpp"
#include "froude/engine/kernels/wendland_c2.hpp"
#include "froude/engine/sph_system.hpp"
#include "froude/engine/state_check.hpp"
#include "flat_bed.hpp"

using namespace froude;
namespace fs = std::filesystem;

namespace {

// Still water in a tank (a few steps of it).
const std::string kTank = R"(
[domain]
min = [-0.2, -0.2]
max = [1.2, 1.0]
[numerics]
dx = 0.05
[time]
end = 0.01
series_interval = 0.005
output_interval = 0.005
[[fluid]]
min = [0.0, 0.0]
max = [1.0, 0.4]
[[wall]]
shape = "box"
min = [0.0, 0.0]
max = [1.0, 0.8]
open_top = true
)";

// A column of water with nothing under it: it falls out through the bottom of the domain.
const std::string kFalling = R"(
[domain]
min = [0.0, 0.0]
max = [1.0, 1.0]
[numerics]
dx = 0.02
[time]
end = 0.3
[[fluid]]
min = [0.4, 0.02]
max = [0.6, 0.22]
)";

fs::path fresh_dir(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path p = fs::temp_directory_path() / ("froude_out_" + std::to_string(::getpid()) + "_" + tag + "_" + info->name());
  fs::remove_all(p);
  return p;
}

void touch(const fs::path& p, const std::string& text = "x") {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

RunOptions quiet(const fs::path& dir) {
  RunOptions o;
  o.out_dir = dir;
  o.progress = false;
  return o;
}

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST(RunOutput, PreviousRunIsRefusedOrReplaced) {
  const fs::path dir = fresh_dir("rerun");
  const CaseSpec s = parse_case_string(kTank);
  ASSERT_EQ(run_case(s, quiet(dir)).status, RunStatus::completed);
  touch(dir / "wall_shear.csv", "stale");  // a file this case does not write: an older run's
  touch(dir / "notes.txt", "mine");        // not a run's file
  const std::string summary = read_text(dir / "summary.json");
  RunOptions refuse = quiet(dir);
  refuse.existing = ExistingRun::refuse;
  try {
    run_case(s, refuse);
    ADD_FAILURE() << "no UsageError";
  } catch (const UsageError& e) {
    EXPECT_TRUE(has(e.what(), "holds a previous run") && has(e.what(), "--overwrite")) << e.what();
  }
  EXPECT_EQ(read_text(dir / "summary.json"), summary);  // untouched
  EXPECT_TRUE(fs::exists(dir / "wall_shear.csv"));
  // replace (the library's default, --overwrite): the older run's files go, others stay.
  ASSERT_EQ(run_case(s, quiet(dir)).status, RunStatus::completed);
  EXPECT_FALSE(fs::exists(dir / "wall_shear.csv"));
  EXPECT_EQ(read_text(dir / "notes.txt"), "mine");
  // A folder with other files only is not a run: refuse lets the run in.
  const fs::path other = fresh_dir("other");
  touch(other / "notes.txt");
  RunOptions r2 = quiet(other);
  r2.existing = ExistingRun::refuse;
  EXPECT_EQ(run_case(s, r2).status, RunStatus::completed);
  fs::remove_all(dir);
  fs::remove_all(other);
}

TEST(RunOutput, TemporariesOfAKilledRunAreRemoved) {
  const fs::path dir = fresh_dir("tmp");
  touch(dir / "summary.json.tmp.12345");
  touch(dir / "frames" / "frame_00003.vtp.tmp.777");
  touch(dir / "data.tmp.1");  // not a temporary of a run file: kept
  EXPECT_FALSE(holds_run(dir));
  RunOptions o = quiet(dir);
  o.existing = ExistingRun::refuse;
  ASSERT_EQ(run_case(parse_case_string(kTank), o).status, RunStatus::completed);
  EXPECT_FALSE(fs::exists(dir / "summary.json.tmp.12345"));
  EXPECT_FALSE(fs::exists(dir / "frames" / "frame_00003.vtp.tmp.777"));
  EXPECT_TRUE(fs::exists(dir / "data.tmp.1"));
  EXPECT_TRUE(holds_run(dir));
  fs::remove_all(dir);
}

TEST(RunOutput, SummaryStartsRunningAndCarriesVersionAndUnits) {
  const CaseSpec s = parse_case_string(kTank);
  const Simulation sim(s);
  const io::Json head = summary_head(sim, 1);
  EXPECT_EQ(head.find("status")->as_string(), "running");
  EXPECT_EQ(head.find("version")->as_string(), version_string());
  EXPECT_TRUE(has(version_string(), std::string("(commit ") + git_commit() + ")"));
  EXPECT_NE(std::string(git_commit()), "");
  // The final summary: every numeric top-level key has a unit.
  const fs::path dir = fresh_dir("units");
  const RunResult r = run_case(s, quiet(dir));
  const io::Json* units = r.summary.find("units");
  ASSERT_NE(units, nullptr);
  for (const std::string& k : r.summary.keys())
    if (r.summary.find(k)->kind() == io::Json::Kind::Number) {
      EXPECT_NE(units->find(k), nullptr) << k;
    }
  EXPECT_EQ(units->find("mass_final")->as_string(), "kg/m");
  EXPECT_EQ(units->find("kinetic_energy")->as_string(), "J/m");
  EXPECT_EQ(r.summary.find("version")->as_string(), version_string());
  EXPECT_EQ(r.summary.find("mass_left_domain")->as_number(), 0.0);
  EXPECT_NE(r.summary.find("mass_left_domain_by_side")->find("z_min"), nullptr);
  fs::remove_all(dir);
}

// Fluid lost through the domain's sides stopped nothing (issue 18: gravity sideways emptied the dam
// break with exit 0, "completed"): above numerics.max_fluid_loss the run stops as unstable, saying
// how much left, by which side and where.
TEST(RunOutput, FluidLeavingTheDomainStopsTheRun) {
  const fs::path dir = fresh_dir("loss");
  const RunResult r = run_case(parse_case_string(kFalling), quiet(dir));
  ASSERT_EQ(r.status, RunStatus::unstable);
  EXPECT_TRUE(has(r.message, "left the domain") && has(r.message, "numerics.max_fluid_loss = 1 %") &&
              has(r.message, "by side z min") && has(r.message, "removed within"))
      << r.message;
  EXPECT_GT(r.mass_left_domain, 0.0);
  EXPECT_EQ(r.summary.find("status")->as_string(), "unstable");
  EXPECT_GT(r.summary.find("mass_left_domain_by_side")->find("z_min")->as_number(), 0.0);
  EXPECT_EQ(r.summary.find("mass_left_domain_by_side")->find("x_max")->as_number(), 0.0);
  // max_fluid_loss = 1: the run goes on, and the summary states what left and where.
  const RunResult all = run_case(parse_case_string(kFalling, {"numerics.max_fluid_loss=1"}), quiet(dir));
  EXPECT_EQ(all.status, RunStatus::completed) << all.message;
  EXPECT_NEAR(all.summary.find("mass_left_domain_fraction")->as_number(), 1.0, 1e-12);
  EXPECT_TRUE(has(all.left_domain_by, "z min"));
  fs::remove_all(dir);
}

// Wall particles are in the instability check, with the fluid's diagnosis (issue 18: outlet-bed wall
// particles at 26 rho0 went unflagged).
TEST(RunOutput, WallParticlesAreInTheInstabilityCheck) {
  const Simulation sim(parse_case_string(kTank));
  FluidSet<2> f = sim.engine().fluid();
  WallSet<2> w = sim.engine().walls();
  const double rho0 = 1000.0;
  EXPECT_FALSE(find_unstable_particle(f, w, rho0, {"", "tank"}).has_value());
  w.body[7] = 1;
  w.rho[7] = 1.6 * rho0;
  const auto d = find_unstable_particle(f, w, rho0, {"", "tank"});
  ASSERT_TRUE(d.has_value());
  EXPECT_TRUE(has(*d, "density 1600 kg/m^3") && has(*d, "wall particle id " + std::to_string(w.id[7])) &&
              has(*d, "(body \"tank\")") && has(*d, "(x, z) = "))
      << *d;
  // A wall particle that only open-boundary buffer particles meet (x outside the felt range) is
  // reported, not a stop.
  const double x7 = w.x[7][0];
  BufferWalls note;
  EXPECT_FALSE(find_unstable_particle(f, w, rho0, {"", "tank"}, x7 + 0.01, 1e9, &note).has_value());
  EXPECT_NEAR(note.deviation, 0.6, 1e-12);
  EXPECT_TRUE(has(note.where, "wall particle id " + std::to_string(w.id[7]))) << note.where;
  EXPECT_TRUE(find_unstable_particle(f, w, rho0, {"", "tank"}, x7 - 0.01, 1e9, &note).has_value());
  w.x[3][1] = std::numeric_limits<double>::quiet_NaN();
  const auto n = find_unstable_particle(f, w, rho0);
  ASSERT_TRUE(n.has_value());
  EXPECT_TRUE(has(*n, "non-finite") && has(*n, "wall particle id " + std::to_string(w.id[3]))) << *n;
  // Fluid first, as before.
  f.rho[0] = 2.0 * rho0;
  w.x[3][1] = 0.0;
  EXPECT_TRUE(has(*find_unstable_particle(f, w, rho0), "fluid particle id"));
}

// numerics.density_out = "remove" (DualSPHysics's RhopOut): fluid particles whose density lies outside
// the instability check's bounds, 1 -+ max_density_deviation rho0 (0.5-1.5 rho0), are removed and
// booked in the loss's density slot; a particle on the bound, a non-finite one (check_state's to
// report) and an open-boundary buffer particle stay; with the option off nothing is removed.
TEST(RunOutput, FluidOutOfTheDensityBoundsIsRemovedAndBooked) {
  const double dx = 0.01, rho0 = 1000.0;
  SphParams<2> p = test::bed_params(dx, rho0, 20.0, 1.0, Vec2{{-1.0, -1.0}}, Vec2{{1.0, 1.0}});
  const double rho[] = {1.0, 0.49, 1.51, 0.5, 1.5, std::nan(""), 0.3};
  const std::size_t n = std::size(rho);
  auto make = [&](bool remove) {
    p.remove_density_out = remove;
    FluidSet<2> f;
    f.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      f.x[i] = Vec2{{0.1 * static_cast<double>(i), 0.05}};
      f.rho[i] = rho[i] * rho0;
      f.mass[i] = 0.1 * static_cast<double>(i + 1);  // kg/m, distinct: the sum names who went
      f.id[i] = static_cast<std::int64_t>(i);
    }
    f.zone[n - 1] = kZoneInlet;
    return SphSystem<2, WendlandC2<2>>(p, f, WallSet<2>{});
  };
  auto off = make(false);
  double mass = 0.0;
  DomainLoss<2> loss;
  EXPECT_EQ(off.remove_density_out(mass, loss), 0u);
  EXPECT_EQ(off.fluid().size(), n);
  auto on = make(true);
  EXPECT_EQ(on.remove_density_out(mass, loss), 2u);
  EXPECT_NEAR(mass, 0.2 + 0.3, 1e-12);  // particles 1 (0.49 rho0) and 2 (1.51 rho0)
  EXPECT_NEAR(loss.mass[DomainLoss<2>::kDensity], 0.5, 1e-12);
  EXPECT_EQ(loss.count[DomainLoss<2>::kDensity], 2u);
  EXPECT_EQ(loss.total_count(), 2u);
  EXPECT_NEAR(loss.lo[0], 0.1, 1e-12);
  EXPECT_NEAR(loss.hi[0], 0.2, 1e-12);
  ASSERT_EQ(on.fluid().size(), n - 2);
  for (std::size_t i = 0; i < on.fluid().size(); ++i) {
    EXPECT_NE(on.fluid().id[i], 1);
    EXPECT_NE(on.fluid().id[i], 2);
  }
  // What stays is what the instability check reads: the NaN still stops the run.
  const auto d = find_unstable_particle(on.fluid(), WallSet<2>{}, rho0);
  ASSERT_TRUE(d.has_value());
  EXPECT_TRUE(has(*d, "non-finite")) << *d;
}

// The refined run's quick check of its domains' fluid (fluid_is_sound) flags exactly what the full
// check names, coupling-buffer particles aside (they are not in the merged view it names them from).
TEST(RunOutput, QuickFluidCheckAgreesWithTheFullCheck) {
  const Simulation sim(parse_case_string(kTank));
  FluidSet<2> f = sim.engine().fluid();
  const WallSet<2> none;
  const double rho0 = 1000.0;
  const auto agree = [&] { return fluid_is_sound(f, rho0) == !find_unstable_particle(f, none, rho0).has_value(); };
  EXPECT_TRUE(fluid_is_sound(f, rho0));
  for (double rho : {1.49 * rho0, 1.51 * rho0, 0.49 * rho0, 0.51 * rho0}) {
    f.rho[5] = rho;
    EXPECT_TRUE(agree()) << rho;
  }
  f.rho[5] = 1.51 * rho0;
  EXPECT_FALSE(fluid_is_sound(f, rho0));
  f.zone[5] = kZoneCoupled;  // a coupling buffer's particle is the other domain's to check
  EXPECT_TRUE(fluid_is_sound(f, rho0));
  f.zone[5] = kZoneFluid;
  f.rho[5] = rho0;
  f.v[9][0] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(fluid_is_sound(f, rho0));
  EXPECT_TRUE(agree());
}

// Its walls' counterpart (walls_are_sound, each step of a refined run without the merged wall view):
// false exactly when the full check names a wall or would raise the buffer walls' worst, among the
// walls it is asked about; true of a bad wall outside them (the other domain's).
TEST(RunOutput, QuickWallCheckAgreesWithTheFullCheck) {
  const Simulation sim(parse_case_string(kTank));
  const FluidSet<2> none;
  WallSet<2> w = sim.engine().walls();
  const double rho0 = 1000.0, inf = std::numeric_limits<double>::infinity();
  const double x7 = w.x[7][0], lo = x7 + 0.01;  // wall 7 unfelt (x < lo)
  auto all = [](double) { return true; };
  auto full = [&](double worst) {
    BufferWalls note;
    note.deviation = worst;
    const bool named = find_unstable_particle(none, w, rho0, {}, lo, inf, &note).has_value();
    return !named && note.deviation == worst;  // nothing named, the worst not raised
  };
  for (double rho : {1.0, 1.4, 1.6, 0.45}) {
    w.rho[7] = rho * rho0;
    for (double worst : {0.0, 0.55, 0.7})
      EXPECT_EQ(walls_are_sound(w, rho0, lo, inf, worst, all), full(worst)) << rho << " " << worst;
  }
  w.rho[7] = 1.6 * rho0;
  EXPECT_FALSE(walls_are_sound(w, rho0, -inf, inf, inf, all));  // felt: a stop
  EXPECT_TRUE(walls_are_sound(w, rho0, -inf, inf, inf, [&](double x) { return x != x7; }));
  w.rho[7] = rho0;
  w.v[3][1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(walls_are_sound(w, rho0, -inf, inf, inf, all));
}

// velocity = [1e300, 0] stopped as "dt fell below dt_min" with no particle (issue 18): the
// diagnosis now names the particle with the largest acceleration and where it is.
TEST(RunOutput, TimeStepCollapseNamesAParticle) {
  const fs::path dir = fresh_dir("dtmin");
  // In double: a speed of 1e300 m/s overflows the mixed-precision sweep's float (stopped there as a
  // non-finite velocity of the same particle), not its time step.
  const RunResult r =
      run_case(parse_case_string(kTank, {"fluid[0].velocity=[1e300,0]", "numerics.precision=double"}), quiet(dir));
  ASSERT_EQ(r.status, RunStatus::unstable);
  EXPECT_TRUE(has(r.message, "numerics.dt_min") && has(r.message, "fluid particle id") && has(r.message, "(x, z) = "))
      << r.message;
  fs::remove_all(dir);
}

// The progress line's ETA after a resume: a run resumed at 4 s of 30 that took 100 s of wall time for
// 0.5 s of simulated time has 25.5 s left at 200 s each: 5,100 s. (The time since t = 0 over the wall
// time since the resume gave 100 (1 - 0.15) / 0.15 = 567 s, and grew as the run went on.)
TEST(RunOutput, EtaAfterAResumeIsThePaceSinceTheResume) {
  EXPECT_NEAR(remaining_wall_seconds(100.0, 4.0, 4.5, 30.0), 5100.0, 1e-9);
  EXPECT_NEAR(remaining_wall_seconds(100.0, 0.0, 1.0, 30.0), 2900.0, 1e-9);  // from the start: the same rule
  EXPECT_EQ(remaining_wall_seconds(0.0, 4.0, 4.0, 30.0), 0.0);              // nothing simulated yet
  EXPECT_EQ(remaining_wall_seconds(10.0, 0.0, 31.0, 30.0), 0.0);            // past t_end
}
