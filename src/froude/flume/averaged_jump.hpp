// The analysis of a time-averaged jump profile, shared by JumpMonitor::finish (at the end of a flume run)
// and `froude analyse` (reanalyse.hpp, which reads the same averages back from a run's files): the
// sections, y1, y2, F1, losses, lengths, and the momentum balance in depth form (F: the mean streamwise
// wall force between the section middles) and in flux form (S1, S2: the mean momentum flux in the bins at
// the section middles; P1, P2: the method-of-planes flux through the planes at those bins' centres); then
// the summary's keys and the printed lines.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "froude/case/case.hpp"
#include "froude/flume/jump.hpp"
#include "froude/io/json.hpp"

namespace froude {

struct AveragedProfile {
  diagnostics::Bins bins;
  std::vector<double> depth, u_s, S;      // per bin: time means of depth, surface velocity, momentum flux
  std::vector<double> S_planes;           // per bin: time mean of the method-of-planes flux at its centre (empty: not measured)
  std::vector<double> volume_depth;       // per bin: time mean of the clear-water depth sum V_i / w (empty: not measured)
  std::vector<double> mass_depth;         // per bin: time mean of the mass depth sum m_i / (rho0 w) (empty: not measured)
  std::vector<double> S_advective;        // per bin: time mean of the flux's advective part sum V_i u_i^2 / w (empty: not measured)
  std::vector<double> discharge;          // per bin: time mean of the discharge sum V_i u_i / w (empty: not measured)
  std::vector<double> wall_x, wall_fx;    // each wall particle's x and mean streamwise force from the fluid, N/m
  double toe_spread = 0.0;                // standard deviation of the instantaneous toe over the window
  double toe_mean = std::nan("");         // mean of the instantaneous toe over the window
  double y1_mean = std::nan("");          // mean instantaneous y1 over the window
};
struct AveragedJump {
  diagnostics::JumpAnalysis a;
  double S1 = std::nan(""), S2 = std::nan("");
  double P1 = std::nan(""), P2 = std::nan("");  // method-of-planes fluxes at the section middles
  double xa = std::nan(""), xb = std::nan("");  // the section middles: the control volume's faces
  // The clear-water depths sum V_i / w averaged over the y1 and y2 sections (NaN where not measured).
  double y1_volume = std::nan(""), y2_volume = std::nan("");
  // The mass depths sum m_i / (rho0 w) averaged over the y1 and y2 sections (NaN where not measured).
  double y1_mass = std::nan(""), y2_mass = std::nan("");
  // The momentum flux split, averaged over the y1 and y2 sections (NaN where not measured): the whole flux
  // S, its advective part A = sum V u^2 / w and the discharge q_s = sum V u / w; the pressure part is S - A.
  // beta = A y / q_s^2 is the Boussinesq momentum coefficient of the section's velocity profile (1 for a
  // uniform one); (S - A) / (g y^2/2) the pressure's ratio to hydrostatic.
  double S1_section = std::nan(""), S2_section = std::nan("");
  double A1 = std::nan(""), A2 = std::nan(""), q1_section = std::nan(""), q2_section = std::nan("");
  // Standard errors of the flux-form residuals (S and planes) from batch means over the window (JumpMonitor);
  // NaN where not measured (`froude analyse` has no batches).
  double flux_residual_stderr = std::nan(""), planes_residual_stderr = std::nan("");
};
// The flux-form residuals S(xa) - S(xb) - F/rho of a profile, with the particle-pressure flux S and the
// method-of-planes flux S_planes, F the mean streamwise force on the wall particles with xa <= x <= xb.
struct FluxResiduals {
  double S = std::nan(""), planes = std::nan(""), F_over_rho = std::nan("");
};
FluxResiduals flux_residuals(const AveragedProfile& p, double xa, double xb, double rho);
// The profile's bins of a flume case: jump.x_range (default: the basin, x0..x1 of the expanded flume), width
// jump.bin (default 2 dx). The analysis options from the case: g, rho0, the given y1 / y2 sections.
diagnostics::Bins jump_bins(const CaseSpec& spec, double basin_x0, double basin_x1);
diagnostics::JumpOptions jump_options(const CaseSpec& spec, double g);
// o carries g, rho and the case's sections; the y1 section's margin (2 toe_spread) is set here.
AveragedJump analyse_averaged(const AveragedProfile& p, double q, diagnostics::JumpOptions o);
// Summary keys and printed lines of the jump's characteristics (toe to the flux-form balance); toe_mean
// and toe_spread are the instantaneous toe's mean and standard deviation, c_toe its drift over the window.
void jump_summary(const AveragedJump& r, double q, double toe_mean, double toe_spread, double c_toe, double g,
                  io::Json& js, std::string& report);

namespace jump_json {
// Non-finite numbers as NaN (written as null); a two-number array.
inline double json_num(double v) { return std::isfinite(v) ? v : std::nan(""); }
inline io::Json pair(double a, double b) {
  io::Json j = io::Json::array();
  j.push_back(json_num(a));
  j.push_back(json_num(b));
  return j;
}
}  // namespace jump_json

}  // namespace froude
