#include "froude/flume/jump_monitor.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "froude/flume/jump_report.hpp"
#include "froude/io/csv.hpp"

namespace froude {

namespace d = diagnostics;

namespace {

std::vector<char> free_fluid_mask(const FluidSet<2>& f) {
  std::vector<char> m(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) m[i] = f.zone[i] == kZoneFluid ? 1 : 0;
  return m;
}

using jump_json::json_num;
using jump_json::pair;

bool is_channel(const Simulation& sim, std::int32_t body) {
  const auto& names = sim.derived().bodies;
  return body >= 0 && static_cast<std::size_t>(body) < names.size() && names[static_cast<std::size_t>(body)] == "channel";
}

}  // namespace

JumpMonitor::JumpMonitor(const Simulation& sim, const geometry::FlumeLayout& layout) : layout_(layout) {
  const CaseSpec& s = sim.spec();
  const DerivedValues& dv = sim.derived();
  spec_ = s.jump ? *s.jump : JumpDiagnosticsSpec{};
  toe_target_ = jump_context(s).toe_target;
  dx_ = s.dx;
  g_ = dv.g;
  const auto& L = layout_;
  q_inlet_ = L.q;
  bins_ = jump_bins(s, L.basin_x0, L.basin_x1);
  options_ = jump_options(s, g_);
  shear_bins_ = bins_;
  bed_ = d::Bed{0.0, -s.flume->bed_slope};
  for (std::size_t b = 0; b < dv.bodies.size(); ++b)
    if (!dv.bodies[b].empty() && dv.bodies[b] != "channel") {
      bodies_.push_back(dv.bodies[b]);
      body_index_.push_back(static_cast<int>(b));
    }
  body_force_.resize(bodies_.size());
  bridging_.assign(dv.bodies.size(), 0);
  for (std::size_t b = 0; b < dv.bodies.size(); ++b)
    bridging_[b] = dv.bodies[b] == "porous" || dv.bodies[b] == "obstacle" || dv.bodies[b] == "weir" || dv.bodies[b] == "tailgate";
  if (s.flume->outlet && L.outlet && L.q > 0.0) {
    outlet_ = true;
    yt_ = yt0_ = L.out_depth;
    // Gauge two tailwater depths upstream of the buffer: the flow's adjustment to the buffer's
    // uniform velocity raises the surface right at its entrance.
    x_out_gauge_ = L.out_x_start - std::max(3.0 * dx_, 2.0 * L.out_depth);
  }
  if (outlet_ && s.flume->outlet->hold_toe_at) {
    // A jump whose tailwater is dy too high moves upstream at c ~ dy sqrt(g/y1)/sqrt(2) (moving-jump
    // momentum balance with Belanger's asymptote Y ~ sqrt(2) F1 - 1/2), so K = sqrt(2 y1/g) / tau
    // makes the toe settle with time scale tau. Proportional only (an integral term beats against the
    // basin's own filling time L/u): the toe settles offset from the target by (y_needed - y_t0)/K,
    // with the held depth where the jump needs it, so the measured y2 is the jump's own.
    control_ = true;
    target_ = *s.flume->outlet->hold_toe_at;
    tau_ = s.flume->outlet->toe_response_time;
    gain_ = std::sqrt(2.0 * L.in_depth / g_) / tau_;
  }
  if (L.inlet && s.flume->inlet && s.flume->inlet->hold_toe_at) {
    in_control_ = true;
    in_target_ = *s.flume->inlet->hold_toe_at;
    in_tau_ = s.flume->inlet->toe_response_time;
    in_v0_ = L.in_velocity;
    in_depth_ = L.in_depth;
  }
  window_from_ = s.average_from;
  window_to_ = s.t_end;
  batches_.resize(kBatches);
  vel_u_.resize(spec_.velocity_stations.size());
  vel_w_.resize(spec_.velocity_stations.size());
  for (const auto& b : sim.moving_bodies()) {
    if (b.name == "tailgate") tg_k_ = static_cast<int>(moving_cols_.size());
    moving_cols_.push_back(b.name == "gate" ? "gate_opening" : b.name == "tailgate" ? "tailgate_height" : "offset_" + b.name);
    moving_base_.push_back(b.name == "gate" ? L.gate_opening0 : b.name == "tailgate" ? L.tailgate_height0 : 0.0);
  }
  if (s.flume->tailgate) {
    const Tailgate& tg = *s.flume->tailgate;
    tg_tau_ = tg.response_time;
    if (tg.hold_depth) {
      tg_depth_ = true;
      tg_target_ = *tg.hold_depth;
      tg_gauge_x_ = tg.depth_gauge_x ? *tg.depth_gauge_x : std::max(L.basin_x0, tg.x - 2.0 * tg_target_);
    } else if (tg.hold_toe_at) {
      tg_toe_ = true;
      tg_target_ = *tg.hold_toe_at;
      // The depth the jump needs, to start from: Belanger's conjugate of the inlet's stream; without an
      // inlet, the gauge's first reading.
      if (L.inlet) tg_y_ff_ = L.in_depth * d::belanger_ratio(L.in_velocity / std::sqrt(g_ * L.in_depth));
      // The gauge: in the uniform tailwater, past the jump's end (L_j ~ 6 y2, the USBR rule; validation-references 1.4) and 4 y2 before
      // the gate, out of the drawdown to the crest (a weir's head is gauged 4-5 H upstream, ISO 1438;
      // at 2 y2, in the toe-control trials, the gauge read 0.03 m below the jump's tailwater).
      tg_gauge_x_ = tg.depth_gauge_x              ? *tg.depth_gauge_x
                    : std::isfinite(tg_y_ff_) ? std::min(tg.x - tg_y_ff_, std::max(tg_target_ + 6.0 * tg_y_ff_, tg.x - 4.0 * tg_y_ff_))
                                              : 0.5 * (tg_target_ + tg.x);
    }
  }
}

std::vector<std::string> JumpMonitor::columns() const {
  std::vector<std::string> c = {"jump_toe", "jump_y1", "jump_y2", "jump_F1"};
  for (double x : spec_.gauges) c.push_back(fmt::format("depth_at_{:g}", x));
  for (double x : spec_.discharge_sections) c.push_back(fmt::format("discharge_at_{:g}", x));
  for (const auto& b : bodies_) c.push_back("force_x_" + b);
  c.insert(c.end(), {"mass_in", "mass_out", "mass_lost", "outlet_depth"});
  c.insert(c.end(), moving_cols_.begin(), moving_cols_.end());
  if (in_control_ || layout_.in_ramp_time > 0.0) c.push_back("inlet_velocity");  // held to the toe, or ramped
  if (tg_toe_) c.push_back("tailgate_target_depth");
  return c;
}

d::SurfaceSpec JumpMonitor::surface_spec(const Simulation& sim) const {
  // The obstacles standing in the water bridge the surface's column (flume/jump.hpp): the wall
  // particles of the porous array, the block, the weir and the tailgate, where they are now (gathered
  // once a step: a sample asks for the profile and the gauges at the same positions).
  if (solids_step_ != sim.steps() || solids_.empty()) {
    solids_.clear();
    const auto& w = sim.engine().walls();
    for (std::size_t k = 0; k < w.size(); ++k)
      if (w.body[k] >= 0 && static_cast<std::size_t>(w.body[k]) < bridging_.size() &&
          bridging_[static_cast<std::size_t>(w.body[k])])
        solids_.push_back(w.x[k]);
    solids_step_ = sim.steps();
  }
  d::SurfaceSpec s{dx_, bed_};
  s.solids = solids_;
  if (const auto& r = sim.derived().refinement) {
    s.coarse_dx = r->dx_coarse;
    s.fine_lo = r->x_min;
    s.fine_hi = r->x_max;
  }
  return s;
}

d::SurfaceProfile JumpMonitor::profile(const Simulation& sim) const {
  const auto& f = sim.engine().fluid();
  const auto mask = free_fluid_mask(f);
  return d::surface_profile(f.x, f.v, bins_, surface_spec(sim), mask);
}

std::vector<std::vector<double>> JumpMonitor::surface_rows(const Simulation& sim) const {
  const auto prof = profile(sim);
  std::vector<std::vector<double>> rows;
  rows.reserve(prof.x.size());
  for (std::size_t i = 0; i < prof.x.size(); ++i)
    rows.push_back({sim.time(), prof.x[i], prof.eta[i], prof.depth[i], prof.u_s[i]});
  return rows;
}

// The instantaneous analysis of one sample (no plateau cut: it reads a 3 %-of-the-rise step, below the dx
// step of an instantaneous profile's depth).
d::JumpAnalysis JumpMonitor::analyse(const std::vector<double>& depth, const std::vector<double>& u_s, double q) const {
  d::JumpOptions o = options_;
  o.plateau_rise = 0.0;
  return d::analyse_jump(bins_.centres(), depth, q, o, u_s);
}

// Discharge: the inlet's, or measured through the middle of the y1 section (reservoir flumes).
double JumpMonitor::measured_q(const Simulation& sim, const d::JumpAnalysis& a) const {
  if (q_inlet_ > 0.0) return q_inlet_;
  if (!a.depths_found) return std::nan("");
  const auto& f = sim.engine().fluid();
  const double x_q = 0.5 * (a.y1_section.lo + a.y1_section.hi);
  return d::discharge(f.x, f.v, f.mass, f.rho, x_q, surface_spec(sim).dx_at(x_q));
}

std::vector<double> JumpMonitor::sample(Simulation& sim, bool average) {
  const auto prof = profile(sim);
  d::JumpAnalysis a = analyse(prof.depth, prof.u_s, q_inlet_ > 0.0 ? q_inlet_ : 1.0);
  const double q = measured_q(sim, a);
  if (q_inlet_ <= 0.0 && std::isfinite(q) && q > 0.0) a = analyse(prof.depth, prof.u_s, q);
  std::vector<double> row = {a.x_toe, a.y1, a.y2, a.F1};
  const auto& f = sim.engine().fluid();
  const auto mask = free_fluid_mask(f);
  for (double x : spec_.gauges) row.push_back(d::depth_gauge(f.x, f.v, x, surface_spec(sim), mask).depth);
  for (double x : spec_.discharge_sections)
    row.push_back(d::discharge(f.x, f.v, f.mass, f.rho, x, surface_spec(sim).dx_at(x)));
  std::vector<Vec2> forces;
  if (!bodies_.empty() || average) forces = sim.engine().wall_forces();
  const auto& w = sim.engine().walls();
  std::vector<double> body_fx(bodies_.size(), 0.0);
  for (std::size_t k = 0; k < forces.size(); ++k)
    for (std::size_t b = 0; b < bodies_.size(); ++b)
      if (w.body[k] == body_index_[b]) body_fx[b] += forces[k][0];
  row.insert(row.end(), body_fx.begin(), body_fx.end());
  const auto& e = sim.engine();
  row.insert(row.end(), {e.mass_in(), e.mass_out(), e.mass_lost(), outlet_ ? yt_ : std::nan("")});
  for (std::size_t k = 0; k < moving_base_.size(); ++k) row.push_back(position(sim, k));
  if (in_control_ || layout_.in_ramp_time > 0.0) row.push_back(e.inlet_velocity());
  if (tg_toe_) row.push_back(tg_y_star_);
  last_toe_ = a.x_toe;
  if (std::isfinite(a.y1)) last_y1_ = a.y1;
  if (tg_depth_ || tg_toe_) tg_h_ = d::depth_gauge(f.x, f.v, tg_gauge_x_, surface_spec(sim), mask).depth;
  if ((tg_depth_ || tg_toe_) && q_inlet_ <= 0.0)
    tg_q_ = d::discharge(f.x, f.v, f.mass, f.rho, tg_gauge_x_, surface_spec(sim).dx_at(tg_gauge_x_));
  if (outlet_) h_out_ = d::depth_gauge(f.x, f.v, x_out_gauge_, surface_spec(sim), mask).depth;

  if (average) {
    if (const int lim = control_limit(); lim < 0) ++at_low_limit_;
    else if (lim > 0) ++at_high_limit_;
    if (samples_ == 0) {
      mass_held_first_ = sim.total_mass();
      mass_in_first_ = e.mass_in();
      mass_out_first_ = e.mass_out();
      t_first_ = sim.time();
      std::int64_t nid = 0;
      for (auto id : w.id) nid = std::max(nid, id + 1);
      force_sum_.assign(static_cast<std::size_t>(nid), Vec2{});
    }
    ++samples_;
    mass_held_last_ = sim.total_mass();
    mass_in_last_ = e.mass_in();
    mass_out_last_ = e.mass_out();
    t_last_ = sim.time();
    depth_avg_.add(prof.depth);
    us_avg_.add(prof.u_s);
    // Discharge and momentum flux through each bin, per unit width (slab = the bin):
    // q = sum V_i u_i / w, S = sum V_i (p_i/rho_i + u_i^2) / w (m^3/s^2), V_i = m_i/rho_i. Steady and
    // frictionless, S is the same at every section (momentum conservation), whatever the velocity and
    // pressure profiles; the depth formula g y^2/2 + q^2/y assumes them uniform and hydrostatic.
    // The clear-water depth of the bin, y_V = sum V_i / w: the water's volume per unit bed area; and the
    // mass depth y_m = sum m_i / (rho0 w): the depth the bin's water would have at the reference density.
    // The advective part A = sum V_i u_i^2 / w, apart: S - A is the pressure's part, to hold against g y^2/2,
    // and A y / q^2 the Boussinesq coefficient beta of the velocity profile (Chow 1959, Open-Channel
    // Hydraulics, section 2-7), which the depth formula takes as 1.
    std::vector<double> qb(bins_.n, 0.0), Sb(bins_.n, 0.0), Vb(bins_.n, 0.0), Mb(bins_.n, 0.0), Ab(bins_.n, 0.0);
    const double inv_rho0_w = 1.0 / (options_.rho * bins_.width);
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (!mask[i]) continue;
      const auto b = bins_.index(f.x[i][0]);
      if (!b) continue;
      const double V = f.mass[i] / f.rho[i], u = f.v[i][0];
      qb[*b] += V * u / bins_.width;
      Sb[*b] += V * (f.p[i] / f.rho[i] + u * u) / bins_.width;
      Ab[*b] += V * u * u / bins_.width;
      Vb[*b] += V / bins_.width;
      Mb[*b] += f.mass[i] * inv_rho0_w;
    }
    q_avg_.add(qb);
    S_avg_.add(Sb);
    vol_avg_.add(Vb);
    mass_avg_.add(Mb);
    adv_avg_.add(Ab);
    // Method of planes at the bin centres: the pair forces across each plane (SphSystem::plane_stress_x)
    // plus the advected momentum, sum m_i u_i (dx_i/dt) / w over the bin (every fluid particle, buffers
    // included: they exert the forces the sweep books), per rho0.
    {
      const auto stress = sim.engine().plane_stress_x(bins_.centre(0), bins_.width, bins_.n);
      std::vector<double> Pb(stress);
      for (std::size_t i = 0; i < f.size(); ++i)
        if (const auto b = bins_.index(f.x[i][0])) Pb[*b] += f.mass[i] * f.v[i][0] * f.vmove[i][0] / bins_.width;
      for (double& v : Pb) v /= options_.rho;
      P_avg_.add(Pb);
      const double span = window_to_ - window_from_;
      const double u = span > 0.0 ? (sim.time() - window_from_) / span : 0.0;
      Batch& bt = batches_[std::min(kBatches - 1, static_cast<std::size_t>(std::max(0.0, u) * kBatches))];
      bt.S.add(Sb);
      bt.P.add(Pb);
      if (bt.force_sum.size() != force_sum_.size()) bt.force_sum.assign(force_sum_.size(), Vec2{});
      for (std::size_t k = 0; k < forces.size(); ++k) bt.force_sum[static_cast<std::size_t>(w.id[k])] += forces[k];
      ++bt.samples;
    }
    // By wall id: moving gates re-sort the wall storage.
    for (std::size_t k = 0; k < forces.size(); ++k) force_sum_[static_cast<std::size_t>(w.id[k])] += forces[k];
    if ((tg_depth_ || tg_toe_) && tg_k_ >= 0) tailgate_h_.add(position(sim, static_cast<std::size_t>(tg_k_)));
    if ((tg_depth_ || tg_toe_) && std::isfinite(tg_h_)) tailgate_depth_.add(tg_h_);
    if (tg_toe_ && std::isfinite(tg_y_star_)) tailgate_target_.add(tg_y_star_);
    // Bed shear: the streamwise viscous force (laminar with the no-slip extrapolation, or Monaghan-Kos
    // friction) on the bed's particles (upward normal), per bin width: tau_b = rho nu du/dn at the bed.
    // The pressure term's tangential part (lattice noise of the dynamic boundary) is left out.
    std::vector<d::WallForceRow> bed;
    const auto visc = sim.engine().wall_viscous_forces();
    for (std::size_t k = 0; k < w.size(); ++k)
      if (w.normal[k][1] > 0.7 && is_channel(sim, w.body[k]))
        bed.push_back({w.x[k][0], visc[k][0]});
    shear_avg_.add(d::bed_shear_profile(bed, shear_bins_));
    // Numerical: the artificial viscosity's share of the bed particles' streamwise force (seed eq. 6).
    bed.clear();
    const auto av = sim.engine().wall_av_forces();
    for (std::size_t k = 0; k < w.size(); ++k)
      if (w.normal[k][1] > 0.7 && is_channel(sim, w.body[k])) bed.push_back({w.x[k][0], av[k][0]});
    shear_av_avg_.add(d::bed_shear_profile(bed, shear_bins_));
    // Modelled turbulent stress: the SPS shear stress of the fluid's first layer above the bed (its
    // particles stand dx/2 above the bed's surface; the band is [0, dx)).
    if (sim.spec().turbulence == Turbulence::sps) {
      std::vector<d::NearBedRow> near;
      for (std::size_t i = 0; i < f.size(); ++i)
        if (f.zone[i] == kZoneFluid) near.push_back({f.x[i][0], f.x[i][1], f.rho[i] * f.tau[i][2]});
      shear_sps_avg_.add(d::near_bed_stress_profile(near, shear_bins_, bed_, dx_));
    }
    const double height = sim.spec().flume->wall_height;
    for (std::size_t k = 0; k < spec_.velocity_stations.size(); ++k) {
      d::VelocityProfileSpec vs;
      vs.x_s = spec_.velocity_stations[k];
      vs.dz = dx_;
      vs.dx = dx_;
      vs.bed = bed_;
      vs.height = height;
      const auto vp = d::velocity_profile(f.x, f.v, vs, mask);
      vel_u_[k].add(vp.u);
      vel_w_[k].add(vp.w);
    }
    auto add = [](d::RunningStats& st, double v) {
      if (std::isfinite(v)) st.add(v);
    };
    add(toe_, a.x_toe);
    toe_trend_.add(sim.time(), a.x_toe);
    add(y1_, a.y1);
    add(y2_, a.y2);
    add(F1_, a.F1);
    add(ratio_, a.y2 / a.y1);
    add(loss_, a.EL_over_E1);
    add(Lj_, a.Lj);
    add(Lr_, a.Lr);
    add(V1_, a.V1);
    add(E1_, a.E1);
    add(E2_, a.E2);
    add(q_, q);
    if (in_control_) v_in_.add(e.inlet_velocity());
    for (std::size_t b = 0; b < bodies_.size(); ++b) body_force_[b].add(body_fx[b]);
  }
  return row;
}

bool JumpMonitor::steady_stop_due() const {
  if (!spec_.stop_when_steady || samples_ < static_cast<std::size_t>(kMinSamples)) return false;
  if (t_last_ - t_first_ < spec_.steady_window * (1.0 - 1e-9)) return false;
  // The report's test (steady_window, with kSteadyStopMargin) on the window so far, and the toe within
  // kToeTolerance_y1 y1 of a toe control's target.
  if (toe_.count() < static_cast<std::size_t>(kMinSamples) || y1_.count() == 0) return false;
  const double din = mass_in_last_ - mass_in_first_, dout = mass_out_last_ - mass_out_first_;
  const double y1 = y1_.mean();
  if (!(din > 0.0) || !steady_window(dout / din, toe_trend_.slope(), y1, g_, kSteadyStopMargin)) return false;
  return !std::isfinite(toe_target_) || std::abs(toe_.mean() - toe_target_) <= kToeTolerance_y1 * y1;
}

template <class Ar>
void JumpMonitor::checkpoint_state(Ar& ar) {
  ar(samples_, depth_avg_, us_avg_, shear_avg_, shear_sps_avg_, shear_av_avg_, q_avg_, S_avg_, P_avg_, vol_avg_, mass_avg_, adv_avg_, force_sum_,
     batches_, vel_u_, vel_w_);
  ar(toe_, y1_, y2_, F1_, ratio_, loss_, Lj_, Lr_, V1_, E1_, E2_, q_, toe_trend_, body_force_);
  ar(mass_held_first_, mass_in_first_, mass_out_first_, t_first_, mass_held_last_, mass_in_last_, mass_out_last_,
     t_last_);
  ar(last_toe_, toe_filtered_, last_time_, yt_, h_out_, h_filtered_, q_inlet_, in_toe_filtered_, in_last_time_, v_in_);
  ar(tailgate_h_, tailgate_depth_, tailgate_target_, tg_h_, tg_h_filtered_, tg_toe_filtered_, tg_last_time_, last_y1_,
     tg_integral_, tg_y_ff_, tg_y_star_, tg_toe_speed_, tg_trim_, tg_q_, tg_q_filtered_);
  ar(at_low_limit_, at_high_limit_);
}

void JumpMonitor::save_state(io::BinaryWriter& out) { checkpoint_state(out); }

void JumpMonitor::load_state(io::BinaryReader& in) {
  checkpoint_state(in);
  solids_step_ = -1;  // the obstacles' positions are gathered again
}

}  // namespace froude
