// Hydraulic-jump monitoring for flume runs: what run_case samples and writes besides the engine's
// own output. Every sample (one per series.csv row) gives series.csv columns (jump toe, depth
// gauges, discharges, forces on the named bodies, mass in/out); samples at or after
// time.average_from also enter the time averages: free-surface profile, surface velocity, wall
// forces per particle (bed shear, obstacle force), velocity profiles, and the spread of every
// instantaneous jump characteristic. At the end the averaged profile is analysed
// (diagnostics::analyse_jump): y1, y2, F1, E_L/E1, lengths, momentum balance.
// Files: jump_profile.csv, velocity_profiles.csv, bed_shear.csv; a "jump" block in summary.json.
#pragma once
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "froude/flume/jump.hpp"
#include "froude/flume/averaged_jump.hpp"
#include "froude/flume/flume.hpp"
#include "froude/io/binary_archive.hpp"
#include "froude/io/json.hpp"
#include "froude/engine/simulation.hpp"

namespace froude {

class JumpMonitor {
 public:
  // `layout`: the case's [flume] as expanded (flume/flume_scene.hpp) and built into `sim`.
  JumpMonitor(const Simulation& sim, const geometry::FlumeLayout& layout);

  std::vector<std::string> columns() const;  // series.csv columns, after the engine's
  // Values for the columns; `average` adds the sample to the time averages.
  std::vector<double> sample(Simulation& sim, bool average);
  std::size_t averaged_samples() const { return samples_; }
  // jump.stop_when_steady: the averaging window, at least jump.steady_window long and with kMinSamples
  // samples, is steady by the report's own thresholds (judge_jump: outflow/inflow, toe drift against
  // sqrt(g y1), here with the window's mean instantaneous y1 as the averaged profile's is not yet
  // analysed) and the toe is on its target; the run may end. The final verdict is judge_jump's.
  bool steady_stop_due() const;
  // Outlet control after each sample. The held depth y_t: fixed, or with flume.outlet.hold_toe_at
  // y_t = y_t0 + K e, e = x_toe - x_target (toe low-pass filtered over tau/2).
  // The outlet buffer moves at u = (q / y_t) (h / y_t)^4, h the depth 2 y_t upstream of it.
  void control(Simulation& sim);
  // The instantaneous free-surface profile (one row per bin: time, x, eta, depth, u_s), for
  // surface_profiles.csv at every output time.
  std::vector<std::vector<double>> surface_rows(const Simulation& sim) const;

  // Analyse the averages, write the CSV files into `dir`, return the summary block; `report` gets the
  // lines the command line prints.
  io::Json finish(Simulation& sim, const std::filesystem::path& dir, std::string& report);
  // The files finish() wrote and their data rows (for summary.json's file_rows).
  const std::vector<std::pair<std::string, std::size_t>>& written_rows() const { return written_; }

  // Checkpoints: every average, sample count and controller state, bit for bit (a monitor built from
  // the same case reads them back).
  void save_state(io::BinaryWriter& out);
  void load_state(io::BinaryReader& in);

 private:
  template <class Ar>
  void checkpoint_state(Ar& ar);
  diagnostics::SurfaceProfile profile(const Simulation& sim) const;
  diagnostics::SurfaceSpec surface_spec(const Simulation& sim) const;  // with the obstacles that bridge the column
  diagnostics::JumpAnalysis analyse(const std::vector<double>& depth, const std::vector<double>& u_s, double q) const;
  double measured_q(const Simulation& sim, const diagnostics::JumpAnalysis& a) const;

  JumpDiagnosticsSpec spec_;
  geometry::FlumeLayout layout_;
  double toe_target_ = std::nan("");      // jump_context(): where a toe control holds the toe
  double dx_ = 0.0, g_ = 9.81;
  double q_inlet_ = 0.0;
  diagnostics::Bins bins_;
  diagnostics::JumpOptions options_;      // g, rho, the case's sections (jump_options)
  diagnostics::Bed bed_;
  std::vector<char> bridging_;            // per body: an obstacle in the water (bridges the surface's column)
  mutable std::vector<Vec2> solids_;      // their wall particles' positions at step solids_step_
  mutable std::int64_t solids_step_ = -1;
  std::vector<std::string> bodies_;       // named bodies other than the channel, for force columns
  std::vector<int> body_index_;
  // Averages.
  std::size_t samples_ = 0;
  std::vector<std::pair<std::string, std::size_t>> written_;
  diagnostics::ProfileAverager depth_avg_, us_avg_, shear_avg_, shear_sps_avg_, shear_av_avg_, q_avg_, S_avg_, P_avg_, vol_avg_, mass_avg_, adv_avg_;
  std::vector<Vec2> force_sum_;          // per wall particle
  // Batch means (the sampling uncertainty of the flux-form residuals): the window [average_from, end] cut
  // into kBatches equal spans, each with its own averages of S, the planes' flux and the wall forces.
  struct Batch {
    diagnostics::ProfileAverager S, P;
    std::vector<Vec2> force_sum;  // by wall id
    std::size_t samples = 0;
    template <class Ar>
    void checkpoint_state(Ar& ar) {
      ar(S, P, force_sum, samples);
    }
  };
  static constexpr std::size_t kBatches = 10;
  std::vector<Batch> batches_;
  double window_from_ = 0.0, window_to_ = 0.0;
  std::vector<diagnostics::ProfileAverager> vel_u_, vel_w_;
  diagnostics::RunningStats toe_, y1_, y2_, F1_, ratio_, loss_, Lj_, Lr_, V1_, E1_, E2_, q_;
  diagnostics::LinearTrend toe_trend_;   // the toe's drift over the window (a steady jump: 0)
  std::vector<diagnostics::RunningStats> body_force_;
  double mass_held_first_ = 0.0, mass_in_first_ = 0.0, mass_out_first_ = 0.0, t_first_ = 0.0;
  double mass_held_last_ = 0.0, mass_in_last_ = 0.0, mass_out_last_ = 0.0, t_last_ = 0.0;
  diagnostics::Bins shear_bins_;
  double last_toe_ = std::nan(""), toe_filtered_ = std::nan(""), last_time_ = 0.0;
  double yt0_ = 0.0, yt_ = 0.0, gain_ = 0.0, target_ = 0.0, tau_ = 0.0;
  double x_out_gauge_ = 0.0, h_out_ = std::nan(""), h_filtered_ = std::nan("");
  bool outlet_ = false, control_ = false;
  // Samples of the window with a toe control at a limit of its range (-1 low, +1 high: the outlet's y_t
  // at 0.5 or 1.5 times its start, the inlet's V1 at 0.7 or 1.3 times the case's).
  std::size_t at_low_limit_ = 0, at_high_limit_ = 0;
  int control_limit() const;
  // flume.inlet.hold_toe_at: the inflow velocity V1 = V1_0 - e / tau_in holds the toe; q_inlet_ follows
  // it, and the analysis uses the window's mean inflow (v_in_ times the inlet depth).
  bool in_control_ = false;
  double in_target_ = 0.0, in_tau_ = 1.5, in_v0_ = 0.0, in_depth_ = 0.0, in_toe_filtered_ = std::nan(""), in_last_time_ = 0.0;
  diagnostics::RunningStats v_in_;
  void control_inlet(Simulation& sim);
  // Moving bodies: series columns (gate opening, tailgate height) and the tailgate controller.
  std::vector<std::string> moving_cols_;
  std::vector<double> moving_base_;       // opening / height as built, per moving body
  int tg_k_ = -1;                         // the tailgate's index in sim.moving_bodies() (-1: not moving)
  diagnostics::RunningStats tailgate_h_, tailgate_depth_, tailgate_target_;  // over the averaging window
  bool tg_depth_ = false, tg_toe_ = false;
  double tg_target_ = 0.0, tg_tau_ = 2.0, tg_gauge_x_ = 0.0, tg_h_ = std::nan(""), tg_h_filtered_ = std::nan("");
  double tg_toe_filtered_ = std::nan(""), tg_last_time_ = 0.0, last_y1_ = std::nan(""), tg_integral_ = 0.0;
  double tg_y_ff_ = std::nan(""), tg_y_star_ = std::nan(""), tg_toe_speed_ = std::nan("");  // toe mode: Belanger's start, the depth target now
  double tg_trim_ = 0.0, tg_q_ = std::nan(""), tg_q_filtered_ = std::nan("");  // the weir law's correction; discharge at the gauge
  void control_tailgate(Simulation& sim);
  // Gate opening / tailgate height now: as built + the body's offset.
  double position(const Simulation& sim, std::size_t k) const { return moving_base_[k] + sim.moving_bodies()[k].offset; }
};


}  // namespace froude
