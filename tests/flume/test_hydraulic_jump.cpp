// Whole flume runs in the test suite (label "flume", developer build; each under 3 minutes on 2
// cores): the volume correction's tailwater, the verlet scheme's free jump against Belanger, the sluice
// gate's contraction and the tailgate's depth control. The long runs (the two-sweep free jump at
// y1/dx = 5, the obstacle's momentum balance, the tailgate's toe control) are tests/validation/, run by
// scripts/validate.sh. References:
// shared/docs/validation-references.md (Belanger 1.2, the contraction coefficient 1.7), mass conservation
// of the open boundaries, and the weir equation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "froude/flume/flume_scene.hpp"
#include "froude/flume/jump.hpp"
#include "froude/io/csv.hpp"
#include "froude/engine/run.hpp"
#include "../verification/verification_util.hpp"
#include "flume_util.hpp"

using namespace froude;
using test::num;
using test::obj;
using test::run;

// The free jump of cases/free_jump_inlet.toml with numerics.volume_correction = "summation"
// (filters/volume_correction.hpp), at dx = 1/30 m (y1/dx = 3), where the tailwater's volume error is
// largest without it: there the surface depth stands 12 % above the water's mass depth at y2
// (docs/validation.md). What the correction must do, with its references and tolerances:
//  - mass conservation as incompressible water: the mass depth y_m = sum m/(rho0 w) (the depth the
//    section's water has at the reference density; the start's hydrostatic compression is 0.2 % at
//    y2) equals the surface depth within 2 % at the y2 section (measured 0.987-0.995 in 12 runs, see
//    below; 12 % above it without the correction); at y1, 3 dx deep and near the toe, the surface
//    depth (the top particle + dx/2, a maximum over the bin) stands on the stream's ripples: within
//    5 % (measured +1.8 to +3.2 %);
//  - the basin's energy, against the conservation of specific energy E = y + q^2/(2 g y^2) outside the
//    jump (Chow 1959, section 3-1): along the frictionless, gradually varied subcritical tailwater E
//    stays the y2 section's, within 1 % at the outlet's gauge (measured +0.1 to +0.7 %); along the
//    supercritical approach it can only fall (the artificial viscosity dissipates), so the basin
//    loses at least what the jump does;
//  - mass: held = initial + in - out - lost to round-off;
//  - the correction's own account: it reached the tailwater (most of the fluid), leaving a small gap.
// Not asserted here: the jump against Belanger and its steadiness. At y1/dx = 3 the stream is 3
// particles deep and its toe can stick where the bed's dynamic particles keep a density bump of 2 %
// from the start (a ramp the stream leaves the bed on); which start does it changes with round-off.
// Over 12 runs of this case (both time schemes, jump_start 1.45 or 1.5, cfl 0.19 or 0.2,
// toe_response_time 0.75-1.5, double or mixed precision) y2/y1 lay -2.6 % to -10.7 % from Belanger
// and 2 of them were not steady by 24 s (outflow/inflow 1.035-1.077, the toe stuck 0.23-0.25 m upstream
// of its target); docs/validation.md. The jump's references are asserted at y1/dx = 5, in
// HydraulicJump.VerletFreeJumpAgainstBelanger below and in tests/validation.
TEST(HydraulicJump, VolumeCorrectionKeepsTheTailwaterCompact) {
  const CaseSpec spec = test::load_case("free_jump_inlet.toml", {"numerics.dx=0.0333333333333",
                                                                 "numerics.volume_correction=\"summation\"",
                                                                 "jump.stop_when_steady=true", "jump.steady_window=6"});
  const io::Json s = run(spec, "free_vc");
  const io::Json& j = obj(s, "jump");
  EXPECT_NEAR(num(j, {"surface_over_mass_y2"}), 1.0, 0.02);
  EXPECT_NEAR(num(j, {"surface_over_mass_y1"}), 1.0, 0.05);
  const io::Json& m = obj(j, "mass_balance");
  EXPECT_NEAR(num(m, {"identity_error"}), 0.0, 1e-9 * num(m, {"held"}));
  const double F1 = num(j, {"F1"});
  test::measured("VolumeCorrectedFreeJump", "y2/y1 / Belanger - 1 (not asserted at y1/dx = 3)",
                 num(j, {"y2_over_y1"}) / diagnostics::belanger_ratio(F1) - 1.0, "-0.107 to -0.026 over 12 runs");
  const double E2 = num(j, {"E2"}), Et = num(j, {"basin_E_tailwater"});
  test::measured("VolumeCorrectedFreeJump", "tailwater E at the outlet's gauge / E2 - 1", Et / E2 - 1.0, "0 +- 0.01");
  EXPECT_NEAR(Et / E2, 1.0, 0.01);
  EXPECT_LE(num(j, {"E1"}), num(j, {"basin_E_in"}));
  EXPECT_GE(num(j, {"basin_EL_over_E_in"}), num(j, {"EL_over_E1"}));
  const io::Json& vc = obj(s, "volume_correction");
  EXPECT_GT(num(vc, {"mean_corrected"}), 0.5 * num(s, {"fluid_particles"}));
  EXPECT_LT(std::abs(num(vc, {"mean_gap"})), 0.02);
}

// The one-sweep verlet scheme (integrators/integrators.hpp), the porous cases' default, on the free
// jump of cases/free_jump_inlet.toml at y1/dx = 5, against the references the two-sweep symplectic
// scheme meets there (HydraulicJump.FreeJumpInletAgainstBelanger, tests/validation: y2/y1 -1.4 % from
// Belanger), ending once steady (jump.stop_when_steady, the window [12 s, t] at least 6 s long).
// Measured: -2.5 % (stopped at 18.0 s), -2.7 % with cfl 0.19; run to 24 s: -1.6 %.
TEST(HydraulicJump, VerletFreeJumpAgainstBelanger) { test::free_jump_against_belanger("VerletFreeJumpAgainstBelanger", "verlet", true); }

// Sluice gate: the time-averaged depth just downstream of the gate reaches its minimum, the vena
// contracta, at y1 = Cc a with Cc = pi/(pi + 2) = 0.611 (Kirchhoff); tolerance 10 % (the issue's).
TEST(HydraulicJump, SluiceGateContraction) {
  const CaseSpec spec = test::load_case("sluice_gate_2d.toml");
  RunResult r;
  run(spec, "sluice", &r);
  const auto t = io::read_csv(r.out_dir / "jump_profile.csv");
  const double a = spec.flume->sluice_gate->opening;
  const double x_gate = 0.0;  // upstream face of the gate; the profile starts past its downstream face
  // The contraction: the smallest 5-bin running mean of the averaged depth within 6 a of the gate.
  double y_min = 1e300, x_min = 0.0;
  const auto& x = t.col("x");
  const auto& d = t.col("depth_mean");
  for (std::size_t i = 2; i + 2 < x.size(); ++i) {
    if (!(x[i] > x_gate && x[i] < x_gate + 6 * a)) continue;
    double sum = 0.0;
    int n = 0;
    for (std::size_t k = i - 2; k <= i + 2; ++k)
      if (std::isfinite(d[k])) {
        sum += d[k];
        ++n;
      }
    if (n == 5 && sum / n < y_min) {
      y_min = sum / n;
      x_min = x[i];
    }
  }
  const double Cc = M_PI / (M_PI + 2.0);
  std::printf("vena contracta: y1 = %.4f m at x = %.3f m; Cc a = %.4f m (%+.1f %%)\n", y_min, x_min, Cc * a,
              100.0 * (y_min / (Cc * a) - 1.0));
  EXPECT_NEAR(y_min / (Cc * a), 1.0, 0.10);
}

// Tailgate adjusted to hold a depth (cases/tailgate_control.toml): subcritical inflow q = 0.056 m^2/s,
// target 0.2 m at x = 1.0 m, averages over 8-16 s. References:
//  - the control objective: the held depth within 3 % of the target;
//  - the gate's crest height against the sharp-crested weir equation q = Cd (2/3) sqrt(2 g) H^(3/2)
//    with Rehbock's Cd = 0.611 + 0.08 H/P (P the crest height, H the head over it; e.g. Henderson 1966,
//    Open Channel Flow, section 6.6): the head H = y - P within 10 %;
//  - steady state: outflow / inflow over the window within 2 % of 1.
TEST(HydraulicJump, TailgateHoldsDepth) {
  const CaseSpec spec = test::load_case("tailgate_control.toml");
  const io::Json s = run(spec, "tailgate");
  const io::Json& j = obj(s, "jump");
  const double y = num(j, {"tailgate_gauge_depth_mean"}), P = num(j, {"tailgate_height_mean"});
  EXPECT_NEAR(y / 0.2, 1.0, 0.03);
  const double q = 0.2 * 0.28, g = 9.81;
  // Solve q = (0.611 + 0.08 H/P) (2/3) sqrt(2g) H^1.5 for H by fixed-point iteration (P from the run).
  double H = 0.1;
  for (int it = 0; it < 50; ++it) H = std::pow(q / ((0.611 + 0.08 * H / P) * (2.0 / 3.0) * std::sqrt(2.0 * g)), 2.0 / 3.0);
  const double H_run = y - P;
  std::printf("tailgate: depth %.4f m, crest %.4f m, head %.4f m; Rehbock head %.4f m (%+.1f %%)\n", y, P, H_run, H,
              100.0 * (H_run / H - 1.0));
  EXPECT_NEAR(H_run / H, 1.0, 0.10);
  EXPECT_NEAR(num(obj(j, "mass_balance"), {"window_out_over_in"}), 1.0, 0.02);
}

// The free jump with variable resolution (numerics.refinement: dx = 0.02 m for x < 4.5 m, 0.04 m in the
// tailwater beyond; the inlet, the jump and the y1 section in the window, the outlet outside it), its
// first 3 s, averaged over 1-3 s. References and tolerances:
//  - mass: held = initial + in - out - lost + created at the interface, to round-off; the interface
//    creates at most a particle of debt per coarse row (the exchange hands whole particles over:
//    engine/refinement/coupled_engine.cpp), so |interface| <= rows x the coarse particle's mass;
//  - the subcritical tailwater is gradually varied (dy/dx = S0 - Sf over 1 - F^2, about 0 on this
//    frictionless horizontal bed, F2 = 0.4): the time-averaged depth on either side of the interface
//    (the 0.2 m on each side) agrees within 5 % (a broken coarse-reach surface read 0.05-0.3 m there);
//  - the toe stays in the window and no water leaves but through the outlet.
// The long run against the uniform run is tests/validation (HydraulicJump.RefinedFreeJumpAgainstUniform).
TEST(HydraulicJump, RefinedFreeJumpKeepsItsBooks) {
  const CaseSpec spec = test::load_case("free_jump_inlet.toml", {"numerics.refinement.coarse_ratio=2",
                                                                 "numerics.refinement.x_max=4.5", "time.end=3.0",
                                                                 "time.average_from=1.0"});
  RunResult r;
  const io::Json s = run(spec, "refined_free", &r);
  const io::Json& j = obj(s, "jump");
  const io::Json& m = obj(j, "mass_balance");
  test::expect_refined_books(m, spec, 0.04);
  EXPECT_EQ(num(m, {"lost"}), 0.0);
  EXPECT_LT(num(j, {"x_toe"}), 4.5);
  const auto t = io::read_csv(r.out_dir / "jump_profile.csv");
  const auto& x = t.col("x");
  const auto& d = t.col("depth_mean");
  double up = 0.0, down = 0.0;
  int nu = 0, nd = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(d[i])) continue;
    if (x[i] > 4.3 && x[i] < 4.48) up += d[i], ++nu;
    if (x[i] > 4.52 && x[i] < 4.7) down += d[i], ++nd;
  }
  ASSERT_GT(nu, 0);
  ASSERT_GT(nd, 0);
  std::printf("depth either side of the interface: %.4f m / %.4f m (%+.1f %%)\n", up / nu, down / nd,
              100.0 * (down / nd / (up / nu) - 1.0));
  EXPECT_NEAR(down / nd / (up / nu), 1.0, 0.05);
}

// mDBC walls keep a supercritical stream on its bed under a roller's front
// (numerics.wall_density = "mdbc", engine/mdbc_walls.cpp). cases/porous_jump_resolved.toml (F1 = 3.5,
// y1/dx = 12) to t = 1 s, when the roller's front stands 0.5-0.9 m from the gate over the stream.
// References, per 0.1 m of bed from 0.1 m to 0.9 m (the stream and the roller's front, ahead of the
// array at 1.0 m):
//  - hydrostatics: the top bed layer's mean pressure at most 2.5 rho0 g (z_top + dx/2 - z_w), z_top the
//    highest fluid particle over the bin (a depth that spray can only raise). With the walls' own
//    continuity the floor rho >= rho0 ratchets it to 5.8 times that at 0.7-0.8 m (docs/models.md,
//    walls); measured with mDBC 0.75-2.0 times (the EoS turns 0.1 % of density noise into 1.2 kPa);
//  - contact: the lowest fluid particle within 0.6 dx of the bed surface, where the start's lattice puts
//    it at dx/2. With continuity walls the stream lifts off, 0.90 dx at 0.7-0.8 m; measured with mDBC
//    0.47-0.55 dx.
// The same test with numerics.wall_density = "continuity" fails on both counts.
TEST(HydraulicJump, MdbcBedKeepsTheStreamOnIt) {
  const CaseSpec spec = test::load_case("porous_jump_resolved.toml", {"numerics.wall_density=\"mdbc\""});
  Simulation sim = flume_simulation(spec);
  test::run_until(sim, 1.0);
  const double dx = spec.dx, rho_g = spec.rho0 * sim.derived().g;
  const auto& f = sim.engine().fluid();
  const auto& w = sim.engine().walls();
  double worst_p = 0.0, worst_gap = 0.0;
  for (int b = 0; b < 8; ++b) {
    const double lo = 0.1 + 0.1 * b, hi = lo + 0.1;
    double top = -1.0, low = 1e9, psum = 0.0, zw = 0.0;
    int nw = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (f.zone[i] == 0 && f.x[i][0] >= lo && f.x[i][0] < hi) {
        top = std::max(top, f.x[i][1]);
        low = std::min(low, f.x[i][1]);
      }
    for (std::size_t k = 0; k < w.size(); ++k)
      if (w.x[k][0] >= lo && w.x[k][0] < hi && std::abs(w.x[k][1] + 0.5 * dx) < 0.1 * dx) {
        psum += w.p[k];
        zw = w.x[k][1];
        ++nw;
      }
    ASSERT_GT(nw, 0);
    ASSERT_GT(top, 0.0);
    const double ratio = psum / nw / (rho_g * (top + 0.5 * dx - zw)), gap = low / dx;
    std::printf("bed %.1f-%.1f m: p / rho0 g depth = %.2f, lowest fluid %.2f dx above the bed\n", lo, hi, ratio, gap);
    worst_p = std::max(worst_p, ratio);
    worst_gap = std::max(worst_gap, gap);
  }
  EXPECT_LT(worst_p, 2.5);
  EXPECT_LT(worst_gap, 0.6);
}
