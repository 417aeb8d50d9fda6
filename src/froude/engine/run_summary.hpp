// Parts of a run's summary.json shared by its first version (written at the start, "status":
// "running") and the last: the head (case, version with the commit, counts), the mass that left
// the domain by side, and the "units" object naming the unit of every numeric top-level key.
#pragma once
#include "froude/case/case.hpp"
#include "froude/io/json.hpp"

namespace froude {

class Simulation;

// case, version, status "running", t_end, threads, particle counts (built and estimated),
// warnings, units.
io::Json summary_head(const Simulation& sim, int threads);

// mass_left_domain (kg/m), mass_left_domain_fraction (of the initial + inflow mass) and
// mass_left_domain_by_side {x_min, x_max, z_min, z_max} (kg/m) with particles_left_domain_by_side.
void add_domain_loss(const Simulation& sim, io::Json& js);

// {key: unit} for the numeric top-level keys of `js` (and the by-side objects, the probes by name);
// "count" for counts, "1" for fractions.
io::Json summary_units(const io::Json& js, const CaseSpec& spec);

}  // namespace froude
