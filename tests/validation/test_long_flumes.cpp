// Long validation runs (label "validation": 2-45 minutes each on 2 cores, not in the test suite; run by
// scripts/validate.sh, which writes their numbers to docs/validation.md with the commit): the
// free jump at y1/dx = 5 against Belanger, the momentum balance of the seed's obstacle in a weir basin and the tailgate
// holding the toe. References: shared/docs/validation-references.md (Belanger 1.2, the momentum balance
// of a forced jump 1.8), mass conservation of the open boundaries.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "froude/flume/jump.hpp"
#include "froude/io/csv.hpp"
#include "froude/engine/run.hpp"
#include "froude/flume/flume_run.hpp"
#include "../verification/verification_util.hpp"
#include "../flume/flume_util.hpp"

using namespace froude;
using test::measured;
using test::num;
using test::obj;
using test::run;

// Free jump at F1 = 3.5 between an inlet and an outlet, y1/dx = 5 (cases/free_jump_inlet.toml). The
// outlet holds a fixed tailwater and the inlet's velocity is adjusted to hold the toe at x = 1.5 m
// (flume.inlet.hold_toe_at), so the jump stands still and V1 settles where the jump's own momentum
// balance holds; averages over 12-24 s, after the basin has drained to its steady state.
// References and tolerances:
//  - Belanger y2/y1 = (sqrt(1 + 8 F1^2) - 1)/2 with the F1 measured at the toe: within 5 % (the
//    issue's target; measured -1.6 %, docs/validation.md);
//  - E_L/E1 = (Y-1)^3/(4Y(1+F1^2/2)): within 5 points (the target; measured +0.9);
//  - Belanger with the sections' measured Boussinesq coefficients (momentum conservation with the run's
//    velocity profiles and hydrostatic pressure, Chow 1959, section 3-7; the tailwater's beta2 is 1.18):
//    within 5 % (measured +0.3 %; docs/validation.md);
//  - momentum conservation in flux form (validation-references 1.8 without its uniform-velocity and
//    hydrostatic assumptions): S1 - S2 = F/rho with S = sum V (p/rho + u^2) per unit width at the y1
//    and y2 sections and F the bed force between them, within 5 % of S1;
//  - momentum conservation of the discrete system: the method-of-planes flux (pair forces across the
//    section planes, through the bed's particles too, plus the advected momentum) P1 - P2 = F/rho within
//    1 % of S1 (exact for a steady window; the batch standard error is about 0.8 % of S1; measured -0.2 %);
//  - the water's volume: the clear-water depth sum V/w of the tailwater (y2 section) within 8 % of its
//    surface depth, of the supercritical stream (y1) within 3 % (an incompressible column has y_V = y).
//    Measured 0.945 and 0.984: downstream of the roller the particles stand wider apart than their
//    continuity densities say, an error first order in dx (y_V/y at y2 0.889, 0.927, 0.945 for
//    dx = 0.033, 0.025, 0.02; docs/validation.md); the bound guards against it growing;
//  - a jump that stands still: over the window the outflow equals the inflow within 3 % and the toe
//    drifts less than 0.05 m/s (a drift c shifts Belanger's ratio by about c / sqrt(g y1), 5 %);
//  - mass: held = initial + in - out - lost to round-off, and the discharge measured in the
//    supercritical stream (x = 0.5 m) equals the inlet's mean q = V1 y1 over the window within 1 %;
//  - F1 at the toe within 10 % of the case's 3.5 (the control moves V1, and the stream thickens
//    towards the toe).
TEST(HydraulicJump, FreeJumpInletAgainstBelanger) { test::free_jump_against_belanger("FreeJumpInletAgainstBelanger", "symplectic", false); }

// Forced jump on a solid block (the seed's Fig. 3 obstacle: y1 = 1 m, F1 = 5, the 0.79 x 1.58 m block
// at 13.88 m, dx = 0.2) in a 75 m basin held by a fixed weir (cases/obstacle_weir.toml): 120 s,
// averages over 80-120 s, once the basin is steady. The momentum balance between the y1 section and
// the uniform reach past the second jump (y2 section [57, 67] m) closes within 10 % of F/rho (the
// issue's target), F the streamwise force of the fluid on the block and the bed in between
// (validation-references 1.8), in three forms:
//  - the method of planes P1 - P2 = F/rho: the pair forces and the advected momentum through the
//    section planes, the discrete system's own momentum conservation (exact for a steady window);
//  - the particle-pressure flux S1 - S2 = F/rho, S = sum V (p/rho + u^2);
//  - the depth form with the measured Boussinesq coefficients, g(y1^2 - y2^2)/2 + q^2 (beta1/y1 -
//    beta2/y2) (Chow 1959, section 3-7; hydrostatic pressure on the surface depths).
// Measured at 33d8ccd: +0.9 %, +1.1 %, -3.3 %. The plain depth form (beta = 1) is printed: it misses
// (+20.5 %) because 40 m past the block the flow still carries its deflected jet (beta2 1.17).
// Steadiness first (the balance has no storage term): outflow/inflow over the window within 3 %.
// The outlet-basin version of this case (obstacle_habibzadeh2011.toml, 20 s) never steadies: over
// five runs its window's outflow/inflow lay 0.95-1.31 and the planes form -19 % to +13 % of F/rho
// (docs/validation.md), so it is no check of the balance.
TEST(HydraulicJump, ObstacleWeirMomentumBalance) {
  const CaseSpec spec = test::load_case("obstacle_weir.toml");
  const io::Json s = run(spec, "obstacle_weir");
  const io::Json& j = obj(s, "jump");
  const io::Json& m = obj(j, "mass_balance");
  EXPECT_NEAR(num(m, {"window_out_over_in"}), 1.0, 0.03) << "the window is not steady: the balance cannot close";
  EXPECT_NEAR(num(m, {"identity_error"}), 0.0, 1e-9 * num(m, {"held"}));
  const io::Json& mb = obj(j, "momentum_balance");
  const double F = num(mb, {"F_over_rho"});
  EXPECT_GT(F, 0.0) << "the block is pushed downstream";
  measured("ObstacleWeirMomentumBalance", "planes residual / (F/rho)", num(mb, {"planes_residual"}) / F, "within 0.10");
  measured("ObstacleWeirMomentumBalance", "flux residual / (F/rho)", num(mb, {"flux_residual"}) / F, "within 0.10");
  measured("ObstacleWeirMomentumBalance", "depth form with measured beta / (F/rho)", num(mb, {"beta_residual"}) / F,
           "within 0.10");
  measured("ObstacleWeirMomentumBalance", "outflow / inflow", num(m, {"window_out_over_in"}), "within 0.03 of 1");
  EXPECT_NEAR(num(mb, {"planes_residual"}) / F, 0.0, 0.10)
      << "P1 = " << num(mb, {"planes_S1"}) << ", P2 = " << num(mb, {"planes_S2"}) << " +- " << num(mb, {"planes_residual_stderr"});
  EXPECT_NEAR(num(mb, {"flux_residual"}) / F, 0.0, 0.10)
      << "S1 = " << num(mb, {"flux_S1"}) << ", S2 = " << num(mb, {"flux_S2"}) << ", F/rho = " << F;
  EXPECT_NEAR(num(mb, {"beta_residual"}) / F, 0.0, 0.10)
      << "beta1 = " << num(mb, {"beta1"}) << ", beta2 = " << num(mb, {"beta2"}) << ", M_beta = " << num(mb, {"beta_M"});
}

// Tailgate adjusted to hold the jump's toe (cases/tailgate_toe.toml): inlet y1 = 0.1 m at F1 = 3.5,
// target toe 1.5 m, the gate 5.5 m downstream, open end; averages over 24-40 s (the start pushes the
// toe upstream and the control brings it back by about 25 s). References and tolerances:
//  - the control objective: the mean toe within 0.15 m (1.5 y1) of the target, drifting less than
//    0.05 m/s (as the free jump: a drift c shifts Belanger's ratio by about c / sqrt(g y1));
//  - Belanger y2/y1 within 5 % (the target) and E_L/E1 within 5 points, from the summary's
//    automatic sections: the y1 section ends where the averaged profile leaves its upstream plateau
//    (3 % of the rise, here at 0.99 m), upstream of where the toe's excursions raise the mean depth
//    (0.114 m at 1.0 m, 0.131 m at 1.2 m; with the section ending 2 sigma_toe before the mean toe,
//    at 1.26 m, y1 was 0.116 m and y2/y1 +6.3 % off Belanger; docs/validation.md);
//  - that section measures the inlet's stream: y1 within 5 % of the inlet's 0.1 m (the stream
//    thickens a little by the bed's drag before the toe);
//  - steady state: outflow / inflow over the window within 3 % of 1; mass identity to round-off.
TEST(HydraulicJump, TailgateHoldsToe) {
  const CaseSpec spec = test::load_case("tailgate_toe.toml");
  RunResult r;
  const io::Json s = run(spec, "tailgate_toe", &r);
  const io::Json& j = obj(s, "jump");
  EXPECT_NEAR(num(j, {"x_toe"}), *spec.flume->tailgate->hold_toe_at, 0.15);
  EXPECT_LT(std::abs(num(j, {"toe_velocity"})), 0.05);
  const double F1 = num(j, {"F1"}), ratio = num(j, {"y2_over_y1"}), Y = diagnostics::belanger_ratio(F1);
  std::printf("tailgate toe: y1 %.4f m, F1 %.3f, y2/y1 %.3f, Belanger %.3f (%+.1f %%)\n", num(j, {"y1"}), F1, ratio, Y,
              100.0 * (ratio / Y - 1.0));
  measured("TailgateHoldsToe", "toe - target (m)", num(j, {"x_toe"}) - *spec.flume->tailgate->hold_toe_at, "within 0.15 m");
  measured("TailgateHoldsToe", "y2/y1 over Belanger - 1", ratio / Y - 1.0, "within 0.05");
  EXPECT_NEAR(num(j, {"y1"}) / spec.flume->inlet->depth, 1.0, 0.05);
  EXPECT_NEAR(ratio / Y - 1.0, 0.0, 0.05) << "y2/y1 = " << ratio << ", Belanger " << Y;
  EXPECT_NEAR(num(j, {"EL_over_E1"}), diagnostics::belanger_loss_ratio(F1), 0.05);
  const io::Json& m = obj(j, "mass_balance");
  EXPECT_NEAR(num(m, {"window_out_over_in"}), 1.0, 0.03);
  EXPECT_NEAR(num(m, {"identity_error"}), 0.0, 1e-9 * num(m, {"held"}));
}

// Variable resolution on the free jump of cases/free_jump_inlet.toml: the same case uniformly at
// dx = 0.02 m and with numerics.refinement (dx = 0.02 m for x < 4.5 m, coarse_ratio 2: 0.04 m in the
// tailwater beyond, where the outlet is), each to 24 s, averaged over 12-24 s, 2 threads.
// References and tolerances (the issue's, against the uniform fine run):
//  - y2/y1 within 1 % of the uniform run's;
//  - the refined jump against Belanger within 5 %, as the uniform one (FreeJumpInletAgainstBelanger);
//  - mass: held = initial + in - out - lost + created at the interface, to round-off, with |interface|
//    at most a particle of debt per coarse row; outflow/inflow over the window within 3 % (steady).
// Printed: both runs' V1 (the inflow the toe control settles at: the jump's own momentum balance),
// the toe, the wall time and the particle counts.
TEST(HydraulicJump, RefinedFreeJumpAgainstUniform) {
  const CaseSpec uni = test::load_case("free_jump_inlet.toml");
  const CaseSpec ref = test::load_case("free_jump_inlet.toml", {"numerics.refinement.coarse_ratio=2",
                                                                "numerics.refinement.x_max=4.5"});
  RunResult ru, rr;
  const io::Json su = run(uni, "free_uniform", &ru);
  const io::Json sr = run(ref, "free_refined", &rr);
  const io::Json& ju = obj(su, "jump");
  const io::Json& jr = obj(sr, "jump");
  const double Yu = num(ju, {"y2_over_y1"}), Yr = num(jr, {"y2_over_y1"});
  const double F1 = num(jr, {"F1"}), B = diagnostics::belanger_ratio(F1);
  measured("RefinedFreeJumpAgainstUniform", "y2/y1 refined / uniform - 1", Yr / Yu - 1.0, "within 0.01");
  measured("RefinedFreeJumpAgainstUniform", "y2/y1 refined over Belanger - 1", Yr / B - 1.0, "within 0.05");
  measured("RefinedFreeJumpAgainstUniform", "V1 refined / uniform - 1",
           num(jr, {"inlet_velocity_mean"}) / num(ju, {"inlet_velocity_mean"}) - 1.0, "printed");
  measured("RefinedFreeJumpAgainstUniform", "toe refined - uniform (m)", num(jr, {"x_toe"}) - num(ju, {"x_toe"}),
           "printed");
  measured("RefinedFreeJumpAgainstUniform", "wall time refined / uniform", num(sr, {"wall_seconds"}) / num(su, {"wall_seconds"}),
           "printed");
  measured("RefinedFreeJumpAgainstUniform", "fluid particles refined / uniform",
           num(sr, {"fluid_particles_initial"}) / num(su, {"fluid_particles_initial"}), "printed");
  EXPECT_NEAR(Yr / Yu, 1.0, 0.01) << "refined " << Yr << ", uniform " << Yu;
  EXPECT_NEAR(Yr / B - 1.0, 0.0, 0.05) << "y2/y1 = " << Yr << ", Belanger " << B;
  const io::Json& m = obj(jr, "mass_balance");
  test::expect_refined_books(m, ref, 0.04);
  EXPECT_NEAR(num(m, {"window_out_over_in"}), 1.0, 0.03);
}

// Variable resolution on a porous flume with a jump (cases/porous_jump_inlet.toml: the low porous array
// of porous_jump_resolved.toml, 1.25 y1 high, porosity 0.85, gaps 3.9 dx at y1/dx = 12, 1.8 m past the
// gate; the jump it holds stands in front of it, its toe held towards 1.25 m by the inlet's control,
// with about 0.8 m of supercritical stream upstream for the y1 section): uniform, and with the window
// x < 3.8 m at coarse_ratio 2 (the inlet, the toe, the array and its lee fine; the tailwater's last
// 1.7 m and the outlet coarse), each to 20 s, averaged over 10-20 s, 2 threads.
// References and tolerances (variable resolution's check on the porous flume, against the uniform run):
//  - each jump diagnostic of the refined run (the toe, y1, y2, y2/y1, E_L/E1) within the uniform run's
//    spread over its window (the standard deviation of the instantaneous values; summary.json *_spread);
//  - both runs complete (spray removed and booked, numerics.density_out);
//  - the jump stands in front of the array in both runs: the mean toe plus its spread upstream of the
//    array's face (the toe's distance from the control's target is printed: the control is
//    proportional, so a target the array does not let the toe reach leaves it offset by tau dV1);
//  - the y1 section in uniform supercritical flow in both runs: beta1 within 5 % of 1 (the velocity
//    profile's Boussinesq coefficient, 1 for a uniform stream: the free jump's y1 section reads
//    1.00-1.03, a section the toe's excursions reach 1.2-1.3);
//  - mass: the refined books to round-off, the interface's debt at most a particle per coarse row.
// Printed: both runs' inflow velocity (the control's answer to the array's drag) and wall times.
TEST(HydraulicJump, RefinedPorousJumpAgainstUniform) {
  const CaseSpec uni = test::load_case("porous_jump_inlet.toml");
  const CaseSpec ref = test::load_case("porous_jump_inlet.toml", {"numerics.refinement.coarse_ratio=2",
                                                                  "numerics.refinement.x_max=3.8"});
  const io::Json su = run(uni, "porous_uniform");
  const io::Json sr = run(ref, "porous_refined");
  const io::Json& ju = obj(su, "jump");
  const io::Json& jr = obj(sr, "jump");
  const double target = *uni.flume->inlet->hold_toe_at, face = uni.flume->porous->x;
  struct Diagnostic {
    const char* key;
    const char* spread;
    const char* what;
  };
  for (const Diagnostic d : {Diagnostic{"x_toe_instantaneous", "x_toe_spread", "toe refined - uniform (m)"},
                             Diagnostic{"y1", "y1_spread", "y1 refined - uniform (m)"},
                             Diagnostic{"y2", "y2_spread", "y2 refined - uniform (m)"},
                             Diagnostic{"y2_over_y1", "y2_over_y1_spread", "y2/y1 refined - uniform"},
                             Diagnostic{"EL_over_E1", "EL_over_E1_spread", "E_L/E1 refined - uniform"}}) {
    const double diff = num(jr, {d.key}) - num(ju, {d.key}), spread = num(ju, {d.spread});
    measured("RefinedPorousJumpAgainstUniform", d.what, diff, "within the uniform run's spread");
    measured("RefinedPorousJumpAgainstUniform", d.spread, spread, "the uniform run's");
    EXPECT_LE(std::abs(diff), spread) << d.key << ": refined " << num(jr, {d.key}) << ", uniform " << num(ju, {d.key});
  }
  for (const io::Json* j : {&ju, &jr}) {
    const double beta1 = num(obj(*j, "momentum_balance"), {"beta1"});
    const double toe = num(*j, {"x_toe_instantaneous"}), reach = toe + num(*j, {"x_toe_spread"});
    measured("RefinedPorousJumpAgainstUniform", "toe - target (m)", toe - target, "printed");
    measured("RefinedPorousJumpAgainstUniform", "toe + spread - array face (m)", reach - face, "below 0");
    measured("RefinedPorousJumpAgainstUniform", "beta1 at the y1 section", beta1, "within 0.05 of 1");
    EXPECT_LT(reach, face) << "the jump's toe reaches the array";
    EXPECT_NEAR(beta1, 1.0, 0.05) << "the y1 section is not in uniform supercritical flow";
  }
  measured("RefinedPorousJumpAgainstUniform", "V1 refined / uniform - 1",
           num(jr, {"inlet_velocity_mean"}) / num(ju, {"inlet_velocity_mean"}) - 1.0, "printed");
  measured("RefinedPorousJumpAgainstUniform", "wall time refined / uniform",
           num(sr, {"wall_seconds"}) / num(su, {"wall_seconds"}), "printed");
  test::expect_refined_books(obj(jr, "mass_balance"), ref, 2.0 * uni.dx);
}
