// Allowed ranges of the case-format values, shared by the parser, validate_case and the key
// reference (schema.hpp points each key at its range here; `froude keys`, docs/case-reference.md).
// Ranges that depend on other keys (e.g. [0, flume.wall_height]) are in validate.cpp, and the
// schema says them in words. Keys without a range only need to be finite.
#pragma once
#include <limits>

#include "froude/case/toml_reader.hpp"

namespace froude::case_limits {
using case_detail::closed;
using case_detail::positive;
using case_detail::Range;

inline constexpr Range positive_value = positive();                                    // (0, inf)
inline constexpr Range non_negative = closed(0.0, std::numeric_limits<double>::infinity());  // [0, inf)

inline constexpr Range rho0 = closed(1.0, 1e5);
inline constexpr Range gamma = closed(1.0, 10.0);
inline constexpr Range coef_sound = closed(1.0, 200.0);
inline constexpr Range h_swl = positive();
inline constexpr Range artificial_viscosity = closed(0.0, 1.0);
inline constexpr Range xsph_epsilon = closed(0.0, 1.0);
inline constexpr Range delta_sph = closed(0.0, 1.0);
inline constexpr Range laminar_viscosity = closed(0.0, 1.0);
inline constexpr Range mk_wall_viscosity = closed(0.0, 1.0);

inline constexpr Range dx = positive();
inline constexpr Range h_over_dx = closed(0.5, 3.0);
inline constexpr Range cfl = {0.0, 1.0, true, false};
inline constexpr Range dt_max = positive();
inline constexpr Range dt_min = positive();
inline constexpr Range sort_every = closed(1, 100000);
inline constexpr Range verlet_euler_every = closed(1, 100000);
inline constexpr Range wall_layers = closed(0, 20);
inline constexpr Range wall_density_floor = closed(0.9, 1.0);  // fraction of rho0
inline constexpr Range filter_every = closed(1, 100000);
inline constexpr Range volume_correction_every = closed(1, 100000);
inline constexpr Range volume_correction_blend = {0.0, 1.0, true, false};  // (0, 1]
inline constexpr Range max_fluid_loss = closed(0.0, 1.0);   // fraction of the initial + inflow mass
inline constexpr Range max_particles = closed(1.0, 1e10);  // fluid + wall particles (estimated)
inline constexpr Range max_memory_gb = closed(1e-3, 1e6);  // GB, the run's estimated memory
inline constexpr Range refine_coarse_ratio = closed(1, 4);  // coarse dx / fine dx

inline constexpr Range bed_slope = closed(-1.0, 1.0);
inline constexpr Range porous_rows = closed(0, 200);
inline constexpr Range belanger_fraction = closed(0.3, 1.5);  // tailwater start / Belanger's y2
inline constexpr Range porosity_tolerance = {0.0, 0.5, true, false};  // (0, 0.5]
inline constexpr Range inlet_froude = {1.0, 20.0, true, false};  // supercritical inflow
inline constexpr Range porosity = {0.0, 1.0, false, false};    // 0 solid block, 1 no obstacle

inline constexpr Range t_end = positive();
inline constexpr Range series_interval = positive();
inline constexpr Range progress_interval = positive();
inline constexpr Range checkpoint_wall_interval = closed(0.0, 1e7);  // s of wall time; 0 = none
// checkpoint_interval: 0 or [floor, t_end], like output_interval
// output_interval: [0, t_end]
// Intervals (time.output_interval when > 0, time.series_interval, the control response times) must
// be at least the time step's floor max(numerics.dt_min, interval_floor_of_end * time.end): a smaller
// one is lost in rounding (the output schedule would never advance).
inline constexpr double interval_floor_of_end = 1e-9;
// Flumes: numerics.dx against the flume's own scales: the basin holds at least this many spacings,
// and every depth (reservoir, inlet, outlet, initial water) at least `min_spacings_per_depth`.
inline constexpr double min_spacings_per_length = 10.0;
inline constexpr double min_spacings_per_depth = 3.0;
// jump.bin (when not 0): at least this many particle spacings, at most flume.length.
inline constexpr double min_bin_over_dx = 0.5;

// numerics.dx against the domain: at least `min_cells_each_way` cells of `cell_over_h` * h along
// each axis, at most `max_cells` cells in the whole domain.
inline constexpr double cell_over_h = 4.0;
inline constexpr double min_cells_each_way = 2.0;
inline constexpr double max_cells = 2e8;
}  // namespace froude::case_limits
