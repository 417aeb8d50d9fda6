// Engine: the SPH system, its integrator and the per-step housekeeping (re-sorting, removal of
// particles that left the domain), behind one virtual interface so that the kernel is chosen once at
// set-up (make_engine) and the hot loops are compiled per kernel. One virtual call per step, none
// per pair.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "froude/case/case.hpp"
#include "froude/io/binary_archive.hpp"
#include "froude/engine/particles/particle_set.hpp"
#include "froude/engine/sph_system.hpp"
#include "froude/engine/state_check.hpp"

namespace froude {

template <int Dim>
class EngineBase {
 public:
  virtual ~EngineBase() = default;
  // One time step of length dt (dt = 0: the Beeman priming step). Resets and refills the time-step
  // estimate from this step's sweeps.
  virtual void step(double dt) = 0;
  virtual void initial_sweep() = 0;  // rates and a time-step estimate at the initial state
  virtual bool wants_priming_step() const = 0;
  virtual double dt_estimate() const = 0;
  virtual const FluidSet<Dim>& fluid() const = 0;
  // fluid().size() without building fluid() (a coupled engine merges its domains into it on demand).
  virtual std::size_t fluid_count() const { return fluid().size(); }
  virtual const WallSet<Dim>& walls() const = 0;
  virtual const SphParams<Dim>& params() const = 0;
  virtual const SweepStats& last_stats() const = 0;
  // Pressure interpolated at a point from the current state.
  virtual double pressure_at(const Vec<Dim>& x) = 0;
  // Viscous force of the fluid on each wall particle (SphSystem::wall_viscous_forces).
  virtual std::vector<Vec<Dim>> wall_viscous_forces() = 0;
  // The artificial viscosity's force of the fluid on each wall particle (SphSystem::wall_av_forces).
  virtual std::vector<Vec<Dim>> wall_av_forces() = 0;
  // Total force of the fluid on each wall particle (SphSystem::wall_forces).
  virtual std::vector<Vec<Dim>> wall_forces() = 0;
  // Streamwise pair force across vertical planes (SphSystem::plane_stress_x).
  virtual std::vector<double> plane_stress_x(double x0, double spacing, std::size_t n_planes) = 0;
  // Mass accounting (kg/m in 2D): created at the inlet, left through the outlet, removed elsewhere
  // (outside the domain). held = initial + in - out - lost, exactly.
  virtual double mass_in() const = 0;
  virtual double mass_out() const = 0;
  virtual double mass_lost() const = 0;
  // mass_lost() by the side of the domain box it left by, and where (engine/sph_system.hpp).
  virtual const DomainLoss<Dim>& domain_loss() const = 0;
  // Outlet buffer velocity (open boundaries); the tailwater control changes it during the run.
  virtual double outlet_velocity() const = 0;
  virtual void set_outlet_velocity(double u) = 0;
  // The inflow velocity V1 (flume.inlet.hold_toe_at): the inlet buffer and its new columns move at u.
  virtual double inlet_velocity() const = 0;
  virtual void set_inlet_velocity(double u) = 0;
  // Rigid motion of a named wall body (WallSet::body index): velocity for the coming steps.
  virtual void set_body_velocity(int body, const Vec<Dim>& v) = 0;
  virtual std::int64_t sweeps() const = 0;
  virtual double neighbour_seconds() const = 0;
  virtual double sweep_seconds() const = 0;
  virtual std::size_t removed_total() const = 0;
  virtual std::size_t removed_last_step() const = 0;
  // Volume correction (numerics.volume_correction) over the run: applications, particles corrected
  // (summed over applications) and the sum over them of the relative gap (s/kappa - rho)/rho before it.
  struct VolumeTotals {
    std::int64_t applications = 0;
    double corrected = 0.0, gap_sum = 0.0;
  };
  virtual VolumeTotals volume_totals() const = 0;
  // Variable resolution (engine/refinement/coupled_engine.hpp): the mass the domains' coupling created
  // (> 0) or destroyed (< 0) at their interfaces, kg/m in 2D: held = initial + in - out - lost + this.
  // Zero for one domain.
  virtual double mass_interface() const { return 0.0; }
  // The run's instability check (engine/state_check.hpp) over fluid() and walls(), once a step.
  virtual std::optional<std::string> find_unstable(double rho0, const std::vector<std::string>& bodies,
                                                   double felt_x_lo, double felt_x_hi, BufferWalls* bw) const {
    if constexpr (Dim == 2) return find_unstable_particle(fluid(), walls(), rho0, bodies, felt_x_lo, felt_x_hi, bw);
    return std::nullopt;
  }

  // ---- one domain's side of a coupling (engine/refinement/), between steps -------------------------
  // Kernel interpolation at points from this domain's fluid (every zone but the coupling buffers):
  // velocity and pressure first-order consistent (a linear moving-least-squares fit, exact for a linear
  // field such as the hydrostatic pressure), falling back to the Shepard average where the fit's
  // moment matrix is near singular; `shepard` is sum V_j W_ij (about 1 inside the fluid, ~0.5 at a free
  // surface, 0 outside it); `top` the free surface above the point as the donors within a spacing of
  // its vertical line put it: the highest one's elevation plus half a spacing (-inf with none).
  struct FieldSample {
    Vec<Dim> v{};
    double p = 0.0, shepard = 0.0;
    double top = -1e300;
  };
  virtual void sample_fluid(const std::vector<Vec<Dim>>& x, std::vector<FieldSample>& out) = 0;
  // The domain's particles for the coupling to edit (zones, buffer velocities and densities).
  virtual FluidSet<Dim>& coupling_fluid() = 0;
  // Append n particles (every field sized, ids set; the caller fills the rest); returns the first index.
  virtual std::size_t coupling_append(std::size_t n) = 0;
  // Remove the particles with keep[i] == 0.
  virtual void coupling_remove(const std::vector<char>& keep) = 0;
  // After the coupling set the densities of the particles `changed` (the rest are as the step left
  // them, its EoS with them): their EoS.
  virtual void coupling_done(const std::vector<std::size_t>& changed) = 0;

  // Checkpoints: the whole state between two steps (particles in their storage order, integrator,
  // counters, open-boundary and moving-body state), written and read back bit for bit.
  virtual void save_state(io::BinaryWriter& out) = 0;
  virtual void load_state(io::BinaryReader& in) = 0;
};

struct EngineOptions {
  IntegratorKind integrator = IntegratorKind::symplectic;
  BeemanPosition beeman_position = BeemanPosition::sphysics;
  BeemanStart beeman_start = BeemanStart::copy_rates;
  int sort_every = 20;
  int verlet_euler_every = 40;  // verlet: every N-th step first order
  DensityFilterKind density_filter = DensityFilterKind::none;
  int filter_every = 30;
  int volume_correction_every = 10;  // steps; used when SphParams::volume_correction
};

std::unique_ptr<EngineBase<2>> make_engine(KernelKind kernel, const SphParams<2>& params, const EngineOptions& opt,
                                           FluidSet<2> fluid, WallSet<2> walls);

}  // namespace froude
