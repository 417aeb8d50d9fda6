// The end of a flume run (JumpMonitor::finish): the time averages analysed (averaged_jump.hpp), the
// mass balance over the window, the batch means' standard errors, the files jump_profile.csv,
// bed_shear.csv, velocity_profiles.csv and wall_forces_mean.csv, and the summary's "jump" block.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "froude/flume/jump_monitor.hpp"
#include "froude/io/csv.hpp"

namespace froude {

namespace d = diagnostics;

namespace {

// The window's outflow/inflow within this of 1 counts as a steady basin (the tolerance the flume tests
// hold their steady runs to).
constexpr double kSteadyOutIn = 0.03;

using jump_json::json_num;
using jump_json::pair;

}  // namespace

io::Json JumpMonitor::finish(Simulation& sim, const std::filesystem::path& dir, std::string& report) {
  io::Json js = io::Json::object();
  js["samples"] = static_cast<long long>(samples_);
  js["window"] = pair(t_first_, t_last_);
  const auto& L = layout_;
  if (L.cylinders > 0 || L.porosity_target < 1.0) {
    io::Json p = io::Json::object();
    p["cylinders"] = L.cylinders;
    p["rows"] = L.cylinder_rows;
    p["porosity_target"] = L.porosity_target;
    p["porosity_geometric"] = L.porosity_geometric;
    p["porosity_particles"] = L.porosity_particles;
    p["pitch_longitudinal"] = L.cylinder_pitch_x;
    p["pitch_transverse"] = L.cylinder_pitch_z;
    p["min_gap"] = L.cylinder_min_gap;
    js["porous"] = p;
  }
  // Mass: the bookkeeping identity, and over the window the outflow against the inflow.
  const auto& e = sim.engine();
  io::Json m = io::Json::object();
  m["initial"] = sim.initial_mass();
  m["in"] = e.mass_in();
  m["out"] = e.mass_out();
  m["lost"] = e.mass_lost();
  m["held"] = sim.total_mass();
  m["interface"] = e.mass_interface();  // variable resolution: created (> 0) at the domains' interfaces
  const double identity =
      sim.total_mass() - (sim.initial_mass() + e.mass_in() - e.mass_out() - e.mass_lost() + e.mass_interface());
  m["identity_error"] = identity;
  const double din = mass_in_last_ - mass_in_first_, dout = mass_out_last_ - mass_out_first_;
  const double dheld = mass_held_last_ - mass_held_first_;
  // Steady over the window: the outflow within kSteadyOutIn of the inflow (the basin neither drains nor
  // fills); the jump's balances (momentum, Belanger) hold for a steady basin.
  const double imbalance = din > 0.0 ? dout / din - 1.0 : 0.0;
  if (din > 0.0) {
    m["window_in"] = din;
    m["window_out"] = dout;
    m["window_held_change"] = dheld;
    m["window_out_over_in"] = dout / din;
    m["steady"] = std::abs(imbalance) <= kSteadyOutIn;
  }
  js["mass_balance"] = m;
  if (samples_ == 0) {
    js["message"] = "no samples in the averaging window";
    report = "jump: no samples in the averaging window (time.average_from)\n";
    return js;
  }

  const auto depth = depth_avg_.mean(), depth_sd = depth_avg_.stddev(), us = us_avg_.mean();
  const double q = q_inlet_ > 0.0 ? (v_in_.count() ? v_in_.mean() * in_depth_ : q_inlet_) : q_.mean();
  // Mean wall forces, by wall id (moving gates re-sort the wall storage), in the current storage order.
  const auto& w = sim.engine().walls();
  AveragedProfile ap;
  ap.bins = bins_;
  ap.depth = depth;
  ap.u_s = us;
  ap.S = S_avg_.mean();
  ap.S_planes = P_avg_.mean();
  ap.volume_depth = vol_avg_.mean();
  ap.mass_depth = mass_avg_.mean();
  ap.S_advective = adv_avg_.mean();
  ap.discharge = q_avg_.mean();
  ap.toe_spread = toe_.count() > 1 ? toe_.stddev() : 0.0;
  ap.toe_mean = toe_.count() ? toe_.mean() : std::nan("");
  ap.y1_mean = y1_.count() ? y1_.mean() : std::nan("");
  std::vector<Vec2> mean_force(w.size());
  for (std::size_t k = 0; k < w.size(); ++k) {
    const auto id = static_cast<std::size_t>(w.id[k]);
    if (id < force_sum_.size()) mean_force[k] = force_sum_[id] * (1.0 / static_cast<double>(samples_));
    ap.wall_x.push_back(w.x[k][0]);
    ap.wall_fx.push_back(mean_force[k][0]);
  }
  AveragedJump aj = analyse_averaged(ap, q, options_);
  {
    // Batch means: each batch's residuals at the window's sections; the standard error of the window's
    // residual is their standard deviation over sqrt(batches) (batches longer than the flow's correlation
    // time are independent; Flyvbjerg & Petersen 1989, J. Chem. Phys. 91:461). RunningStats' deviation is the
    // population one: sqrt(n/(n-1)) sd / sqrt(n) = sd / sqrt(n - 1).
    d::RunningStats rs, rp;
    for (const Batch& bt : batches_) {
      if (bt.samples == 0 || !std::isfinite(aj.xa)) continue;
      AveragedProfile pb = ap;
      pb.S = bt.S.mean();
      pb.S_planes = bt.P.mean();
      for (std::size_t k = 0; k < w.size(); ++k) {
        const auto id = static_cast<std::size_t>(w.id[k]);
        pb.wall_fx[k] = id < bt.force_sum.size() ? bt.force_sum[id][0] / static_cast<double>(bt.samples) : 0.0;
      }
      const FluxResiduals fr = flux_residuals(pb, aj.xa, aj.xb, options_.rho);
      if (std::isfinite(fr.S)) rs.add(fr.S);
      if (std::isfinite(fr.planes)) rp.add(fr.planes);
    }
    if (rs.count() >= 3) aj.flux_residual_stderr = rs.stddev() / std::sqrt(static_cast<double>(rs.count() - 1));
    if (rp.count() >= 3) aj.planes_residual_stderr = rp.stddev() / std::sqrt(static_cast<double>(rp.count() - 1));
  }
  {
    // The mean wall forces, for `froude analyse` (the momentum balance with other sections).
    io::CsvSeries c(dir / "wall_forces_mean.csv", {"x", "z", "fx_mean", "fz_mean"});
    for (std::size_t k = 0; k < w.size(); ++k) c.row({w.x[k][0], w.x[k][1], mean_force[k][0], mean_force[k][1]});
    written_.emplace_back("wall_forces_mean.csv", c.rows());
  }

  {
    io::CsvSeries c(dir / "jump_profile.csv", {"x", "depth_mean", "depth_std", "eta_mean", "surface_u_mean",
                                               "discharge_mean", "momentum_flux_mean", "momentum_flux_planes_mean",
                                               "volume_depth_mean", "mass_depth_mean", "momentum_flux_advective_mean",
                                               "samples"});
    const auto cnt = depth_avg_.count();
    for (std::size_t i = 0; i < bins_.n; ++i)
      c.row({bins_.centre(i), depth[i], depth_sd[i], bed_.z(bins_.centre(i)) + depth[i], us[i], ap.discharge[i], ap.S[i],
             ap.S_planes[i], ap.volume_depth[i], ap.mass_depth[i], ap.S_advective[i], static_cast<double>(cnt[i])});
    written_.emplace_back("jump_profile.csv", c.rows());
  }
  {
    // tau_b: laminar viscosity (or Monaghan-Kos friction) on the bed's particles; tau_sps: the SPS stress of
    // the first fluid layer (0 when turbulence is off); the modelled bed shear is their sum, also in the
    // seed's kinematic units tau/rho0; tau_av: what the artificial viscosity transmits (numerical).
    io::CsvSeries c(dir / "bed_shear.csv", {"x", "tau_b_mean", "tau_b_std", "tau_sps_mean", "tau_model_mean",
                                            "tau_model_kinematic_mean", "tau_av_mean"});
    const auto mean = shear_avg_.mean(), sd = shear_avg_.stddev(), av = shear_av_avg_.mean();
    const bool sps = shear_sps_avg_.samples() > 0;
    const auto sps_mean = sps ? shear_sps_avg_.mean() : std::vector<double>(shear_bins_.n, 0.0);
    const double rho0 = sim.spec().rho0;
    for (std::size_t i = 0; i < shear_bins_.n; ++i) {
      const double model = mean[i] + (std::isfinite(sps_mean[i]) ? sps_mean[i] : 0.0);
      c.row({shear_bins_.centre(i), mean[i], sd[i], sps_mean[i], model, model / rho0, av[i]});
    }
  }
  if (!spec_.velocity_stations.empty()) {
    io::CsvSeries c(dir / "velocity_profiles.csv", {"x", "z", "u_mean", "u_std", "w_mean", "samples"});
    for (std::size_t k = 0; k < vel_u_.size(); ++k) {
      const auto u = vel_u_[k].mean(), usd = vel_u_[k].stddev(), wv = vel_w_[k].mean();
      const auto cnt = vel_u_[k].count();
      for (std::size_t j = 0; j < u.size(); ++j)
        c.row({spec_.velocity_stations[k], bed_.z(spec_.velocity_stations[k]) + (static_cast<double>(j) + 0.5) * dx_, u[j],
               usd[j], wv[j], static_cast<double>(cnt[j])});
    }
  }

  auto spread = [](const d::RunningStats& st) { return st.count() ? json_num(st.stddev()) : std::nan(""); };
  std::string lines;
  jump_summary(aj, q, ap.toe_mean, ap.toe_spread, toe_trend_.slope(), g_, js, lines);
  // The basin's energy loss, from the inflow to the tailwater, whether or not a free jump stands between
  // them (a submerged or drowned jump has no toe): E = y + q^2/(2 g y^2) (specific energy, Chow 1959,
  // section 3-1), E_in at the inlet's y1 and the window's mean V1, E_t at the time-averaged depth over
  // one tailwater depth centred on the outlet's gauge (2 y_t upstream of its buffer). It is the loss a
  // submerged jump's experiments report (E1 at the vena contracta, E2 downstream).
  if (q_inlet_ > 0.0 && outlet_ && q > 0.0) {
    const double y_in = layout_.in_depth, E_in = y_in + std::pow(q / y_in, 2) / (2.0 * g_);
    d::RunningStats yt;
    for (std::size_t i = 0; i < bins_.n; ++i)
      if (std::abs(bins_.centre(i) - x_out_gauge_) <= 0.5 * yt_ && std::isfinite(depth[i]) && depth[i] > 0.0) yt.add(depth[i]);
    if (yt.count()) {
      const double y = yt.mean(), E_t = y + q * q / (2.0 * g_ * y * y);
      js["basin_E_in"] = E_in;
      js["basin_tailwater_x"] = x_out_gauge_;
      js["basin_tailwater_depth"] = y;
      js["basin_E_tailwater"] = E_t;
      js["basin_EL_over_E_in"] = 1.0 - E_t / E_in;
    }
  }
  js["y1_spread"] = spread(y1_);
  js["y2_spread"] = spread(y2_);
  js["q_source"] = q_inlet_ > 0.0 ? (in_control_ ? "inlet (mean over the window; V1 adjusted to hold the toe)" : "inlet")
                                  : "measured at the y1 section";
  if (in_control_) {
    js["inlet_velocity_mean"] = json_num(v_in_.mean());
    js["inlet_velocity_spread"] = spread(v_in_);
  }
  if (control_ || in_control_) {
    js["toe_control"] = control_ ? "outlet" : "inlet";
    js["toe_control_at_low_limit"] = static_cast<double>(at_low_limit_) / static_cast<double>(samples_);
    js["toe_control_at_high_limit"] = static_cast<double>(at_high_limit_) / static_cast<double>(samples_);
  }
  js["F1_spread"] = spread(F1_);
  js["y2_over_y1_spread"] = spread(ratio_);
  js["EL_over_E1_spread"] = spread(loss_);
  js["jump_length_spread"] = spread(Lj_);
  js["roller_length_spread"] = spread(Lr_);
  js["V1_spread"] = spread(V1_);
  js["E1_spread"] = spread(E1_);
  js["E2_spread"] = spread(E2_);
  io::Json bf = io::Json::object();
  for (std::size_t b = 0; b < bodies_.size(); ++b) bf[bodies_[b]] = json_num(body_force_[b].mean());
  js["body_force_x_mean"] = bf;
  for (std::size_t k = 0; k < moving_cols_.size(); ++k)
    js[moving_cols_[k] + "_final"] = position(sim, k);
  if (tailgate_h_.count()) {
    js["tailgate_height_mean"] = tailgate_h_.mean();
    js["tailgate_height_spread"] = json_num(tailgate_h_.stddev());
  }
  if (tailgate_depth_.count()) {
    js["tailgate_gauge_x"] = tg_gauge_x_;
    js["tailgate_gauge_depth_mean"] = tailgate_depth_.mean();
    js["tailgate_gauge_depth_spread"] = json_num(tailgate_depth_.stddev());
    if (tg_depth_) js["tailgate_hold_depth"] = tg_target_;
  }
  if (tg_toe_) {
    js["tailgate_hold_toe_at"] = tg_target_;
    if (tailgate_target_.count()) js["tailgate_target_depth_mean"] = tailgate_target_.mean();
  }

  report = fmt::format("hydraulic jump (averaged over {} samples, t = {:.3g}..{:.3g} s):\n", samples_, t_first_, t_last_);
  report += lines;
  if (in_control_ && v_in_.count())
    report += fmt::format("  inflow adjusted to hold the toe at x = {:.3f} m: V1 = {:.4f} +- {:.4f} m/s (case {:.4f})\n", in_target_,
                          v_in_.mean(), v_in_.stddev(), in_v0_);
  if (din > 0.0)
    report += fmt::format("  mass: in {:.5g}, out {:.5g}, held {:.5g} kg/m; over the window out/in = {:.4f}\n",
                          e.mass_in(), e.mass_out(), sim.total_mass(), dout / din);
  if (std::abs(imbalance) > kSteadyOutIn)
    report += fmt::format("  not steady: over the window the basin {} {:.1f} % of the inflow; the jump's balances assume a "
                          "steady basin (average later, or run longer)\n",
                          imbalance > 0.0 ? "lost" : "gained", 100.0 * std::abs(imbalance));
  for (std::size_t k = 0; k < moving_cols_.size(); ++k)
    report += fmt::format("  {} at the end: {:.4f} m{}\n", moving_cols_[k], position(sim, k),
                          static_cast<int>(k) == tg_k_ && tailgate_h_.count()
                              ? fmt::format(" (mean over the window {:.4f} +- {:.4f})", tailgate_h_.mean(), tailgate_h_.stddev())
                              : std::string());
  if (tailgate_depth_.count() && tg_depth_)
    report += fmt::format("  tailgate holds the depth at x = {:.3f} m: {:.4f} +- {:.4f} m (target {:.4f})\n", tg_gauge_x_,
                          tailgate_depth_.mean(), tailgate_depth_.stddev(), tg_target_);
  if (tailgate_depth_.count() && tg_toe_ && tailgate_target_.count())
    report += fmt::format("  tailgate holds the toe at x = {:.3f} m: depth at x = {:.3f} m {:.4f} +- {:.4f} m (target depth {:.4f}, "
                          "Belanger's start {:.4f})\n", tg_target_, tg_gauge_x_, tailgate_depth_.mean(), tailgate_depth_.stddev(),
                          tailgate_target_.mean(), tg_y_ff_);
  if (L.cylinders > 0)
    report += fmt::format("  porous array: {} cylinders in {} rows, porosity {:.3f} (target {:.3f}, particles {:.3f})\n",
                          L.cylinders, L.cylinder_rows, L.porosity_geometric, L.porosity_target, L.porosity_particles);
  return js;
}

}  // namespace froude
