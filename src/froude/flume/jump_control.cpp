// The flume's controllers, run after each series row (JumpMonitor::control): the tailgate holding a depth
// or the toe, the outlet's tailwater and the inlet's velocity holding the toe. Their state lives in the
// JumpMonitor (flume/jump_monitor.hpp) and is saved in its checkpoints.
#include <algorithm>
#include <cmath>

#include "froude/flume/jump_monitor.hpp"
#include "froude/flume/jump_report.hpp"

namespace froude {

namespace d = diagnostics;

namespace {

// First-order low-pass filter of the controllers: y -> y + min(1, dt/T) (x - y), started at x.
void low_pass(double& y, double x, double dt, double T) {
  if (!std::isfinite(y)) y = x;
  y += std::min(1.0, dt / T) * (x - y);
}

}  // namespace

// Tailgate control. Holding a depth y_t at the gauge: the gate is set from the weir law, its crest
// P = P_c(y_t, q) + trim, P_c the crest over which q passes at critical depth when the depth upstream is
// y_t (d::weir_crest_for_depth: y_t + q^2/(2 g y_t^2) = P + 1.5 y_c; q the inlet's, or measured at the
// gauge and filtered over tau), and the trim integrates the depth error, d(trim)/dt = -(y - y_t)/tau,
// y the gauge's depth filtered over 0.25 s; the gate follows its setting within 0.5 s, its speed capped
// at 0.1 sqrt(g y_t). (The critical-flow relation fits froude's 3 dx plate within 0.002-0.004 m of P in
// both tailgate cases; Rehbock's sharp-crested equation was 0.034 m off at H/P = 2.5.) The
// basin answers a move of the gate with the filling time T_f = L_b H/(1.5 q) (storage over the weir's
// dq/dy), so the depth follows a change of y_t within T_f without overshoot (the weir law carries it),
// and the trim removes the weir law's error with T_f e'' + e' + e/tau = 0, damping 0.5 sqrt(tau/T_f).
// An earlier controller moved the gate by the integral alone, which at T_f ~ tau rang with a period of
// 2 pi sqrt(T_f tau) (about 20 s for the toe case, docs/validation.md).
// Holding the toe: a cascade onto that depth loop.
// The depth target is the tailwater the jump needs, y* = y_ff + sqrt(2 y1/g) ((e + (1/T_i) int e dt)/tau
// + c), e = x_toe - x_target (filtered over tau/2), c the toe's speed (the filtered toe's rate, filtered
// over tau/2), y_ff Belanger's conjugate depth of the inlet's stream, T_i = 3 tau. A tailwater dy too
// high moves the jump upstream at c = -dy sqrt(g/(2 y1)) (the moving-jump relation of the outlet
// control), so the c term is the tailwater deficit the drift shows and the e term brings the toe back
// within tau; the integral removes the offset of y_ff (the 2-6 % by which the needed tailwater differs
// from Belanger's). With the depth loop a lag T_f, the toe loop is T_f z'' + 2 z' + z/tau = 0 for the
// depth error z: damping sqrt(tau/T_f), so tau >= T_f.
void JumpMonitor::control_tailgate(Simulation& sim) {
  if (!tg_depth_ && !tg_toe_) return;
  const double t = sim.time(), dt = t - tg_last_time_;
  tg_last_time_ = t;
  if (tg_k_ < 0 || !std::isfinite(tg_h_)) return;
  low_pass(tg_h_filtered_, tg_h_, dt, 0.25);
  if (q_inlet_ <= 0.0 && std::isfinite(tg_q_)) low_pass(tg_q_filtered_, tg_q_, dt, tg_tau_);
  double y_target = tg_target_;
  if (tg_toe_) {
    if (!std::isfinite(tg_y_ff_)) tg_y_ff_ = tg_h_filtered_;  // no inlet: start from the tailwater as it is
    y_target = std::isfinite(tg_y_star_) ? tg_y_star_ : tg_y_ff_;
    if (std::isfinite(last_toe_)) {  // no toe in this sample: keep the depth target
      const double toe_before = tg_toe_filtered_;
      low_pass(tg_toe_filtered_, last_toe_, dt, 0.5 * tg_tau_);
      if (std::isfinite(toe_before) && dt > 0.0) low_pass(tg_toe_speed_, (tg_toe_filtered_ - toe_before) / dt, dt, 0.5 * tg_tau_);
      const double y1 = q_inlet_ > 0.0 ? layout_.in_depth : last_y1_;
      if (std::isfinite(y1)) {
        const double tau_o = tg_tau_, e = tg_toe_filtered_ - tg_target_, c = std::isfinite(tg_toe_speed_) ? tg_toe_speed_ : 0.0;
        tg_integral_ += e * dt / (3.0 * tau_o);
        y_target = std::clamp(tg_y_ff_ + std::sqrt(2.0 * y1 / g_) * ((e + tg_integral_) / tau_o + c), 0.5 * tg_y_ff_, 1.5 * tg_y_ff_);
      }
    }
    tg_y_star_ = y_target;
  }
  tg_trim_ -= (tg_h_filtered_ - y_target) * dt / tg_tau_;
  const double q = q_inlet_ > 0.0 ? q_inlet_ : (std::isfinite(tg_q_filtered_) ? tg_q_filtered_ : 0.0);
  const double P = position(sim, static_cast<std::size_t>(tg_k_));
  const double P_set = d::weir_crest_for_depth(y_target, q, g_) + tg_trim_;
  const double w = (P_set - P) / 0.5, cap = 0.1 * std::sqrt(g_ * y_target);
  sim.set_body_velocity("tailgate", std::clamp(w, -cap, cap));
}

// Holding the toe with the inflow (flume.inlet.hold_toe_at). At a fixed y1 and tailwater, raising V1
// by dV raises the tailwater the jump needs by sqrt(2 y1/g) dV (Belanger's asymptote Y ~ sqrt(2) F1)
// and so its speed by k sqrt(2 y1/g) dV = dV (k = sqrt(g/(2 y1)), the moving-jump relation of the
// outlet control). So V1 = V1_0 - e/tau, e = x_toe - x_target (toe filtered over tau/2), gives
// dx/dt = c0 - e/tau: the toe settles within tau, offset c0 tau from the target (c0 its drift at
// V1_0). A change of V1 reaches the toe in x_target/V1 (0.4 s for the shipped free jump), against
// the 3.5 s a change of the outlet takes to cross the subcritical basin; the loop stays
// non-oscillatory while that delay is under tau/e. V1 is kept within 30 % of the case's value.
void JumpMonitor::control_inlet(Simulation& sim) {
  if (!in_control_) return;
  const double t = sim.time(), dt = t - in_last_time_;
  in_last_time_ = t;
  if (!std::isfinite(last_toe_)) return;  // no toe in this sample: keep the setting
  low_pass(in_toe_filtered_, last_toe_, dt, 0.5 * in_tau_);
  const double e = in_toe_filtered_ - in_target_;
  const double v = std::clamp(in_v0_ - e / in_tau_, kInletVelocityMin * in_v0_, kInletVelocityMax * in_v0_);
  sim.engine().set_inlet_velocity(v);
  q_inlet_ = v * in_depth_;
}

int JumpMonitor::control_limit() const {
  constexpr double eps = 1e-9;
  if (control_) {
    if (yt_ <= kOutletDepthMin * yt0_ * (1.0 + eps)) return -1;
    if (yt_ >= kOutletDepthMax * yt0_ * (1.0 - eps)) return 1;
  }
  if (in_control_ && in_depth_ > 0.0) {
    const double v = q_inlet_ / in_depth_;
    if (v <= kInletVelocityMin * in_v0_ * (1.0 + eps)) return -1;
    if (v >= kInletVelocityMax * in_v0_ * (1.0 - eps)) return 1;
  }
  return 0;
}

void JumpMonitor::control(Simulation& sim) {
  control_tailgate(sim);
  control_inlet(sim);
  if (!outlet_) return;
  const double t = sim.time(), dt = t - last_time_;
  last_time_ = t;
  // During the inflow's ramp (flume.inlet.ramp_time) the outlet passes the inflow of the moment, and
  // the toe control holds its start: the toe then only follows the ramp.
  const bool ramping = t < layout_.in_ramp_time;
  const double q = ramping ? sim.engine().inlet_velocity() * layout_.in_depth : q_inlet_;
  if (control_ && !ramping && std::isfinite(last_toe_)) {  // no toe in this sample: keep the setting
    low_pass(toe_filtered_, last_toe_, dt, 0.5 * tau_);
    const double e = toe_filtered_ - target_;
    yt_ = std::clamp(yt0_ + gain_ * e, kOutletDepthMin * yt0_, kOutletDepthMax * yt0_);
  }
  // The outlet drains like a weir: u = (q / y_t) (h / y_t)^4, h the depth 2 y_t upstream of the outlet
  // (filtered over 0.25 s). Its outflow q (h/y_t)^5 equals the inflow only at h = y_t, and the basin
  // relaxes to it five times faster than with a fixed u = q / y_t (time scale L / (5 u)).
  if (std::isfinite(h_out_)) low_pass(h_filtered_, h_out_, dt, 0.25);
  const double r = std::isfinite(h_filtered_) ? std::clamp(h_filtered_ / yt_, 0.7, 1.3) : 1.0;
  sim.engine().set_outlet_velocity(q / yt_ * std::pow(r, 4.0));
}

}  // namespace froude
