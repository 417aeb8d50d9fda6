// The resolved case: plain data produced by the case layer (parse + validate + resolve) and read by
// the simulation. The time loop never sees TOML. Every option is a named enum parsed from a string.
// Defaults here are the documented defaults of the case format (README "Case format").
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace froude {

enum class KernelKind { wendland_c2, cubic_spline };           // "wendland_c2" (alias "quintic"), "cubic_spline"
enum class IntegratorKind { symplectic, predictor_corrector, beeman };
enum class BeemanPosition { sphysics, textbook };                // corrector uses V* (SPHysics) or V^n (textbook)
enum class BeemanStart { priming_step, copy_rates };             // zero-length first step, or F^{-1} := F^0
enum class WallKind { dynamic, monaghan_kos };
enum class Lattice { square, staggered };                         // staggered = BCC (second particle at +dx/2,+dz/2)
enum class ShapeKind { box, polygon, polyline };
enum class FluidSide { left, right, both, inside, outside };      // which side of a wall line the fluid is on
enum class ProbeKind { pressure, front, depth };
enum class DensityDiffusion { none, molteni_colagrossi, fourtakas };  // delta-SPH density diffusion
enum class Periodicity { none, x, z, xz };                        // periodic axes of the domain
enum class Turbulence { none, sps };                              // sub-particle-scale model
enum class DensityFilterKind { none, shepard, mls };              // periodic density re-initialisation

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
};

struct Probe {
  ProbeKind kind = ProbeKind::pressure;
  std::string name;                   // column name in series.csv (unique)
  Point2 at{0, 0};                    // pressure: the point; depth: at[0] is the x of the gauge
  // front: the largest x of fluid particles with z below `at[1]` (at[1] <= 0: all particles)
};

struct CaseSpec {
  // [case]
  std::string name = "case";
  std::string description;

  // [domain]: particles leaving this box are removed and counted
  Point2 domain_min{0, 0}, domain_max{1, 1};
  Periodicity periodic = Periodicity::none;  // periodic axes: the domain extent is the period

  // [physics]
  Point2 gravity{0.0, -9.81};        // m/s^2
  double rho0 = 1000.0;              // kg/m^3, reference density
  double gamma = 7.0;                // Tait exponent (eq. 10)
  double coef_sound = 10.0;          // c0 = coef_sound * sqrt(g * h_swl), [1, 200]
  std::optional<double> h_swl;       // m, reference depth for c0; default: highest fluid surface - lowest fluid bottom
  double artificial_viscosity = 0.01;  // Monaghan alpha (eq. 6), [0, 1]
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
  BeemanPosition beeman_position = BeemanPosition::sphysics;
  BeemanStart beeman_start = BeemanStart::priming_step;
  WallKind walls = WallKind::dynamic;
  double cfl = 0.2;                  // (0, 1]
  std::optional<double> dt_max;      // s, upper bound on dt (default: none)
  double dt_min = 1e-9;              // s, a step below this stops the run as unstable
  int sort_every = 20;               // steps between re-sorting particles by cell, [1, 100000]
  int wall_layers = 0;               // dynamic walls: layers (0 = enough to cover the kernel support)
  DensityFilterKind density_filter = DensityFilterKind::none;  // Shepard / MLS every filter_every steps
  int filter_every = 30;             // steps, [1, 100000] (the seed: 30)

  // [time]
  double t_end = 1.0;                // s
  double output_interval = 0.05;     // s between VTK frames (0 = only first and last)
  double series_interval = 0.01;     // s between rows of series.csv
  double progress_interval = 2.0;    // s of wall time between progress lines
  double average_from = 0.0;         // s, start of the time-averaging window (wall shear), [0, end]

  std::vector<FluidBlock> fluid;     // [[fluid]]
  std::vector<WallBlock> walls_geom; // [[wall]]
  std::vector<Probe> probes;         // [[probe]]
};

}  // namespace froude
