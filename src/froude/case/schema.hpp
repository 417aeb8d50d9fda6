// The case file's schema: the tables of a case, the keys each allows (unknown keys are errors,
// named with their path and the allowed list), and each key's documentation. Shared by the reader
// (parse.cpp, parse_flume.cpp), the --set override walker and the key reference (`froude keys`,
// docs/case-reference.md, written by `froude keys --markdown`). Internal to the case layer.
//
// Adding a key, e.g. numerics.foo:
//  1. the value in CaseSpec (case.hpp) with its default; read it in parse.cpp / parse_flume.cpp,
//     check it in validate.cpp and echo it in echo.cpp;
//  2. one entry in its table below, e.g.
//       {.name = "foo", .type = "float", .def = "0.5", .unit = "m", .range = &lim::foo,
//        .meaning = "what it does, in one line"},
//     with `.range` the same case_limits Range the validator checks (add it to case_limits.hpp), or
//     `.choices = names_of<enum_tables::foo>` for a named option (enum_names.hpp), or `.allowed`
//     in words where the range depends on other keys; `.def` as a case file writes it (a TOML
//     value where there is one: tests/unit/test_key_reference.cpp checks those against the echo);
//  3. `froude keys --markdown > docs/case-reference.md` (the test case_reference fails until then).
// A new table: a Section below, its key array, a case in section_keys, and a key with `.child`.
#pragma once
#include <span>
#include <string>
#include <type_traits>

#include "froude/case/case_limits.hpp"
#include "froude/case/toml_reader.hpp"

namespace froude::case_detail {

// The schema's tables (KeyDef::child).
enum Section : int {
  kRoot,
  kCase,
  kDomain,
  kPhysics,
  kMonaghanKos,
  kNumerics,
  kBeeman,
  kRefinement,
  kTime,
  kFluid,
  kWall,
  kProbe,
  kFlume,
  kReservoir,
  kGate,
  kWeir,
  kTailgate,
  kObstacle,
  kPorous,
  kInlet,
  kOutlet,
  kJump,
  kDerived  // [derived]: output only (the resolved-case echo of `froude check`); ignored on input
};

namespace lim = case_limits;

// `"a", "b"`: the names a named option accepts (the parser reads the same table).
template <const auto& Table>
std::string names_of() {
  using Entry = typename std::remove_cvref_t<decltype(Table)>::value_type;
  return enum_name_list(std::span<const Entry>(Table));
}

inline constexpr KeyDef kRootKeys[] = {
    {.name = "case", .child = kCase, .meaning = "the run's name and description"},
    {.name = "domain", .child = kDomain,
     .meaning = "the computational box: fluid particles leaving it are removed and counted"},
    {.name = "physics", .child = kPhysics, .meaning = "fluid properties and the terms of the momentum and continuity equations"},
    {.name = "numerics", .child = kNumerics, .meaning = "resolution, kernel, time stepping, walls, filters and run limits"},
    {.name = "time", .child = kTime, .meaning = "end time, output intervals and the averaging window"},
    {.name = "fluid", .child = kFluid, .table_array = true,
     .meaning = "blocks of water at the start, any number, in order (not needed with a [flume])"},
    {.name = "wall", .child = kWall, .table_array = true,
     .meaning = "walls, any number, in order (not needed with a [flume])"},
    {.name = "probe", .child = kProbe, .table_array = true, .meaning = "point probes written to series.csv"},
    {.name = "flume", .child = kFlume,
     .meaning = "a channel in the seed's terms, expanded into walls, fluid and open boundaries; x = 0 is the gate's "
                "upstream face or the inlet's release plane, the basin runs to flume.length"},
    {.name = "jump", .child = kJump,
     .meaning = "the hydraulic-jump analysis of a flume (on by default): where and what is sampled"},
    {.name = "derived", .child = kDerived,
     .meaning = "output only: the derived values `froude check` and resolved.toml print (h, c0, counts); ignored "
                "on input"}};

inline constexpr KeyDef kCaseKeys[] = {
    {.name = "name", .type = "string", .def = "\"case\"", .allowed = "A-Z a-z 0-9 _ . -",
     .meaning = "run name, and the output folder runs/NAME"},
    {.name = "description", .type = "string", .def = "\"\"", .meaning = "free text"}};

inline constexpr KeyDef kDomainKeys[] = {
    {.name = "min", .type = "[x, z]", .def = "required (a flume: its extent)", .unit = "m",
     .meaning = "lower corner of the domain"},
    {.name = "max", .type = "[x, z]", .def = "required (a flume: its extent)", .unit = "m",
     .allowed = "> min componentwise", .meaning = "upper corner of the domain"},
    {.name = "periodic", .type = "string", .def = "\"none\"", .choices = names_of<enum_tables::periodicity>,
     .meaning = "periodic axes; the domain's extent is the period (at least 3 kernel supports)"}};

inline constexpr KeyDef kPhysicsKeys[] = {
    {.name = "gravity", .type = "[x, z]", .def = "[0.0, -9.81]", .unit = "m/s²", .meaning = "gravity"},
    {.name = "rho0", .type = "float", .def = "1000.0", .unit = "kg/m³", .range = &lim::rho0,
     .meaning = "reference density"},
    {.name = "gamma", .type = "float", .def = "7.0", .range = &lim::gamma,
     .meaning = "Tait exponent (seed eq. 10)"},
    {.name = "coef_sound", .type = "float", .def = "10.0", .range = &lim::coef_sound,
     .meaning = "c0 = coef_sound √(g h_swl); the seed asks c0 ≥ 10 v_max"},
    {.name = "h_swl", .type = "float", .def = "highest fluid surface − lowest fluid bottom", .unit = "m",
     .range = &lim::h_swl, .meaning = "reference depth for c0 and the Monaghan-Kos depth factor"},
    {.name = "artificial_viscosity", .type = "float", .def = "0.01", .range = &lim::artificial_viscosity,
     .meaning = "Monaghan α (seed eq. 6); 0.01-0.1 for free-surface flows"},
    {.name = "xsph_epsilon", .type = "float", .def = "0.0", .range = &lim::xsph_epsilon,
     .meaning = "XSPH ε (seed eq. 9); 0 = off, the seed uses 0.5"},
    {.name = "density_diffusion", .type = "string", .def = "\"fourtakas\"",
     .choices = names_of<enum_tables::density_diffusion>,
     .meaning = "delta-SPH term in the continuity equation (Molteni & Colagrossi 2009; with the hydrostatic "
                "correction of Fourtakas et al. 2019)"},
    {.name = "wall_artificial_viscosity", .type = "bool", .def = "true",
     .meaning = "dynamic walls: artificial viscosity in fluid-wall pairs too; false removes that numerical bed "
                "friction (Belanger's frictionless bed)"},
    {.name = "wall_density_diffusion", .type = "bool", .def = "false",
     .allowed = "true only with dynamic walls and a density-diffusion term",
     .meaning = "dynamic walls: the density-diffusion term in the wall particles' continuity equation too (keeps "
                "the bed's pressure from drifting under a strong roller; docs/validation.md)"},
    {.name = "delta_sph", .type = "float", .def = "0.1", .range = &lim::delta_sph,
     .meaning = "coefficient δ of the density-diffusion term"},
    {.name = "laminar_viscosity", .type = "float", .def = "0.0", .unit = "m²/s", .range = &lim::laminar_viscosity,
     .meaning = "ν of the Lo & Shao laminar term (seed eq. 16); 0 = off, water 1e-6; adds the time-step limit "
                "0.125 h²/ν; no-slip at dynamic walls (Morris et al. 1997)"},
    {.name = "turbulence", .type = "string", .def = "\"none\"", .choices = names_of<enum_tables::turbulence>,
     .meaning = "sub-particle-scale stress (Dalrymple & Rogers 2006, seed eqs. 11-15; C_s = 0.12, C_I = 0.0066); "
                "usually with laminar_viscosity = 1e-6"},
    {.name = "monaghan_kos", .child = kMonaghanKos,
     .meaning = "the repulsive walls' parameters (numerics.walls = \"monaghan_kos\")"}};

inline constexpr KeyDef kMonaghanKosKeys[] = {
    {.name = "wall_viscosity", .type = "float", .def = "1e-5", .unit = "m²/s", .range = &lim::mk_wall_viscosity,
     .meaning = "wall friction ν_wall (seed-methods 2.2 item 11)"},
    {.name = "bed_level", .type = "float", .def = "0.0", .unit = "m",
     .meaning = "bed elevation for the depth factor ε_z"}};

inline constexpr KeyDef kNumericsKeys[] = {
    {.name = "dx", .type = "float", .def = "required", .unit = "m", .range = &lim::dx,
     .allowed = "the domain holds ≥ 2 cells of 4h each way and ≤ 2e8 cells; a flume: length ≥ 10 dx, wall height "
                "and depths ≥ 3 dx",
     .meaning = "particle spacing"},
    {.name = "h_over_dx", .type = "float", .def = "1.3", .range = &lim::h_over_dx,
     .meaning = "smoothing length h = h_over_dx dx (the seed: 0.92 √2 = 1.30)"},
    {.name = "kernel", .type = "string", .def = "\"wendland_c2\"", .choices = names_of<enum_tables::kernel>,
     .meaning = "smoothing kernel (\"quintic\" is the Wendland C2)"},
    {.name = "integrator", .type = "string", .def = "\"symplectic\"", .choices = names_of<enum_tables::integrator>,
     .meaning = "time stepping: symplectic, predictor_corrector and beeman take two force sweeps a step, verlet one "
                "(docs/models.md)"},
    {.name = "precision", .type = "string", .def = "\"mixed\"", .choices = names_of<enum_tables::precision>,
     .meaning = "the force sweep's fluid-fluid pair arithmetic: mixed (positions and integration in double, each "
                "pair's terms in float, vectorised: about 1.8 times as fast) or double (docs/models.md)"},
    {.name = "walls", .type = "string", .def = "\"dynamic\"", .choices = names_of<enum_tables::walls>,
     .meaning = "dynamic boundary particles (Crespo et al. 2007) or repulsive walls (Monaghan & Kos 1999, seed eq. 7)"},
    {.name = "cfl", .type = "float", .def = "0.2", .range = &lim::cfl,
     .meaning = "dt = cfl min(√(h/|a|max), h/(c_max + h μ_max))"},
    {.name = "dt_max", .type = "float", .def = "none", .unit = "s", .allowed = "≥ max(numerics.dt_min, 1e-9 time.end)",
     .meaning = "upper bound on dt; below the time step's floor it is refused (more than 1e9 steps, lost in rounding "
                "against t)"},
    {.name = "dt_min", .type = "float", .def = "1e-9", .unit = "s", .range = &lim::dt_min,
     .allowed = "≤ dt_max", .meaning = "a time step below this stops the run as unstable (exit 3)"},
    {.name = "sort_every", .type = "integer", .def = "20", .unit = "steps", .range = &lim::sort_every,
     .meaning = "steps between re-sorting the particles by cell"},
    {.name = "verlet_euler_every", .type = "integer", .def = "40", .unit = "steps", .range = &lim::verlet_euler_every,
     .meaning = "verlet: every N-th step is a first-order step that couples the leapfrog's two solutions again"},
    {.name = "wall_layers", .type = "integer", .def = "0", .range = &lim::wall_layers,
     .meaning = "dynamic walls: layers of wall particles; 0 = ⌈2h/dx⌉ (covers the kernel support)"},
    {.name = "wall_density_floor", .type = "float", .def = "1.0", .range = &lim::wall_density_floor,
     .allowed = "< 1 only with dynamic walls",
     .meaning = "dynamic walls: each wall particle's density is held ≥ this × ρ0 and its pressure ≥ 0 (1: Hughes & "
                "Graham 2010's ρ ≥ ρ0, which rectifies the fluid's fluctuations into a bed pressure that ratchets up "
                "under a roller; below 1 the wall follows them but a dry wall is softer: a splash can pass a thin "
                "gate lip; docs/models.md)"},
    {.name = "wall_density", .type = "string", .def = "\"continuity\"", .choices = names_of<enum_tables::wall_density>,
     .allowed = "\"mdbc\" only with dynamic walls",
     .meaning = "dynamic walls: each wall particle's density from its own continuity (Crespo et al. 2007), or "
                "\"mdbc\": from the fluid at its mirror image across the wall surface, a first-order corrected "
                "interpolation extrapolated back (English et al. 2022); two-sided walls keep their continuity "
                "(docs/models.md)"},
    {.name = "density_filter", .type = "string", .def = "\"none\"", .choices = names_of<enum_tables::density_filter>,
     .meaning = "density re-initialisation of the fluid every filter_every steps (MLS falls back to Shepard where "
                "its matrix is singular)"},
    {.name = "filter_every", .type = "integer", .def = "30", .unit = "steps", .range = &lim::filter_every,
     .meaning = "period of the density filter (the seed: 30)"},
    {.name = "volume_correction", .type = "string", .def = "\"none\"",
     .choices = names_of<enum_tables::volume_correction>,
     .meaning = "relax the continuity density towards the kernel sum so that Σ m/ρ stays the volume the particles "
                "fill (docs/models.md)"},
    {.name = "volume_correction_every", .type = "integer", .def = "10", .unit = "steps",
     .range = &lim::volume_correction_every, .meaning = "period of the volume correction"},
    {.name = "volume_correction_blend", .type = "float", .def = "0.01", .range = &lim::volume_correction_blend,
     .meaning = "fraction of the density gap closed each time (small: 1 % of density is c0² ρ0/100 of pressure)"},
    {.name = "max_fluid_loss", .type = "float", .def = "0.01", .range = &lim::max_fluid_loss,
     .meaning = "fluid leaving the domain box (not through an outlet) above this fraction of the initial + inflow "
                "mass stops the run (exit 3); 1 = never"},
    {.name = "density_out", .type = "string", .def = "\"stop\"", .choices = names_of<enum_tables::density_out>,
     .meaning = "a fluid particle outside 0.5-1.5 rho0 (spray flown apart, fluid through a wall): \"stop\" the run, or \"remove\" it and book its mass as fluid that left the domain (under max_fluid_loss; summary.json mass_left_domain_by_side.density), as DualSPHysics's RhopOut; a non-finite or wall particle always stops the run"},
    {.name = "max_particles", .type = "float", .def = "5e6", .range = &lim::max_particles,
     .meaning = "particle budget: a larger count estimated from the geometry is a case error naming numerics.dx"},
    {.name = "max_memory_gb", .type = "float", .def = "8.0", .unit = "GB (10⁹ B)", .range = &lim::max_memory_gb,
     .meaning = "memory budget: the estimate made before anything is built (particle counts times the bytes each "
                "carries, plus the neighbour grids' cells) above it is a case error naming numerics.dx (or a flume's "
                "length), or domain.max when the grid dominates; the same on every machine; `froude check` prints "
                "the estimate (memory_estimate_gb in [derived])"},
    {.name = "beeman", .child = kBeeman, .meaning = "the Beeman integrator's variants (numerics.integrator = \"beeman\")"},
    {.name = "refinement", .child = kRefinement,
     .meaning = "variable resolution: numerics.dx inside a window along x, a coarser spacing outside it (docs/models.md)"}};

inline constexpr KeyDef kRefinementKeys[] = {
    {.name = "coarse_ratio", .type = "integer", .def = "1", .range = &lim::refine_coarse_ratio,
     .meaning = "spacing outside the window / numerics.dx; 1 = uniform resolution (no window); an inlet outside "
                "the window needs a depth of whole coarse spacings"},
    {.name = "x_min", .type = "float", .def = "none", .unit = "m",
     .allowed = "< x_max - 8 coarse kernel supports; inside the domain, 4 coarse kernel supports from its ends; clear of the inlet's and outlet's buffers and of every wall body but the channel (by both coupling buffers); none = the domain's lower end",
     .meaning = "the fine window's upstream end"},
    {.name = "x_max", .type = "float", .def = "none", .unit = "m",
     .allowed = "> x_min + 8 coarse kernel supports; inside the domain, 4 coarse kernel supports from its ends; clear of the inlet's and outlet's buffers and of every wall body but the channel (by both coupling buffers); none = the domain's upper end",
     .meaning = "the fine window's downstream end"}};

inline constexpr KeyDef kBeemanKeys[] = {
    {.name = "position", .type = "string", .def = "\"sphysics\"", .choices = names_of<enum_tables::beeman_position>,
     .meaning = "the corrector moves x with V* (SPHysics, first order) or Vⁿ (textbook)"},
    {.name = "start", .type = "string", .def = "\"priming_step\"", .choices = names_of<enum_tables::beeman_start>,
     .meaning = "zero-length first step (SPHysics) or F⁻¹ := F⁰; the states are identical"}};

inline constexpr KeyDef kTimeKeys[] = {
    {.name = "end", .type = "float", .def = "required", .unit = "s", .range = &lim::t_end, .meaning = "end time"},
    {.name = "output_interval", .type = "float", .def = "0.05", .unit = "s",
     .allowed = "0 or [floor, time.end], floor = max(numerics.dt_min, 1e-9 time.end)",
     .meaning = "time between VTK frames; 0 = the first and last only"},
    {.name = "series_interval", .type = "float", .def = "0.01", .unit = "s", .range = &lim::series_interval,
     .allowed = "≥ max(numerics.dt_min, 1e-9 time.end)", .meaning = "time between rows of series.csv"},
    {.name = "progress_interval", .type = "float", .def = "2.0", .unit = "s (wall)",
     .range = &lim::progress_interval, .meaning = "wall time between progress lines"},
    {.name = "average_from", .type = "float", .def = "0.0", .unit = "s", .allowed = "[0, time.end]",
     .meaning = "start of the time-averaging window (wall shear, the jump analysis)"},
    {.name = "checkpoint_interval", .type = "float", .def = "0.0", .unit = "s",
     .allowed = "0 (off) or [the time step's floor, time.end]",
     .meaning = "simulated time between checkpoints (RUN_DIR/checkpoint.bin, the full state in double precision; "
                "`froude run --resume RUN_DIR` continues bit for bit)"},
    {.name = "checkpoint_wall_interval", .type = "float", .def = "600.0", .unit = "s (wall)",
     .range = &lim::checkpoint_wall_interval,
     .meaning = "wall-clock time between checkpoints; 0 = off. A stop request (Ctrl-C, SIGTERM) always writes one"}};

inline constexpr KeyDef kFluidKeys[] = {
    {.name = "shape", .type = "string", .def = "\"box\"", .choices = names_of<enum_tables::fluid_shape>,
     .meaning = "a box (min, max) or a closed polygon (vertices)"},
    {.name = "min", .type = "[x, z]", .def = "required (box)", .unit = "m", .meaning = "lower corner of a box"},
    {.name = "max", .type = "[x, z]", .def = "required (box)", .unit = "m", .allowed = "> min componentwise",
     .meaning = "upper corner of a box"},
    {.name = "vertices", .type = "[[x, z], ...]", .def = "required (polygon)", .unit = "m",
     .allowed = "≥ 3 points, non-zero area", .meaning = "polygon vertices"},
    {.name = "lattice", .type = "string", .def = "\"square\"", .choices = names_of<enum_tables::lattice>,
     .meaning = "particles at (i + ½)dx; staggered = BCC, two per dx² (the seed's)"},
    {.name = "surface", .type = "float", .def = "the block's top", .unit = "m",
     .meaning = "free-surface level of the hydrostatic start: ρ from the inverted Tait equation, "
                "P = ρ0 g (surface − z)"},
    {.name = "velocity", .type = "[u, w]", .def = "[0.0, 0.0]", .unit = "m/s", .meaning = "initial velocity"}};

inline constexpr KeyDef kWallKeys[] = {
    {.name = "shape", .type = "string", .def = "\"box\"", .choices = names_of<enum_tables::shape>,
     .meaning = "a box (min, max), a closed polygon or an open polyline (points)"},
    {.name = "min", .type = "[x, z]", .def = "required (box)", .unit = "m", .meaning = "lower corner of a box"},
    {.name = "max", .type = "[x, z]", .def = "required (box)", .unit = "m", .allowed = "> min componentwise",
     .meaning = "upper corner of a box"},
    {.name = "open_top", .type = "bool", .def = "false", .meaning = "box only: leave the top side out (a tank)"},
    {.name = "points", .type = "[[x, z], ...]", .def = "required (polygon, polyline)", .unit = "m",
     .allowed = "≥ 3 points (polygon), ≥ 2 (polyline)", .meaning = "polygon vertices or polyline points"},
    {.name = "fluid_side", .type = "string", .def = "\"inside\" (polyline: \"left\")",
     .allowed = "box, polygon: \"inside\", \"outside\", \"both\"; polyline: \"left\", \"right\", \"both\"",
     .meaning = "where the fluid is; dynamic walls put ⌈2h/dx⌉ layers on the other side (centred for both), "
                "Monaghan-Kos walls one chain on the line"},
    {.name = "velocity", .type = "[u, w]", .def = "[0.0, 0.0]", .unit = "m/s",
     .meaning = "velocity of a wall sliding along itself (Couette); the particles keep their place"}};

inline constexpr KeyDef kProbeKeys[] = {
    {.name = "kind", .type = "string", .def = "\"pressure\"", .choices = names_of<enum_tables::probe>,
     .meaning = "pressure: Shepard-interpolated at `at`; front: largest fluid x (+ dx/2) below z = at[1] (all if "
                "at[1] ≤ 0); depth: top of the fluid within dx of x = at[0], minus the bed level at[1]"},
    {.name = "name", .type = "string", .def = "required", .allowed = "A-Z a-z 0-9 _, unique",
     .meaning = "column name in series.csv"},
    {.name = "at", .type = "[x, z]", .def = "[0.0, 0.0]", .unit = "m", .meaning = "where (see kind)"}};

inline constexpr KeyDef kFlumeKeys[] = {
    {.name = "length", .type = "float", .def = "required", .unit = "m", .range = &lim::positive_value,
     .meaning = "basin length"},
    {.name = "wall_height", .type = "float", .def = "2.0", .unit = "m", .range = &lim::positive_value,
     .meaning = "height of the end walls and the gate's top above the bed"},
    {.name = "bed_slope", .type = "float", .def = "0.0", .range = &lim::bed_slope,
     .meaning = "bed z_b(x) = −bed_slope x (positive: falling downstream; 0 with an inlet or outlet)"},
    {.name = "initial_depth", .type = "float", .def = "0.0", .unit = "m", .allowed = "[0, flume.wall_height]",
     .meaning = "water in the basin at the start: at rest behind a gate; below an inlet moving at q/initial_depth"},
    {.name = "jump_start", .type = "float", .def = "0.3 flume.length", .unit = "m", .allowed = "[0, flume.length]",
     .meaning = "inlet flumes: x of the start's step from y1 to the tailwater depth"},
    {.name = "lattice", .type = "string", .def = "\"square\"", .choices = names_of<enum_tables::lattice>,
     .meaning = "lattice of the water (staggered: the seed's)"},
    {.name = "end", .type = "string", .def = "\"wall\"", .choices = names_of<enum_tables::flume_end>,
     .meaning = "downstream end without an outlet: an end wall, or open (the bed stops, what falls off is mass out)"},
    {.name = "reservoir", .child = kReservoir,
     .meaning = "still water upstream of a sluice gate (instead of an inlet), hydrostatic at the start"},
    {.name = "sluice_gate", .child = kGate,
     .meaning = "a gate from `opening` above the bed to the wall's top; fixed, or moving on a schedule"},
    {.name = "weir", .child = kWeir, .meaning = "a crested weir on the bed"},
    {.name = "tailgate", .child = kTailgate,
     .meaning = "a plate on the bed: fixed, or adjusted during the run to hold a depth or the jump's toe"},
    {.name = "obstacle", .child = kObstacle, .meaning = "a solid block on the bed (body \"obstacle\")"},
    {.name = "porous", .child = kPorous,
     .meaning = "a staggered cylinder array designed to a porosity (docs/guide.md, section 2)"},
    {.name = "inlet", .child = kInlet,
     .meaning = "a prescribed supercritical inflow y1, V1 through a buffer upstream of x = 0"},
    {.name = "outlet", .child = kOutlet,
     .meaning = "the downstream end: the flow leaves through a buffer (x ≥ flume.length) that holds the tailwater"}};

inline constexpr KeyDef kReservoirKeys[] = {
    {.name = "length", .type = "float", .def = "required", .unit = "m", .range = &lim::positive_value,
     .meaning = "reservoir length upstream of the gate (needs a sluice gate)"},
    {.name = "depth", .type = "float", .def = "required", .unit = "m", .allowed = "(0, flume.wall_height]",
     .meaning = "still-water depth"}};

inline constexpr KeyDef kGateKeys[] = {
    {.name = "x", .type = "float", .def = "0.0", .unit = "m", .meaning = "upstream face of the gate"},
    {.name = "opening", .type = "float", .def = "required (or a schedule)", .unit = "m",
     .allowed = "(0, flume.wall_height), ≥ 3 dx", .meaning = "gap between the bed and the gate's lower edge"},
    {.name = "thickness", .type = "float", .def = "0.0", .unit = "m", .range = &lim::non_negative,
     .meaning = "0 = the kernel support 2h rounded up to whole dx (dynamic walls need ≥ 2h)"},
    {.name = "opening_times", .type = "[t, ...]", .def = "none", .unit = "s", .allowed = "increasing from ≥ 0",
     .meaning = "instead of opening: a schedule's times; the gate moves vertically as a rigid body, linear "
                "between, held outside (series column gate_opening)"},
    {.name = "openings", .type = "[m, ...]", .def = "none", .unit = "m", .allowed = "[0, flume.wall_height), one per time",
     .meaning = "the gap at each of opening_times (0 = closed)"}};

inline constexpr KeyDef kWeirKeys[] = {
    {.name = "x", .type = "float", .def = "required", .unit = "m", .meaning = "the weir's upstream face"},
    {.name = "crest", .type = "float", .def = "required", .unit = "m", .allowed = "(0, flume.wall_height]",
     .meaning = "crest height above the bed"},
    {.name = "thickness", .type = "float", .def = "0.0", .unit = "m", .range = &lim::non_negative,
     .meaning = "0 = 2h rounded up to whole dx"}};

inline constexpr KeyDef kTailgateKeys[] = {
    {.name = "x", .type = "float", .def = "required", .unit = "m", .meaning = "the tailgate's upstream face"},
    {.name = "height", .type = "float", .def = "required", .unit = "m", .allowed = "(0, flume.wall_height]",
     .meaning = "height above the bed (the start's, when adjusted)"},
    {.name = "thickness", .type = "float", .def = "0.0", .unit = "m", .range = &lim::non_negative,
     .meaning = "0 = 2h rounded up to whole dx"},
    {.name = "hold_depth", .type = "float", .def = "none", .unit = "m", .allowed = "(0, flume.wall_height]",
     .meaning = "adjust the height to hold this depth at depth_gauge_x (weir law plus an integral trim)"},
    {.name = "depth_gauge_x", .type = "float", .def = "x − 2 hold_depth (hold_toe_at: x − 4 y_B)", .unit = "m",
     .allowed = "[0, x]", .meaning = "where the controlled depth is measured"},
    {.name = "hold_toe_at", .type = "float", .def = "none", .unit = "m", .allowed = "[0, x]",
     .meaning = "or adjust it to keep the jump's toe here (a cascade onto the depth control; slow: use "
                "flume.inlet.hold_toe_at for a fast hold)"},
    {.name = "response_time", .type = "float", .def = "2.0", .unit = "s", .range = &lim::positive_value,
     .allowed = "≥ the time step's floor",
     .meaning = "τ of the control; ≥ 2 L H/(1.5 q), twice the basin's filling time"},
    {.name = "min_height", .type = "float", .def = "0.0", .unit = "m", .allowed = "[0, max_height)",
     .meaning = "lowest adjusted height"},
    {.name = "max_height", .type = "float", .def = "0.0", .unit = "m", .allowed = "[0, flume.wall_height]",
     .meaning = "highest adjusted height; 0 = flume.wall_height"}};

inline constexpr KeyDef kObstacleKeys[] = {
    {.name = "x", .type = "float", .def = "0.0", .unit = "m", .meaning = "upstream face of the block (the seed's: 13.88)"},
    {.name = "thickness", .type = "float", .def = "0.79", .unit = "m", .range = &lim::positive_value,
     .meaning = "block length along the flow"},
    {.name = "height", .type = "float", .def = "1.58", .unit = "m", .allowed = "(0, flume.wall_height]",
     .meaning = "block height above the bed"}};

inline constexpr KeyDef kPorousKeys[] = {
    {.name = "x", .type = "float", .def = "13.88", .unit = "m",
     .meaning = "upstream face of the array's region (with porosity 1 it still marks the face)"},
    {.name = "length", .type = "float", .def = "4.0", .unit = "m", .range = &lim::positive_value,
     .meaning = "region along the flow"},
    {.name = "height", .type = "float", .def = "1.0", .unit = "m", .allowed = "(0, flume.wall_height]",
     .meaning = "region above the bed"},
    {.name = "diameter", .type = "float", .def = "0.16", .unit = "m", .range = &lim::positive_value,
     .meaning = "cylinder diameter D"},
    {.name = "rows", .type = "integer", .def = "6", .range = &lim::porous_rows,
     .meaning = "rows along the flow; 0 = chosen with the per-row count"},
    {.name = "porosity", .type = "float", .def = "required", .range = &lim::porosity,
     .meaning = "φ = 1 − V_s/V_t (seed eq. 18); 1 = no array, 0 = a solid block of the region (body \"porous\")"},
    {.name = "porosity_tolerance", .type = "float", .def = "0.02", .range = &lim::porosity_tolerance,
     .meaning = "allowed |built − asked| porosity"},
    {.name = "layout", .type = "string", .def = "\"tube_bank\"", .choices = names_of<enum_tables::porous_layout>,
     .meaning = "across the flow: rows at (k + ½) S_T, or every clearance one gap g = (H − nD)/(n + 1)"}};

inline constexpr KeyDef kInletKeys[] = {
    {.name = "depth", .type = "float", .def = "required (or discharge + froude)", .unit = "m",
     .allowed = "(0, flume.wall_height], a whole number of dx ≥ 3 dx",
     .meaning = "y1; with depth give one of velocity, froude, discharge"},
    {.name = "velocity", .type = "float", .def = "from the others", .unit = "m/s", .range = &lim::positive_value,
     .meaning = "V1"},
    {.name = "froude", .type = "float", .def = "none", .range = &lim::inlet_froude,
     .meaning = "F1 = V1/√(g y1)"},
    {.name = "discharge", .type = "float", .def = "none", .unit = "m²/s", .range = &lim::positive_value,
     .meaning = "q = V1 y1; with froude and no depth, y1 = (q/(F1 √g))^(2/3) rounded to whole dx, q kept "
                "([derived] inlet_froude is the F1 built)"},
    {.name = "length", .type = "float", .def = "0.0", .unit = "m", .range = &lim::non_negative,
     .meaning = "buffer upstream of x = 0; 0 = 2h + dx"},
    {.name = "hold_toe_at", .type = "float", .def = "none", .unit = "m", .allowed = "[0, flume.length]",
     .meaning = "adjust V1 (within ±30 %) to keep the jump's toe here; excludes the outlet's and tailgate's toe "
                "controls; series column inlet_velocity"},
    {.name = "toe_response_time", .type = "float", .def = "1.5", .unit = "s", .range = &lim::positive_value,
     .allowed = "≥ the time step's floor", .meaning = "τ of that control"},
    {.name = "gate", .type = "bool", .def = "false", .meaning = "a sluice gate's lip over the inflow from z = y1 up, so that a roller cannot spill back over it"},
    {.name = "ramp_time", .type = "float", .def = "0.0", .unit = "s", .allowed = "[0, time.average_from] ([0, time.end] without averaging)",
     .meaning = "a gentler start: V1 starts at V_a, the velocity whose conjugate depth is the starting tailwater (Belanger; F_a >= 1), the stream and tailwater move with q_a = V_a y1, and V1 rises to its value over this time (half cosine); the toe controls start after it; 0 = V1 from the start"}};

inline constexpr KeyDef kOutletKeys[] = {
    {.name = "depth", .type = "float", .def = "0.0", .unit = "m", .allowed = "[0, flume.wall_height]",
     .meaning = "tailwater y_t held; 0 = Belanger's conjugate of the inlet, rounded to whole dx"},
    {.name = "belanger_fraction", .type = "float", .def = "1.0", .range = &lim::belanger_fraction,
     .allowed = "only with depth = 0",
     .meaning = "with depth = 0: y_t starts at this fraction of Belanger's conjugate depth (an array or block at the "
                "toe takes part of the jump's momentum: about 0.6-0.8; the toe control adjusts it)"},
    {.name = "length", .type = "float", .def = "0.0", .unit = "m", .range = &lim::non_negative,
     .meaning = "buffer length; 0 = 2h + dx; particles past its end are removed (mass out)"},
    {.name = "hold_toe_at", .type = "float", .def = "none", .unit = "m", .allowed = "[0, flume.length]",
     .meaning = "adjust y_t (proportional control) to keep the jump's toe here"},
    {.name = "toe_response_time", .type = "float", .def = "2.0", .unit = "s", .range = &lim::positive_value,
     .allowed = "≥ the time step's floor", .meaning = "τ of that control"}};

inline constexpr KeyDef kJumpKeys[] = {
    {.name = "x_range", .type = "[x_a, x_b]", .def = "the basin less the buffers", .unit = "m",
     .allowed = "x_b > x_a", .meaning = "range of the profiles and the jump analysis"},
    {.name = "bin", .type = "float", .def = "0.0", .unit = "m", .allowed = "0, or [dx/2, flume.length]",
     .meaning = "profile bin width; 0 = 2 dx (a narrower bin than dx/2 holds no particle column)"},
    {.name = "y1_section", .type = "[x_a, x_b]", .def = "found from the profile", .unit = "m",
     .allowed = "x_b > x_a", .meaning = "where y1 is averaged"},
    {.name = "y2_section", .type = "[x_a, x_b]", .def = "found from the profile", .unit = "m",
     .allowed = "x_b > x_a", .meaning = "where y2 is averaged"},
    {.name = "gauges", .type = "[x, ...]", .def = "[]", .unit = "m", .meaning = "x of depth gauges (series.csv)"},
    {.name = "velocity_stations", .type = "[x, ...]", .def = "[]", .unit = "m",
     .meaning = "x of time-averaged u(z) profiles (velocity_profiles.csv)"},
    {.name = "discharge_sections", .type = "[x, ...]", .def = "[]", .unit = "m",
     .meaning = "x of discharge sections (series.csv)"},
    {.name = "stop_when_steady", .type = "bool", .def = "false",
     .meaning = "end the run once the jump is steady over the averaging window (the report's test with 10 % to "
                "spare: outflow/inflow within 2.7 %, toe drift below 0.045 sqrt(g y1); the toe within 2 y1 of its "
                "target): time.end is then the longest"},
    {.name = "steady_window", .type = "float", .def = "2.0", .unit = "s",
     .allowed = "> 0 and ≥ the time step's floor; with stop_when_steady at most time.end - time.average_from",
     .meaning = "the shortest averaging window that may end a run with stop_when_steady"}};

inline std::span<const KeyDef> section_keys(int section) {
  switch (section) {
    case kRoot:
      return kRootKeys;
    case kCase:
      return kCaseKeys;
    case kDomain:
      return kDomainKeys;
    case kPhysics:
      return kPhysicsKeys;
    case kMonaghanKos:
      return kMonaghanKosKeys;
    case kNumerics:
      return kNumericsKeys;
    case kBeeman:
      return kBeemanKeys;
    case kRefinement:
      return kRefinementKeys;
    case kTime:
      return kTimeKeys;
    case kFluid:
      return kFluidKeys;
    case kWall:
      return kWallKeys;
    case kProbe:
      return kProbeKeys;
    case kFlume:
      return kFlumeKeys;
    case kReservoir:
      return kReservoirKeys;
    case kGate:
      return kGateKeys;
    case kWeir:
      return kWeirKeys;
    case kTailgate:
      return kTailgateKeys;
    case kObstacle:
      return kObstacleKeys;
    case kPorous:
      return kPorousKeys;
    case kInlet:
      return kInletKeys;
    case kOutlet:
      return kOutletKeys;
    case kJump:
      return kJumpKeys;
    default:
      return {};
  }
}

// The [flume] and [jump] tables (parse_flume.cpp).
void read_flume(const Reader& top, CaseSpec& s);
void read_jump(const Reader& top, CaseSpec& s);

}  // namespace froude::case_detail
