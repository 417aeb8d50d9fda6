#include "froude/engine/run_summary.hpp"

#include <string_view>

#include "froude/core/version.hpp"
#include "froude/engine/simulation.hpp"

namespace froude {

namespace {

// The unit of each top-level key a summary may hold (numbers, or objects of numbers of one unit).
struct KeyUnit {
  std::string_view key, unit;
};
constexpr KeyUnit kUnits[] = {
    {"time", "s"},
    {"t_end", "s"},
    {"steps", "count"},
    {"sweeps", "count"},
    {"threads", "count"},
    {"fluid_particles_initial", "count"},
    {"fluid_particles", "count"},
    {"wall_particles", "count"},
    {"particles_estimated", "count"},
    {"memory_estimated", "B"},
    {"series_time_last", "s"},
    {"particles_removed", "count"},
    {"wall_seconds", "s (wall clock)"},
    {"particle_steps_per_second", "1/s (wall clock)"},
    {"particle_sweeps_per_second", "1/s (wall clock)"},
    {"neighbour_search_seconds", "s (wall clock)"},
    {"force_sweep_seconds", "s (wall clock)"},
    {"mass_initial", "kg/m"},
    {"mass_final", "kg/m"},
    {"mass_left_domain", "kg/m"},
    {"mass_left_domain_fraction", "1 (of the initial + inflow mass)"},
    {"mass_left_domain_by_side", "kg/m"},
    {"particles_left_domain_by_side", "count"},
    {"kinetic_energy", "J/m"},
    {"potential_energy", "J/m"},
};

constexpr const char* kSides[] = {"x_min", "x_max", "z_min", "z_max", "density"};

}  // namespace

io::Json summary_head(const Simulation& sim, int threads) {
  const DerivedValues& d = sim.derived();
  io::Json js = io::Json::object();
  js["case"] = sim.spec().name;
  js["version"] = version_string();
  js["status"] = "running";
  js["t_end"] = sim.spec().t_end;
  js["threads"] = threads;
  js["fluid_particles_initial"] = d.n_fluid;
  js["wall_particles"] = d.n_wall;
  js["particles_estimated"] = d.particles_estimated;
  js["memory_estimated"] = d.memory_estimated;
  io::Json warnings = io::Json::array();
  for (const auto& w : d.warnings) warnings.push_back(w);
  js["warnings"] = warnings;
  js["units"] = summary_units(js, sim.spec());
  return js;
}

void add_domain_loss(const Simulation& sim, io::Json& js) {
  const auto& L = sim.engine().domain_loss();
  js["mass_left_domain"] = sim.engine().mass_lost();
  js["mass_left_domain_fraction"] = sim.fluid_loss_fraction();
  io::Json mass = io::Json::object(), count = io::Json::object();
  for (std::size_t k = 0; k < 5; ++k) {
    mass[kSides[k]] = L.mass[k];
    count[kSides[k]] = L.count[k];
  }
  js["mass_left_domain_by_side"] = mass;
  js["particles_left_domain_by_side"] = count;
}

io::Json summary_units(const io::Json& js, const CaseSpec& spec) {
  io::Json units = io::Json::object();
  for (const std::string& key : js.keys()) {
    for (const KeyUnit& ku : kUnits)
      if (ku.key == key) units[key] = std::string(ku.unit);
  }
  if (js.find("probes")) {  // each probe's quantity: pressure (Pa), front position or depth (m)
    io::Json p = io::Json::object();
    for (const auto& pr : spec.probes) p[pr.name] = pr.kind == ProbeKind::pressure ? "Pa" : "m";
    units["probes"] = p;
  }
  return units;
}

}  // namespace froude
