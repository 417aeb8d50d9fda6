// Hydraulic-jump diagnostics (flume/jump.hpp) on synthetic particle fields and profiles with analytic answers.
// References: shared/docs/validation-references.md section 1 (Belanger y2/y1 = (sqrt(1 + 8 F1^2) - 1)/2, the oracle
// table 1.5, E = y + q^2/(2 g y^2), momentum balance 1.8); Welford (1962) for the running statistics.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "froude/flume/jump.hpp"

using namespace froude;
using namespace froude::diagnostics;

namespace {

constexpr double kG = 9.81, kDx = 0.01, kRho = 1000.0;

struct Field {
  std::vector<Vec2> pos, vel;
};

// Square lattice of spacing kDx on a horizontal bed z = 0: columns at x = (i + 1/2) dx in [0, length); in each
// column the particles whose cells' centres (k + 1/2) dx lie below depth(x) (so the cell tops reach within dx/2
// of the depth); velocity (u(x, z), 0).
template <class Depth, class U>
Field lattice(double length, Depth depth, U u) {
  Field f;
  for (int i = 0; (i + 0.5) * kDx < length; ++i) {
    const double x = (i + 0.5) * kDx;
    for (int k = 0; (k + 0.5) * kDx < depth(x); ++k) {
      const double z = (k + 0.5) * kDx;
      f.pos.push_back({{x, z}});
      f.vel.push_back({{u(x, z), 0.0}});
    }
  }
  return f;
}

// The smooth step of the tests: d(x) = y1 + (y2 - y1)(1 + tanh((x - xc)/w))/2, y1 = 0.1, F1 = 3.5, y2 = Belanger.
constexpr double kY1 = 0.1, kF1 = 3.5, kXc = 1.5, kW = 0.05, kLength = 3.0;
const double kY2 = kY1 * 0.5 * (std::sqrt(1.0 + 8.0 * kF1 * kF1) - 1.0);
const double kQ = kF1 * std::sqrt(kG * kY1) * kY1;
double step_depth(double x) { return kY1 + 0.5 * (kY2 - kY1) * (1.0 + std::tanh((x - kXc) / kW)); }
Field step_field() {
  return lattice(kLength, step_depth, [](double x, double) { return kQ / step_depth(x); });
}
const SurfaceSpec kSpec{kDx, Bed{}, 2.5, 1.5};

}  // namespace

TEST(JumpDiagnostics, BelangerAgainstOracleTable) {
  // validation-references 1.5: F1 -> y2/y1, F2, dE/E1 (printed to 3 decimals; tolerance 1e-3).
  struct Row {
    double F1, Y, F2, loss;
  };
  for (const Row& r : {Row{2.0, 2.372, 0.547, 0.091}, Row{3.0, 3.772, 0.410, 0.257}, Row{4.5, 5.884, 0.315, 0.445},
                       Row{5.0, 6.589, 0.296, 0.491}, Row{9.0, 12.238, 0.210, 0.699}, Row{13.0, 17.892, 0.172, 0.788}}) {
    const double Y = belanger_ratio(r.F1);
    EXPECT_NEAR(Y, r.Y, 1e-3) << r.F1;
    EXPECT_NEAR(r.F1 / std::pow(Y, 1.5), r.F2, 1e-3) << r.F1;  // F2 = F1 / Y^{3/2} (1.2)
    EXPECT_NEAR(belanger_loss_ratio(r.F1), r.loss, 1e-3) << r.F1;
    // For conjugate depths the energy difference E1 - E2 equals the classical (y2 - y1)^3/(4 y1 y2) (1.2).
    const double y1 = 0.1, q = r.F1 * std::sqrt(kG * y1) * y1, y2 = Y * y1;
    EXPECT_NEAR(specific_energy(y1, q, kG) - specific_energy(y2, q, kG), head_loss(y1, y2), 1e-12);
    EXPECT_NEAR(head_loss(y1, y2) / specific_energy(y1, q, kG), r.loss, 1e-3);
  }
}

// A moving jump conserves mass and momentum in the ground frame, where the flow is unsteady: with c the
// toe's speed, (V1 - c) y1 = (V2 - c) y2 and g y1^2/2 + (V1 - c)^2 y1 = g y2^2/2 + (V2 - c)^2 y2. The
// depth from belanger_ratio_moving must satisfy both with V2 from the first (an independent check of
// the frame change); c = 0 is Belanger's.
TEST(JumpDiagnostics, MovingJumpConservesMassAndMomentum) {
  const double y1 = 0.1, V1 = 3.5 * std::sqrt(kG * y1);
  EXPECT_DOUBLE_EQ(belanger_ratio_moving(V1, y1, 0.0, kG), belanger_ratio(3.5));
  for (double c : {-0.5, 0.1, 0.3}) {
    const double y2 = belanger_ratio_moving(V1, y1, c, kG) * y1;
    const double V2 = c + (V1 - c) * y1 / y2;  // mass flux through the moving jump
    const double m1 = 0.5 * kG * y1 * y1 + (V1 - c) * (V1 - c) * y1;
    const double m2 = 0.5 * kG * y2 * y2 + (V2 - c) * (V2 - c) * y2;
    EXPECT_NEAR(m1 / m2, 1.0, 1e-12) << "c = " << c;
  }
  // A toe moving downstream needs less tailwater: y2 falls with c.
  EXPECT_LT(belanger_ratio_moving(V1, y1, 0.1, kG), belanger_ratio(3.5));
}

// Belanger with the Boussinesq coefficients (Chow 1959, section 3-7): the depth must conserve
// g y^2/2 + beta q^2/y between the sections; beta1 = beta2 = 1 is Belanger's ratio. Reference values: the
// largest root of Y^3 - (1 + 2 F1^2 beta1) Y + 2 F1^2 beta2 by Viete's trigonometric formula (Python, not
// this code's Newton iteration): 4.430680767667199 for F1 = 3.5, beta1 = 1.02, beta2 = 1.15. A profile
// so peaked downstream that no subcritical conjugate exists gives NaN (F1 = 1.2, beta2 = 1.3: the
// cubic's local minimum is above zero).
TEST(JumpDiagnostics, BelangerWithBetaConservesMomentum) {
  for (double F1 : {1.5, 3.5, 7.0}) EXPECT_NEAR(belanger_ratio_beta(F1, 1.0, 1.0), belanger_ratio(F1), 1e-12 * F1);
  const double F1 = 3.5, b1 = 1.02, b2 = 1.15, Y = belanger_ratio_beta(F1, b1, b2);
  EXPECT_NEAR(Y, 4.430680767667199, 1e-12);
  const double y1 = 0.1, q = F1 * std::sqrt(kG * y1) * y1, y2 = Y * y1;
  EXPECT_NEAR((0.5 * kG * y1 * y1 + b1 * q * q / y1) / (0.5 * kG * y2 * y2 + b2 * q * q / y2), 1.0, 1e-12);
  EXPECT_LT(Y, belanger_ratio(F1));  // a peaked tailwater profile carries more momentum: less depth needed
  EXPECT_TRUE(std::isnan(belanger_ratio_beta(1.2, 1.0, 1.3)));
  EXPECT_TRUE(std::isnan(belanger_ratio_beta(0.0, 1.0, 1.0)));
}

// The crest the tailgate's setting uses: over it, q passes at the critical depth, i.e. at the least
// specific energy. Checked independently: the specific energy left over the crest, E(y) - P, has to be
// the minimum over depths of z + q^2/(2 g z^2) (searched on a fine grid, not the closed form), and the
// minimising depth must be where the Froude number is 1. Hand value: q = 0.347 m^2/s, y = 0.43 m:
// E = 0.4633 m, y_c = 0.2307 m, P = 0.1172 m. No flow: the crest at the water line.
TEST(JumpDiagnostics, WeirCrestPassesTheDischargeAtCriticalDepth) {
  for (double q : {0.056, 0.347, 2.0}) {
    const double y = 3.0 * std::cbrt(q * q / kG);  // a subcritical approach
    const double P = weir_crest_for_depth(y, q, kG);
    double emin = 1e30, zmin = 0.0;
    for (int k = 1; k < 200000; ++k) {
      const double z = y * k / 200000.0, e = z + q * q / (2.0 * kG * z * z);
      if (e < emin) emin = e, zmin = z;
    }
    EXPECT_NEAR(specific_energy(y, q, kG) - P, emin, 1e-9 * y) << "q = " << q;
    EXPECT_NEAR(q / (zmin * std::sqrt(kG * zmin)), 1.0, 1e-4) << "q = " << q;
  }
  EXPECT_NEAR(weir_crest_for_depth(0.43, 0.347, 9.81), 0.1172, 0.0002);
  EXPECT_EQ(weir_crest_for_depth(0.3, 0.0, kG), 0.3);
}

TEST(JumpDiagnostics, LinearTrendIsTheLeastSquaresSlope) {
  LinearTrend lt;
  EXPECT_TRUE(std::isnan(lt.slope()));
  // Points on x = 2 + 0.1 t (times far from 0, as in a run's window): the slope exactly.
  for (int k = 0; k < 100; ++k) {
    const double t = 5.0 + 0.05 * k;
    lt.add(t, 2.0 + 0.1 * t);
  }
  lt.add(7.0, std::nan(""));  // skipped
  EXPECT_EQ(lt.count(), 100u);
  EXPECT_NEAR(lt.slope(), 0.1, 1e-12);
}

TEST(JumpDiagnostics, MomentumBalanceOfConjugateDepthsIsZero) {
  // 1.8: for Belanger-conjugate depths on a free jump, g(y1^2 - y2^2)/2 + q^2(1/y1 - 1/y2) = 0.
  for (double F1 : {1.5, 3.5, 8.0, 13.0}) {
    const double y1 = 0.07, q = F1 * std::sqrt(kG * y1) * y1, y2 = belanger_ratio(F1) * y1;
    EXPECT_LE(std::abs(momentum_defect(y1, y2, q, kG)), 1e-9 * momentum_function(y1, q, kG)) << F1;
  }
  // Through analyse_jump on a two-level profile, with explicit sections: free jump, then an obstacle force.
  const double F1 = 4.0, y1 = 0.1, q = F1 * std::sqrt(kG * y1) * y1, y2c = belanger_ratio(F1) * y1;
  std::vector<double> x, d;
  for (int i = 0; i < 200; ++i) {
    x.push_back((i + 0.5) * kDx);
    d.push_back(x.back() < 1.0 ? y1 : y2c);
  }
  JumpOptions o;
  o.y1_section = Range{0.1, 0.5};
  o.y2_section = Range{1.5, 1.9};
  JumpAnalysis r = analyse_jump(x, d, q, o);
  ASSERT_TRUE(r.depths_found) << r.message;
  EXPECT_LE(std::abs(r.M), 1e-9 * momentum_function(y1, q, kG));
  EXPECT_LE(std::abs(r.momentum_residual_rel), 1e-9);
  EXPECT_NEAR(r.belanger_deviation, 0.0, 1e-12);
  // A lower tailwater (0.8 y2c): the momentum defect is taken by an obstacle; closure 0 at F = rho M and
  // (M - 0.9 M)/M = 0.1 at F = 0.9 rho M (closure normalised by max(|M|, |F/rho|)).
  for (double& v : d) v = v > y1 ? 0.8 * y2c : v;
  const double M = momentum_defect(y1, 0.8 * y2c, q, kG);
  ASSERT_GT(M, 0.0);
  o.rho = kRho;
  o.obstacle_force = kRho * M;
  r = analyse_jump(x, d, q, o);
  EXPECT_NEAR(r.M, M, 1e-12);
  EXPECT_NEAR(r.momentum_closure, 0.0, 1e-9);
  o.obstacle_force = 0.9 * kRho * M;
  EXPECT_NEAR(analyse_jump(x, d, q, o).momentum_closure, 0.1, 1e-9);
}

TEST(JumpDiagnostics, SurfaceProfileRecoversLatticeDepth) {
  // Reference: the tanh step d(x) sampled by a lattice; per bin (one column), |depth - d(x)| <= dx/2, and the
  // surface velocity = q/d(x) (the column's uniform u).
  const Field f = step_field();
  const SurfaceProfile p = surface_profile(f.pos, f.vel, Bins::cover(0.0, kLength, kDx), kSpec);
  ASSERT_EQ(p.x.size(), 300u);
  for (std::size_t b = 0; b < p.x.size(); ++b) {
    EXPECT_LE(std::abs(p.depth[b] - step_depth(p.x[b])), 0.5 * kDx + 1e-12) << p.x[b];
    EXPECT_DOUBLE_EQ(p.eta[b], p.depth[b]);  // bed z = 0
    EXPECT_NEAR(p.u_s[b], kQ / step_depth(p.x[b]), 1e-12) << p.x[b];
  }
  // Gauge at x = 2.5 (bin [x - dx, x + dx), two columns): depth of the tail within dx/2.
  const SurfacePoint g = depth_gauge(f.pos, f.vel, 2.5, kSpec);
  EXPECT_NEAR(g.depth, kY2, 0.5 * kDx);
  EXPECT_EQ(g.count, 90);  // 2 columns x 45 particles ((k + 1/2) dx < 0.4475)
  // An empty bin (beyond the fluid) is NaN.
  const SurfaceProfile e = surface_profile(f.pos, f.vel, Bins::cover(kLength, kLength + 0.1, kDx), kSpec);
  EXPECT_TRUE(std::isnan(e.depth[0]) && std::isnan(e.u_s[0]) && e.count[0] == 0);
}

TEST(JumpDiagnostics, SprayDoesNotSetTheSurface) {
  // Reference: the profile of the clean field. Spray 1 m above a bin, and a droplet 3 dx above the top particle
  // (gap > 2.5 dx), change nothing; a particle 2 dx above (gap <= 2.5 dx) joins the column; masked-out
  // particles are ignored.
  Field f = step_field();
  const Bins bins = Bins::cover(0.0, kLength, kDx);
  const SurfaceProfile clean = surface_profile(f.pos, f.vel, bins, kSpec);
  const std::size_t n0 = f.pos.size();
  f.pos.push_back({{0.505, 1.0}});
  f.vel.push_back({{-5.0, 3.0}});
  f.pos.push_back({{0.705, 0.095 + 3.0 * kDx}});
  f.vel.push_back({{-5.0, 0.0}});
  const SurfaceProfile spray = surface_profile(f.pos, f.vel, bins, kSpec);
  for (std::size_t b = 0; b < bins.n; ++b) {
    EXPECT_EQ(spray.depth[b], clean.depth[b]) << b;
    EXPECT_EQ(spray.u_s[b], clean.u_s[b]) << b;
  }
  f.pos.push_back({{1.005, 0.095 + 2.0 * kDx}});
  f.vel.push_back({{0.0, 0.0}});
  std::vector<char> keep(f.pos.size(), 1);
  const std::size_t b_attached = *bins.index(1.005);
  EXPECT_NEAR(surface_profile(f.pos, f.vel, bins, kSpec).depth[b_attached], 0.1 + 2.0 * kDx, 1e-12);
  keep[n0 + 2] = 0;
  EXPECT_EQ(surface_profile(f.pos, f.vel, bins, kSpec, keep).depth[b_attached], clean.depth[b_attached]);
}

TEST(JumpDiagnostics, AnalysisOfTanhJump) {
  // Reference: d(x) = tanh step (y1 = 0.1, y2 = Belanger(3.5) y1 = 0.4475, xc = 1.5, w = 0.05) on the lattice.
  // Toe at the 10 % rise: tanh((x - xc)/w) = -0.8 -> x = xc - w atanh(0.8); jump end at the 95 % rise:
  // x = xc + w atanh(0.9). y1, y2 within 1 %; F1 = V1/sqrt(g y1) = 3.5; dE/E1 against Belanger's closed form.
  const Field f = step_field();
  const SurfaceProfile p = surface_profile(f.pos, f.vel, Bins::cover(0.0, kLength, kDx), kSpec);
  const JumpAnalysis r = analyse_jump(p.x, p.depth, kQ, JumpOptions{}, p.u_s);
  ASSERT_TRUE(r.toe_found && r.depths_found && r.end_found) << r.message;
  EXPECT_NEAR(r.x_toe, kXc - kW * std::atanh(0.8), 2.0 * kDx);
  EXPECT_NEAR(r.x_end, kXc + kW * std::atanh(0.9), 2.0 * kDx);
  EXPECT_NEAR(r.Lj, r.x_end - r.x_toe, 1e-12);
  EXPECT_NEAR(r.y1, kY1, 0.01 * kY1);
  EXPECT_NEAR(r.y2, kY2, 0.01 * kY2);
  EXPECT_NEAR(r.F1, kF1, 0.01 * kF1);
  EXPECT_NEAR(r.V1, kQ / r.y1, 1e-12);
  EXPECT_NEAR(r.F2, kQ / r.y2 / std::sqrt(kG * r.y2), 1e-12);
  EXPECT_NEAR(r.Y_B, belanger_ratio(r.F1), 1e-12);
  EXPECT_NEAR(r.belanger_deviation, 0.0, 0.01);
  EXPECT_NEAR(r.EL_over_E1, belanger_loss_ratio(kF1), 0.02 * belanger_loss_ratio(kF1));
  EXPECT_NEAR(r.EL, r.E1 - r.E2, 1e-15);
  EXPECT_NEAR(r.head_loss_classical, head_loss(r.y1, r.y2), 1e-15);
  EXPECT_NEAR(r.momentum_residual_rel, 0.0, 0.01);  // nearly conjugate depths: small momentum defect
  // u_s = q/d > 0 everywhere: no roller, and the message says so.
  EXPECT_FALSE(r.roller_found);
  EXPECT_TRUE(std::isnan(r.Lr));
  EXPECT_NE(r.message.find("reverse flow"), std::string::npos);
}

TEST(JumpDiagnostics, RollerLengthFromSurfaceReverseFlow) {
  // Reference: u_s(x) = x - 3.2 downstream of the toe region (reverse flow up to x = 3.2, its linear zero) and
  // a patch of reverse flow far downstream (x > 5.4, beyond x_end + Lj/2) that must be ignored.
  std::vector<double> x, d, us;
  for (int i = 0; i < 600; ++i) {
    x.push_back((i + 0.5) * kDx);
    d.push_back(kY1 + 0.5 * (kY2 - kY1) * (1.0 + std::tanh((x.back() - 3.0) / 0.3)));
    us.push_back(x.back() < 2.5 ? 2.0 : x.back() > 5.4 ? -0.2 : x.back() - 3.2);
  }
  const JumpAnalysis r = analyse_jump(x, d, kQ, JumpOptions{}, us);
  ASSERT_TRUE(r.toe_found && r.end_found && r.roller_found) << r.message;
  EXPECT_NEAR(r.x_toe, 3.0 - 0.3 * std::atanh(0.8), 2.0 * kDx);
  EXPECT_NEAR(r.x_roller_end, 3.2, 1e-9);
  EXPECT_NEAR(r.Lr, 3.2 - r.x_toe, 1e-9);
  EXPECT_TRUE(r.message.empty()) << r.message;
  // Without u_s: no roller length.
  const JumpAnalysis r2 = analyse_jump(x, d, kQ);
  EXPECT_FALSE(r2.roller_found);
  EXPECT_TRUE(std::isnan(r2.Lr));
}

TEST(JumpDiagnostics, ExplicitSectionsOverrideAutomaticOnes) {
  // Reference: the tanh step with 0.08 upstream of x = 0.5 and a 0.40 tail beyond x = 2.8. Automatic windows
  // average 0.1 (upstream of the toe) and ~0.4475 (after the jump end); the sections [0.05, 0.3] and
  // [2.85, 2.95] give exactly 0.08 and 0.40.
  std::vector<double> x, d;
  for (int i = 0; i < 300; ++i) {
    x.push_back((i + 0.5) * kDx);
    d.push_back(x.back() < 0.5 ? 0.08 : x.back() > 2.8 ? 0.40 : step_depth(x.back()));
  }
  const JumpAnalysis a = analyse_jump(x, d, kQ);
  ASSERT_TRUE(a.depths_found) << a.message;
  EXPECT_NEAR(a.y1, kY1, 0.01 * kY1);
  EXPECT_NEAR(a.y2, kY2, 0.02 * kY2);  // the window after the jump end reaches a few bins into the 0.40 tail
  JumpOptions o;
  o.y1_section = Range{0.05, 0.3};
  o.y2_section = Range{2.85, 2.95};
  const JumpAnalysis e = analyse_jump(x, d, kQ, o);
  ASSERT_TRUE(e.toe_found && e.depths_found) << e.message;
  EXPECT_DOUBLE_EQ(e.y1, 0.08);
  EXPECT_DOUBLE_EQ(e.y2, 0.40);
  EXPECT_EQ(e.y1_section.lo, 0.05);
  EXPECT_EQ(e.y2_section.hi, 2.95);
  EXPECT_NEAR(e.F1, kQ / 0.08 / std::sqrt(kG * 0.08), 1e-12);
  EXPECT_NEAR(e.x_toe, a.x_toe, 3.0 * kDx);  // the toe is still the tanh rise
}

TEST(JumpDiagnostics, Y1SectionEndsWhereTheAveragedProfileLeavesItsPlateau) {
  // Reference: the time-averaged profile of a wandering toe (the tailgate toe run, docs/validation.md): a stream of exactly
  // y1 = 0.1 up to x = 0.8, then a linear rise of 0.03 per 0.5 m (the toe's excursions) into the tanh step at
  // xc = 1.5. The toe (10 % of the rise) is on the step; the old section [toe - 6 y1, toe - y1] reached into
  // the ramp (its mean is > 5 % above 0.1). The plateau's end is where the ramp crosses the 3 %-of-the-rise
  // level, x_p = 0.8 + (level - y1)/0.06; the section must end there and span 5 y1 = 0.5 m, so its mean is
  // y1 + 0.06 (x_p - 0.8)^2 / (2 * 0.5) (the ramp's part), within a bin's worth. With plateau_rise = 0 the old
  // section comes back.
  auto depth = [](double x) {
    const double ramp = x > 0.8 ? 0.06 * (x - 0.8) : 0.0;
    return std::max(kY1 + ramp, step_depth(x));
  };
  std::vector<double> x, d;
  for (int i = 0; i < 300; ++i) {
    x.push_back((i + 0.5) * kDx);
    d.push_back(depth(x.back()));
  }
  const JumpAnalysis a = analyse_jump(x, d, kQ);
  ASSERT_TRUE(a.toe_found && a.depths_found) << a.message;
  const double level = a.y1_ref + 0.03 * (a.y2_ref - a.y1_ref);
  const double x_plateau_end = 0.8 + (level - kY1) / 0.06;
  EXPECT_NEAR(a.y1_ref, kY1, 1e-12);  // median of the first fifth: the plateau
  EXPECT_NEAR(a.y1_section.hi, x_plateau_end, kDx);
  EXPECT_LT(a.y1_section.hi, a.x_toe - a.y1_ref);
  EXPECT_NEAR(a.y1_section.hi - a.y1_section.lo, 5.0 * a.y1_ref, kDx);
  EXPECT_NEAR(a.y1, kY1 + 0.06 * std::pow(x_plateau_end - 0.8, 2) / (2.0 * 0.5), 1e-4);
  EXPECT_LT(a.y1, 0.5 * (kY1 + level));  // the ramp adds less than half the plateau level's excess
  JumpOptions o;
  o.plateau_rise = 0.0;
  const JumpAnalysis b = analyse_jump(x, d, kQ, o);
  EXPECT_NEAR(b.y1_section.hi, b.x_toe - b.y1_ref, 1e-12);
  EXPECT_GT(b.y1, 1.05 * kY1);  // the ramp inside the old section
}

TEST(JumpDiagnostics, NoJumpInRange) {
  // Reference: a uniform stream has no rise: toe not found, the message says why, nothing derived.
  std::vector<double> x, d(100, 0.1);
  for (int i = 0; i < 100; ++i) x.push_back((i + 0.5) * kDx);
  const JumpAnalysis r = analyse_jump(x, d, 0.2);
  EXPECT_FALSE(r.toe_found);
  EXPECT_FALSE(r.depths_found);
  EXPECT_TRUE(std::isnan(r.F1));
  EXPECT_NE(r.message.find("no jump"), std::string::npos) << r.message;
}

TEST(JumpDiagnostics, DischargeOfUniformStream) {
  // Reference: q = U d = 2 * 0.1 = 0.2 m^2/s for a uniform stream, m = rho dx^2, at stations on, between and off
  // the lattice columns, slab widths 2 dx (default) and 3 dx; tolerance 1 %.
  const Field f = lattice(1.0, [](double) { return 0.1; }, [](double, double) { return 2.0; });
  const std::vector<double> m(f.pos.size(), kRho * kDx * kDx), rho(f.pos.size(), kRho);
  for (double xs : {0.5, 0.505, 0.5033, 0.2071})
    for (std::optional<double> slab : {std::optional<double>{}, std::optional<double>{3.0 * kDx}})
      EXPECT_NEAR(discharge(f.pos, f.vel, m, rho, xs, kDx, slab), 0.2, 0.002) << xs;
  // A mask that drops every particle gives 0.
  const std::vector<char> none(f.pos.size(), 0);
  EXPECT_EQ(discharge(f.pos, f.vel, m, rho, 0.5, kDx, {}, none), 0.0);
}

TEST(JumpDiagnostics, VelocityProfileOfLinearShear) {
  // Reference: u = a z with a = 3 /s, w = 0, depth 0.1; bins dz = 0.02 each hold two rows at (2k + 1/2) dx and
  // (2k + 3/2) dx, so the bin mean is a (k + 1/2) dz; station x = 0.5 takes the columns 0.495 and 0.505 (2 x 2).
  const double a = 3.0;
  const Field f = lattice(1.0, [](double) { return 0.1; }, [a](double, double z) { return a * z; });
  VelocityProfileSpec s;
  s.x_s = 0.5;
  s.dz = 0.02;
  s.dx = kDx;
  const VelocityProfile v = velocity_profile(f.pos, f.vel, s);
  ASSERT_EQ(v.z.size(), 5u);
  for (std::size_t k = 0; k < v.z.size(); ++k) {
    EXPECT_NEAR(v.z[k], (static_cast<double>(k) + 0.5) * 0.02, 1e-12);
    EXPECT_NEAR(v.u[k], a * v.z[k], 1e-12);
    EXPECT_EQ(v.w[k], 0.0);
    EXPECT_EQ(v.count[k], 4);
  }
  // Fixed height 0.14 (7 bins, the top two empty) for time averaging; two samples average to the same profile.
  s.height = 0.14;
  const VelocityProfile vh = velocity_profile(f.pos, f.vel, s);
  ASSERT_EQ(vh.u.size(), 7u);
  EXPECT_TRUE(std::isnan(vh.u[5]) && std::isnan(vh.u[6]));
  ProfileAverager avg;
  avg.add(vh.u);
  avg.add(vh.u);
  EXPECT_NEAR(avg.mean()[2], a * 0.05, 1e-12);
  EXPECT_EQ(avg.count()[6], 0u);
}

TEST(JumpDiagnostics, TimeAveragerIgnoresNaN) {
  // Hand-computed: bin 0 {1, 3, 5}: mean 3, population std sqrt(8/3); bin 1 {2}: mean 2, std 0; bin 2 {3};
  // bin 3 never finite: NaN, count 0. Scalars {2, 4, 4, 4, 5, 5, 7, 9} (+ a NaN): mean 5, std 2.
  const double nan = kNaN;
  ProfileAverager p;
  p.add(std::vector<double>{1.0, nan, 3.0, nan});
  p.add(std::vector<double>{3.0, nan, nan, nan});
  p.add(std::vector<double>{5.0, 2.0, nan, nan});
  EXPECT_EQ(p.samples(), 3u);
  EXPECT_EQ(p.count(), (std::vector<std::size_t>{3, 1, 1, 0}));
  const std::vector<double> m = p.mean(), sd = p.stddev();
  EXPECT_DOUBLE_EQ(m[0], 3.0);
  EXPECT_NEAR(sd[0], std::sqrt(8.0 / 3.0), 1e-14);
  EXPECT_DOUBLE_EQ(m[1], 2.0);
  EXPECT_EQ(sd[1], 0.0);
  EXPECT_DOUBLE_EQ(m[2], 3.0);
  EXPECT_TRUE(std::isnan(m[3]) && std::isnan(sd[3]));
  EXPECT_THROW(p.add(std::vector<double>{1.0}), std::invalid_argument);
  RunningStats s;
  for (double v : {2.0, 4.0, 4.0, 4.0, nan, 5.0, 5.0, 7.0, 9.0}) s.add(v);
  EXPECT_EQ(s.count(), 8u);
  EXPECT_DOUBLE_EQ(s.mean(), 5.0);
  EXPECT_NEAR(s.stddev(), 2.0, 1e-14);
}

TEST(JumpDiagnostics, BedShearBinning) {
  // Reference: 100 wall particles at (i + 1/2) dx with f_t = 0.02 N/m; bins of 0.05 m hold 5: tau = 0.1/0.05 = 2 Pa;
  // bins past x = 1 hold none: NaN.
  std::vector<WallForceRow> rows;
  for (int i = 0; i < 100; ++i) rows.push_back({(i + 0.5) * kDx, 0.02});
  const std::vector<double> tau = bed_shear_profile(rows, Bins::cover(0.0, 1.2, 0.05));
  ASSERT_EQ(tau.size(), 24u);
  for (std::size_t b = 0; b < 20; ++b) EXPECT_NEAR(tau[b], 2.0, 1e-12) << b;
  for (std::size_t b = 20; b < 24; ++b) EXPECT_TRUE(std::isnan(tau[b])) << b;
}

TEST(JumpDiagnostics, NearBedStressOfTheFirstLayer) {
  // A sloping bed z = 0.1 x and a log-law-like shear flow u = u* / kappa ln(z / z0): an SPS stress
  // tau = rho (C_s dl)^2 (du/dz)^2 falling with height. Particles on a lattice of spacing dx above the
  // bed; the mean over the band [0, dx) is the first layer's value alone (centre dx/2), the other layers
  // (1.5 dx and up) are left out; bins past the water hold none (NaN).
  const Bed bed{0.0, 0.1};
  const double rho = 1000.0, cs_dl2 = 1e-6, ustar_k = 0.1;
  auto tau = [&](double above) { return rho * cs_dl2 * (ustar_k / above) * (ustar_k / above); };
  std::vector<NearBedRow> rows;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 10; ++j) {
      const double x = (i + 0.5) * kDx, above = (j + 0.5) * kDx;
      rows.push_back({x, bed.z(x) + above, tau(above)});
    }
  const std::vector<double> t = near_bed_stress_profile(rows, Bins::cover(0.0, 1.2, 0.05), bed, kDx);
  ASSERT_EQ(t.size(), 24u);
  for (std::size_t b = 0; b < 20; ++b) EXPECT_NEAR(t[b], tau(0.5 * kDx), 1e-9 * tau(0.5 * kDx)) << b;
  for (std::size_t b = 20; b < 24; ++b) EXPECT_TRUE(std::isnan(t[b])) << b;
}

// The surface over a submerged obstacle. Reference: the lattice's own surface, 0.5 m of water (top
// particles at 0.5 - dx/2, depth 0.5 within dx/2) with a cylinder of D = 0.2 m centred 0.2 m above the
// bed cut out of it. Without the cylinder's wall particles the connected column stops at the
// cylinder's foot (depth about 0.1 m: the defect the quick start showed at every cylinder); with them
// passed as solids it crosses the cylinder and finds the water's surface, and the solids neither set
// the top nor count as fluid.
TEST(JumpDiagnostics, SurfaceCrossesASubmergedObstacle) {
  const double xc = 0.5, zc = 0.2, r = 0.1;
  auto in_cylinder = [&](double x, double z) { return std::hypot(x - xc, z - zc) < r + 0.5 * kDx; };
  Field f, all = lattice(1.0, [](double) { return 0.5; }, [](double, double) { return 1.0; });
  std::vector<Vec2> solid;
  for (std::size_t i = 0; i < all.pos.size(); ++i) {
    if (in_cylinder(all.pos[i][0], all.pos[i][1])) {
      if (std::hypot(all.pos[i][0] - xc, all.pos[i][1] - zc) < r) solid.push_back(all.pos[i]);  // the wall's particles
      continue;
    }
    f.pos.push_back(all.pos[i]);
    f.vel.push_back(all.vel[i]);
  }
  const Bins bins = Bins::cover(0.0, 1.0, kDx);
  const std::size_t b = *bins.index(xc);
  EXPECT_LT(surface_profile(f.pos, f.vel, bins, kSpec).depth[b], 0.15);  // without the solids: the foot
  SurfaceSpec spec = kSpec;
  spec.solids = solid;
  const SurfaceProfile p = surface_profile(f.pos, f.vel, bins, spec);
  for (std::size_t k = 0; k < p.x.size(); ++k) {
    EXPECT_NEAR(p.depth[k], 0.5, 0.5 * kDx + 1e-12) << p.x[k];
    EXPECT_DOUBLE_EQ(p.u_s[k], 1.0);
  }
  int fluid_in_bin = 0;
  for (const Vec2& q : f.pos) fluid_in_bin += bins.index(q[0]) == b;
  EXPECT_EQ(p.count[b], fluid_in_bin);
  // An emergent obstacle (solids above the water) does not lift the surface.
  std::vector<Vec2> tall = solid;
  for (double z = 0.5; z < 0.8; z += kDx) tall.push_back({{xc, z}});
  spec.solids = tall;
  EXPECT_NEAR(surface_profile(f.pos, f.vel, bins, spec).depth[b], 0.5, 0.5 * kDx + 1e-12);
}
