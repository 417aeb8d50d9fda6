// The engineer's report and its judgement (flume/jump_report.hpp) on a hand-made summary "jump" block:
// the steady criterion at its stated thresholds (outflow/inflow within 3 %, toe drift below
// 0.05 sqrt(g y1): 0.0495 m/s at y1 = 0.1 m), each warning on its own cause and none on a clean jump,
// and a report of at most 9 lines plus one per warning.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "froude/io/json.hpp"
#include "froude/flume/jump_report.hpp"

using namespace froude;

namespace {

io::Json clean_jump() {
  io::Json j = io::Json::object();
  j["samples"] = 150;
  io::Json w = io::Json::array();
  w.push_back(5.0);
  w.push_back(8.0);
  j["window"] = w;
  j["y1"] = 0.1;
  j["y2"] = 0.44;
  j["F1"] = 3.45;
  j["V1"] = 3.42;
  j["q"] = 0.342;
  j["y2_over_y1"] = 4.4;
  j["y2_over_y1_belanger"] = 4.4;
  j["EL_over_E1"] = 0.32;
  j["EL_over_E1_belanger"] = 0.32;
  j["jump_length"] = 2.6;
  j["roller_length"] = 1.4;
  j["x_toe"] = 1.62;
  j["x_toe_spread"] = 0.05;
  j["x_toe_instantaneous"] = 1.63;
  j["toe_velocity"] = 0.04;
  io::Json m = io::Json::object();
  m["window_out_over_in"] = 1.02;
  j["mass_balance"] = m;
  io::Json mb = io::Json::object();
  mb["beta1"] = 1.01;
  mb["pressure_over_hydrostatic1"] = 0.98;
  j["momentum_balance"] = mb;
  return j;
}

JumpContext context() {
  JumpContext c;
  c.F1_asked = 3.5;
  c.toe_target = 1.6;
  c.array_x = 1.6;
  c.array_length = 1.0;
  c.porosity_asked = 0.78;
  return c;
}

bool has(const JumpVerdict& v, const std::string& what) {
  return std::any_of(v.warnings.begin(), v.warnings.end(), [&](const std::string& w) { return w.find(what) != std::string::npos; });
}

}  // namespace

TEST(JumpReport, CleanJumpIsSteadyWithoutWarnings) {
  const JumpVerdict v = judge_jump(clean_jump(), context());
  EXPECT_TRUE(v.steady);
  EXPECT_TRUE(v.warnings.empty()) << v.warnings.front();
  const std::string r = engineer_report(clean_jump(), context(), v);
  EXPECT_LE(std::count(r.begin(), r.end(), '\n'), 9);
  EXPECT_NE(r.find("y2/y1 = 4.4 (Belanger 4.4: +0.0 %)"), std::string::npos) << r;
  EXPECT_NE(r.find("steady   yes"), std::string::npos) << r;
  // The time-averaged profile's toe, then the instantaneous toe's mean and spread.
  EXPECT_NE(r.find("toe      x = 1.62 m (instantaneous 1.63 +- 0.05 m), held at 1.6 m"), std::string::npos) << r;
}

TEST(JumpReport, SteadyCriterionAtItsThresholds) {
  io::Json j = clean_jump();
  j["toe_velocity"] = 0.051;  // above 0.05 sqrt(9.81 * 0.1) = 0.0495 m/s
  EXPECT_FALSE(judge_jump(j, context()).steady);
  j["toe_velocity"] = -0.049;
  EXPECT_TRUE(judge_jump(j, context()).steady);
  j["mass_balance"]["window_out_over_in"] = 0.969;
  const JumpVerdict v = judge_jump(j, context());
  EXPECT_FALSE(v.steady);
  EXPECT_TRUE(has(v, "not steady"));
  JumpContext c = context();
  c.status = "unstable";
  j["mass_balance"]["window_out_over_in"] = 1.0;
  EXPECT_FALSE(judge_jump(j, c).steady);
  EXPECT_TRUE(has(judge_jump(j, c), "run unstable"));
}

// jump.stop_when_steady ends a run only with 10 % to spare on both bounds, so that the report at the end
// (its own window and y1) reads it steady: the free jump of cases/free_jump_inlet.toml stopped at a drift
// the stop found just inside its bound and the report found 0.0509 m/s against 0.0501.
TEST(JumpReport, SteadyStopKeepsAMargin) {
  const double g = 9.81, y1 = 0.1025, bound = kSteadyToe * std::sqrt(g * y1);  // 0.0501 m/s
  EXPECT_TRUE(steady_window(1.0, 0.95 * bound, y1, g));
  EXPECT_FALSE(steady_window(1.0, 0.95 * bound, y1, g, kSteadyStopMargin));
  EXPECT_TRUE(steady_window(1.0, 0.85 * bound, y1, g, kSteadyStopMargin));
  EXPECT_TRUE(steady_window(1.0 + 0.95 * kSteadyMass, 0.0, y1, g));
  EXPECT_FALSE(steady_window(1.0 + 0.95 * kSteadyMass, 0.0, y1, g, kSteadyStopMargin));
}

TEST(JumpReport, EachWarningOnItsCause) {
  auto with = [](const char* key, double v) {
    io::Json j = clean_jump();
    j[key] = v;
    return judge_jump(j, context());
  };
  EXPECT_TRUE(has(with("samples", 20), "only 20 samples"));
  EXPECT_TRUE(has(with("x_toe", 1.35), "off its target"));  // 2.5 y1 upstream of the target
  EXPECT_FALSE(has(with("x_toe", 1.45), "off its target")); // 1.5 y1
  EXPECT_TRUE(has(with("x_toe", 2.7), "toe off the array"));
  EXPECT_TRUE(has(with("F1", 3.3), "measured F1"));         // -5.7 % from 3.5
  EXPECT_FALSE(has(with("F1", 3.4), "measured F1"));        // -2.9 %
  io::Json j = clean_jump();
  j["momentum_balance"]["beta1"] = 1.27;
  EXPECT_TRUE(has(judge_jump(j, context()), "not in uniform supercritical flow"));
  j = clean_jump();
  j["momentum_balance"]["pressure_over_hydrostatic1"] = 0.55;
  EXPECT_TRUE(has(judge_jump(j, context()), "not in uniform supercritical flow"));
  JumpContext c = context();
  c.bed_shear_modelled = false;
  EXPECT_TRUE(has(judge_jump(clean_jump(), c), "bed shear unavailable"));
  // Variable resolution: the clean jump's roller ends at 1.62 + 1.4 = 3.02 m; the window must reach
  // 2 y2 (0.88 m) beyond it, to 3.90 m; the toe (1.62 +- 0.05 m) must stand inside its start.
  c = context();
  c.fine_x_max = 3.8;
  EXPECT_TRUE(has(judge_jump(clean_jump(), c), "the roller reaches 3.02 m"));
  c.fine_x_max = 4.0;
  EXPECT_FALSE(has(judge_jump(clean_jump(), c), "the roller reaches"));
  // The obstacle's lee: the context's array ends at array_x + array_length; the window must reach 2 y2
  // beyond it.
  c = context();
  const double end = c.array_x + c.array_length, y2 = 0.44;  // clean_jump()'s y2
  c.fine_x_max = end + 1.9 * y2;
  EXPECT_TRUE(has(judge_jump(clean_jump(), c), "the obstacle's lee"));
  c.fine_x_max = end + 2.1 * y2;
  EXPECT_FALSE(has(judge_jump(clean_jump(), c), "the obstacle's lee"));
  c.porosity_asked = 1.0;  // no obstacle
  c.fine_x_max = end;
  EXPECT_FALSE(has(judge_jump(clean_jump(), c), "the obstacle's lee"));
  // No jump found in the averaged profile: not steady, whatever the window's books (a roller drowned
  // at the gate can hold outflow = inflow and a still "toe").
  io::Json none = clean_jump();
  none["depths_found"] = false;
  EXPECT_FALSE(judge_jump(none, context()).steady);
  EXPECT_TRUE(judge_jump(clean_jump(), context()).steady);
  // A toe control at a limit of its range for more than half the window: reported, with the side.
  io::Json lim = clean_jump();
  lim["toe_control"] = "outlet";
  lim["toe_control_at_low_limit"] = 0.8;
  lim["toe_control_at_high_limit"] = 0.0;
  EXPECT_TRUE(has(judge_jump(lim, context()), "lower limit for 80 % of the window (tailwater 0.5 of its start)"));
  lim["toe_control_at_low_limit"] = 0.4;
  EXPECT_FALSE(has(judge_jump(lim, context()), "limit for"));
  lim["toe_control_at_high_limit"] = 0.6;
  EXPECT_TRUE(has(judge_jump(lim, context()), "upper limit for 60 %"));
  // The tailwater against the critical depth (q^2/g)^(1/3) = 0.2285 m at q = 0.342 m^2/s.
  io::Json tw = clean_jump();
  tw["basin_tailwater_depth"] = 0.22;
  EXPECT_TRUE(has(judge_jump(tw, context()), "below the critical depth (0.228 m)"));
  tw["basin_tailwater_depth"] = 0.24;
  EXPECT_FALSE(has(judge_jump(tw, context()), "critical depth"));
  // No roller found: the jump's end, 1.62 + 2.6 = 4.22 m, stands for it, and the warning says so.
  io::Json nr = clean_jump();
  nr["roller_length"] = nullptr;
  EXPECT_TRUE(has(judge_jump(nr, c), "the jump (no roller found) reaches 4.22 m"));
  c.fine_x_min = 1.6;
  EXPECT_TRUE(has(judge_jump(clean_jump(), c), "wanders upstream of the fine window"));
  c.fine_x_min = 1.5;
  EXPECT_FALSE(has(judge_jump(clean_jump(), c), "wanders upstream of the fine window"));
  // No obstacle: the toe's place relative to the array is not judged.
  c = context();
  c.porosity_asked = 1.0;
  io::Json far = clean_jump();
  far["x_toe"] = 2.7;
  EXPECT_FALSE(has(judge_jump(far, c), "toe off the array"));
}
