// Simulation: a resolved case turned into a running engine. It derives h, c0, B and the particle sets
// from the CaseSpec (plus the Scene a layer above adds: engine/scene.hpp), advances time step by step with the variable time step, checks every step for
// instability, and evaluates diagnostics (energies, mass, probes). Output lives in engine/run.hpp.
#pragma once
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "froude/case/case.hpp"
#include "froude/engine/engine.hpp"
#include "froude/engine/geometry/body_motion.hpp"
#include "froude/engine/scene.hpp"
#include "froude/engine/state_check.hpp"

namespace froude {

// Every value derived from the case, echoed next to the results.
struct DerivedValues {
  double h = 0.0;            // smoothing length, m
  double support = 0.0;      // kernel support radius, m
  double g = 0.0;            // |gravity|, m/s^2
  double h_swl = 0.0;        // reference depth, m
  double c0 = 0.0;           // reference sound speed, m/s
  double B = 0.0;            // Tait constant, Pa
  std::size_t n_fluid = 0, n_wall = 0, fluid_removed_overlap = 0;
  int wall_layers = 0;
  double mass_min = 0.0, mass_max = 0.0;  // fluid particle masses, kg/m
  double wall_mass = 0.0;
  double dt_acoustic_bound = 0.0;  // CFL h / c0, s (advisory)
  double dt_initial = 0.0;         // first time step, s
  std::vector<std::string> bodies; // wall body names (WallSet::body indexes this)
  double particles_estimated = 0.0;  // from the geometry, before building (engine/geometry/estimate.hpp)
  double memory_estimated = 0.0;     // bytes, before building (engine/memory_estimate.hpp)
  std::string memory_detail;         // its parts, "1.2e+05 fluid particles x 418 B, ..."
  // Variable resolution (numerics.refinement): the window as built (its ends on the coarse lattice's
  // cell boundaries), the coarse spacing, the fluid particles of each domain (buffers excluded).
  struct Refinement {
    double x_min = 0.0, x_max = 0.0, dx_coarse = 0.0;
    std::size_t n_fine = 0, n_coarse = 0;
  };
  std::optional<Refinement> refinement;
  std::vector<std::string> warnings; // named warnings of the set-up ("key: text", engine/geometry/case_checks.hpp)
};

class Simulation {
 public:
  // Throws CaseError for cases that cannot be built. `scene`: the shapes, boundaries and motions a layer
  // above adds (a [flume] case is built through the flume layer: flume/flume_scene.hpp).
  explicit Simulation(const CaseSpec& spec, const Scene& scene = {});

  const CaseSpec& spec() const { return spec_; }  // the case as built (the scene's walls and fluid, the domain)
  const DerivedValues& derived() const { return derived_; }
  EngineBase<2>& engine() { return *engine_; }
  const EngineBase<2>& engine() const { return *engine_; }

  double time() const { return t_; }
  std::int64_t steps() const { return steps_; }
  double dt() const { return dt_; }
  // Advance one step; throws SimulationError with a diagnosis when the run goes unstable.
  void step();

  double kinetic_energy() const;    // sum m v^2 / 2, J/m
  double potential_energy() const;  // sum -m g.x (zero at the origin), J/m
  double total_mass() const;
  double initial_mass() const { return mass0_; }
  // Fluid removed because it left the domain box (not through an outlet), as a fraction of the
  // initial plus inflow mass; above numerics.max_fluid_loss the run stops as unstable.
  double fluid_loss_fraction() const;
  // The mass that left the domain by side, "x min 0.12 kg/m (40 particles), z min ..." ("none").
  std::string domain_loss_text() const;
  // A named warning when wall particles that only the open-boundary buffers meet (deeper inside a
  // buffer than the kernel support; the flow does not feel them) left the density bounds.
  std::optional<std::string> buffer_wall_warning() const;
  // numerics.density_out = "remove": how many fluid particles were removed for a density out of
  // bounds, their mass against the initial + inflow mass, and where; none when nothing was removed.
  std::optional<std::string> density_out_warning() const;
  std::vector<double> probe_values();  // in spec().probes order

  // Bodies that move vertically as rigid bodies (a sluice gate on a schedule, an adjusted tailgate):
  // offset (m) from the position built at t = 0, and the velocity of the last step.
  struct MovingBody {
    std::string name;
    int index = -1;  // WallSet::body
    geometry::BodyMotion motion;
    double offset = 0.0, velocity = 0.0;
  };
  const std::vector<MovingBody>& moving_bodies() const { return moving_; }
  // Velocity (m/s, up) of a controlled body for the coming steps; the step stops it at the ends of
  // its range. Throws std::invalid_argument for a body that is not controlled.
  void set_body_velocity(const std::string& name, double w);

  // Checkpoints (engine/checkpoint.hpp): the state between two steps, written and read back bit for bit
  // into a Simulation built from the same case. load_state throws froude::Error when it does not fit.
  void save_state(io::BinaryWriter& out);
  void load_state(io::BinaryReader& in);

 private:
  void check_state();
  void move_bodies(double dt);
  CaseSpec spec_;
  DerivedValues derived_;
  std::vector<MovingBody> moving_;
  std::unique_ptr<EngineBase<2>> engine_;
  double t_ = 0.0, dt_ = 0.0, mass0_ = 0.0;
  // Wall particles with x outside [felt_x_lo_, felt_x_hi_] meet only buffer particles (engine/state_check.hpp).
  double felt_x_lo_ = -std::numeric_limits<double>::infinity(), felt_x_hi_ = std::numeric_limits<double>::infinity();
  std::string inlet_key_, outlet_key_;  // the buffers' key paths, for the warning
  double ramp_from_ = 0.0, ramp_to_ = 0.0, ramp_time_ = 0.0;  // the inflow's start (OpenBoundaryParams)
  BufferWalls buffer_walls_;
  double buffer_walls_time_ = 0.0;  // when their worst density was seen
  std::int64_t steps_ = 0;
};

}  // namespace froude
