// Time integrators. Each is written against a System that offers
//   fluid()  -> FluidSet (x, v, rho and the rates acc = dv/dt, vmove = dx/dt, drho = drho/dt),
//   walls()  -> WallSet (rho, drho) when integrate_wall_density() is true,
//   sweep()  -> evaluates all rates at the current state,
//   after_density_update() -> post-update corrections (dynamic walls: rho >= rho0).
// So the SPH system and the harmonic-oscillator test system share the same code. symplectic,
// predictor_corrector and beeman make two force sweeps per step; verlet makes one.
//
// symplectic: position Verlet in two half steps (Leimkuhler et al. 1996; the DualSPHysics form,
//   Crespo et al. 2015): x^{1/2} = x^n + dt/2 V^n, v^{1/2} = v^n + dt/2 F^n, rho^{1/2} = rho^n + dt/2 D^n;
//   sweep at n+1/2; v^{n+1} = v^n + dt F^{1/2}; x^{n+1} = x^{1/2} + dt/2 (v^{n+1} + V^{1/2} - v^{1/2});
//   rho^{n+1} = rho^n (2 - e)/(2 + e), e = -(D^{1/2}/rho^{1/2}) dt (Monaghan 2005). Second order.
// predictor_corrector: SPHysics's half-step predictor-corrector (seed-methods 1.5), i.e. the midpoint
//   rule: phi^{1/2} = phi^n + dt/2 rate^n; sweep; phi^{n+1} = phi^n + dt rate^{1/2}. Second order.
//   (SPHysics advances time by the new dt after taking the half steps with the old one; froude uses
//   one dt per step.)
// beeman: the seed's modified Beeman (seed-methods 1.2; Capone et al. 2007): Beeman predictor
//   x* = x^n + dt V^n + dt^2 (2/3 F^n - 1/6 F^{n-1}),  v* = v^n + dt (3/2 F^n - 1/2 F^{n-1}), rho* likewise,
//   sweep at *, Adams-Bashforth-Moulton corrector
//   x^{n+1} = x^n + dt Vc + dt^2 (1/6 F* + 1/3 F^n),  v^{n+1} = v^n + dt/12 (5 F* + 8 F^n - F^{n-1}), rho likewise,
//   with Vc = V* (position = "sphysics", first order in x, seed-methods 1.3) or V^n ("textbook").
//   F^{n-1}, D^{n-1} are the first-sweep rates of the previous step. Start (beeman.start):
//   "copy_rates" sets F^{-1} := F^0 in the first step; "priming_step" takes one zero-length step
//   first, as SPHysics does (finding 1): it leaves the state unchanged and sets the same history, so
//   both starts give identical states; the priming step costs two sweeps and is counted as a step.
// verlet: the leapfrog Verlet scheme of Verlet (1967) in the form used for WCSPH by Monaghan (1989)
//   and DualSPHysics (Crespo et al. 2015, eqs. 29-31): one sweep at n, then
//   x^{n+1} = x^n + dt V^n + dt^2/2 F^n,  v^{n+1} = v^{n-1} + 2 dt F^n,  rho^{n+1} = rho^{n-1} + 2 dt D^n.
//   Every euler_every-th step, the first step, and the step after a density filter (restart_leapfrog())
//   are first-order steps v^{n+1} = v^n + dt F^n, rho^{n+1} = rho^n +
//   dt D^n, which couple the leapfrog's odd and even solutions again. (v, rho)^{n-1} are kept in
//   v_n, rho_n between steps. With a variable dt the leap is 2 dt of the current step, as in
//   DualSPHysics. Second order between the first-order steps. The volume correction's small relaxation
//   of rho is added to both levels instead (shift_leapfrog_density).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "froude/case/case.hpp"

namespace froude {

class TimeIntegrator {
 public:
  TimeIntegrator(IntegratorKind kind, BeemanPosition pos = BeemanPosition::sphysics,
                 BeemanStart start = BeemanStart::copy_rates, int verlet_euler_every = 40)
      : kind_(kind), pos_(pos), start_(start), euler_every_(verlet_euler_every < 1 ? 1 : verlet_euler_every) {}

  IntegratorKind kind() const { return kind_; }
  // True when the scheme wants a zero-length priming step before the first real one.
  bool wants_priming_step() const {
    return kind_ == IntegratorKind::beeman && start_ == BeemanStart::priming_step && !primed_;
  }
  // Forget the rate history (after particles are added or removed, the history is still valid per
  // particle since every array is compacted together, so this is only for restarts).
  void reset() {
    primed_ = false;
    leap_ready_ = false;
  }
  // verlet: the state was changed outside the scheme (a density filter), so
  // (v, rho)^{n-1} no longer belong to it: the next step is a first-order one.
  void restart_leapfrog() { leap_ready_ = false; }
  // verlet: a change of the fluid's density between steps that is a small relaxation, not a new state
  // (the volume correction, rho <- rho + delta), is added to rho^{n-1} too, so that both of the
  // leapfrog's levels carry it and the leap rho^{n+1} = rho^{n-1} + 2 dt D^n goes on (a restart would
  // make every volume_correction_every-th step a first-order one). rho_before: the density before it.
  bool keeps_density_history() const { return kind_ == IntegratorKind::verlet && leap_ready_; }
  template <class Sys>
  void shift_leapfrog_density(Sys& sys, const std::vector<double>& rho_before) {
    if (!keeps_density_history()) return;
    auto& f = sys.fluid();
    for (std::size_t i = 0; i < f.size(); ++i) f.rho_n[i] += f.rho[i] - rho_before[i];
  }
  int sweeps_per_step() const { return kind_ == IntegratorKind::verlet ? 1 : 2; }
  // The integrator's own state between steps, for checkpoints (io/binary_archive.hpp): every member
  // that changes during a run must be listed here (the rate history lives in the particle arrays).
  template <class Ar>
  void checkpoint_state(Ar& ar) {
    ar(primed_);
    ar(leap_ready_);
    ar(verlet_steps_);
  }

  template <class Sys>
  void step(Sys& sys, double dt) {
    switch (kind_) {
      case IntegratorKind::symplectic: symplectic(sys, dt); break;
      case IntegratorKind::predictor_corrector: predictor_corrector(sys, dt); break;
      case IntegratorKind::beeman: beeman(sys, dt); break;
      case IntegratorKind::verlet: verlet(sys, dt); break;
    }
  }

 private:
  // The first half of the symplectic and predictor-corrector steps: sweep at n, store the state,
  // phi^{1/2} = phi^n + dt/2 rate^n, then sweep at n + 1/2.
  template <class Sys>
  static void half_step(Sys& sys, double dt) {
    auto& f = sys.fluid();
    auto& w = sys.walls();
    const double hdt = 0.5 * dt;
    sys.sweep();
    const std::size_t n = f.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      f.x_n[i] = f.x[i];
      f.v_n[i] = f.v[i];
      f.rho_n[i] = f.rho[i];
      f.x[i] += hdt * f.vmove[i];
      f.v[i] += hdt * f.acc[i];
      f.rho[i] += hdt * f.drho[i];
    }
    if (sys.integrate_wall_density())
      for (std::size_t k = 0; k < w.size(); ++k) {
        w.rho_n[k] = w.rho[k];
        w.rho[k] += hdt * w.drho[k];
      }
    sys.after_density_update();
    sys.sweep();
  }

  template <class Sys>
  void symplectic(Sys& sys, double dt) {
    auto& f = sys.fluid();
    auto& w = sys.walls();
    const bool wd = sys.integrate_wall_density();
    const double hdt = 0.5 * dt;
    const std::size_t n = f.size();
    half_step(sys, dt);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const auto xsph_corr = f.vmove[i] - f.v[i];
      f.v[i] = f.v_n[i] + dt * f.acc[i];
      f.x[i] += hdt * (f.v[i] + xsph_corr);
      const double e = -(f.drho[i] / f.rho[i]) * dt;
      f.rho[i] = f.rho_n[i] * (2.0 - e) / (2.0 + e);
    }
    if (wd)
      for (std::size_t k = 0; k < w.size(); ++k) {
        const double e = -(w.drho[k] / w.rho[k]) * dt;
        w.rho[k] = w.rho_n[k] * (2.0 - e) / (2.0 + e);
      }
    sys.after_density_update();
  }

  template <class Sys>
  void predictor_corrector(Sys& sys, double dt) {
    auto& f = sys.fluid();
    auto& w = sys.walls();
    const bool wd = sys.integrate_wall_density();
    const std::size_t n = f.size();
    half_step(sys, dt);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      f.x[i] = f.x_n[i] + dt * f.vmove[i];
      f.v[i] = f.v_n[i] + dt * f.acc[i];
      f.rho[i] = f.rho_n[i] + dt * f.drho[i];
    }
    if (wd)
      for (std::size_t k = 0; k < w.size(); ++k) w.rho[k] = w.rho_n[k] + dt * w.drho[k];
    sys.after_density_update();
  }

  template <class Sys>
  void beeman(Sys& sys, double dt) {
    auto& f = sys.fluid();
    auto& w = sys.walls();
    const bool wd = sys.integrate_wall_density();
    sys.sweep();
    const std::size_t n = f.size();
    if (!primed_) {  // F^{-1} := F^0 (both starts; see the header comment)
      for (std::size_t i = 0; i < n; ++i) {
        f.acc_prev[i] = f.acc[i];
        f.drho_prev[i] = f.drho[i];
      }
      if (wd)
        for (std::size_t k = 0; k < w.size(); ++k) w.drho_prev[k] = w.drho[k];
      primed_ = true;
    }
    const double dt2 = dt * dt;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      f.x_n[i] = f.x[i];
      f.v_n[i] = f.v[i];
      f.rho_n[i] = f.rho[i];
      f.acc_n[i] = f.acc[i];
      f.vmove_n[i] = f.vmove[i];
      f.drho_n[i] = f.drho[i];
      f.x[i] = f.x_n[i] + dt * f.vmove_n[i] + dt2 * ((2.0 / 3.0) * f.acc_n[i] - (1.0 / 6.0) * f.acc_prev[i]);
      f.v[i] = f.v_n[i] + dt * (1.5 * f.acc_n[i] - 0.5 * f.acc_prev[i]);
      f.rho[i] = f.rho_n[i] + dt * (1.5 * f.drho_n[i] - 0.5 * f.drho_prev[i]);
    }
    if (wd)
      for (std::size_t k = 0; k < w.size(); ++k) {
        w.rho_n[k] = w.rho[k];
        w.drho_n[k] = w.drho[k];
        w.rho[k] = w.rho_n[k] + dt * (1.5 * w.drho_n[k] - 0.5 * w.drho_prev[k]);
      }
    sys.after_density_update();
    sys.sweep();
    const bool sph_pos = pos_ == BeemanPosition::sphysics;
    const double d12 = dt / 12.0;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const auto vc = sph_pos ? f.vmove[i] : f.vmove_n[i];
      f.x[i] = f.x_n[i] + dt * vc + dt2 * ((1.0 / 6.0) * f.acc[i] + (1.0 / 3.0) * f.acc_n[i]);
      f.v[i] = f.v_n[i] + d12 * (5.0 * f.acc[i] + 8.0 * f.acc_n[i] - f.acc_prev[i]);
      f.rho[i] = f.rho_n[i] + d12 * (5.0 * f.drho[i] + 8.0 * f.drho_n[i] - f.drho_prev[i]);
      f.acc_prev[i] = f.acc_n[i];
      f.drho_prev[i] = f.drho_n[i];
    }
    if (wd)
      for (std::size_t k = 0; k < w.size(); ++k) {
        w.rho[k] = w.rho_n[k] + d12 * (5.0 * w.drho[k] + 8.0 * w.drho_n[k] - w.drho_prev[k]);
        w.drho_prev[k] = w.drho_n[k];
      }
    sys.after_density_update();
  }

  template <class Sys>
  void verlet(Sys& sys, double dt) {
    auto& f = sys.fluid();
    auto& w = sys.walls();
    const bool wd = sys.integrate_wall_density();
    sys.sweep();
    ++verlet_steps_;
    const bool euler = !leap_ready_ || verlet_steps_ % euler_every_ == 0;
    leap_ready_ = true;
    const double hdt2 = 0.5 * dt * dt, dt2 = 2.0 * dt;
    const std::size_t n = f.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const auto v_old = f.v[i];
      const double rho_old = f.rho[i];
      f.x[i] += dt * f.vmove[i] + hdt2 * f.acc[i];
      if (euler) {
        f.v[i] = v_old + dt * f.acc[i];
        f.rho[i] = rho_old + dt * f.drho[i];
      } else {
        f.v[i] = f.v_n[i] + dt2 * f.acc[i];
        f.rho[i] = f.rho_n[i] + dt2 * f.drho[i];
      }
      f.v_n[i] = v_old;
      f.rho_n[i] = rho_old;
    }
    if (wd)
      for (std::size_t k = 0; k < w.size(); ++k) {
        const double rho_old = w.rho[k];
        w.rho[k] = euler ? rho_old + dt * w.drho[k] : w.rho_n[k] + dt2 * w.drho[k];
        w.rho_n[k] = rho_old;
      }
    sys.after_density_update();
  }

  IntegratorKind kind_;
  BeemanPosition pos_;
  BeemanStart start_;
  int euler_every_ = 40;
  std::int64_t verlet_steps_ = 0;
  bool leap_ready_ = false;  // verlet: (v, rho)^{n-1} are in v_n, rho_n
  bool primed_ = false;
};

}  // namespace froude
