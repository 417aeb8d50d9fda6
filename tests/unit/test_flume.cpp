// Flume features ([flume], flume/flume.hpp) and their particles: inlet parameters against the
// seed's own numbers, buffers and outlet depth, solid bodies without fluid inside, porous arrays, the
// named bodies, the thin-wall and resolution errors, and the case round trip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "froude/case/parse.hpp"
#include "froude/core/error.hpp"
#include "froude/flume/jump.hpp"
#include "froude/engine/geometry/builder.hpp"
#include "froude/flume/flume.hpp"
#include "froude/flume/porous.hpp"
#include "froude/io/csv.hpp"
#include "froude/flume/reanalyse.hpp"
#include "froude/engine/run.hpp"
#include "froude/engine/simulation.hpp"
#include "froude/flume/flume_run.hpp"
#include "froude/flume/flume_scene.hpp"

using namespace froude;

namespace {

const std::string kInletFlume = R"(
[case]
name = "t"
[numerics]
dx = 0.02
[time]
end = 0.1
[flume]
length = 2.5
wall_height = 0.6
jump_start = 0.8
[flume.inlet]
depth = 0.1
froude = 3.5
[flume.outlet]
depth = 0.0
)";

std::string expect_case_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    const CaseSpec s = parse_case_string(text, overrides, "test");
    Simulation sim = flume_simulation(s);
  } catch (const CaseError& e) {
    return e.key + " | " + e.what();
  }
  ADD_FAILURE() << "no CaseError";
  return {};
}

}  // namespace

TEST(Flume, InletFromDischargeAndFroudeMatchesTheSeed) {
  // Seed section 3.2: q = 10.96 m^2/s gives y1 = 1.76, 1.0, 0.846, 0.788 m for F1 = 1.5, 3.5, 4.5, 5.0
  // (y1 = (q / (F1 sqrt g))^(2/3)); the seed prints them to 2-3 digits. The inlet's columns hold whole
  // particles, so y1 is the nearest multiple of dx and q is kept: V1 = q / y1, and F1 = q / (sqrt(g)
  // y1^1.5) is off the asked value by at most 1.5 (dx/2) / y1 (relative).
  const double expect[][2] = {{1.5, 1.76}, {3.5, 1.0}, {4.5, 0.846}, {5.0, 0.788}};
  for (const double dx : {0.01, 0.03}) {
    for (const auto& e : expect) {
      const std::string text = "[case]\nname = \"t\"\n[numerics]\ndx = " + std::to_string(dx) +
                               "\n[time]\nend = 1.0\n[flume]\nlength = 20.0\n"
                               "wall_height = 12.0\n[flume.inlet]\ndischarge = 10.96\nfroude = " + std::to_string(e[0]) + "\n";
      const CaseSpec s = parse_case_string(text, {}, "test");
      ASSERT_TRUE(s.flume && s.flume->inlet);
      const double y1 = s.flume->inlet->depth;
      EXPECT_NEAR(y1, e[1], 0.5 * dx + 0.005) << "F1 = " << e[0];
      EXPECT_NEAR(y1 / dx, std::round(y1 / dx), 1e-9) << "F1 = " << e[0];
      EXPECT_NEAR(s.flume->inlet->velocity * y1, 10.96, 1e-12);
      const double F1 = s.flume->inlet->velocity / std::sqrt(9.81 * y1);
      EXPECT_NEAR(F1 / e[0] - 1.0, 0.0, 1.5 * 0.5 * dx / y1 + 1e-9) << "F1 = " << e[0] << ", dx = " << dx;
      Simulation sim = flume_simulation(s);  // and the flume builds (its inlet-depth check passes)
    }
  }
}

TEST(Flume, InletVelocityAndBuffers) {
  const CaseSpec s = parse_case_string(kInletFlume, {}, "test");
  ASSERT_TRUE(s.flume && s.flume->inlet);
  const double V1 = 3.5 * std::sqrt(9.81 * 0.1);  // F1 = V1 / sqrt(g y1)
  EXPECT_NEAR(s.flume->inlet->velocity, V1, 1e-12);
  Simulation sim = flume_simulation(s);
  const FlumeScene scene = flume_scene(s);
  const auto& L = *scene.layout;
  EXPECT_NEAR(L.q, V1 * 0.1, 1e-12);
  // Buffers: 2h + dx rounded up to whole dx (h = 1.3 dx: 3.6 dx -> 4 dx).
  EXPECT_NEAR(L.in_x_hi - L.in_x_lo, 0.08, 1e-12);
  EXPECT_NEAR(L.out_x_end - L.out_x_start, 0.08, 1e-12);
  // Outlet depth: Belanger's conjugate depth 4.475 y1 rounded to whole dx = 0.44 m; u_out = q / y_t.
  EXPECT_NEAR(diagnostics::belanger_ratio(3.5), (std::sqrt(99.0) - 1.0) / 2.0, 1e-12);
  EXPECT_NEAR(L.out_depth, 0.44, 1e-12);
  EXPECT_NEAR(L.out_velocity, L.q / 0.44, 1e-12);
  // c0 >= coef V1: the reference depth becomes V1^2 / g (seed-methods 7.1, c0 >= 10 v_max).
  EXPECT_NEAR(sim.derived().c0, 10.0 * V1, 1e-9);
  // Particles: the supercritical strip (5 rows) from the buffer to the jump start, then 22 rows.
  const auto& f = sim.engine().fluid();
  std::size_t inlet = 0;
  for (std::size_t i = 0; i < f.size(); ++i) inlet += f.zone[i] == kZoneInlet ? 1 : 0;
  EXPECT_EQ(inlet, 4u * 5u);
  EXPECT_EQ(f.size(), 4u * 5u + 40u * 5u + (85u + 4u) * 22u);
  // The engine starts with the buffer particles at V1.
  for (std::size_t i = 0; i < f.size(); ++i)
    if (f.zone[i] == kZoneInlet) {
      EXPECT_DOUBLE_EQ(f.v[i][0], V1);
    }
}

// flume.jump_start between lattice points (dx = 0.02 m): the step moves onto the lattice, so the
// stream's last column and the water's first beyond it stand one spacing apart (dx/2 apart before:
// verlet's start blew up there), and no two fluid particles near the step are closer than dx; with an
// outlet's tailwater (0.81 m) and with a basin filled to initial_depth below the inlet
// (cases/tailgate_toe.toml, 1.51 m).
TEST(Flume, JumpStartBetweenLatticePointsKeepsTheSpacing) {
  auto closest_near = [](const CaseSpec& s, double x_step) {
    Simulation sim = flume_simulation(s);
    const auto& f = sim.engine().fluid();
    std::vector<std::size_t> near;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (std::abs(f.x[i][0] - x_step) < 0.1) near.push_back(i);
    double closest = 1e300;
    for (std::size_t a = 0; a < near.size(); ++a)
      for (std::size_t b = a + 1; b < near.size(); ++b)
        closest = std::min(closest, std::sqrt(norm2(f.x[near[a]] - f.x[near[b]])));
    return closest;
  };
  EXPECT_NEAR(closest_near(parse_case_string(kInletFlume, {"flume.jump_start=0.81"}, "test"), 0.81), 0.02, 1e-9);
  const CaseSpec t = parse_case_file(std::string(FROUDE_SOURCE_DIR) + "/cases/tailgate_toe.toml", {"flume.jump_start=1.51"});
  ASSERT_TRUE(t.flume && t.flume->initial_depth > 0.0 && !t.flume->outlet);
  EXPECT_NEAR(closest_near(t, 1.51), 0.02, 1e-9);
}

// flume.outlet.belanger_fraction: the tailwater starts at that fraction of Belanger's conjugate depth
// (validation-references 1.1: y2/y1 = (sqrt(1 + 8 F1^2) - 1)/2 = 4.475 at F1 = 3.5), rounded to whole dx:
// 0.7 x 0.4475 = 0.313 m -> 16 dx = 0.32 m, and the basin is filled to it. With a depth given, the
// fraction is refused by name.
TEST(Flume, TailwaterStartsAtAFractionOfBelanger) {
  const CaseSpec s = parse_case_string(kInletFlume, {"flume.outlet.belanger_fraction=0.7"}, "test");
  const FlumeScene scene = flume_scene(s);
  EXPECT_NEAR(scene.layout->out_depth, 0.32, 1e-12);
  EXPECT_NEAR(scene.layout->out_velocity, scene.layout->q / 0.32, 1e-12);
  Simulation sim = flume_simulation(s);
  double top = 0.0;
  const auto& f = sim.engine().fluid();
  for (std::size_t i = 0; i < f.size(); ++i)
    if (f.x[i][0] > 1.0) top = std::max(top, f.x[i][1]);
  EXPECT_NEAR(top, 0.32 - 0.01, 1e-9);  // the top row's centres stand dx/2 below the surface
  const std::string e = expect_case_error(kInletFlume, {"flume.outlet.depth=0.3", "flume.outlet.belanger_fraction=0.7"});
  EXPECT_NE(e.find("flume.outlet.belanger_fraction"), std::string::npos) << e;
  const std::string r = expect_case_error(kInletFlume, {"flume.outlet.belanger_fraction=0.2"});
  EXPECT_NE(r.find("flume.outlet.belanger_fraction"), std::string::npos) << r;
  EXPECT_NE(r.find("[0.3, 1.5]"), std::string::npos) << r;
}

// flume.inlet.ramp_time, the gentler start. At belanger_fraction 0.7 the tailwater starts at 0.32 m
// (above); the start's stream moves at V_a, whose conjugate depth (Belanger, validation-references 1.1)
// is those 0.32 m: y1 (sqrt(1 + 8 F_a^2) - 1) / 2 = y_t, and the tailwater at V_a y1 / y_t. Then the
// inflow follows V_a + (V1 - V_a)(1 - cos(pi t/T))/2, taken at each step's middle: at t = T/2 it is
// halfway, within the ramp's largest change over one step; from T on it is V1 exactly. The outlet
// passes the inflow of the moment during the ramp. Refused: a ramp without an outlet, a ramp with the
// inflow's toe control, a ramp past the averaging window's start.
TEST(Flume, InflowRampStartsFromTheConjugateVelocity) {
  const CaseSpec s = parse_case_string(
      kInletFlume, {"flume.outlet.belanger_fraction=0.7", "flume.inlet.ramp_time=0.04", "time.end=0.05"}, "test");
  const FlumeScene scene = flume_scene(s);
  const geometry::FlumeLayout& L = *scene.layout;
  const double y1 = L.in_depth, V1 = L.in_velocity, yt = L.out_depth, g = 9.81;
  ASSERT_NEAR(yt, 0.32, 1e-12);
  const double Va = L.in_start_velocity, Fa = Va / std::sqrt(g * y1);
  EXPECT_NEAR(y1 * 0.5 * (std::sqrt(1.0 + 8.0 * Fa * Fa) - 1.0), yt, 1e-9);
  EXPECT_LT(Va, V1);
  EXPECT_GT(Fa, 1.0);
  EXPECT_NEAR(L.out_velocity, Va * y1 / yt, 1e-12);
  EXPECT_NEAR(L.q, y1 * V1, 1e-12);  // the case's discharge: the diagnostics' q
  Simulation sim = flume_simulation(s);
  {
    const auto& f = sim.engine().fluid();
    for (std::size_t i = 0; i < f.size(); ++i) {
      const double x = f.x[i][0];
      if (x < 0.75) {
        ASSERT_NEAR(f.v[i][0], Va, 1e-12) << "x = " << x;
      } else if (x > 0.85 && x < 2.4) {
        ASSERT_NEAR(f.v[i][0], Va * y1 / yt, 1e-12) << "x = " << x;
      }
    }
    EXPECT_NEAR(sim.engine().inlet_velocity(), Va, 1e-12);
  }
  const double T = 0.04, rate = (V1 - Va) * M_PI / (2.0 * T);  // the ramp's largest dV/dt
  while (sim.time() < 0.5 * T) sim.step();
  EXPECT_NEAR(sim.engine().inlet_velocity(), Va + 0.5 * (V1 - Va), rate * 2.0 * sim.dt());
  while (sim.time() < T + 0.002) sim.step();
  EXPECT_EQ(sim.engine().inlet_velocity(), V1);
  const auto& f = sim.engine().fluid();
  for (std::size_t i = 0; i < f.size(); ++i)
    if (f.zone[i] == kZoneInlet) {
      ASSERT_EQ(f.v[i][0], V1) << i;
    }
  std::string bare = kInletFlume;
  bare.erase(bare.find("[flume.outlet]"));
  const std::string no_outlet = expect_case_error(bare, {"flume.inlet.ramp_time=0.04"});
  EXPECT_TRUE(no_outlet.find("flume.inlet.ramp_time | ") == 0 && no_outlet.find("outlet") != std::string::npos)
      << no_outlet;
  const std::string held = expect_case_error(kInletFlume, {"flume.inlet.ramp_time=0.04", "flume.inlet.hold_toe_at=1.0"});
  EXPECT_TRUE(held.find("flume.inlet.ramp_time | ") == 0 && held.find("hold_toe_at") != std::string::npos) << held;
  const std::string late = expect_case_error(kInletFlume, {"flume.inlet.ramp_time=0.06", "time.average_from=0.05"});
  EXPECT_TRUE(late.find("flume.inlet.ramp_time | ") == 0 && late.find("[0, 0.05]") != std::string::npos) << late;
}

TEST(Flume, InletInsertsColumnsAndCountsMass) {
  // After the buffer has moved n dx, n new columns have been created: mass_in = n * rows * rho dx^2,
  // and held = initial + in - out - lost exactly (a conservation identity of the bookkeeping).
  const CaseSpec s = parse_case_string(kInletFlume, {"flume.length=0.6", "flume.jump_start=0.3"}, "test");
  Simulation sim = flume_simulation(s);
  const double V1 = s.flume->inlet->velocity;
  while (sim.time() < 0.02) sim.step();
  const double moved = V1 * sim.time();
  const auto columns = static_cast<int>(std::floor(moved / 0.02 + 1e-9));
  const double m_col_lo = 5 * 1000.0 * 0.02 * 0.02, m_col_hi = 5 * 1001.0 * 0.02 * 0.02;
  EXPECT_GE(sim.engine().mass_in(), columns * m_col_lo * 0.999);
  EXPECT_LE(sim.engine().mass_in(), columns * m_col_hi * 1.001);
  const auto& e = sim.engine();
  EXPECT_NEAR(sim.total_mass(), sim.initial_mass() + e.mass_in() - e.mass_out() - e.mass_lost(),
              1e-9 * sim.total_mass());
}

// flume.inlet.hold_toe_at adjusts V1 through EngineBase::set_inlet_velocity: the buffer's particles
// take the new velocity at once, and new columns come at the new rate (mass in = rows rho dx^2 per dx
// of travel, the same bookkeeping as above with V1 replaced).
TEST(Flume, InletVelocityCanBeAdjusted) {
  const CaseSpec s = parse_case_string(kInletFlume, {"flume.length=0.6", "flume.jump_start=0.3"}, "test");
  Simulation sim = flume_simulation(s);
  const double V = 1.2 * s.flume->inlet->velocity;
  sim.engine().set_inlet_velocity(V);
  EXPECT_EQ(sim.engine().inlet_velocity(), V);
  const auto& f = sim.engine().fluid();
  for (std::size_t i = 0; i < f.size(); ++i)
    if (f.zone[i] == kZoneInlet) {
      ASSERT_EQ(f.v[i][0], V) << i;
    }
  while (sim.time() < 0.02) sim.step();
  const auto columns = static_cast<int>(std::floor(V * sim.time() / 0.02 + 1e-9));
  const double m_col_lo = 5 * 1000.0 * 0.02 * 0.02, m_col_hi = 5 * 1001.0 * 0.02 * 0.02;
  EXPECT_GE(sim.engine().mass_in(), columns * m_col_lo * 0.999);
  EXPECT_LE(sim.engine().mass_in(), columns * m_col_hi * 1.001);
}

TEST(Flume, InletToeControlKeys) {
  const CaseSpec d = parse_case_string(kInletFlume, {"flume.inlet.hold_toe_at=1.0", "flume.inlet.toe_response_time=2"});
  const CaseSpec back = parse_case_string(case_to_toml(d));
  ASSERT_TRUE(back.flume->inlet->hold_toe_at);
  EXPECT_EQ(*back.flume->inlet->hold_toe_at, 1.0);
  EXPECT_EQ(back.flume->inlet->toe_response_time, 2.0);
  // One controller for the toe; ranges name the key.
  const std::string both = expect_case_error(kInletFlume, {"flume.inlet.hold_toe_at=1.0", "flume.outlet.hold_toe_at=1.0"});
  EXPECT_NE(both.find("flume.inlet.hold_toe_at"), std::string::npos) << both;
  EXPECT_NE(both.find("not both"), std::string::npos) << both;
  EXPECT_NE(expect_case_error(kInletFlume, {"flume.inlet.hold_toe_at=9"}).find("flume.inlet.hold_toe_at"), std::string::npos);
  EXPECT_NE(expect_case_error(kInletFlume, {"flume.inlet.toe_response_time=0"}).find("flume.inlet.toe_response_time"),
            std::string::npos);
}

TEST(Flume, ReservoirGateWeirAndObstacleHaveNoFluidInside) {
  const std::string text = R"(
[case]
name = "t"
[numerics]
dx = 0.1
[time]
end = 0.1
[flume]
length = 10.0
wall_height = 3.0
initial_depth = 0.5
[flume.reservoir]
length = 3.0
depth = 2.0
[flume.sluice_gate]
opening = 0.5
[flume.obstacle]
x = 4.0
thickness = 0.8
height = 1.0
[flume.weir]
x = 8.0
crest = 0.6
)";
  const CaseSpec s = parse_case_string(text, {}, "test");
  Simulation sim = flume_simulation(s);
  const auto& f = sim.engine().fluid();
  const double t_gate = std::ceil(2 * 0.13 / 0.1) * 0.1;  // default thickness: 2h rounded up to dx
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double x = f.x[i][0], z = f.x[i][1];
    EXPECT_FALSE(x > 0.0 && x < t_gate && z > 0.5) << "fluid inside the gate at " << x << ", " << z;
    EXPECT_FALSE(x > 4.0 && x < 4.8 && z < 1.0) << "fluid inside the obstacle at " << x << ", " << z;
    EXPECT_FALSE(x > 8.0 && z < 0.6 && x < 8.0 + t_gate) << "fluid inside the weir";
    EXPECT_FALSE(x > 8.0 + t_gate) << "initial basin water stops at the weir";
  }
  // Reservoir: 30 x 20 particles; basin water from the gate to the weir: (8 - t_gate)/dx x 5, less the obstacle 8 x 5.
  const auto nres = 30u * 20u, nbasin = static_cast<unsigned>(std::lround((8.0 - t_gate) / 0.1)) * 5u - 8u * 5u;
  EXPECT_EQ(f.size(), nres + nbasin);
  const auto& names = sim.derived().bodies;
  for (const char* b : {"channel", "gate", "obstacle", "weir"})
    EXPECT_NE(std::find(names.begin(), names.end(), b), names.end()) << b;
}

TEST(Flume, PorousArrayAsBuilt) {
  const std::string text = kInletFlume + R"(
[flume.porous]
x = 0.9
length = 1.15
height = 0.46
diameter = 0.1
rows = 0
porosity = 0.88
)";
  const CaseSpec s = parse_case_string(text, {}, "test");
  Simulation sim = flume_simulation(s);
  const FlumeScene scene = flume_scene(s);
  const auto& L = *scene.layout;
  ASSERT_GT(L.cylinders, 0);
  // Geometric porosity from the count: 1 - N pi D^2 / (4 L H) (seed eq. 18).
  EXPECT_NEAR(L.porosity_geometric, 1.0 - L.cylinders * M_PI * 0.01 / (4 * 1.15 * 0.46), 1e-12);
  EXPECT_NEAR(L.porosity_geometric, 0.88, 0.02);
  EXPECT_NEAR(L.porosity_particles, L.porosity_geometric, 0.03);
  EXPECT_GE(L.cylinder_min_gap, 3 * 0.02 - 1e-12);
  // No fluid particle starts inside a cylinder (or within 0.45 dx of its surface).
  geometry::CylinderArraySpec cs{0.9, 1.15, 0.0, 0.46, 0.1, 0, 0.88, 0.02};
  const auto arr = geometry::design_cylinder_array(cs, 0.02, "flume.porous");
  const auto& f = sim.engine().fluid();
  for (std::size_t i = 0; i < f.size(); ++i)
    for (const auto& c : arr.centres) ASSERT_GT(norm(f.x[i] - c), 0.05 + 0.4 * 0.02);
  // Every cylinder's outline carries wall particles of the body "porous".
  const auto& w = sim.engine().walls();
  const auto& names = sim.derived().bodies;
  const auto porous = std::find(names.begin(), names.end(), "porous") - names.begin();
  std::size_t n = 0;
  for (std::size_t k = 0; k < w.size(); ++k) n += w.body[k] == porous ? 1 : 0;
  EXPECT_GE(n, static_cast<std::size_t>(L.cylinders) * 8u);
}

TEST(Flume, ErrorsNameTheKey) {
  // Dynamic walls thinner than the support 2h let fluid interact through them.
  EXPECT_NE(expect_case_error(kInletFlume + "[flume.obstacle]\nx = 1.0\nthickness = 0.03\nheight = 0.2\n")
                .find("flume.obstacle.thickness"),
            std::string::npos);
  // Under-resolved inflow and porous gaps.
  EXPECT_NE(expect_case_error(kInletFlume, {"flume.inlet.depth=0.04"}).find("flume.inlet.depth"), std::string::npos);
  const std::string porous = kInletFlume + "[flume.porous]\nx = 1.0\nlength = 0.8\nheight = 0.4\ndiameter = 0.1\n"
                                           "rows = 6\nporosity = 0.6\n";
  const std::string msg = expect_case_error(porous);
  EXPECT_NE(msg.find("flume.porous.porosity"), std::string::npos) << msg;
  // Inlet needs exactly the documented pairs.
  EXPECT_NE(expect_case_error(kInletFlume, {"flume.inlet.velocity=3"}).find("flume.inlet"), std::string::npos);
  // Unknown keys name their path.
  EXPECT_NE(expect_case_error(kInletFlume, {"flume.outlet.dept=0.3"}).find("flume.outlet.dept"), std::string::npos);
  EXPECT_NE(expect_case_error(kInletFlume, {"flume.end=\"closed\""}).find("flume.end"), std::string::npos);
  // A steady-stop window longer than the averaging can last; a window of no length.
  const std::string stop = expect_case_error(kInletFlume + "[jump]\nstop_when_steady = true\n",
                                             {"time.end=2.0", "time.average_from=1.0", "jump.steady_window=1.5"});
  EXPECT_NE(stop.find("jump.steady_window"), std::string::npos) << stop;
  EXPECT_NE(stop.find("time.end - time.average_from"), std::string::npos) << stop;
  EXPECT_NE(expect_case_error(kInletFlume + "[jump]\nsteady_window = 0.0\n").find("jump.steady_window"), std::string::npos);
}

TEST(Flume, CaseRoundTrip) {
  const CaseSpec s = parse_case_string(kInletFlume + "[jump]\ngauges = [0.5, 1.5]\ny1_section = [0.2, 0.6]\n", {},
                                       "test");
  const CaseSpec back = parse_case_string(case_to_toml(s), {}, "echo");
  ASSERT_TRUE(back.flume && back.flume->inlet && back.flume->outlet && back.jump);
  EXPECT_EQ(back.flume->inlet->velocity, s.flume->inlet->velocity);
  EXPECT_EQ(back.flume->length, s.flume->length);
  EXPECT_EQ(back.jump->gauges, s.jump->gauges);
  EXPECT_TRUE(back.domain_auto);
  EXPECT_EQ(case_to_toml(back), case_to_toml(s));
}

TEST(Flume, ShortRunWritesTheJumpDiagnostics) {
  // The quick-start flume for a few steps: every flume output exists and the summary has the jump
  // block with the porous array as built (the code paths of the long verification runs, cheap enough
  // for the sanitizer build).
  CaseSpec s = parse_case_file(std::string(FROUDE_SOURCE_DIR) + "/cases/porous_jump_quick.toml",
                               {"time.end=0.02", "time.average_from=0.0", "time.series_interval=0.005", "time.output_interval=0.01"});
  RunOptions o;
  o.out_dir = std::filesystem::temp_directory_path() / "froude_unit_flume_run";
  o.progress = false;
  o.frames = false;
  const RunResult r = run_flume_case(s, o);
  ASSERT_EQ(r.status, RunStatus::completed) << r.message;
  for (const char* f : {"jump_profile.csv", "bed_shear.csv", "velocity_profiles.csv", "surface_profiles.csv",
                        "series.csv", "summary.json", "wall_forces_mean.csv"})
    EXPECT_TRUE(std::filesystem::exists(o.out_dir / f)) << f;
  // Every file of the folder is one that a rerun clears (engine/output_folder.hpp kRunFiles).
  for (const auto& e : std::filesystem::directory_iterator(o.out_dir)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "frames" || std::find(std::begin(kRunFiles), std::end(kRunFiles), name) != std::end(kRunFiles))
        << name << " is not in kRunFiles";
  }
  // Bed shear (the case has laminar viscosity and SPS): the modelled total is the laminar part plus the
  // SPS stress of the first layer, and its kinematic form is that over rho0; under the supercritical
  // stream (x 0.1-1.3 m, moving downstream over the no-slip bed, du/dz > 0) the SPS shear stress is
  // positive on average.
  const io::CsvTable bs = io::read_csv(o.out_dir / "bed_shear.csv");
  double sps_sum = 0.0;
  int sps_n = 0;
  for (std::size_t k = 0; k < bs.rows(); ++k) {
    const double lam = bs.col("tau_b_mean")[k], sps = bs.col("tau_sps_mean")[k], tot = bs.col("tau_model_mean")[k];
    if (!std::isfinite(lam) || !std::isfinite(sps)) continue;
    EXPECT_NEAR(tot, lam + sps, 1e-9 * (std::abs(lam) + std::abs(sps) + 1e-30)) << k;
    EXPECT_NEAR(bs.col("tau_model_kinematic_mean")[k], tot / s.rho0, 1e-12 * (std::abs(tot) + 1e-30)) << k;
    const double x = bs.col("x")[k];
    if (x > 0.1 && x < 1.3) sps_sum += sps, ++sps_n;
  }
  ASSERT_GT(sps_n, 10);
  EXPECT_GT(sps_sum / sps_n, 0.0);
  // Surface profiles at every output time (0, 0.01, 0.02 s). At t = 0 the supercritical stream
  // upstream of flume.jump_start is the inlet's lattice of depth y1 = 0.1 m: the top particle sits at
  // y1 - dx/2, so the measured depth (top + dx/2) is y1 to round-off; allow dx/4.
  const io::CsvTable sp = io::read_csv(o.out_dir / "surface_profiles.csv");
  std::vector<double> times;
  int upstream = 0;
  for (std::size_t k = 0; k < sp.rows(); ++k) {
    const double t = sp.col("time")[k], x = sp.col("x")[k];
    if (times.empty() || times.back() != t) times.push_back(t);
    if (t == 0.0 && x > 0.1 && x < 1.4 - 0.1) {
      ++upstream;
      EXPECT_NEAR(sp.col("depth")[k], 0.1, 0.005) << "x = " << x;
    }
  }
  EXPECT_GT(upstream, 20);
  ASSERT_EQ(times.size(), 3u);
  EXPECT_NEAR(times[1], 0.01, 2e-4);
  EXPECT_NEAR(times[2], 0.02, 2e-4);
  // Time to solution counts each step's own fluid particles (the inlet adds and the outlet removes some
  // every step here), so the sum over the steps lies between the first and the last count times the
  // steps, and below the larger (it was the first count times the steps).
  const auto num = [&](const char* k) { return r.summary.find(k)->as_number(); };
  const double n0 = num("fluid_particles_initial"), n1 = num("fluid_particles"), steps = num("steps");
  ASSERT_NE(n1, n0);
  const double particle_steps = num("particle_steps_per_second") * num("wall_seconds");
  EXPECT_GE(particle_steps, std::min(n0, n1) * steps * (1.0 - 1e-12));
  EXPECT_LT(particle_steps, std::max(n0, n1) * steps * (1.0 - 1e-9));
  const io::Json* j = r.summary.find("jump");
  ASSERT_NE(j, nullptr);
  ASSERT_NE(j->find("porous"), nullptr);
  EXPECT_GT(j->find("porous")->find("cylinders")->as_number(), 0.0);
  const io::Json* m = j->find("mass_balance");
  ASSERT_NE(m, nullptr);
  // held = initial + in - out - lost, to round-off.
  EXPECT_NEAR(m->find("identity_error")->as_number(), 0.0, 1e-9 * m->find("held")->as_number());
  EXPECT_GT(m->find("in")->as_number(), 0.0);
  EXPECT_NE(r.report.find("hydraulic jump"), std::string::npos);
  // The basin's energy: at the inlet E_in = y1 + V1^2/(2 g) = y1 (1 + F1^2/2) = 0.1 x 7.125 m (the inlet's
  // own y1 and V1, no toe control of the inflow here); at the outlet's gauge, 2 y_t = 0.88 m upstream of its
  // buffer (x = 3.8 - 0.88 = 2.92 m), the tailwater after 0.02 s is still the built 0.44 m, within a dx.
  EXPECT_NEAR(j->find("basin_E_in")->as_number(), 0.1 * (1.0 + 3.5 * 3.5 / 2.0), 1e-9);
  EXPECT_NEAR(j->find("basin_tailwater_x")->as_number(), 2.92, 1e-9);
  const double yt = j->find("basin_tailwater_depth")->as_number();
  EXPECT_NEAR(yt, 0.44, 0.02);
  const double q = 0.1 * 3.5 * std::sqrt(9.81 * 0.1);
  EXPECT_NEAR(j->find("basin_E_tailwater")->as_number(), yt + q * q / (2.0 * 9.81 * yt * yt), 1e-9);
  EXPECT_NEAR(j->find("basin_EL_over_E_in")->as_number(),
              1.0 - j->find("basin_E_tailwater")->as_number() / j->find("basin_E_in")->as_number(), 1e-12);
}

TEST(Flume, AnalyseReadsBackTheRunsAnalysis) {
  // `froude analyse`: the same analysis from the run's files. References: (1) with the run's own sections
  // it reproduces the run's summary (the same function on the same averages, read back from CSV files of
  // 10 significant digits: relative 1e-7); (2) with a given y1 section, y1 is the mean of the averaged
  // depth over the bins whose centres lie in it (jump_profile.csv), and F1 = q / (y1 sqrt(g y1));
  // (3) other keys are refused naming the key, a folder without a run's files is refused naming the file.
  CaseSpec s = parse_case_file(std::string(FROUDE_SOURCE_DIR) + "/cases/free_jump_inlet.toml",
                               {"time.end=0.03", "time.average_from=0.0", "time.series_interval=0.005", "time.output_interval=0.01"});
  RunOptions o;
  o.out_dir = std::filesystem::temp_directory_path() / "froude_unit_analyse_run";
  o.progress = false;
  o.frames = false;
  const RunResult r = run_flume_case(s, o);
  ASSERT_EQ(r.status, RunStatus::completed) << r.message;
  const io::Json& j = *r.summary.find("jump");
  ASSERT_TRUE(j.find("depths_found")->as_bool()) << "the start's step is a jump";
  // Every characteristic comes with its spread over the window (the issue's list): a standard deviation.
  for (const char* k : {"x_toe_spread", "y1_spread", "y2_spread", "V1_spread", "F1_spread", "y2_over_y1_spread", "E1_spread",
                        "E2_spread", "EL_over_E1_spread", "jump_length_spread"}) {
    ASSERT_NE(j.find(k), nullptr) << k;
    EXPECT_GE(j.find(k)->as_number(), 0.0) << k;
  }
  ASSERT_NE(j.find("roller_length_spread"), nullptr);
  // The instantaneous toe's mean is series.csv's jump_toe over the window (every row here: the window
  // starts at 0), its samples where a toe was found.
  const io::CsvTable series = io::read_csv(o.out_dir / "series.csv");
  double toe_sum = 0.0;
  int toe_n = 0;
  for (const double x : series.col("jump_toe"))
    if (std::isfinite(x)) toe_sum += x, ++toe_n;
  ASSERT_GT(toe_n, 0);
  EXPECT_NEAR(j.find("x_toe_instantaneous")->as_number(), toe_sum / toe_n, 1e-9);
  const Reanalysis a = reanalyse_run(o.out_dir, {});
  EXPECT_NEAR(a.json.find("x_toe_instantaneous")->as_number(), toe_sum / toe_n, 1e-6);
  for (const char* k : {"x_toe", "y1", "y2", "F1", "y2_over_y1", "EL_over_E1", "jump_length"})
    EXPECT_NEAR(a.json.find(k)->as_number(), j.find(k)->as_number(), 1e-7 * std::abs(j.find(k)->as_number())) << k;
  const io::Json& mb = *j.find("momentum_balance");
  const io::Json& mb2 = *a.json.find("momentum_balance");
  for (const char* k : {"M", "F_over_rho", "flux_S1", "flux_S2", "depth_M1", "depth_M2", "planes_S1", "planes_S2"})
    EXPECT_NEAR(mb2.find(k)->as_number(), mb.find(k)->as_number(), 1e-6 * std::abs(mb.find(k)->as_number()) + 1e-9) << k;
  // The depth form's momentum functions at the sections (validation-references 1.8): M(y) = g y^2/2 + q^2/y,
  // and the balance's M is their difference; each is set beside the measured flux there.
  {
    const double g = 9.81, qq = j.find("q")->as_number(), ya = j.find("y1")->as_number(), yb = j.find("y2")->as_number();
    EXPECT_NEAR(mb.find("depth_M1")->as_number(), 0.5 * g * ya * ya + qq * qq / ya, 1e-9 * qq * qq / ya);
    EXPECT_NEAR(mb.find("depth_M2")->as_number(), 0.5 * g * yb * yb + qq * qq / yb, 1e-9 * qq * qq / yb);
  }
  const double M1 = mb.find("depth_M1")->as_number(), M2 = mb.find("depth_M2")->as_number();
  EXPECT_NEAR(M1 - M2, mb.find("M")->as_number(), 1e-9 * M1);
  EXPECT_NEAR(mb.find("section1_depth_vs_flux")->as_number(), M1 / mb.find("flux_S1")->as_number() - 1.0, 1e-12);
  EXPECT_NEAR(mb.find("section2_depth_vs_flux")->as_number(), M2 / mb.find("flux_S2")->as_number() - 1.0, 1e-12);
  // The method-of-planes balance: P1 - P2 - F/rho, and the depth form set beside those fluxes.
  {
    const double P1 = mb.find("planes_S1")->as_number(), P2 = mb.find("planes_S2")->as_number();
    const double F = mb.find("F_over_rho")->as_number();
    EXPECT_NEAR(mb.find("planes_residual")->as_number(), P1 - P2 - F, 1e-9 * P1);
    EXPECT_NEAR(mb.find("section1_depth_vs_planes")->as_number(), M1 / P1 - 1.0, 1e-12);
    EXPECT_NEAR(mb.find("section2_depth_vs_planes")->as_number(), M2 / P2 - 1.0, 1e-12);
    EXPECT_NE(r.report_detail.find("momentum flux through the planes"), std::string::npos) << r.report_detail;
    // Batch standard errors: the run has them (7 samples over 10 batches: 7 batches), `analyse` has no batches.
    for (const char* k : {"flux_residual_stderr", "planes_residual_stderr"}) {
      const double e = mb.find(k)->is_null() ? std::nan("") : mb.find(k)->as_number();
      EXPECT_TRUE(std::isfinite(e) && e >= 0.0) << k << " = " << e;
      EXPECT_TRUE(mb2.find(k)->is_null() || std::isnan(mb2.find(k)->as_number())) << k;
    }
  }
  // The depth form with the clear-water depth y_V = sum V_i / w (the water's volume per bed area). Reference:
  // 0.03 s after a lattice start, every bin holds whole columns of particles of volume dx^2 (hydrostatic
  // density, mass rho dx^2) from the bed to the surface particle, so y_V equals the surface depth (the top
  // particle + dx/2) to the start's compression (p/(rho0 c0^2) < 1e-3) and the first steps' motion: 1 %.
  {
    const double yv1 = mb.find("volume_y1")->as_number(), yv2 = mb.find("volume_y2")->as_number();
    EXPECT_NEAR(yv1 / j.find("y1")->as_number(), 1.0, 0.01);
    EXPECT_NEAR(yv2 / j.find("y2")->as_number(), 1.0, 0.01);
    const double g = 9.81, qq = j.find("q")->as_number(), F = mb.find("F_over_rho")->as_number();
    const double Mv = 0.5 * g * (yv1 * yv1 - yv2 * yv2) + qq * qq * (1.0 / yv1 - 1.0 / yv2);
    EXPECT_NEAR(mb.find("volume_M")->as_number(), Mv, 1e-9 * std::abs(Mv) + 1e-12);
    EXPECT_NEAR(mb.find("volume_residual")->as_number(), Mv - F, 1e-9 * std::abs(Mv) + 1e-12);
    EXPECT_NE(r.report_detail.find("clear-water depth"), std::string::npos) << r.report_detail;
    for (const char* k : {"volume_y1", "volume_y2", "volume_M"})  // `froude analyse` reads the column back
      EXPECT_NEAR(mb2.find(k)->as_number(), mb.find(k)->as_number(), 1e-7 * std::abs(mb.find(k)->as_number())) << k;
  }
  // The flux's split at the sections (column momentum_flux_advective_mean): read back by `froude analyse`;
  // on the start's stream, uniform at the inlet's velocity, the Boussinesq beta1 is 1 to the first steps'
  // motion (1 %).
  {
    EXPECT_NEAR(mb.find("beta1")->as_number(), 1.0, 0.01);
    for (const char* k : {"beta1", "beta2", "beta_M", "pressure_over_hydrostatic1", "pressure_over_hydrostatic2"})
      EXPECT_NEAR(mb2.find(k)->as_number(), mb.find(k)->as_number(), 1e-6 * std::abs(mb.find(k)->as_number()) + 1e-9) << k;
    EXPECT_NE(r.report_detail.find("depth form with beta"), std::string::npos) << r.report_detail;
  }
  // The mass depth y_m = sum m_i / (rho0 w). Reference: the same whole columns, of mass rho dx^2 with rho
  // the hydrostatic density (at most p/c0^2 = 0.1 % above rho0 here): y_m equals the surface depth to 1 %,
  // and the two ratios are y / y_m.
  {
    const double ym1 = j.find("mass_y1")->as_number(), ym2 = j.find("mass_y2")->as_number();
    EXPECT_NEAR(ym1 / j.find("y1")->as_number(), 1.0, 0.01);
    EXPECT_NEAR(ym2 / j.find("y2")->as_number(), 1.0, 0.01);
    EXPECT_NEAR(j.find("surface_over_mass_y2")->as_number(), j.find("y2")->as_number() / ym2, 1e-12);
    EXPECT_NE(r.report_detail.find("mass depth"), std::string::npos) << r.report_detail;
    for (const char* k : {"mass_y1", "mass_y2"})  // `froude analyse` reads the column back
      EXPECT_NEAR(a.json.find(k)->as_number(), j.find(k)->as_number(), 1e-7 * j.find(k)->as_number()) << k;
  }
  // Steady means the window's outflow within 3 % of its inflow.
  const io::Json& mass = *j.find("mass_balance");
  EXPECT_EQ(mass.find("steady")->as_bool(), std::abs(mass.find("window_out_over_in")->as_number() - 1.0) <= 0.03);

  const Reanalysis b = reanalyse_run(o.out_dir, {"jump.y1_section=[0.3,0.8]"});
  const io::CsvTable t = io::read_csv(o.out_dir / "jump_profile.csv");
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < t.rows(); ++i)
    if (t.col("x")[i] >= 0.3 && t.col("x")[i] <= 0.8) {
      sum += t.col("depth_mean")[i];
      ++n;
    }
  ASSERT_GT(n, 10);
  const double y1 = sum / n, q = j.find("q")->as_number();
  EXPECT_NEAR(b.json.find("y1")->as_number(), y1, 1e-12);
  EXPECT_NEAR(b.json.find("F1")->as_number(), q / (y1 * std::sqrt(9.81 * y1)), 1e-9);
  EXPECT_NE(b.report.find("y1 over [0.300, 0.800] m"), std::string::npos) << b.report;

  EXPECT_THROW(reanalyse_run(o.out_dir, {"numerics.dx=0.01"}), CaseError);
  EXPECT_THROW(reanalyse_run(o.out_dir, {"jump.y1_section=[0.8]"}), CaseError);
  try {
    reanalyse_run(o.out_dir, {"time.end=1"});
    ADD_FAILURE() << "no error for time.end";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("time.end"), std::string::npos) << e.what();
  }
  std::filesystem::remove(o.out_dir / "wall_forces_mean.csv");
  try {
    reanalyse_run(o.out_dir, {});
    ADD_FAILURE() << "no error without wall_forces_mean.csv";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("wall_forces_mean.csv"), std::string::npos) << e.what();
  }
}

namespace {
const std::string kScheduledGate = R"(
[case]
name = "t"
[numerics]
dx = 0.02
[time]
end = 1.2
[flume]
length = 1.5
wall_height = 0.6
end = "open"
[flume.reservoir]
length = 1.0
depth = 0.4
[flume.sluice_gate]
x = 0.0
opening_times = [0.0, 0.3, 0.4]
openings = [0.0, 0.0, 0.1]
)";

int body_of(const Simulation& sim, const std::string& name) {
  const auto& b = sim.derived().bodies;
  return static_cast<int>(std::find(b.begin(), b.end(), name) - b.begin());
}
}  // namespace

TEST(Flume, GateOpensOnItsSchedule) {
  // A closed gate (opening 0 until 0.3 s) lifted at 1 m/s to 0.1 m by 0.4 s. Checks: (1) kinematics:
  // every gate particle is at its built height + the schedule's offset (to round-off of the summed
  // steps) and moves with the schedule's velocity; (2) a closed gate holds the reservoir: no fluid
  // below it or past it before it opens (mass conservation: nothing leaks); (3) once open, water
  // flows under it (Torricelli: the discharge is checked in the verification run of the case).
  const CaseSpec s = parse_case_string(kScheduledGate, {}, "test");
  Simulation sim = flume_simulation(s);
  const int gate = body_of(sim, "gate");
  ASSERT_LT(static_cast<std::size_t>(gate), sim.derived().bodies.size());
  ASSERT_EQ(sim.moving_bodies().size(), 1u);
  const auto& w0 = sim.engine().walls();
  std::vector<double> z0(w0.size());
  double zmin0 = 1e9;
  for (std::size_t k = 0; k < w0.size(); ++k) {
    z0[static_cast<std::size_t>(w0.id[k])] = w0.x[k][1];
    if (w0.body[k] == gate) zmin0 = std::min(zmin0, w0.x[k][1]);
  }
  EXPECT_LT(zmin0, 0.02);  // closed: the gate's lowest particles within a spacing of the bed
  auto check_gate = [&](double offset, double w) {
    const auto& wl = sim.engine().walls();
    int n = 0;
    for (std::size_t k = 0; k < wl.size(); ++k) {
      const double dz = wl.x[k][1] - z0[static_cast<std::size_t>(wl.id[k])];
      if (wl.body[k] == gate) {
        ++n;
        EXPECT_NEAR(dz, offset, 1e-9) << "t = " << sim.time();
        EXPECT_NEAR(wl.v[k][1], w, 1e-6) << "t = " << sim.time();
      } else {
        EXPECT_EQ(dz, 0.0);
      }
    }
    EXPECT_GT(n, 20);
  };
  auto past_gate = [&] {
    int n = 0;
    for (const auto& x : sim.engine().fluid().x) n += x[0] > 0.0 ? 1 : 0;
    return n;
  };
  auto scheduled = [&] { return std::clamp(sim.time() - 0.3, 0.0, 0.1); };  // the schedule's offset at t
  while (sim.time() + sim.dt() <= 0.3) sim.step();
  check_gate(0.0, 0.0);
  EXPECT_EQ(past_gate(), 0) << "fluid leaked under the closed gate";
  EXPECT_NEAR(sim.total_mass(), sim.initial_mass(), 1e-12 * sim.initial_mass());
  while (sim.time() < 0.35) sim.step();
  // While lifting: offset = (t - 0.3) * 1 m/s, velocity 1 m/s.
  check_gate(scheduled(), 1.0);
  while (sim.time() < 0.5) sim.step();
  check_gate(0.1, 0.0);
  EXPECT_GT(past_gate(), 20) << "no flow under the opened gate";
  // Free flow under the opened gate, 0.7-1.2 s: the discharge through x = 0.25 m against the
  // Torricelli / contraction estimate q = Cc a sqrt(2 g (H - Cc a)), Cc = 0.61 (validation-references
  // 1.7), H the reservoir's mean depth (its volume over its length). Measured: -15.6 % at a/dx = 5
  // (the fixed-gate case at a/dx = 10 gives -7 %, docs/validation.md): the dynamic boundary's
  // particles stand about dx/2 off the gate's edge and off the bed, so the effective opening is about
  // a - dx. The guard is 20 %; the deficit is reported in the validation document.
  double q_sum = 0.0, H_sum = 0.0;
  int n = 0;
  std::int64_t last = -1;
  while (sim.time() < 1.2 - 1e-9) {  // time.end = 1.2
    sim.step();
    if (sim.time() < 0.7 || sim.steps() - last < 20) continue;
    last = sim.steps();
    const auto& f = sim.engine().fluid();
    double vol = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (f.x[i][0] < 0.0) vol += f.mass[i] / f.rho[i];
    H_sum += vol / 1.0;
    q_sum += diagnostics::discharge(f.x, f.v, f.mass, f.rho, 0.25, 0.02);
    ++n;
  }
  ASSERT_GT(n, 10);
  const double H = H_sum / n, q = q_sum / n, cca = 0.61 * 0.1;
  const double q_ref = cca * std::sqrt(2.0 * 9.81 * (H - cca));
  std::printf("scheduled gate: H = %.4f m, q = %.4f m^2/s, Cc a sqrt(2 g (H - Cc a)) = %.4f (%+.1f %%)\n", H, q, q_ref,
              100.0 * (q / q_ref - 1.0));
  EXPECT_NEAR(q / q_ref, 1.0, 0.20);
}

TEST(Flume, ScheduleErrorsNameTheKey) {
  EXPECT_NE(expect_case_error(kScheduledGate, {"flume.sluice_gate.openings=[0.0, 0.1]"}).find("flume.sluice_gate.openings"),
            std::string::npos);
  EXPECT_NE(expect_case_error(kScheduledGate, {"flume.sluice_gate.opening_times=[0.0, 0.3, 0.3]"})
                .find("flume.sluice_gate.opening_times[2]"),
            std::string::npos);
  EXPECT_NE(expect_case_error(kScheduledGate, {"flume.sluice_gate.opening=0.1"}).find("flume.sluice_gate.opening"),
            std::string::npos);
  EXPECT_NE(expect_case_error(kScheduledGate, {"flume.sluice_gate.openings=[0.0, 0.0, 0.04]"}).find("under-resolved"),
            std::string::npos);
}

TEST(Flume, TailgateSlidesInABedSlot) {
  // cases/tailgate_control.toml: a tailgate at x = 1.4 m (0.06 m thick) with depth control. The bed is
  // cut where the plate passes, the plate reaches a support + dx below the bed at its highest
  // (wall_height 0.5 m, built at 0.08 m), and a controlled velocity moves it rigidly, stopped at
  // min_height (0).
  const CaseSpec s = parse_case_file(std::string(FROUDE_SOURCE_DIR) + "/cases/tailgate_control.toml", {});
  const CaseSpec back = parse_case_string(case_to_toml(s), {}, "echo");
  EXPECT_EQ(case_to_toml(back), case_to_toml(s));
  ASSERT_TRUE(back.flume->tailgate && back.flume->tailgate->hold_depth);
  EXPECT_EQ(*back.flume->tailgate->hold_depth, 0.2);
  Simulation sim = flume_simulation(s);
  const int tg = body_of(sim, "tailgate"), ch = body_of(sim, "channel");
  const auto& w = sim.engine().walls();
  const double support = 2.0 * 1.3 * 0.02;
  double zmin = 1e9, ztop = -1e9;
  for (std::size_t k = 0; k < w.size(); ++k) {
    if (w.body[k] == ch) {
      EXPECT_FALSE(w.x[k][0] > 1.4 && w.x[k][0] < 1.46) << "bed particle in the slot at " << w.x[k][0];
    }
    if (w.body[k] == tg) {
      zmin = std::min(zmin, w.x[k][1]);
      ztop = std::max(ztop, w.x[k][1]);
    }
  }
  EXPECT_LE(zmin, -(support + (0.5 - 0.08)) + 0.02);
  EXPECT_NEAR(ztop, 0.08, 0.02);
  ASSERT_EQ(sim.moving_bodies().size(), 1u);
  EXPECT_TRUE(sim.moving_bodies()[0].motion.controlled);
  EXPECT_THROW(sim.set_body_velocity("gate", 1.0), std::invalid_argument);
  sim.set_body_velocity("tailgate", -0.1);
  for (int i = 0; i < 20; ++i) sim.step();
  EXPECT_NEAR(sim.moving_bodies()[0].offset, -0.1 * sim.time(), 1e-12);
  double ztop2 = -1e9;
  for (std::size_t k = 0; k < w.size(); ++k)
    if (sim.engine().walls().body[k] == tg) ztop2 = std::max(ztop2, sim.engine().walls().x[k][1]);
  EXPECT_NEAR(ztop2 - ztop, -0.1 * sim.time(), 1e-9);
  sim.set_body_velocity("tailgate", -1e3);  // far past the range: stopped at min_height = 0
  sim.step();
  sim.step();
  EXPECT_NEAR(sim.moving_bodies()[0].offset, -0.08, 1e-12);
  EXPECT_NEAR(sim.moving_bodies()[0].velocity, 0.0, 1e-6);
}

// Below an inlet the basin water starts at q / initial_depth (mass-consistent with the inflow, as in
// Federico et al. 2012's conjugate start) and the supercritical strip at V1; the tailgate's toe mode
// accepts a depth gauge (its inner depth loop), which is refused without a control.
TEST(Flume, BasinBelowAnInletStartsMassConsistent) {
  const CaseSpec s = parse_case_file(std::string(FROUDE_SOURCE_DIR) + "/cases/tailgate_toe.toml", {});
  ASSERT_TRUE(s.flume && s.flume->inlet && s.flume->tailgate && s.flume->tailgate->hold_toe_at);
  const double q = s.flume->inlet->depth * s.flume->inlet->velocity, u_basin = q / s.flume->initial_depth;
  Simulation sim = flume_simulation(s);
  const auto& f = sim.engine().fluid();
  std::size_t n_sup = 0, n_sub = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f.x[i][0] > 0.05 && f.x[i][0] < 1.45) {
      EXPECT_NEAR(f.v[i][0], s.flume->inlet->velocity, 1e-12) << "x = " << f.x[i][0];
      ++n_sup;
    } else if (f.x[i][0] > 1.55 && f.x[i][0] < 6.9) {
      EXPECT_NEAR(f.v[i][0], u_basin, 1e-12) << "x = " << f.x[i][0];
      ++n_sub;
    }
  }
  EXPECT_GT(n_sup, 100u);
  EXPECT_GT(n_sub, 1000u);
  const std::string path = std::string(FROUDE_SOURCE_DIR) + "/cases/tailgate_toe.toml";
  EXPECT_NO_THROW(parse_case_file(path, {"flume.tailgate.depth_gauge_x=6.0"}));
  try {
    parse_case_file(path, {"flume.tailgate.depth_gauge_x=7.5"});
    ADD_FAILURE() << "a gauge past the tailgate was accepted";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("flume.tailgate.depth_gauge_x"), std::string::npos) << e.what();
  }
}

// The outlet bed's wall particles keep a hydrostatic density. The buffer's fluid leaves at its end, and
// the walls under it integrated that removal as a compression: in the quick-start flume the bed's
// particles at the outlet's end reached 1.5 rho0 (the instability check's bound) within 0.28 s, and
// 26 rho0 in longer runs. Reference: hydrostatics, rho = rho0 (1 + rho0 g d / B)^(1/7) < 1.001 rho0 for
// the d < 0.5 m of water over this bed; allowed 2 % for the weakly compressible flow's fluctuations.
TEST(Flume, OutletBedWallsKeepTheirDensity) {
  const CaseSpec s = parse_case_file(std::string(FROUDE_SOURCE_DIR) + "/cases/porous_jump_quick.toml",
                                     {"time.end=0.3", "time.output_interval=0.1", "time.average_from=0",
                                      "flume.porous.porosity=1.0", "flume.inlet.froude=3.0"});
  Simulation sim = flume_simulation(s);
  while (sim.time() < 0.3) sim.step();
  const auto& w = sim.engine().walls();
  double worst = 0.0, x_worst = 0.0;
  for (std::size_t k = 0; k < w.size(); ++k)
    if (w.x[k][0] > s.flume->length - 0.2 && std::abs(w.rho[k] / s.rho0 - 1.0) > worst) {  // the outlet's reach
      worst = std::abs(w.rho[k] / s.rho0 - 1.0);
      x_worst = w.x[k][0];
    }
  EXPECT_LT(worst, 0.02) << "wall particle at x = " << x_worst << " m";
}

// flume.inlet.gate: a wall over the inlet's buffer from the stream's surface up (a sluice gate's lip),
// its downstream face at x = 0. Reference: the geometry asked for, every particle of body "inlet_gate"
// over the buffer and above y1 (a dynamic wall's layers lie inside the box), and none without the key.
TEST(Flume, InletGateLipOverTheInflow) {
  const std::string path = std::string(FROUDE_SOURCE_DIR) + "/cases/porous_jump_quick.toml";
  auto gate_particles = [&](bool on) {
    const CaseSpec spec = parse_case_file(path, {std::string("flume.inlet.gate=") + (on ? "true" : "false")});
    Simulation sim = flume_simulation(spec);
    const auto& d = sim.derived();
    const FlumeScene scene = flume_scene(spec);
    const auto& w = sim.engine().walls();
    int n = 0;
    for (std::size_t k = 0; k < w.size(); ++k) {
      if (d.bodies[static_cast<std::size_t>(w.body[k])] != "inlet_gate") continue;
      ++n;
      EXPECT_LE(w.x[k][0], 0.0) << k;
      EXPECT_GE(w.x[k][0], scene.layout->in_x_lo - 1e-9) << k;
      EXPECT_GE(w.x[k][1], 0.1) << k;  // y1 = 0.1 m
    }
    return n;
  };
  EXPECT_GT(gate_particles(true), 0);
  EXPECT_EQ(gate_particles(false), 0);
}
