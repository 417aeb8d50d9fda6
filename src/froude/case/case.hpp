// The resolved case: plain data produced by the case layer (parse + validate + resolve) and read by
// the simulation. The time loop never sees TOML. Every option is a named enum parsed from a string.
// Defaults here are the documented defaults of the case format (schema.hpp, docs/case-reference.md).
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace froude {

enum class KernelKind { wendland_c2, cubic_spline };           // "wendland_c2" (alias "quintic"), "cubic_spline"
enum class IntegratorKind { symplectic, predictor_corrector, beeman, verlet };
enum class Precision { double_, mixed };  // the sweep's fluid-fluid pair arithmetic (numerics.precision)
enum class BeemanPosition { sphysics, textbook };                // corrector uses V* (SPHysics) or V^n (textbook)
enum class BeemanStart { priming_step, copy_rates };             // zero-length first step, or F^{-1} := F^0
enum class WallKind { dynamic, monaghan_kos };
enum class Lattice { square, staggered };                         // staggered = BCC (second particle at +dx/2,+dz/2)
// Cylinder array layout across the flow: even rows at (k + 1/2) S_T from the bed ("tube_bank": bed and top
// clearances half the in-row gap), or with every clearance equal to the in-row gap ("even_gaps").
enum class PorousLayout { tube_bank, even_gaps };
enum class ShapeKind { box, polygon, polyline };
enum class FluidSide { left, right, both, inside, outside };      // which side of a wall line the fluid is on
enum class ProbeKind { pressure, front, depth };
enum class DensityDiffusion { none, molteni_colagrossi, fourtakas };  // delta-SPH density diffusion
enum class Periodicity { none, x, z, xz };                        // periodic axes of the domain
enum class Turbulence { none, sps };                              // sub-particle-scale model
enum class DensityFilterKind { none, shepard, mls };              // periodic density re-initialisation
enum class WallDensity { continuity, mdbc };                      // dynamic walls: own continuity, or from a mirrored ghost node
enum class VolumeCorrection { none, summation };                  // continuity density relaxed to the particles' spacing
enum class FlumeEnd { wall, open };                               // downstream end of a flume without an outlet
enum class DensityOut { stop, remove };                           // a fluid particle outside the density bounds

using Point2 = std::array<double, 2>;

struct FluidBlock {
  ShapeKind shape = ShapeKind::box;   // box or polygon
  Point2 min{0, 0}, max{0, 0};        // box
  std::vector<Point2> vertices;       // polygon (closed)
  Lattice lattice = Lattice::square;
  std::optional<double> surface;      // free-surface level for the hydrostatic start (default: block top)
  Point2 velocity{0, 0};              // initial velocity
};

struct WallBlock {
  ShapeKind shape = ShapeKind::box;   // box (closed rectangle), polygon (closed), polyline (open)
  Point2 min{0, 0}, max{0, 0};        // box
  bool open_top = false;              // box only: leave the top side out (a tank)
  std::vector<Point2> points;         // polygon vertices / polyline points
  FluidSide fluid_side = FluidSide::inside;  // box/polygon: inside|outside|both; polyline: left|right|both
  Point2 velocity{0, 0};              // m/s, surface velocity of a wall sliding along itself (Couette); the
                                      // particles keep their place
  std::string body;                   // name of the body the force diagnostics sum over (flume features)
};

struct Probe {
  ProbeKind kind = ProbeKind::pressure;
  std::string name;                   // column name in series.csv (unique)
  Point2 at{0, 0};                    // pressure: the point; depth: at[0] is the x of the gauge
  // front: the largest x of fluid particles with z below `at[1]` (at[1] <= 0: all particles)
};

// ---- hydraulic flume ([flume]): named features that expand into walls, fluid and open boundaries
// (flume/flume.hpp). x = 0 is the gate (or the inlet's release plane); the basin runs to x = length.
struct SluiceGate {
  double x = 0.0;                     // m, upstream face of the gate
  double opening = 1.0;               // m, gap between the bed and the gate's lower edge (fixed gate)
  double thickness = 0.0;             // m; 0 = the kernel support 2h rounded up to dx (dynamic walls need >= 2h)
  // Opening on a schedule: the gap at these times (s, increasing from >= 0), linear between them, held
  // before the first and after the last; the gate moves vertically as a rigid body. Empty = fixed.
  std::vector<double> opening_times, openings;
};
struct Weir { double x = 0.0, crest = 1.0, thickness = 0.0; };      // crest height above the bed
struct Tailgate {                      // a plate standing on the bed (it slides in a slot below it)
  double x = 0.0, height = 1.0, thickness = 0.0;
  // Adjusted during the run (one of the two, or neither = fixed): hold the depth at depth_gauge_x
  // (default 2 hold_depth upstream of the gate) at hold_depth, or hold the jump toe at hold_toe_at.
  std::optional<double> hold_depth, depth_gauge_x, hold_toe_at;
  double response_time = 2.0;          // s, time scale of the control
  double min_height = 0.0;             // m, range of the adjusted height; max 0 = flume.wall_height
  double max_height = 0.0;
};
struct Obstacle { double x = 0.0, thickness = 0.79, height = 1.58; };  // solid block on the bed
struct PorousArray {                   // staggered cylinder array (seed section 3.2, eq. 18)
  double x = 13.88, length = 4.0, height = 1.0, diameter = 0.16;
  int rows = 6;                        // rows along the flow; 0 = chosen with the per-row count
  double porosity = 0.85;              // phi = 1 - V_s / V_t, [0, 1]; 1 = no obstacle; 0 = a solid block of the outline
  double porosity_tolerance = 0.02;    // |achieved - target| allowed
  PorousLayout layout = PorousLayout::tube_bank;
};
struct Reservoir { double length = 20.0, depth = 10.0; };  // upstream of the gate, hydrostatic start
struct Inlet {                         // prescribed supercritical inflow: depth y1, velocity V1
  double depth = 0.1, velocity = 1.0;  // resolved from depth + one of velocity / froude / discharge,
                                        // or from discharge + froude
  double length = 0.0;                 // m, buffer length upstream of x = 0; 0 = 2h + dx
  std::optional<double> hold_toe_at;   // m: V1 is adjusted to keep the jump toe here (the tailwater stays as held)
  double toe_response_time = 1.5;      // s, time scale of that control
  bool gate = false;                   // a sluice gate's lip above the inflow: a wall over the buffer from
                                       // z = y1 up, so that a roller pushed upstream cannot spill back over it
  double ramp_time = 0.0;              // s: the inflow starts at the velocity V_a that holds the start's step
                                       // against the tailwater and rises to V1 over this time (flume/flume.cpp)
};
struct Outlet {                        // downstream end: the flow leaves through a buffer moving at q / y_t
  double depth = 0.0;                  // m, tailwater depth y_t held; 0 = Belanger's conjugate of the inlet
  double belanger_fraction = 1.0;      // with depth 0: y_t starts at this fraction of Belanger's conjugate depth
  double length = 0.0;                 // m, buffer length; 0 = 2h + dx
  std::optional<double> hold_toe_at;   // m: y_t is adjusted to keep the jump toe here (proportional control)
  double toe_response_time = 2.0;      // s, time scale of that control
};
struct Flume {
  double length = 10.0;                // m, basin length (x = 0 .. length)
  double wall_height = 2.0;            // m, height of the end walls above the bed
  double bed_slope = 0.0;              // bed elevation z_b(x) = -bed_slope * x (positive: falling downstream)
  double initial_depth = 0.0;          // m, still water in the basin at the start (0 = dry)
  FlumeEnd end = FlumeEnd::wall;       // "open": the bed stops at x = length and water falling off leaves (mass out)
  std::optional<double> jump_start;    // m, inlet flumes: x of the initial step from y1 to the tailwater depth
  Lattice lattice = Lattice::square;
  std::optional<Reservoir> reservoir;
  std::optional<SluiceGate> sluice_gate;
  std::optional<Weir> weir;
  std::optional<Tailgate> tailgate;
  std::optional<Obstacle> obstacle;
  std::optional<PorousArray> porous;
  std::optional<Inlet> inlet;
  std::optional<Outlet> outlet;
};

// ---- jump diagnostics ([jump]); sampled with every series.csv row, averaged over [time.average_from, time.end]
struct JumpDiagnosticsSpec {
  std::optional<Point2> x_range;      // analysis range (default: the basin, 0 .. length, less the buffers)
  double bin = 0.0;                   // m, profile bin (0 = 2 dx)
  std::optional<Point2> y1_section;   // [x_a, x_b] for y1; default: found from the profile
  std::optional<Point2> y2_section;   // [x_a, x_b] for y2
  std::vector<double> gauges;         // x of depth gauges (series.csv)
  std::vector<double> velocity_stations;  // x of time-averaged u(z) profiles
  std::vector<double> discharge_sections; // x of discharge sections (series.csv)
  // End the run once the jump is steady over the averaging window (at least steady_window s long):
  // outflow/inflow within kSteadyMass, toe drift below kSteadyToe sqrt(g y1), the toe on its target
  // (flume/jump_report.hpp); time.end is then the longest the run may take.
  bool stop_when_steady = false;
  double steady_window = 2.0;             // s
};

struct CaseSpec {
  // [case]
  std::string name = "case";
  std::string description;

  // [domain]: particles leaving this box are removed and counted
  Point2 domain_min{0, 0}, domain_max{1, 1};
  bool domain_auto = false;          // a flume without [domain] min/max: the flume's extent, set at build time
  Periodicity periodic = Periodicity::none;  // periodic axes: the domain extent is the period

  // [physics]
  Point2 gravity{0.0, -9.81};        // m/s^2
  double rho0 = 1000.0;              // kg/m^3, reference density
  double gamma = 7.0;                // Tait exponent (eq. 10)
  double coef_sound = 10.0;          // c0 = coef_sound * sqrt(g * h_swl), [1, 200]
  std::optional<double> h_swl;       // m, reference depth for c0; default: highest fluid surface - lowest fluid bottom
  double artificial_viscosity = 0.01;  // Monaghan alpha (eq. 6), [0, 1]
  bool wall_artificial_viscosity = true;  // dynamic walls: AV in fluid-wall pairs (false: no numerical bed friction)
  bool wall_density_diffusion = false;    // dynamic walls: the density-diffusion term in the walls' continuity too
  double xsph_epsilon = 0.0;         // XSPH (eq. 9), [0, 1]; 0 = off; the seed uses 0.5
  DensityDiffusion density_diffusion = DensityDiffusion::fourtakas;  // delta-SPH term in the continuity equation
  double delta_sph = 0.1;            // its coefficient delta, [0, 1]
  double laminar_viscosity = 0.0;    // m^2/s, Lo & Shao laminar viscosity (seed eq. 16); 0 = off; water 1e-6
  Turbulence turbulence = Turbulence::none;  // "sps": Dalrymple & Rogers (2006) sub-particle-scale stress
  double mk_wall_viscosity = 1e-5;   // Monaghan-Kos wall friction nu_wall, m^2/s (seed-methods 2.2 item 11)
  double mk_bed_level = 0.0;         // bed elevation used by the Monaghan-Kos depth factor, m

  // [numerics]
  double dx = 0.01;                  // m, particle spacing
  double h_over_dx = 1.3;            // h = h_over_dx * dx, [0.5, 3]
  KernelKind kernel = KernelKind::wendland_c2;
  IntegratorKind integrator = IntegratorKind::symplectic;
  Precision precision = Precision::mixed;
  BeemanPosition beeman_position = BeemanPosition::sphysics;
  BeemanStart beeman_start = BeemanStart::priming_step;
  WallKind walls = WallKind::dynamic;
  double cfl = 0.2;                  // (0, 1]
  std::optional<double> dt_max;      // s, upper bound on dt (default: none)
  double dt_min = 1e-9;              // s, a step below this stops the run as unstable
  int sort_every = 20;               // steps between re-sorting particles by cell, [1, 100000]
  int verlet_euler_every = 40;       // verlet: every N-th step is a first-order step (Monaghan 1989), [1, 100000]
  int wall_layers = 0;               // dynamic walls: layers (0 = enough to cover the kernel support)
  double wall_density_floor = 1.0;   // dynamic walls: rho_wall >= this x rho0, [0.9, 1] (1: Hughes & Graham 2010)
  WallDensity wall_density = WallDensity::continuity;  // dynamic walls: continuity (Crespo 2007) or mDBC (English 2022)
  DensityFilterKind density_filter = DensityFilterKind::none;  // Shepard / MLS every filter_every steps
  int filter_every = 30;             // steps, [1, 100000] (the seed: 30)
  VolumeCorrection volume_correction = VolumeCorrection::none;  // filters/volume_correction.hpp
  int volume_correction_every = 10;  // steps, [1, 100000]
  double volume_correction_blend = 0.01;  // fraction of the gap closed per application, (0, 1]
  // Fluid that leaves the domain box (not through an outlet) above this fraction of the initial plus
  // inflow mass stops the run as unstable, [0, 1]; 1 = never.
  double max_fluid_loss = 0.01;
  // A fluid particle whose density leaves the run's bounds (engine/state_check.hpp): the run stops as
  // unstable ("stop"), or the particle is removed and its mass counted with the fluid that left the
  // domain, under max_fluid_loss ("remove", as DualSPHysics's RhopOutMin/RhopOutMax do).
  DensityOut density_out = DensityOut::stop;
  // Largest particle count (fluid + walls, estimated from the geometry before anything is built).
  double max_particles = 5e6;
  // Largest memory the run may need, GB (1e9 bytes), estimated from the particle count, the arrays
  // each particle carries and the neighbour grid before anything is built (engine/memory_estimate.hpp).
  double max_memory_gb = 8.0;
  // [numerics.refinement]: variable resolution (engine/refinement/). numerics.dx holds inside the
  // window [x_min, x_max] (a missing end: the domain's), coarse_ratio x dx outside it; two independent
  // domains coupled through buffer layers. coarse_ratio 1 = uniform resolution.
  int refine_coarse_ratio = 1;           // [1, 4]
  std::optional<double> refine_x_min;    // m; none: the window reaches the domain's lower x end
  std::optional<double> refine_x_max;    // m; none: the window reaches the domain's upper x end

  // [time]
  double t_end = 1.0;                // s
  double output_interval = 0.05;     // s between VTK frames (0 = only first and last)
  double series_interval = 0.01;     // s between rows of series.csv
  double progress_interval = 2.0;    // s of wall time between progress lines
  double average_from = 0.0;         // s, start of the time-averaging window (wall shear), [0, end]
  double checkpoint_interval = 0.0;  // s of simulated time between checkpoints (engine/checkpoint.hpp); 0 = none
  double checkpoint_wall_interval = 600.0;  // s of wall time between checkpoints; 0 = none

  std::vector<FluidBlock> fluid;     // [[fluid]]
  std::vector<WallBlock> walls_geom; // [[wall]]
  std::vector<Probe> probes;         // [[probe]]
  std::optional<Flume> flume;        // [flume]
  std::optional<JumpDiagnosticsSpec> jump;  // [jump] (default on for a flume)
};

}  // namespace froude
