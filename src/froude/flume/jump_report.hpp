// What a hydraulic engineer reads at the end of a flume run: the jump's characteristics against the
// classical free jump in a dozen lines, whether the jump was steady, and warnings where a number should
// not be trusted. The same judgement (steady or not, the warnings) fills the study's table. It reads
// the summary's "jump" block (jump_monitor.cpp, averaged_jump.cpp), so that `froude run`, `froude
// analyse` and `froude study` judge a run alike. The research diagnostics (the forms of the momentum
// balance, the volume and mass depths) stay in summary.json and `froude run --verbose`.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "froude/case/case.hpp"
#include "froude/io/json.hpp"

namespace froude {

// A steady jump: over the averaging window the outflow equals the inflow within kSteadyMass, and the
// toe drifts less than kSteadyToe sqrt(g y1) (a drift c shifts Belanger's ratio by about c / sqrt(g y1)).
inline constexpr double kSteadyMass = 0.03;
inline constexpr double kSteadyToe = 0.05;
// That test, on a window's outflow/inflow, the toe's drift (m/s) and y1 (m): false where any is not
// finite. judge_jump's verdict and jump.stop_when_steady (JumpMonitor::steady_stop_due) both use it.
// `margin` (<= 1) tightens both bounds: the stop uses kSteadyStopMargin, because its y1 (the mean of the
// samples' y1) and its window end a sample earlier than the report's (y1 of the averaged profile), and
// a run that ended as steady must not be reported unsteady (measured: a free jump stopped at drift
// 0.0499 m/s read 0.0509 at the end, against a bound of 0.0501).
inline constexpr double kSteadyStopMargin = 0.9;
inline bool steady_window(double out_in, double drift, double y1, double g, double margin = 1.0) {
  return std::isfinite(out_in) && std::abs(out_in - 1.0) <= margin * kSteadyMass && std::isfinite(drift) &&
         std::isfinite(y1) && y1 > 0.0 && std::abs(drift) <= margin * kSteadyToe * std::sqrt(g * y1);
}
// Warnings: the measured F1 this far from the asked one (relative); the toe this many y1 from its
// target; fewer samples than this in the window; the y1 section outside uniform supercritical flow
// (Boussinesq beta1 above, or the pressure's part below this fraction of hydrostatic).
inline constexpr double kF1Tolerance = 0.05;
inline constexpr double kToeTolerance_y1 = 2.0;
inline constexpr int kMinSamples = 50;
inline constexpr double kUniformBeta = 1.1;
inline constexpr double kUniformPressure = 0.8;

// What the case asked, for judging the jump.
struct JumpContext {
  std::string status = "completed";     // the run's status
  double g = 9.81;
  double F1_asked = std::nan("");       // the inlet's F1 as asked (or as built)
  double toe_target = std::nan("");     // where a toe control holds the toe (m)
  double array_x = std::nan(""), array_length = std::nan("");  // porous array or solid block (m)
  double porosity_asked = 1.0;          // 1 no obstacle, 0 solid block
  bool bed_shear_modelled = true;       // laminar viscosity on: the bed's shear stress is computed
  // Variable resolution's fine window (numerics.refinement; NaN: that end is the domain's, or uniform).
  double fine_x_min = std::nan(""), fine_x_max = std::nan("");
};
// Variable resolution is verified with the toe, the roller and kRollerMargin_y2 y2 beyond it inside the
// fine window (docs/validation.md: the free jump's interface stood 2 y2 past its roller's end).
inline constexpr double kRollerMargin_y2 = 2.0;
// The toe controls' ranges (flume/jump_control.cpp): the outlet's y_t within these times its start,
// the inlet's V1 within these times the case's.
inline constexpr double kOutletDepthMin = 0.5, kOutletDepthMax = 1.5;
inline constexpr double kInletVelocityMin = 0.7, kInletVelocityMax = 1.3;
// A toe control at a limit of its range for more than this share of the window is reported.
inline constexpr double kControlLimitShare = 0.5;
JumpContext jump_context(const CaseSpec& spec);

struct JumpVerdict {
  bool steady = false;
  std::vector<std::string> warnings;
};
JumpVerdict judge_jump(const io::Json& jump, const JumpContext& c);

// The engineer's report: at most 9 lines plus one per warning.
std::string engineer_report(const io::Json& jump, const JumpContext& c, const JumpVerdict& v);

}  // namespace froude
