// The SPH system: particle sets, neighbour search and the force sweep. One sweep evaluates, for
// every fluid particle, dv/dt (pressure, artificial viscosity, gravity, wall forces), drho/dt
// (continuity) and dx/dt (XSPH), and for dynamic wall particles drho/dt. Integrators
// (integrators/*.hpp) call sweep() and advance the state; they know nothing else of the physics.
// Kernel is a template parameter (decided once at set-up); wall treatment is one branch per
// particle, never per pair.
#pragma once
#include <array>
#include <atomic>
#include <cstdint>
#include <optional>
#include <vector>

#include "froude/case/case.hpp"
#include "froude/core/vec.hpp"
#include "froude/engine/filters/volume_correction.hpp"
#include "froude/engine/mixed_pairs.hpp"
#include "froude/engine/neighbors/cell_list.hpp"
#include "froude/engine/particles/particle_set.hpp"
#include "froude/engine/physics/monaghan_kos.hpp"
#include "froude/engine/physics/pair_terms.hpp"
#include "froude/engine/physics/sps_turbulence.hpp"
#include "froude/engine/physics/tait_eos.hpp"
#include "froude/engine/domain_loss.hpp"

namespace froude {

// Open boundaries (inlet/outlet flumes): buffer zones whose particles move kinematically (no
// pressure or gravity acceleration), seen by the fluid as ordinary neighbours. Inlet: particles carry
// the prescribed velocity and hydrostatic density; outlet: the prescribed velocity, density from
// continuity. Zones are tagged per particle (FluidSet::zone); engine.cpp moves particles between them.
struct OpenBoundaryParams {
  bool inlet = false;
  double in_x_lo = 0.0, in_x_hi = 0.0;   // buffer [x_lo, x_hi]; particles are released at x_hi
  double in_z_bed = 0.0, in_depth = 0.0, in_velocity = 0.0;
  // The inflow's start (flume.inlet.ramp_time): in_velocity rises to in_ramp_to over in_ramp_time s
  // along a half cosine (Simulation::step); 0 = none.
  double in_ramp_time = 0.0, in_ramp_to = 0.0;
  bool outlet = false;
  double out_x_start = 0.0, out_x_end = 0.0;  // buffer [x_start, x_end]; particles past x_end leave
  double out_velocity = 0.0;
  // Variable resolution (engine/refinement/): the domain's interior is [interior_lo, interior_hi) in x
  // (interior_inside) or its complement; walls outside it (under the coupling buffers) and within
  // hold_margin of its ends hold their density.
  bool coupled = false, interior_inside = true;
  double interior_lo = 0.0, interior_hi = 0.0, hold_margin = 0.0;
};

template <int Dim>
struct SphParams {
  using V = Vec<Dim>;
  double dx = 0.0, h = 0.0;
  V gravity{};
  TaitEos eos;
  double alpha = 0.0;       // artificial viscosity (seed eq. 6)
  bool wall_av = true;      // artificial viscosity in fluid-wall pairs too (dynamic walls); off = free-slip bed
  bool wall_diffusion = false;  // dynamic walls: the density-diffusion term from the fluid neighbours in their continuity
  double wall_density_floor = 1.0;  // dynamic walls: rho >= this x rho0 (after_density_update), p >= 0
  bool remove_density_out = false;  // fluid outside the density bounds is removed (numerics.density_out)
  bool mdbc = false;        // dynamic walls: one-sided wall particles take their density from a ghost node (engine/mdbc_walls.cpp)
  double xsph_eps = 0.0;    // XSPH (seed eq. 9)
  DensityDiffusionTerm diffusion;  // delta-SPH (coef 0 = off)
  double nu = 0.0;          // laminar kinematic viscosity (Lo & Shao), m^2/s; 0 = off
  bool sps = false;         // SPS turbulence (physics/sps_turbulence.hpp)
  SpsModel sps_model;
  WallKind walls = WallKind::dynamic;
  MonaghanKosWall<Dim> mk;  // used when walls == monaghan_kos
  double cfl = 0.2;
  double viscous_dt_factor = 1.0;  // the viscous limit is viscous_dt_factor * 0.125 h^2 / nu (verlet: < 1)
  std::optional<double> dt_max;
  V grid_lo{}, grid_hi{};      // neighbour grid (covers walls and domain)
  V domain_lo{}, domain_hi{};  // fluid particles leaving this box are removed (open axes)
  std::array<bool, Dim> periodic{};  // periodic axes: the domain extent is the period
  OpenBoundaryParams open;
  bool volume_correction = false;  // numerics.volume_correction = "summation" (filters/volume_correction.hpp)
  VolumeCorrectionParams volume;   // its blend; kappa is set by the constructor from the lattice
  bool staggered_lattice = false;  // the start lattice, for kappa
  bool mixed_precision = false;    // numerics.precision = "mixed" (the case default): fluid-fluid pairs in float (engine/mixed_pairs.hpp)
};

// Maxima over one sweep, for the time step (seed-methods 1.4).
struct SweepStats {
  double max_acc = 0.0;  // max |dv/dt| with gravity
  double max_mu = 0.0;   // max |v_ij.r_ij| / (r^2 + eta^2)
  double max_c = 0.0;    // max sound speed
};

template <int Dim, class Kernel>
class SphSystem {
 public:
  using V = Vec<Dim>;
  SphSystem(const SphParams<Dim>& params, FluidSet<Dim> fluid, WallSet<Dim> walls);

  FluidSet<Dim>& fluid() { return fluid_; }
  const FluidSet<Dim>& fluid() const { return fluid_; }
  WallSet<Dim>& walls() { return walls_; }
  const WallSet<Dim>& walls() const { return walls_; }
  const SphParams<Dim>& params() const { return p_; }
  void set_outlet_velocity(double u) { p_.open.out_velocity = u; }
  void set_inlet_velocity(double u) { p_.open.in_velocity = u; }
  const Kernel& kernel() const { return kernel_; }

  // Dynamic walls integrate their density with the fluid's scheme; Monaghan-Kos walls do not.
  bool integrate_wall_density() const { return p_.walls == WallKind::dynamic && walls_.size() > 0; }
  // Hughes & Graham (2010) correction for dynamic walls: rho_wall >= rho0 (times wall_density_floor).
  void after_density_update();

  // Evaluate all rates at the current state (EoS, neighbour lists, pair sums).
  void sweep();
  // Time step from the sweeps since the last reset: CFL min(sqrt(h/|a|max), h/(c_max + h mu_max)).
  double dt_estimate() const;
  void reset_dt_estimate() { dt_est_ = 1e300; }

  // Re-sort fluid storage by cell, for memory locality (all fields, history included).
  void sort_by_cell();
  // Density re-initialisation (Shepard or MLS, filters/density_filter.hpp) at the current state,
  // fluid only, then the EoS. Returns how many MLS particles fell back to Shepard.
  std::size_t filter_density(DensityFilterKind kind);
  // Volume correction (filters/volume_correction.hpp) at the current state, then the EoS.
  VolumeCorrectionStats correct_volume();
  // Bring positions back into the domain along periodic axes.
  void wrap_periodic();
  // Remove fluid particles outside the domain box (non-finite ones stay, for check_state); returns how
  // many, and adds their mass to `mass`.
  std::size_t remove_outside(double& mass);
  // The same, also recording by side and place in `loss` (the mass added to `mass` is unchanged).
  std::size_t remove_outside(double& mass, DomainLoss<Dim>& loss);
  // numerics.density_out = "remove": removes the fluid particles (not buffers) whose finite density
  // lies outside 1 -+ max_density_deviation rho0 (engine/state_check.hpp), records them in loss's
  // density slot, adds their mass to `mass`, returns how many (0 when the option is off).
  std::size_t remove_density_out(double& mass, DomainLoss<Dim>& loss);

 private:
  std::size_t remove_outside(double& mass, DomainLoss<Dim>* loss);

 public:
  // Remove the fluid particles for which keep[i] == 0 (the last kept fill their places: the rest's
  // order changes; the fluid cell list is stale until rebuilt); returns their mass.
  double remove(const std::vector<char>& keep);
  // Append n fluid particles (every field sized; the caller fills them). Returns the first new index.
  std::size_t append(std::size_t n);

  // Moving bodies (gates): the velocity of every wall particle of body b, seen by the sweep (continuity,
  // viscosity, Monaghan-Kos repulsion); move_walls advances those particles by v dt and re-sorts the
  // wall storage by cell (wall indices change: accumulate per-wall data by WallSet::id).
  void set_body_velocity(int body, const V& v);
  void move_walls(double dt);
  bool walls_moving() const { return moving_; }

  // Rebuild the fluid cell list at the current positions (before diagnostics that search neighbours).
  void rebuild_cells() { cells_.build(fluid_.x); }
  // Viscous force of the fluid on each wall particle (N/m in 2D): the reaction of the laminar term
  // (dynamic walls, with the no-slip extrapolation) or of the Monaghan-Kos friction. Summed along a
  // wall and divided by its length it is the wall shear stress tau_w = rho nu du_t/dn.
  std::vector<V> wall_viscous_forces();
  // The artificial viscosity's force (seed eq. 6) of the fluid on each wall particle (dynamic walls with
  // physics.wall_artificial_viscosity; zero otherwise): numerical, not a modelled stress.
  std::vector<V> wall_av_forces();
  // Total force of the fluid on each wall particle (N/m in 2D): the reaction of every fluid-wall pair
  // term (dynamic walls: pressure, artificial and laminar viscosity; Monaghan-Kos: repulsion and friction).
  std::vector<V> wall_forces();
  // Method of planes (Irving & Kirkwood 1950; Todd, Evans & Daivis 1995): the streamwise force that the
  // fluid upstream of each vertical plane X_p = x0 + p spacing (p < n_planes) exerts on the fluid
  // downstream of it, through the pairs that straddle the plane, N/m in 2D: sum over pairs x_j < X_p <= x_i
  // of m_i (dv_i/dt)_j, every fluid-fluid momentum term of the sweep (pressure, artificial and laminar
  // viscosity, SPS), and likewise over the fluid-wall pairs that straddle it (the plane runs on through
  // the walls: near the bed part of the pressure is carried by those pairs). With the advected momentum it
  // is the exact momentum flux of the discrete system: two planes' fluxes differ by the force of the fluid
  // on the wall particles between them (wall_forces) and the change of the momentum held there.
  std::vector<double> plane_stress_x(double x0, double spacing, std::size_t n_planes);
  // Pressure interpolated at a point (Shepard-normalised kernel sum over fluid); 0 with no fluid near.
  double pressure_at(const V& x) const;

  std::int64_t sweeps() const { return sweeps_; }
  double neighbour_seconds() const { return t_neigh_; }
  double sweep_seconds() const { return t_sweep_; }
  const SweepStats& last_stats() const { return stats_; }
  const CellList<Dim>& fluid_cells() const { return cells_; }

  // Pressure and sound speed from the current densities (EoS); sweep() calls it first.
  void update_eos();
  // The same for the fluid particles idx alone (whose densities were set from outside: a coupling's
  // buffer), where the rest are as the last update_eos left them; the same values.
  void update_eos_at(const std::vector<std::size_t>& idx) {
    for (const std::size_t i : idx) {
      fluid_.p[i] = p_.eos.pressure(fluid_.rho[i]);
      fluid_.c[i] = p_.eos.sound_speed(fluid_.rho[i]);
    }
  }

  // Checkpoints (io/binary_archive.hpp): every particle array in its current order, the open
  // boundaries' velocities, the moving bodies, the last sweep's maxima and the counters. After a
  // load, restored() rebuilds what derives from them (cell lists, EoS).
  template <class Ar>
  void checkpoint_state(Ar& ar) {
    fluid_.for_each_field([&](auto& a) { ar(a); });
    walls_.for_each_field([&](auto& a) { ar(a); });
    ar(p_.open.in_velocity, p_.open.out_velocity, body_v_, moving_, stats_, dt_est_, sweeps_, t_neigh_, t_sweep_);
  }
  void restored() {
    wall_cells_.build(walls_.x);
    cells_.build(fluid_.x);
    update_eos();
  }

 private:
  // The EoS, the fluid cell list and the packed neighbour records at the current state (sweep's first step).
  void pack();
  // The same for the mixed-precision sweep: its float neighbour arrays (no packed record), and its rates
  // (engine/sph_sweep_parts.cpp), with the sweep's maxima.
  void pack_mixed();
  void mixed_rates(double& max_acc2, double& max_mu, double& max_c);
  // Fluid particle i's rates from its pair sums: gravity, the open-boundary and coupling zones'
  // overrides, the SPS stress for the next sweep. Returns |dv/dt|^2.
  double store_rates(std::uint32_t i, V a, V xs, double dr, const std::array<double, 4>& grad, const V& vi);
  // dv/dt of a fluid particle at xi from the Monaghan-Kos wall particles (repulsion and friction), with
  // the time step's viscous measure raised to theirs in mu.
  V monaghan_kos_walls(const V& xi, const V& vi, double ci, double vol_i, double& mu) const;
  // dv_i/dt of fluid particle i (at xi, periodic image included) due to wall particle k: the fluid-wall
  // terms of sweep() (dynamic walls: pressure, artificial and laminar viscosity; Monaghan-Kos: repulsion
  // and friction), for wall_forces() and plane_stress_x(). Needs update_eos() at the current state.
  V wall_pair_acc(std::uint32_t i, const V& xi, std::size_t k) const;
  // Whether wall particle k holds its density (under an open boundary's or a coupling buffer, or within
  // a support of a coupling interface): its continuity rate is zeroed and mDBC leaves it alone.
  bool wall_holds_density(const V& xk) const;
  // mDBC (numerics.wall_density = "mdbc", engine/mdbc_walls.cpp): every one-sided wall particle's
  // density from the fluid at its ghost node, then the walls' EoS. Needs the fluid cell list built.
  void mdbc_wall_densities();
  void wall_eos();
  SphParams<Dim> p_;
  Kernel kernel_;
  ArtificialViscosity av_;
  double support2_ = 0.0, eta2_ = 0.0;
  FluidSet<Dim> fluid_;
  WallSet<Dim> walls_;
  CellList<Dim> cells_, wall_cells_;
  std::vector<double> p_rho2_, wall_p_rho2_;
  struct Packed {  // per-sweep copy of what a neighbour contributes, in cell order
    V x, v;
    double m, p_rho2, c, rho;
    std::array<double, 3> tau_rho;  // SPS: (tau/rho) / rho (2D components xx, zz, xz)
  };
  std::vector<Packed> packed_;
  MixedNeighbours2D mixed_;       // numerics.precision = "mixed": the neighbours' fields in float, cell order
  MixedPairParams mixed_params_;
  MixedSums2D mixed_sums_;
  MixedWalls2D mixed_walls_;
  // The mixed sweep's blocks of cells (engine/sph_sweep_parts.cpp): their first cells, and each
  // thread's counter over its own run of blocks (a cache line each).
  static constexpr std::size_t kBlocksPerThread = 16;
  struct alignas(64) PaddedCounter {
    std::atomic<std::size_t> next{0};
    PaddedCounter() = default;
    PaddedCounter(const PaddedCounter&) {}
    PaddedCounter& operator=(const PaddedCounter&) { return *this; }
  };
  std::vector<std::int64_t> block_cells_;
  std::vector<PaddedCounter> block_next_;

 public:
  // Bytes the sweep keeps per fluid particle besides its FluidSet arrays (the packed neighbour record,
  // p / rho^2) and per wall particle besides its WallSet arrays (p / rho^2), for the memory estimate.
  static constexpr std::size_t kSweepBytesPerFluid = sizeof(Packed) + sizeof(double);
  static constexpr std::size_t kSweepBytesPerWall = sizeof(double);
  // numerics.precision = "mixed" adds, per fluid particle, its fields in float with its position (the
  // neighbour data) and its sums; per dynamic wall particle its fields in float with its position.
  static constexpr std::size_t kMixedBytesPerFluid = 2 * sizeof(double) + 20 * sizeof(float);
  static constexpr std::size_t kMixedBytesPerWall = 2 * sizeof(double) + 9 * sizeof(float);

 private:
  std::vector<V> body_v_;  // per body index
  bool moving_ = false;
  SweepStats stats_;
  double dt_est_ = 1e300;
  std::int64_t sweeps_ = 0;
  double t_neigh_ = 0.0, t_sweep_ = 0.0;
};

}  // namespace froude
