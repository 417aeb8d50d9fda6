// validate_case: ranges of every value, shape rules and the cross checks, on a parsed or a
// code-built CaseSpec. Keys in the errors are the case-file key paths.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "froude/case/case_limits.hpp"
#include "froude/case/parse.hpp"
#include "froude/case/toml_reader.hpp"

namespace froude {
namespace {

using case_detail::check_finite;
using case_detail::check_range;
using case_detail::format_number;
using case_detail::index_key;
using case_detail::Range;
namespace lim = case_limits;

bool name_ok(std::string_view name, bool allow_dot_dash) {
  if (name.empty()) return false;
  return std::all_of(name.begin(), name.end(), [&](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           (allow_dot_dash && (c == '.' || c == '-'));
  });
}

std::string fmt_point(const Point2& p) {
  return fmt::format("[{}, {}]", format_number(p[0]), format_number(p[1]));
}

std::string fmt_box(const Point2& lo, const Point2& hi) {
  return fmt::format("[{}, {}] x [{}, {}]", format_number(lo[0]), format_number(hi[0]), format_number(lo[1]),
                     format_number(hi[1]));
}

void check_points(const std::string& key, const std::vector<Point2>& points, std::size_t min_count,
                  std::string_view what) {
  if (points.size() < min_count)
    throw CaseError(key, fmt::format("{} needs at least {} points, got {}", what, min_count, points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) check_finite(index_key(key, i), points[i]);
}

void check_box(const std::string& key, const Point2& lo, const Point2& hi) {
  check_finite(key + ".min", lo);
  check_finite(key + ".max", hi);
  if (!(hi[0] > lo[0] && hi[1] > lo[1]))
    throw CaseError(key + ".max", fmt::format("must be greater than min componentwise; got min {}, max {}",
                                              fmt_point(lo), fmt_point(hi)));
}

double polygon_area(const std::vector<Point2>& v) {
  double twice = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Point2& a = v[i];
    const Point2& b = v[(i + 1) % v.size()];
    twice += a[0] * b[1] - b[0] * a[1];
  }
  return 0.5 * twice;
}

void bounding_box(const std::vector<Point2>& v, Point2& lo, Point2& hi) {
  lo = hi = v.front();
  for (const Point2& p : v)
    for (int k = 0; k < 2; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
}

// A closed polygon must enclose an area (its orientation decides inside/outside).
void check_polygon_area(const std::string& key, const std::vector<Point2>& v) {
  Point2 lo{}, hi{};
  bounding_box(v, lo, hi);
  const double area = std::abs(polygon_area(v));
  if (!(area > 0.0) || !(area > 1e-9 * (hi[0] - lo[0]) * (hi[1] - lo[1])))
    throw CaseError(key, "the polygon is degenerate (zero area)");
}

void check_numerics_rest(const CaseSpec& s);

// The time step's floor: intervals below it are lost in rounding against the run's times.
double interval_floor(const CaseSpec& s) { return std::max(s.dt_min, lim::interval_floor_of_end * s.t_end); }

// An interval of the case (s): at least the floor, so that an output schedule always advances.
void check_interval(const CaseSpec& s, const std::string& key, double value) {
  const double floor = interval_floor(s);
  if (!(value >= floor))
    throw CaseError(key, fmt::format("value {} s is below the time step's floor {:.6g} s (the larger of "
                                     "numerics.dt_min = {} s and {} x time.end); allowed >= {:.6g} s",
                                     format_number(value), floor, format_number(s.dt_min),
                                     format_number(lim::interval_floor_of_end), floor));
}

// Flumes (domain from the flume): dx against the flume's own lengths and depths. The lower bound
// on dx is the particle budget (numerics.max_particles), checked on the expanded flume.
void check_flume_dx(const CaseSpec& s) {
  const Flume& f = *s.flume;
  struct Scale {
    const char* key;
    double value, spacings;
  };
  std::vector<Scale> scales = {{"flume.length", f.length, lim::min_spacings_per_length},
                               {"flume.wall_height", f.wall_height, lim::min_spacings_per_depth}};
  if (f.reservoir) scales.push_back({"flume.reservoir.depth", f.reservoir->depth, lim::min_spacings_per_depth});
  if (f.reservoir) scales.push_back({"flume.reservoir.length", f.reservoir->length, lim::min_spacings_per_depth});
  if (f.initial_depth > 0.0) scales.push_back({"flume.initial_depth", f.initial_depth, lim::min_spacings_per_depth});
  if (f.outlet && f.outlet->depth > 0.0) scales.push_back({"flume.outlet.depth", f.outlet->depth, lim::min_spacings_per_depth});
  for (const Scale& sc : scales) {
    const double dx_hi = sc.value / sc.spacings;
    if (s.dx > dx_hi * (1 + 1e-9))
      throw CaseError("numerics.dx",
                      fmt::format("value {} m is out of range; allowed (0, {:.6g}] for this flume: {} = {} m must hold at "
                                  "least {} particle spacings",
                                  format_number(s.dx), dx_hi, sc.key, format_number(sc.value), sc.spacings));
  }
}

void check_section(const std::string& key, const Point2& p) {
  check_finite(key, p);
  if (!(p[1] > p[0]))
    throw CaseError(key, fmt::format("must be [x_a, x_b] with x_b > x_a; got {}", fmt_point(p)));
}

void check_flume(const CaseSpec& s) {
  const Flume& f = *s.flume;
  const Range pos = lim::positive_value;
  const Range nonneg = lim::non_negative;
  check_range("flume.length", f.length, pos);
  check_range("flume.wall_height", f.wall_height, pos);
  check_range("flume.bed_slope", f.bed_slope, lim::bed_slope);
  if (to_string(f.end) == "<invalid>") throw CaseError("flume.end", "invalid enum value");
  if (f.outlet && f.end == FlumeEnd::open)
    throw CaseError("flume.end", "\"open\" and [flume.outlet] both end the flume; choose one");
  check_range("flume.initial_depth", f.initial_depth, case_detail::closed(0.0, f.wall_height));
  if (f.jump_start) check_range("flume.jump_start", *f.jump_start, case_detail::closed(0.0, f.length));
  if (f.reservoir) {
    check_range("flume.reservoir.length", f.reservoir->length, pos);
    check_range("flume.reservoir.depth", f.reservoir->depth, case_detail::Range{0.0, f.wall_height, true, false});
  }
  if (f.sluice_gate) {
    check_finite("flume.sluice_gate.x", f.sluice_gate->x);
    check_range("flume.sluice_gate.thickness", f.sluice_gate->thickness, nonneg);
    const auto& ts = f.sluice_gate->opening_times;
    const auto& os = f.sluice_gate->openings;
    if (ts.empty()) {
      check_range("flume.sluice_gate.opening", f.sluice_gate->opening, case_detail::Range{0.0, f.wall_height, true, true});
    } else {
      if (ts.size() != os.size())
        throw CaseError("flume.sluice_gate.openings",
                        fmt::format("has {} values; flume.sluice_gate.opening_times has {}: one opening per time",
                                    os.size(), ts.size()));
      for (std::size_t k = 0; k < ts.size(); ++k) {
        const std::string kt = fmt::format("flume.sluice_gate.opening_times[{}]", k);
        check_range(kt, ts[k], nonneg);
        if (k > 0 && !(ts[k] > ts[k - 1]))
          throw CaseError(kt, fmt::format("value {:.6g} s must be later than the previous time {:.6g} s", ts[k], ts[k - 1]));
        check_range(fmt::format("flume.sluice_gate.openings[{}]", k), os[k],
                    case_detail::Range{0.0, f.wall_height, false, true});
      }
    }
  }
  if (f.weir) {
    check_finite("flume.weir.x", f.weir->x);
    check_range("flume.weir.crest", f.weir->crest, case_detail::Range{0.0, f.wall_height, true, false});
    check_range("flume.weir.thickness", f.weir->thickness, nonneg);
  }
  if (f.tailgate) {
    check_finite("flume.tailgate.x", f.tailgate->x);
    check_range("flume.tailgate.height", f.tailgate->height, case_detail::Range{0.0, f.wall_height, true, false});
    check_range("flume.tailgate.thickness", f.tailgate->thickness, nonneg);
    const Tailgate& t = *f.tailgate;
    if (t.hold_depth && t.hold_toe_at)
      throw CaseError("flume.tailgate.hold_toe_at", "give hold_depth or hold_toe_at, not both");
    if (t.hold_depth) check_range("flume.tailgate.hold_depth", *t.hold_depth, case_detail::Range{0.0, f.wall_height, true, false});
    if (t.depth_gauge_x) {
      if (!t.hold_depth && !t.hold_toe_at)
        throw CaseError("flume.tailgate.depth_gauge_x", "is used only with flume.tailgate.hold_depth or hold_toe_at");
      check_range("flume.tailgate.depth_gauge_x", *t.depth_gauge_x, case_detail::closed(0.0, t.x));
    }
    if (t.hold_toe_at) check_range("flume.tailgate.hold_toe_at", *t.hold_toe_at, case_detail::closed(0.0, t.x));
    check_range("flume.tailgate.response_time", t.response_time, pos);
    check_interval(s, "flume.tailgate.response_time", t.response_time);
    const double hmax = t.max_height > 0.0 ? t.max_height : f.wall_height;
    check_range("flume.tailgate.max_height", t.max_height, case_detail::closed(0.0, f.wall_height));
    check_range("flume.tailgate.min_height", t.min_height, case_detail::Range{0.0, hmax, false, true});
    if (t.hold_depth || t.hold_toe_at)
      check_range("flume.tailgate.height", t.height, case_detail::closed(t.min_height, hmax));
  }
  if (f.obstacle) {
    check_finite("flume.obstacle.x", f.obstacle->x);
    check_range("flume.obstacle.thickness", f.obstacle->thickness, pos);
    check_range("flume.obstacle.height", f.obstacle->height, case_detail::Range{0.0, f.wall_height, true, false});
  }
  if (f.porous) {
    check_finite("flume.porous.x", f.porous->x);
    check_range("flume.porous.length", f.porous->length, pos);
    check_range("flume.porous.height", f.porous->height, case_detail::Range{0.0, f.wall_height, true, false});
    check_range("flume.porous.diameter", f.porous->diameter, pos);
    check_range("flume.porous.rows", f.porous->rows, lim::porous_rows);
    check_range("flume.porous.porosity", f.porous->porosity, case_limits::porosity);
    check_range("flume.porous.porosity_tolerance", f.porous->porosity_tolerance, lim::porosity_tolerance);
  }
  if (f.inlet) {
    check_range("flume.inlet.depth", f.inlet->depth, case_detail::Range{0.0, f.wall_height, true, false});
    check_range("flume.inlet.velocity", f.inlet->velocity, pos);
    check_range("flume.inlet.length", f.inlet->length, nonneg);
    if (f.inlet->hold_toe_at) {
      check_range("flume.inlet.hold_toe_at", *f.inlet->hold_toe_at, case_detail::closed(0.0, f.length));
      if (f.outlet && f.outlet->hold_toe_at)
        throw CaseError("flume.inlet.hold_toe_at", "the toe is held either by the inflow (flume.inlet.hold_toe_at) or by the "
                                                   "outlet's tailwater (flume.outlet.hold_toe_at), not both");
      if (f.tailgate && f.tailgate->hold_toe_at)
        throw CaseError("flume.inlet.hold_toe_at", "the toe is held either by the inflow or by the tailgate "
                                                   "(flume.tailgate.hold_toe_at), not both");
    }
    check_range("flume.inlet.toe_response_time", f.inlet->toe_response_time, pos);
    check_interval(s, "flume.inlet.toe_response_time", f.inlet->toe_response_time);
    // The ramp ends before the averaging window opens (time.average_from > 0) and before the run ends.
    const double ramp_max = s.average_from > 0.0 ? std::min(s.average_from, s.t_end) : s.t_end;
    check_range("flume.inlet.ramp_time", f.inlet->ramp_time, case_detail::closed(0.0, ramp_max));
    if (f.inlet->ramp_time > 0.0 && !f.outlet)
      throw CaseError("flume.inlet.ramp_time", "needs an outlet (flume.outlet): the ramp starts from the velocity whose "
                                               "conjugate depth is the outlet's starting tailwater");
    if (f.inlet->ramp_time > 0.0 && f.inlet->hold_toe_at)
      throw CaseError("flume.inlet.ramp_time", "the inflow's velocity is either ramped at the start or held to the toe "
                                               "(flume.inlet.hold_toe_at), not both");
  }
  if (f.outlet) {
    check_range("flume.outlet.depth", f.outlet->depth, case_detail::closed(0.0, f.wall_height));
    check_range("flume.outlet.belanger_fraction", f.outlet->belanger_fraction, lim::belanger_fraction);
    if (f.outlet->depth > 0.0 && f.outlet->belanger_fraction != 1.0)
      throw CaseError("flume.outlet.belanger_fraction",
                      "sets the start of a tailwater taken from Belanger's depth (flume.outlet.depth = 0); "
                      "with flume.outlet.depth given, leave it out");
    check_range("flume.outlet.length", f.outlet->length, nonneg);
    if (f.outlet->hold_toe_at) check_range("flume.outlet.hold_toe_at", *f.outlet->hold_toe_at, case_detail::closed(0.0, f.length));
    check_range("flume.outlet.toe_response_time", f.outlet->toe_response_time, pos);
    check_interval(s, "flume.outlet.toe_response_time", f.outlet->toe_response_time);
  }
  check_flume_dx(s);
  if (s.jump) {
    const JumpDiagnosticsSpec& j = *s.jump;
    if (j.x_range) check_section("jump.x_range", *j.x_range);
    if (j.y1_section) check_section("jump.y1_section", *j.y1_section);
    if (j.y2_section) check_section("jump.y2_section", *j.y2_section);
    check_range("jump.bin", j.bin, nonneg);
    // A bin against the case's scales: at least half a particle spacing (narrower bins hold no
    // particle column), at most the basin's length.
    if (j.bin > 0.0 && !(j.bin >= lim::min_bin_over_dx * s.dx && j.bin <= f.length))
      throw CaseError("jump.bin", fmt::format("value {} m is out of range; allowed 0 (2 numerics.dx) or [{:.6g}, {:.6g}] m "
                                              "({} numerics.dx to flume.length)",
                                              format_number(j.bin), lim::min_bin_over_dx * s.dx, f.length,
                                              lim::min_bin_over_dx));
    for (std::size_t i = 0; i < j.gauges.size(); ++i) check_finite(index_key("jump.gauges", i), j.gauges[i]);
    for (std::size_t i = 0; i < j.velocity_stations.size(); ++i)
      check_finite(index_key("jump.velocity_stations", i), j.velocity_stations[i]);
    for (std::size_t i = 0; i < j.discharge_sections.size(); ++i)
      check_finite(index_key("jump.discharge_sections", i), j.discharge_sections[i]);
    check_range("jump.steady_window", j.steady_window, lim::positive_value);
    check_interval(s, "jump.steady_window", j.steady_window);
    // A window longer than the averaging can last would never end the run early.
    if (j.stop_when_steady && j.steady_window > s.t_end - s.average_from)
      throw CaseError("jump.steady_window",
                      fmt::format("value {} s is out of range; allowed (0, {:.6g}] s (time.end - time.average_from) "
                                  "with jump.stop_when_steady",
                                  format_number(j.steady_window), s.t_end - s.average_from));
  }
}

void check_numerics(const CaseSpec& s) {
  check_range("numerics.h_over_dx", s.h_over_dx, lim::h_over_dx);
  check_range("numerics.dx", s.dx, lim::dx);
  if (s.domain_auto) return check_numerics_rest(s);
  // The domain must hold >= 2 cells of 4h each way and <= 2e8 cells in all.
  const double lx = s.domain_max[0] - s.domain_min[0];
  const double lz = s.domain_max[1] - s.domain_min[1];
  const double cell_per_dx = lim::cell_over_h * s.h_over_dx;
  const double dx_hi = std::min(lx, lz) / (lim::min_cells_each_way * cell_per_dx);
  const double dx_lo = std::sqrt(lx * lz / lim::max_cells) / cell_per_dx;
  constexpr double tol = 1e-9;  // relative, so that e.g. 0.8 / (8 * 0.1) is not rejected by rounding
  if (s.dx > dx_hi * (1 + tol) || s.dx < dx_lo * (1 - tol))
    throw CaseError(
        "numerics.dx",
        fmt::format("value {} is out of range; allowed [{:.6g}, {:.6g}] for this domain and h_over_dx = {} "
                    "(the domain must hold at least {} cells of {}h each way and at most {} cells)",
                    format_number(s.dx), dx_lo, dx_hi, format_number(s.h_over_dx), lim::min_cells_each_way,
                    lim::cell_over_h, format_number(lim::max_cells)));
  check_numerics_rest(s);
}

// [numerics.refinement]: the window's ends in order and far enough apart that each interface's two
// buffer layers (a kernel support each side, at each resolution) and the fluid between them fit.
void check_refinement(const CaseSpec& s) {
  check_range("numerics.refinement.coarse_ratio", s.refine_coarse_ratio, lim::refine_coarse_ratio);
  if (s.refine_coarse_ratio == 1) {
    if (s.refine_x_min || s.refine_x_max)
      throw CaseError(s.refine_x_min ? "numerics.refinement.x_min" : "numerics.refinement.x_max",
                      "a refinement window needs numerics.refinement.coarse_ratio in [2, 4] (1 = uniform resolution)");
    return;
  }
  if (!s.refine_x_min && !s.refine_x_max)
    throw CaseError("numerics.refinement.x_min",
                    "missing: numerics.refinement.coarse_ratio > 1 needs a window; give x_min, x_max or both (m)");
  const double reach = 8.0 * 2.0 * s.h_over_dx * s.dx * s.refine_coarse_ratio;  // 8 coarse kernel supports
  if (s.refine_x_min && s.refine_x_max && !(*s.refine_x_max - *s.refine_x_min >= reach))
    case_detail::throw_out_of_range("numerics.refinement.x_max", *s.refine_x_max,
                                    Range{*s.refine_x_min + reach, std::numeric_limits<double>::infinity(), false, true},
                                    fmt::format("the window must span at least 8 coarse kernel supports ({:.4g} m) so "
                                                "that the buffers of both interfaces fit",
                                                reach));
  if (!s.domain_auto)
    for (const auto& [key, x] : {std::pair{"numerics.refinement.x_min", s.refine_x_min},
                                 std::pair{"numerics.refinement.x_max", s.refine_x_max}})
      if (x && !(*x > s.domain_min[0] + reach / 2 && *x < s.domain_max[0] - reach / 2))
        case_detail::throw_out_of_range(key, *x,
                                        Range{s.domain_min[0] + reach / 2, s.domain_max[0] - reach / 2, false, false},
                                        "an interface lies inside the domain, 4 coarse kernel supports from its ends "
                                        "(leave the key out for a window that reaches the domain's end)");
  if (s.walls != WallKind::dynamic)
    throw CaseError("numerics.refinement.coarse_ratio", "variable resolution needs numerics.walls = \"dynamic\"");
  if (s.periodic == Periodicity::z || s.periodic == Periodicity::xz)
    throw CaseError("numerics.refinement.coarse_ratio", "variable resolution is along x; domain.periodic must be "
                                                        "\"none\" or \"x\"");
}

void check_numerics_rest(const CaseSpec& s) {
  check_range("numerics.cfl", s.cfl, lim::cfl);
  if (s.dt_max) check_range("numerics.dt_max", *s.dt_max, lim::dt_max);
  check_range("numerics.dt_min", s.dt_min, lim::dt_min);
  if (s.dt_max && s.dt_min > *s.dt_max)
    case_detail::throw_out_of_range("numerics.dt_min", s.dt_min, Range{0.0, *s.dt_max, true, false},
                                    "dt_min must not exceed numerics.dt_max");
  check_range("numerics.max_fluid_loss", s.max_fluid_loss, lim::max_fluid_loss);
  check_range("numerics.max_particles", s.max_particles, lim::max_particles);
  check_range("numerics.max_memory_gb", s.max_memory_gb, lim::max_memory_gb);
  check_range("numerics.sort_every", s.sort_every, lim::sort_every);
  check_range("numerics.verlet_euler_every", s.verlet_euler_every, lim::verlet_euler_every);
  check_range("numerics.wall_layers", s.wall_layers, lim::wall_layers);
  check_range("numerics.wall_density_floor", s.wall_density_floor, lim::wall_density_floor);
  if (s.wall_density_floor < 1.0 && s.walls != WallKind::dynamic)
    throw CaseError("numerics.wall_density_floor", "applies to dynamic walls only (numerics.walls = \"dynamic\"); "
                                                   "Monaghan-Kos walls carry no density");
  if (to_string(s.density_out) == "<invalid>") throw CaseError("numerics.density_out", "invalid enum value");
  if (to_string(s.wall_density) == "<invalid>") throw CaseError("numerics.wall_density", "invalid enum value");
  if (s.wall_density == WallDensity::mdbc && s.walls != WallKind::dynamic)
    throw CaseError("numerics.wall_density", "\"mdbc\" applies to dynamic walls only (numerics.walls = \"dynamic\"); "
                                             "Monaghan-Kos walls carry no density");
  check_refinement(s);
  // Enums built in code from out-of-range integers.
  if (to_string(s.kernel) == "<invalid>") throw CaseError("numerics.kernel", "invalid enum value");
  if (to_string(s.integrator) == "<invalid>") throw CaseError("numerics.integrator", "invalid enum value");
  if (to_string(s.precision) == "<invalid>") throw CaseError("numerics.precision", "invalid enum value");
  if (to_string(s.walls) == "<invalid>") throw CaseError("numerics.walls", "invalid enum value");
  if (to_string(s.density_diffusion) == "<invalid>")
    throw CaseError("physics.density_diffusion", "invalid enum value");
  if (s.wall_density_diffusion && s.walls != WallKind::dynamic)
    throw CaseError("physics.wall_density_diffusion", "applies to dynamic walls only (numerics.walls = \"dynamic\"); "
                                                     "Monaghan-Kos walls carry no density");
  if (s.wall_density_diffusion && (s.density_diffusion == DensityDiffusion::none || !(s.delta_sph > 0.0)))
    throw CaseError("physics.wall_density_diffusion", "needs a density-diffusion term: physics.density_diffusion "
                                                     "\"molteni_colagrossi\" or \"fourtakas\" with physics.delta_sph > 0");
  if (to_string(s.beeman_position) == "<invalid>")
    throw CaseError("numerics.beeman.position", "invalid enum value");
  if (to_string(s.beeman_start) == "<invalid>")
    throw CaseError("numerics.beeman.start", "invalid enum value");
}

void check_fluid(const CaseSpec& s, std::size_t i) {
  const FluidBlock& f = s.fluid[i];
  const std::string key = index_key("fluid", i);
  Point2 lo{}, hi{};
  if (f.shape == ShapeKind::box) {
    if (!f.vertices.empty()) throw CaseError(key + ".vertices", "not used by shape \"box\"; remove it");
    check_box(key, f.min, f.max);
    lo = f.min;
    hi = f.max;
  } else if (f.shape == ShapeKind::polygon) {
    check_points(key + ".vertices", f.vertices, 3, "a polygon");
    check_polygon_area(key + ".vertices", f.vertices);
    bounding_box(f.vertices, lo, hi);
  } else {
    throw CaseError(key + ".shape", fmt::format("unknown value \"{}\"; allowed: {}", to_string(f.shape),
                                                enum_name_list<ShapeKind>(enum_tables::fluid_shape)));
  }
  if (!s.domain_auto && (lo[0] < s.domain_min[0] || lo[1] < s.domain_min[1] || hi[0] > s.domain_max[0] ||
      hi[1] > s.domain_max[1]))
    throw CaseError(key, fmt::format("the block {} is not inside the domain {}", fmt_box(lo, hi),
                                     fmt_box(s.domain_min, s.domain_max)));
  if (to_string(f.lattice) == "<invalid>") throw CaseError(key + ".lattice", "invalid enum value");
  if (f.surface) check_finite(key + ".surface", *f.surface);
  check_finite(key + ".velocity", f.velocity);
}

void check_wall(const CaseSpec& s, std::size_t i) {
  const WallBlock& w = s.walls_geom[i];
  const std::string key = index_key("wall", i);
  std::span<const EnumName<FluidSide>> sides = enum_tables::closed_side;
  if (w.shape == ShapeKind::box) {
    if (!w.points.empty()) throw CaseError(key + ".points", "not used by shape \"box\"; remove it");
    check_box(key, w.min, w.max);
  } else if (w.shape == ShapeKind::polygon || w.shape == ShapeKind::polyline) {
    const bool line = w.shape == ShapeKind::polyline;
    if (w.open_top) throw CaseError(key + ".open_top", "only a box has an open top");
    check_points(key + ".points", w.points, line ? 2 : 3, line ? "a polyline" : "a polygon");
    if (line) sides = enum_tables::open_side;
    if (!line) check_polygon_area(key + ".points", w.points);
  } else {
    throw CaseError(key + ".shape", "invalid enum value");
  }
  if (!enum_from_string<FluidSide>(to_string(w.fluid_side), sides))
    throw CaseError(key + ".fluid_side",
                    fmt::format("value \"{}\" is not allowed for shape \"{}\"; allowed: {}",
                                to_string(w.fluid_side), to_string(w.shape), enum_name_list(sides)));
}

}  // namespace

void validate_case(const CaseSpec& s) {
  if (!name_ok(s.name, true))
    throw CaseError("case.name",
                    fmt::format("invalid name \"{}\"; use a non-empty name of A-Z a-z 0-9 _ . -", s.name));

  check_finite("domain.min", s.domain_min);
  check_finite("domain.max", s.domain_max);
  if (!(s.domain_max[0] > s.domain_min[0] && s.domain_max[1] > s.domain_min[1]))
    throw CaseError("domain.max",
                    fmt::format("must be greater than domain.min componentwise; got min {}, max {}",
                                fmt_point(s.domain_min), fmt_point(s.domain_max)));

  check_finite("physics.gravity", s.gravity);
  check_range("physics.rho0", s.rho0, lim::rho0);
  check_range("physics.gamma", s.gamma, lim::gamma);
  check_range("physics.coef_sound", s.coef_sound, lim::coef_sound);
  if (s.h_swl) check_range("physics.h_swl", *s.h_swl, lim::h_swl);
  check_range("physics.artificial_viscosity", s.artificial_viscosity, lim::artificial_viscosity);
  check_range("physics.xsph_epsilon", s.xsph_epsilon, lim::xsph_epsilon);
  check_range("physics.delta_sph", s.delta_sph, lim::delta_sph);
  check_range("physics.laminar_viscosity", s.laminar_viscosity, lim::laminar_viscosity);
  if (to_string(s.density_filter) == "<invalid>") throw CaseError("numerics.density_filter", "invalid enum value");
  check_range("numerics.filter_every", s.filter_every, lim::filter_every);
  if (to_string(s.volume_correction) == "<invalid>") throw CaseError("numerics.volume_correction", "invalid enum value");
  check_range("numerics.volume_correction_every", s.volume_correction_every, lim::volume_correction_every);
  check_range("numerics.volume_correction_blend", s.volume_correction_blend, lim::volume_correction_blend);
  if (to_string(s.periodic) == "<invalid>") throw CaseError("domain.periodic", "invalid enum value");
  if (to_string(s.turbulence) == "<invalid>") throw CaseError("physics.turbulence", "invalid enum value");

  check_range("physics.monaghan_kos.wall_viscosity", s.mk_wall_viscosity, lim::mk_wall_viscosity);
  check_finite("physics.monaghan_kos.bed_level", s.mk_bed_level);

  check_numerics(s);

  check_range("time.end", s.t_end, lim::t_end);
  check_range("time.output_interval", s.output_interval, case_detail::closed(0.0, s.t_end));
  check_range("time.series_interval", s.series_interval, lim::series_interval);
  if (s.output_interval > 0.0) check_interval(s, "time.output_interval", s.output_interval);
  check_interval(s, "time.series_interval", s.series_interval);
  // A step bound below the floor would need more than 1e9 steps (and is lost in rounding against t).
  if (s.dt_max) check_interval(s, "numerics.dt_max", *s.dt_max);
  check_range("time.progress_interval", s.progress_interval, lim::progress_interval);
  check_range("time.checkpoint_interval", s.checkpoint_interval, case_detail::closed(0.0, s.t_end));
  if (s.checkpoint_interval > 0.0) check_interval(s, "time.checkpoint_interval", s.checkpoint_interval);
  check_range("time.checkpoint_wall_interval", s.checkpoint_wall_interval, lim::checkpoint_wall_interval);
  if (!(s.average_from >= 0.0 && s.average_from <= s.t_end))
    throw CaseError("time.average_from",
                    fmt::format("value {} is out of range; allowed [0, {}] (time.end)", s.average_from, s.t_end));

  if (s.fluid.empty() && !s.flume) throw CaseError("fluid", "at least one [[fluid]] block (or a [flume]) is required");
  if (s.jump && !s.flume) throw CaseError("jump", "jump diagnostics need a [flume]");
  if (s.flume) check_flume(s);
  for (std::size_t i = 0; i < s.fluid.size(); ++i) check_fluid(s, i);
  for (std::size_t i = 0; i < s.walls_geom.size(); ++i) check_wall(s, i);

  for (std::size_t i = 0; i < s.probes.size(); ++i) {
    const Probe& p = s.probes[i];
    const std::string key = index_key("probe", i);
    if (to_string(p.kind) == "<invalid>") throw CaseError(key + ".kind", "invalid enum value");
    if (!name_ok(p.name, false))
      throw CaseError(key + ".name",
                      fmt::format("invalid name \"{}\"; use a non-empty name of A-Z a-z 0-9 _", p.name));
    for (std::size_t j = 0; j < i; ++j)
      if (s.probes[j].name == p.name)
        throw CaseError(key + ".name",
                        fmt::format("duplicate probe name \"{}\" (also probe[{}])", p.name, j));
    check_finite(key + ".at", p.at);
  }
}

}  // namespace froude
