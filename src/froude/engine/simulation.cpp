#include "froude/engine/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "froude/core/error.hpp"
#include "froude/core/stop.hpp"
#include "froude/engine/memory_estimate.hpp"
#include "froude/engine/geometry/builder.hpp"
#include "froude/engine/geometry/case_checks.hpp"
#include "froude/engine/geometry/estimate.hpp"
#include "froude/engine/refinement/refined_setup.hpp"
#include "froude/engine/state_check.hpp"

namespace froude {

namespace {

// The verlet scheme's leap v^{n+1} = v^{n-1} + 2 dt F^n is unstable for diffusion (dv/dt = -lambda v):
// its parasitic root grows by (1 + lambda dt) a step. The first-order step every N steps
// (numerics.verlet_euler_every) resets that mode to a fraction ~lambda dt of itself, so over a cycle it is
// amplified by about x (1 + x)^N, x = lambda dt. Morris et al.'s (1997) limit dt = 0.125 h^2 / nu is
// x = 2 (forward Euler's bound) for the stiffest viscous mode, lambda_max = 16 nu / h^2; the verlet scheme
// takes the x that keeps the cycle's amplification at 1/2, as a fraction x / 2 of that limit (N = 40:
// x = 0.055, a factor 0.027). Laminar viscosity only: in a flume (nu = 1e-6 m^2/s) the viscous limit is
// orders of magnitude above the acoustic one and this factor does not bind.
double verlet_viscous_dt_factor(const CaseSpec& spec) {
  if (spec.integrator != IntegratorKind::verlet || spec.verlet_euler_every < 2) return 1.0;
  const int N = spec.verlet_euler_every;
  double lo = 0.0, hi = 2.0;
  for (int it = 0; it < 60; ++it) {
    const double x = 0.5 * (lo + hi);
    (x * std::pow(1.0 + x, N) > 0.5 ? hi : lo) = x;
  }
  return 0.5 * lo;
}

}  // namespace

namespace {

// The case as built: the scene's walls and fluid after the case's own, its domain when the case's is
// automatic, and the reference depth for the speed it expects.
CaseSpec with_scene(const CaseSpec& in, const Scene& scene, double g) {
  CaseSpec s = in;
  if (scene.empty()) return s;
  s.walls_geom.insert(s.walls_geom.end(), scene.walls.begin(), scene.walls.end());
  s.fluid.insert(s.fluid.end(), scene.fluid.begin(), scene.fluid.end());
  if (in.domain_auto && scene.domain) {
    s.domain_min = (*scene.domain)[0];
    s.domain_max = (*scene.domain)[1];
  }
  // A flow faster than sqrt(g H): the reference depth grows to V^2 / g so that
  // c0 = coef sqrt(g h_swl) >= coef V (the seed's c0 >= 10 v_max, seed-methods 7.1).
  if (!s.h_swl && scene.expected_speed > 0.0) {
    const double H = geometry::reference_depth(s);
    s.h_swl = std::max(H, scene.expected_speed * scene.expected_speed / g);
  }
  return s;
}


// Periodic duplicates and bed slots out of freshly built particles (the constructor says why).
void tidy_built(geometry::BuiltParticles& built, const CaseSpec& spec, const std::array<bool, 2>& per,
                const Scene& scene) {
  auto outside_period = [&](const Vec2& x) {
    for (int k = 0; k < 2; ++k) {
      const double lo = spec.domain_min[k], hi = spec.domain_max[k], tol = 1e-9 * (hi - lo);
      if (per[k] && (x[k] < lo - tol || x[k] >= hi - tol)) return true;
    }
    return false;
  };
  if (per[0] || per[1]) {
    std::vector<char> keep(built.walls.size());
    for (std::size_t k = 0; k < keep.size(); ++k) keep[k] = outside_period(built.walls.x[k]) ? 0 : 1;
    built.walls.compact(keep);
    keep.assign(built.fluid.size(), 1);
    for (std::size_t k = 0; k < keep.size(); ++k) keep[k] = outside_period(built.fluid.x[k]) ? 0 : 1;
    built.fluid.compact(keep);
  }
  if (!scene.bed_slots.empty()) {
    const auto ch = std::find(built.bodies.begin(), built.bodies.end(), scene.slot_body);
    const int channel = ch == built.bodies.end() ? -1 : static_cast<int>(ch - built.bodies.begin());
    std::vector<char> keep(built.walls.size(), 1);
    for (std::size_t k = 0; k < keep.size(); ++k)
      for (const auto& s : scene.bed_slots)
        if (built.walls.body[k] == channel && built.walls.x[k][0] > s[0] - 0.25 * spec.dx &&
            built.walls.x[k][0] < s[1] + 0.25 * spec.dx)
          keep[k] = 0;
    built.walls.compact(keep);
    for (std::size_t k = 0; k < built.walls.size(); ++k) built.walls.id[k] = static_cast<std::int64_t>(k);  // ids stay 0..n-1
  }
}

}  // namespace

Simulation::Simulation(const CaseSpec& in, const Scene& scene) {
  DerivedValues& d = derived_;
  d.g = std::hypot(in.gravity[0], in.gravity[1]);
  d.h = in.h_over_dx * in.dx;
  d.support = 2.0 * d.h;
  if (in.flume && scene.empty())  // the one place the engine looks at [flume]: a guard against a bare build
    throw Error("a case with a [flume] is built through the flume layer (flume/flume_scene.hpp: flume_simulation)");
  spec_ = with_scene(in, scene, d.g);
  const CaseSpec& spec = spec_;
  // Bounded set-up: the particle count from the geometry, before anything is built; then the
  // geometry checks (fluid or walls outside the domain, overlaps, probes and sections).
  const std::size_t user_fluid = in.fluid.size(), user_walls = in.walls_geom.size();
  const geometry::ParticleEstimate estimate = geometry::estimate_particles(spec, user_fluid, user_walls, d.h, scene.label,
                                                                                 scene.size_key, scene.size_detail);
  geometry::check_particle_budget(spec, estimate);
  d.particles_estimated = estimate.total();
  const MemoryEstimate memory = estimate_memory(spec, estimate, d.support, spec.dx);
  check_memory_budget(spec, estimate, memory);
  d.memory_estimated = memory.total();
  d.memory_detail = memory_parts(estimate, memory);
  poll_stop("set-up");
  geometry::check_case_geometry(spec, user_fluid, user_walls, d.warnings, scene.key);
  if (scene.check) scene.check(spec, d.warnings);
  d.h_swl = geometry::reference_depth(spec);
  if (!(d.h_swl > 0.0)) throw CaseError("physics.h_swl", "reference depth is zero; give physics.h_swl > 0");
  if (!(d.g > 0.0)) throw CaseError("physics.gravity", "zero gravity needs physics.h_swl and a sound speed; not supported");
  // c0 = coef sqrt(g H) (seed-methods 7.1); B = c0^2 rho0 / gamma (seed eq. 10).
  d.c0 = spec.coef_sound * std::sqrt(d.g * d.h_swl);
  const TaitEos eos(spec.rho0, spec.gamma, d.c0);
  d.B = eos.B;

  // Along a periodic axis, a shape that spans the period puts particles on both ends: those at or
  // beyond the upper end duplicate images of the lower end and are dropped (fluid too). A body that
  // slides in a slot (a tailgate): the bed is cut where it passes (its own particles fill the slot).
  const std::array<bool, 2> per = {spec.periodic == Periodicity::x || spec.periodic == Periodicity::xz,
                                   spec.periodic == Periodicity::z || spec.periodic == Periodicity::xz};
  auto build = [&](const CaseSpec& sp, double h) {
    auto b = geometry::build_particles(sp, eos, h);
    poll_stop("set-up");
    tidy_built(b, sp, per, scene);
    return b;
  };
  auto built = build(spec, d.h);
  for (const auto& m : scene.motions) {
    const auto it = std::find(built.bodies.begin(), built.bodies.end(), m.body);
    if (it == built.bodies.end()) continue;
    MovingBody b;
    b.name = m.body;
    b.index = static_cast<int>(it - built.bodies.begin());
    b.motion = m;
    b.offset = m.offset_at(0.0);  // 0: built at the schedule's first opening
    moving_.push_back(b);
  }
  d.n_fluid = built.fluid.size();
  d.n_wall = built.walls.size();
  d.fluid_removed_overlap = built.fluid_removed_overlap;
  d.wall_layers = built.wall_layers;
  d.bodies = built.bodies;
  d.mass_min = *std::min_element(built.fluid.mass.begin(), built.fluid.mass.end());
  d.mass_max = *std::max_element(built.fluid.mass.begin(), built.fluid.mass.end());
  d.wall_mass = built.walls.size() ? built.walls.mass[0] : 0.0;
  d.dt_acoustic_bound = spec.cfl * d.h / d.c0;

  auto make_params = [&](double dx, double h, const WallSet<2>& walls) {
    SphParams<2> p;
    p.dx = dx;
    p.h = h;
    p.gravity = Vec2{{spec.gravity[0], spec.gravity[1]}};
    p.eos = eos;
    p.alpha = spec.artificial_viscosity;
    p.wall_av = spec.wall_artificial_viscosity;
    p.wall_diffusion = spec.wall_density_diffusion;
    p.wall_density_floor = spec.wall_density_floor;
    p.mdbc = spec.wall_density == WallDensity::mdbc;
    p.remove_density_out = spec.density_out == DensityOut::remove;
    p.xsph_eps = spec.xsph_epsilon;
    p.nu = spec.laminar_viscosity;
    p.sps = spec.turbulence == Turbulence::sps;
    p.sps_model = SpsModel(std::sqrt(2.0) * dx / 2.0);  // dl = sqrt(dx^2 + dz^2) / 2 (seed-methods 5.2)
    p.periodic = per;
    if (spec.density_diffusion != DensityDiffusion::none) {
      p.diffusion.coef = 2.0 * spec.delta_sph * h * d.c0;
      p.diffusion.hydro_coef = spec.density_diffusion == DensityDiffusion::fourtakas ? spec.rho0 / (d.c0 * d.c0) : 0.0;
    }
    p.walls = spec.walls;
    p.mk.h = h;
    p.mk.beta = spec.coef_sound / 10.0;
    p.mk.c0 = d.c0;
    p.mk.h_swl = d.h_swl;
    p.mk.z_bed = spec.mk_bed_level;
    p.mk.g = d.g;
    p.mk.nu_wall = spec.mk_wall_viscosity;
    p.cfl = spec.cfl;
    p.viscous_dt_factor = verlet_viscous_dt_factor(spec);
    p.dt_max = spec.dt_max;
    p.domain_lo = Vec2{{spec.domain_min[0], spec.domain_min[1]}};
    p.domain_hi = Vec2{{spec.domain_max[0], spec.domain_max[1]}};
    // The neighbour grid covers the domain and every wall particle, with a margin of one support.
    Vec2 lo = p.domain_lo, hi = p.domain_hi;
    for (const auto& x : walls.x)
      for (int k = 0; k < 2; ++k) {
        lo[k] = std::min(lo[k], x[k]);
        hi[k] = std::max(hi[k], x[k]);
      }
    for (int k = 0; k < 2; ++k) {
      if (p.periodic[static_cast<std::size_t>(k)]) {  // a periodic axis: the grid is exactly one period
        lo[k] = p.domain_lo[k];
        hi[k] = p.domain_hi[k];
        continue;
      }
      lo[k] -= 2.0 * h;
      hi[k] += 2.0 * h;
    }
    for (const auto& b : moving_) {  // room for the moving bodies' whole travel
      lo[1] += std::min(0.0, b.motion.offset_min);
      hi[1] += std::max(0.0, b.motion.offset_max);
    }
    if ((p.periodic[0] && (hi[0] - lo[0]) < 6 * h) || (p.periodic[1] && (hi[1] - lo[1]) < 6 * h))
      throw CaseError("domain.periodic", fmt::format("a periodic axis must span at least 3 kernel supports (3 x {:.4g} m)",
                                                     2.0 * h));
    p.grid_lo = lo;
    p.grid_hi = hi;
    p.open = scene.open;
    p.mixed_precision = spec.precision == Precision::mixed;

    // Volume correction: kappa is the lattice sum of the start lattice, one for every fluid block.
    p.volume_correction = spec.volume_correction == VolumeCorrection::summation;
    p.volume.blend = spec.volume_correction_blend;
    if (!spec.fluid.empty()) {
      p.staggered_lattice = spec.fluid.front().lattice == Lattice::staggered;
      for (const auto& b : spec.fluid)
        if (p.volume_correction && (b.lattice == Lattice::staggered) != p.staggered_lattice)
          throw CaseError("numerics.volume_correction",
                          "needs one lattice (square or staggered) for every fluid block: its reference density "
                          "is the kernel's sum on the start lattice");
    }
    return p;
  };
  SphParams<2> p = make_params(spec.dx, d.h, built.walls);
  EngineOptions opt{spec.integrator,         spec.beeman_position, spec.beeman_start, spec.sort_every,
                    spec.verlet_euler_every, spec.density_filter,  spec.filter_every, spec.volume_correction_every};
  poll_stop("set-up");
  if (spec.refine_coarse_ratio > 1) {  // variable resolution (engine/refinement/refined_setup.hpp)
    RefinedInfo info;
    engine_ = build_refined_engine(spec, p, opt, std::move(built), build, make_params, info);
    d.refinement = DerivedValues::Refinement{info.x_min, info.x_max, info.dx_coarse, info.n_fine, info.n_coarse};
    d.n_fluid = engine_->fluid().size();
    d.n_wall = engine_->walls().size();
  } else {
    engine_ = make_engine(spec.kernel, p, opt, std::move(built.fluid), std::move(built.walls));
  }
  poll_stop("set-up (the neighbour search)");
  // Wall particles a kernel support or more inside the inlet buffer (x < in_x_hi) or the outlet
  // buffer (x > out_x_start) meet only buffer particles (engine/state_check.hpp). Less a quarter
  // spacing: wall particles on the lattice exactly one support in must not depend on round-off.
  const double reach = d.support - 0.25 * spec.dx;
  if (p.open.inlet) felt_x_lo_ = p.open.in_x_hi - reach;
  if (p.open.inlet && p.open.in_ramp_time > 0.0)
    ramp_from_ = p.open.in_velocity, ramp_to_ = p.open.in_ramp_to, ramp_time_ = p.open.in_ramp_time;
  if (p.open.outlet && p.open.out_x_start < 1e299) felt_x_hi_ = p.open.out_x_start + reach;
  inlet_key_ = scene.inlet_key;
  outlet_key_ = scene.outlet_key;
  mass0_ = total_mass();
  engine_->initial_sweep();
  poll_stop("set-up (the first sweep)");
  dt_ = engine_->dt_estimate();
  d.dt_initial = dt_;  // checked against dt_min after the first step, inside the run (output kept)
}

void Simulation::step() {
  if (engine_->wants_priming_step()) {  // Beeman's zero-length priming step (seed-methods finding 1)
    engine_->step(0.0);
    ++steps_;
    dt_ = engine_->dt_estimate();
    return;
  }
  double dt = dt_;
  if (t_ + dt > spec_.t_end) dt = std::max(spec_.t_end - t_, 0.0);  // land on t_end
  move_bodies(dt);
  if (ramp_time_ > 0.0 && (t_ <= ramp_time_ || engine_->inlet_velocity() != ramp_to_)) {
    // The inflow's start: V(t) = V_a + (V1 - V_a) (1 - cos(pi t / T)) / 2 at the step's middle, V1 from T on;
    // its acceleration (V1 - V_a) pi / (2 T) at most, no jump in V or in dV/dt at either end.
    const double tm = t_ + 0.5 * dt;
    const double v = tm >= ramp_time_ ? ramp_to_
                                       : ramp_from_ + (ramp_to_ - ramp_from_) * 0.5 * (1.0 - std::cos(M_PI * tm / ramp_time_));
    engine_->set_inlet_velocity(v);
  }
  engine_->step(dt);
  for (auto& b : moving_) b.offset += b.velocity * dt;
  t_ += dt;
  ++steps_;
  dt_ = engine_->dt_estimate();
  check_state();
}

// Velocities of the moving bodies for a step of dt: a schedule's offset is reached exactly at t + dt
// (up to round-off in the sum of steps); a controlled body keeps its set velocity, stopped at its range.
void Simulation::move_bodies(double dt) {
  if (!(dt > 0.0)) return;
  for (auto& b : moving_) {
    double w = b.velocity;
    if (!b.motion.controlled) {
      w = (b.motion.offset_at(t_ + dt) - b.offset) / dt;
    } else {
      const double next = std::clamp(b.offset + w * dt, b.motion.offset_min, b.motion.offset_max);
      w = (next - b.offset) / dt;
    }
    if (w != 0.0 || b.velocity != 0.0) engine_->set_body_velocity(b.index, Vec2{{0.0, w}});
    b.velocity = w;
  }
}

void Simulation::save_state(io::BinaryWriter& out) {
  const std::uint64_t n_bodies = moving_.size();
  out(t_, dt_, mass0_, steps_, n_bodies);
  for (auto& b : moving_) out(b.offset, b.velocity);
  out(buffer_walls_.deviation, buffer_walls_.where, buffer_walls_.x, buffer_walls_time_);
  engine_->save_state(out);
}

void Simulation::load_state(io::BinaryReader& in) {
  std::uint64_t n_bodies = 0;
  in(t_, dt_, mass0_, steps_, n_bodies);
  if (n_bodies != moving_.size())
    throw Error(fmt::format("checkpoint: {} moving bodies, the case has {}", n_bodies, moving_.size()));
  for (auto& b : moving_) in(b.offset, b.velocity);
  in(buffer_walls_.deviation, buffer_walls_.where, buffer_walls_.x, buffer_walls_time_);
  engine_->load_state(in);
}

void Simulation::set_body_velocity(const std::string& name, double w) {
  for (auto& b : moving_)
    if (b.name == name && b.motion.controlled) {
      b.velocity = w;
      return;
    }
  throw std::invalid_argument("no controlled moving body named " + name);
}

void Simulation::check_state() {
  const double worst_before = buffer_walls_.deviation;
  if (const auto bad = engine_->find_unstable(spec_.rho0, derived_.bodies, felt_x_lo_, felt_x_hi_, &buffer_walls_))
    throw SimulationError(fmt::format("unstable at t = {:.6g} s, step {}: {}", t_, steps_, *bad));
  if (buffer_walls_.deviation > worst_before) buffer_walls_time_ = t_;
  // Fluid that left the domain box (not through an outlet, which is accounted as mass out).
  const double lost = fluid_loss_fraction();
  if (lost > spec_.max_fluid_loss) {
    const auto& L = engine_->domain_loss();
    throw SimulationError(fmt::format(
        "unstable at t = {:.6g} s, step {}: {:.6g} kg/m of fluid ({:.3g} % of the initial + inflow mass {:.6g} kg/m) "
        "left the domain [{:.6g}, {:.6g}] x [{:.6g}, {:.6g}] m, above numerics.max_fluid_loss = {:.3g} %: by side {}; "
        "removed within [{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] m (enlarge domain.min / domain.max, close the walls, "
        "or find why the fluid leaves)",
        t_, steps_, engine_->mass_lost(), 100.0 * lost, mass0_ + engine_->mass_in(), spec_.domain_min[0],
        spec_.domain_max[0], spec_.domain_min[1], spec_.domain_max[1], 100.0 * spec_.max_fluid_loss,
        domain_loss_text(), L.lo[0], L.hi[0], L.lo[1], L.hi[1]));
  }
  if (dt_ < spec_.dt_min && t_ < spec_.t_end) {
    const auto& st = engine_->last_stats();
    // The particle that drives the step down: the largest acceleration (overflowed ones count as
    // infinite), the lowest index among equals.
    const auto& f = engine_->fluid();
    std::size_t k = f.size();
    double worst = -1.0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const double a = std::hypot(f.acc[i][0], f.acc[i][1]);
      const double key = std::isnan(a) ? std::numeric_limits<double>::infinity() : a;
      if (key > worst) worst = key, k = i;
    }
    const std::string who =
        k < f.size() ? fmt::format("; the largest at fluid particle id {} at (x, z) = ({:.4g}, {:.4g}) m, velocity "
                                   "({:.4g}, {:.4g}) m/s, acceleration {:.4g} m/s^2",
                                   f.id[k], f.x[k][0], f.x[k][1], f.v[k][0], f.v[k][1], worst)
                     : std::string();
    throw SimulationError(fmt::format(
        "unstable at t = {:.6g} s, step {}: time step {:.3g} s fell below numerics.dt_min = {:.3g} s (largest "
        "acceleration {:.4g} m/s^2, largest sound speed {:.4g} m/s, viscous rate {:.4g} 1/s{})",
        t_, steps_, dt_, spec_.dt_min, st.max_acc, st.max_c, st.max_mu, who));
  }
}

std::optional<std::string> Simulation::buffer_wall_warning() const {
  if (!(buffer_walls_.deviation > max_density_deviation)) return std::nullopt;
  return fmt::format("{}: wall particles that only the open-boundary buffers meet (deeper inside a buffer "
                     "than the kernel support, x outside [{:.4g}, {:.4g}] m) left the density bounds {:.2g}-{:.2g} rho0, "
                     "at worst {} at t = {:.6g} s; the buffers move kinematically, so the computed flow does not "
                     "feel them",
                     buffer_walls_.x < felt_x_lo_ ? inlet_key_ : outlet_key_, felt_x_lo_, felt_x_hi_,
                     1.0 - max_density_deviation, 1.0 + max_density_deviation,
                     buffer_walls_.where, buffer_walls_time_);
}

std::optional<std::string> Simulation::density_out_warning() const {
  const auto& L = engine_->domain_loss();
  const std::size_t n = L.count[DomainLoss<2>::kDensity];
  if (n == 0) return std::nullopt;
  const double m = L.mass[DomainLoss<2>::kDensity], total = mass0_ + engine_->mass_in();
  return fmt::format("numerics.density_out: {} fluid particles ({:.4g} kg/m, {:.2g} % of the initial + inflow mass) "
                     "left the density bounds {:.2g}-{:.2g} rho0 and were removed (spray flown apart, or fluid pushed "
                     "through a wall); every removal lay within [{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] m, with the fluid "
                     "that left the domain",
                     n, m, total > 0.0 ? 100.0 * m / total : 0.0, 1.0 - max_density_deviation,
                     1.0 + max_density_deviation, L.lo[0], L.hi[0], L.lo[1], L.hi[1]);
}

double Simulation::fluid_loss_fraction() const {
  const double total = mass0_ + engine_->mass_in();
  return total > 0.0 ? engine_->mass_lost() / total : 0.0;
}

std::string Simulation::domain_loss_text() const {
  static constexpr const char* kSide[] = {"x min", "x max", "z min", "z max", "density out of bounds"};
  const auto& L = engine_->domain_loss();
  std::string s;
  for (std::size_t k = 0; k < 5; ++k)
    if (L.count[k] > 0)
      s += fmt::format("{}{} {:.6g} kg/m ({} particles)", s.empty() ? "" : ", ", kSide[k], L.mass[k], L.count[k]);
  return s.empty() ? "none" : s;
}

double Simulation::kinetic_energy() const {
  const auto& f = engine_->fluid();
  double e = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) e += 0.5 * f.mass[i] * norm2(f.v[i]);
  return e;
}

double Simulation::potential_energy() const {
  const auto& f = engine_->fluid();
  const Vec2 g{{spec_.gravity[0], spec_.gravity[1]}};
  double e = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) e -= f.mass[i] * dot(g, f.x[i]);
  return e;
}

double Simulation::total_mass() const {
  const auto& f = engine_->fluid();
  double m = 0.0;
  for (double mi : f.mass) m += mi;
  return m;
}

std::vector<double> Simulation::probe_values() {
  std::vector<double> out;
  const auto& f = engine_->fluid();
  for (const auto& pr : spec_.probes) {
    double val = 0.0;
    switch (pr.kind) {
      case ProbeKind::pressure: val = engine_->pressure_at(Vec2{{pr.at[0], pr.at[1]}}); break;
      case ProbeKind::front: {  // leading edge: largest x of fluid below z = at[1] (at[1] <= 0: all fluid)
        double xf = -1e300;
        for (std::size_t i = 0; i < f.size(); ++i)
          if (pr.at[1] <= 0.0 || f.x[i][1] < pr.at[1]) xf = std::max(xf, f.x[i][0]);
        val = xf > -1e300 ? xf + 0.5 * spec_.dx : 0.0;
        break;
      }
      case ProbeKind::depth: {  // water depth above z = at[1] at x = at[0]: top of the highest particle near x
        double top = pr.at[1];
        for (std::size_t i = 0; i < f.size(); ++i)
          if (std::abs(f.x[i][0] - pr.at[0]) <= spec_.dx) top = std::max(top, f.x[i][1] + 0.5 * spec_.dx);
        val = top - pr.at[1];
        break;
      }
    }
    out.push_back(val);
  }
  return out;
}

}  // namespace froude
