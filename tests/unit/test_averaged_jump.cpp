// The time-averaged jump's momentum balance (flume/averaged_jump.hpp): the split of the depth form's error
// into the velocity profile's part (the Boussinesq coefficient beta) and the pressure's part, on a
// synthetic steady jump whose sections' fluxes are integrated from known profiles.
// References: the power-law velocity profile u = (n + 1)/n U (z/y)^(1/n) has beta = (n + 1)^2 / (n (n + 2))
// (Chow 1959, Open-Channel Hydraulics, section 2-7, with the profile's integrals in closed form); the
// hydrostatic pressure's flux integral is g y^2 / 2; Belanger y2/y1 = (sqrt(1 + 8 F1^2) - 1)/2.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "froude/flume/jump.hpp"
#include "froude/flume/averaged_jump.hpp"

using namespace froude;

namespace {

constexpr double kG = 9.81, kRho = 1000.0, kDx = 0.01, kY1 = 0.1, kF1 = 3.5, kXc = 1.5, kW = 0.05;
constexpr double kN = 3.0;  // the tailwater's power-law exponent 1/n: beta = 16/15

struct ColumnFlux {
  double q, A, Pi;  // discharge, advective part sum u^2 dz, pressure part sum g (y - z) dz
};

// Midpoint sums over 400 cells of a column of depth y whose velocity blends a uniform profile (weight 1 - s)
// and the power law (weight s), mean velocity U: the fluxes a particle column would carry.
ColumnFlux column(double y, double U, double s) {
  const int cells = 400;
  const double dz = y / cells;
  ColumnFlux c{0.0, 0.0, 0.0};
  for (int k = 0; k < cells; ++k) {
    const double z = (k + 0.5) * dz;
    const double u = U * ((1.0 - s) + s * (kN + 1.0) / kN * std::pow(z / y, 1.0 / kN));
    c.q += u * dz;
    c.A += u * u * dz;
    c.Pi += kG * (y - z) * dz;
  }
  return c;
}

const double kQ = kF1 * std::sqrt(kG * kY1) * kY1;
const double kY2 = kY1 * diagnostics::belanger_ratio(kF1);

// The tanh step from y1 to Belanger's y2 on bins of kDx over [0, 3] m: depth and surface velocity; the
// step's blend (0 upstream, 1 downstream) per bin for the caller's fluxes.
AveragedProfile step_profile(std::vector<double>& blend) {
  AveragedProfile p;
  p.bins = diagnostics::Bins::cover(0.0, 3.0, kDx);
  blend.clear();
  for (std::size_t i = 0; i < p.bins.n; ++i) {
    blend.push_back(0.5 * (1.0 + std::tanh((p.bins.centre(i) - kXc) / kW)));
    const double y = kY1 + (kY2 - kY1) * blend.back();
    p.depth.push_back(y);
    p.u_s.push_back(kQ / y);
  }
  return p;
}

}  // namespace

TEST(AveragedJump, SplitsTheDepthFormsErrorIntoVelocityProfileAndPressure) {
  // A steady jump: a uniform, hydrostatic stream of y1 = 0.1 m at F1 = 3.5, a tanh step to Belanger's y2,
  // and downstream of the step a tailwater whose velocity profile turns into the 1/3 power law (beta = 16/15)
  // with hydrostatic pressure. The wall force is set so that the flux form closes exactly. Then beta1 = 1,
  // beta2 = 16/15 and both pressures hydrostatic, from the midpoint sums, within their quadrature error;
  // the depth form with beta closes like the flux form; the plain depth form is off by q^2 (beta2 - 1)/y2.
  const double q = kQ;
  std::vector<double> blend;
  AveragedProfile p = step_profile(blend);
  for (std::size_t i = 0; i < p.bins.n; ++i) {
    const ColumnFlux c = column(p.depth[i], q / p.depth[i], blend[i]);
    p.discharge.push_back(c.q);
    p.S_advective.push_back(c.A);
    p.S.push_back(c.A + c.Pi);
  }
  // The profile's own sections (analyse_jump's automatic ones), then the force that closes the flux form.
  const AveragedJump first = analyse_averaged(p, q, diagnostics::JumpOptions{});
  ASSERT_TRUE(first.a.depths_found) << first.a.message;
  const double F_over_rho = first.S1 - first.S2;
  p.wall_x = {kXc};
  p.wall_fx = {kRho * F_over_rho};
  diagnostics::JumpOptions o;
  o.rho = kRho;
  const AveragedJump r = analyse_averaged(p, q, o);
  ASSERT_TRUE(r.a.depths_found) << r.a.message;
  io::Json js = io::Json::object();
  std::string report;
  jump_summary(r, q, std::nan(""), 0.0, std::nan(""), kG, js, report);
  const io::Json& mb = *js.find("momentum_balance");
  auto num = [&](const char* k) {
    const io::Json* v = mb.find(k);
    EXPECT_NE(v, nullptr) << k;
    return v ? v->as_number() : std::nan("");
  };
  EXPECT_NEAR(num("beta1"), 1.0, 1e-4);                      // uniform stream (the tanh tail: 2e-6)
  EXPECT_NEAR(num("beta2"), 16.0 / 15.0, 2e-3);              // the 1/3 power law, midpoint sums
  EXPECT_NEAR(num("pressure_over_hydrostatic1"), 1.0, 1e-3);  // midpoint sums of a linear profile: exact
  EXPECT_NEAR(num("pressure_over_hydrostatic2"), 1.0, 1e-3);
  const double S1 = diagnostics::momentum_function(r.a.y1, q, kG);
  EXPECT_NEAR(num("beta_residual"), 0.0, 2e-3 * S1);
  // The plain depth form misses by the tailwater's velocity-profile term, q^2 (beta2 - 1) / y2.
  EXPECT_NEAR(num("residual"), q * q * (16.0 / 15.0 - 1.0) / r.a.y2, 2e-3 * S1);
  EXPECT_GT(num("residual"), 0.01 * S1);  // 1.5 % of S1: large enough that the test tells the forms apart
  // The split is exact: S2 - M(y2) = pressure error + profile error (section means).
  EXPECT_NEAR(num("section2_pressure_error") + num("section2_profile_error"),
              r.S2_section - diagnostics::momentum_function(r.a.y2, q, kG), 1e-9 * S1);
  EXPECT_NE(report.find("depth form with beta"), std::string::npos);
  // Belanger with the measured beta: the ratio that conserves momentum with these profiles and no force.
  // The synthetic jump has Belanger's (beta = 1) depths, so it stands above that ratio by Y_B/Y_beta - 1
  // = 1.09 % for beta2 = 16/15 at F1 = 3.5 (Viete's formula, Python), to the section means' rounding.
  EXPECT_NEAR(js.find("y2_over_y1_belanger_beta")->as_number(),
              diagnostics::belanger_ratio_beta(r.a.F1, num("beta1"), num("beta2")), 1e-12);
  EXPECT_NEAR(js.find("belanger_beta_deviation")->as_number(), 0.0109, 0.002);
}

TEST(AveragedJump, NoSplitWithoutTheAdvectivePart) {
  // Older runs' profiles have no advective column: no beta keys, the rest of the balance as before.
  const double q = kQ;
  std::vector<double> blend;
  AveragedProfile p = step_profile(blend);
  for (std::size_t i = 0; i < p.bins.n; ++i) {
    p.S.push_back(diagnostics::momentum_function(p.depth[i], q, kG));
  }
  const AveragedJump r = analyse_averaged(p, q, diagnostics::JumpOptions{});
  ASSERT_TRUE(r.a.depths_found);
  io::Json js = io::Json::object();
  std::string report;
  jump_summary(r, q, std::nan(""), 0.0, std::nan(""), kG, js, report);
  EXPECT_EQ(js.find("momentum_balance")->find("beta2"), nullptr);
  // Belanger's depths with no force: the depth form closes (M = 0 to the step's rounding).
  EXPECT_NEAR(js.find("momentum_balance")->find("M")->as_number(), 0.0,
              1e-3 * diagnostics::momentum_function(kY1, q, kG));
}

TEST(AveragedJump, TheY1SectionLiesInUniformSupercriticalFlow) {
  // The failure of a wandering toe (seen at F1 = 5-7): upstream of the mean toe, the roller comes and goes
  // over a reach a few y1 long, so there the time-averaged stream is thicker than y1, its velocity
  // profile far from uniform (beta 1.3) and its pressure well below hydrostatic (0.55); the depth there
  // rises by 10 % (below the plateau test's 3 % of the rise: the profile alone does not show it).
  // Upstream of that reach the stream is uniform and hydrostatic at y1 = 0.1 m. The automatic y1 section
  // must lie there: y1 = 0.1 m within 1 %, beta1 within 1 % of 1 (the uniform profile), the pressure
  // hydrostatic within 1 %. Without the section's uniformity test it ends 1 y1 ahead of the toe, inside
  // the disturbed reach, and reads y1 about 4 % high.
  const double q = kQ;
  std::vector<double> blend;
  AveragedProfile p = step_profile(blend);
  const double x0 = kXc - 0.12 - 0.5, x1 = kXc - 0.12;  // the disturbed reach, up to the step's foot
  for (std::size_t i = 0; i < p.bins.n; ++i) {
    const double x = p.bins.centre(i);
    const double s = x > x0 && x < x1 ? (x - x0) / (x1 - x0) : 0.0;  // 0 upstream, 1 at the reach's end
    if (x < x1) p.depth[i] = kY1 * (1.0 + 0.1 * s);
    const double y = p.depth[i];
    const ColumnFlux c = column(y, q / y, blend[i]);
    const double beta = 1.0 + 0.3 * (x > x0 && x < x1 ? 1.0 : 0.0), pressure = x > x0 && x < x1 ? 0.55 : 1.0;
    p.discharge.push_back(c.q);
    p.S_advective.push_back(x > x0 && x < x1 ? beta * q * q / y : c.A);
    p.S.push_back(p.S_advective.back() + pressure * c.Pi);
  }
  const AveragedJump r = analyse_averaged(p, q, diagnostics::JumpOptions{});
  ASSERT_TRUE(r.a.depths_found) << r.a.message;
  EXPECT_LE(r.a.y1_section.hi, x0 + kDx);
  EXPECT_NEAR(r.a.y1 / kY1, 1.0, 0.01);
  const double beta1 = r.A1 * r.a.y1 / (r.q1_section * r.q1_section);
  EXPECT_NEAR(beta1, 1.0, 0.01);
  EXPECT_NEAR((r.S1_section - r.A1) / (0.5 * kG * r.a.y1 * r.a.y1), 1.0, 0.01);
  // A case's own y1 section is kept as given, whatever the flow there.
  diagnostics::JumpOptions given;
  given.y1_section = diagnostics::Range{x1 - 0.3, x1 - 0.05};
  EXPECT_NEAR(analyse_averaged(p, q, given).a.y1_section.hi, x1 - 0.05, 1e-12);
}
