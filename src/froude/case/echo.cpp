// case_to_toml: the resolved input echoed as a TOML case that parses back to the same spec.
#include <fmt/format.h>

#include <cmath>
#include <string>

#include "froude/case/parse.hpp"

namespace froude {
namespace {

// A TOML float literal that reads back as exactly `v` (shortest round-trip digits, always with a
// '.' or an exponent so that it stays a float).
std::string toml_float(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

std::string toml_string(std::string_view s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (c < 0x20 || c == 0x7f)
          out += fmt::format("\\u{:04X}", static_cast<unsigned>(c));
        else
          out += ch;
    }
  }
  out += '"';
  return out;
}

std::string toml_point(const Point2& p) {
  return fmt::format("[{}, {}]", toml_float(p[0]), toml_float(p[1]));
}

std::string toml_points(const std::vector<Point2>& points) {
  std::string out = "[";
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i) out += ", ";
    out += toml_point(points[i]);
  }
  out += ']';
  return out;
}

class Writer {
 public:
  void table(std::string_view header) { text_ += fmt::format("{}[{}]\n", text_.empty() ? "" : "\n", header); }
  void array_table(std::string_view header) { text_ += fmt::format("\n[[{}]]\n", header); }
  void raw(std::string_view key, std::string_view value) { text_ += fmt::format("{} = {}\n", key, value); }
  void num(std::string_view key, double v) { raw(key, toml_float(v)); }
  void num(std::string_view key, const std::optional<double>& v) {
    if (v) num(key, *v);
  }
  void integer(std::string_view key, int v) { raw(key, fmt::format("{}", v)); }
  void boolean(std::string_view key, bool v) { raw(key, v ? "true" : "false"); }
  void str(std::string_view key, std::string_view v) { raw(key, toml_string(v)); }
  void point(std::string_view key, const Point2& p) { raw(key, toml_point(p)); }
  void points(std::string_view key, const std::vector<Point2>& p) { raw(key, toml_points(p)); }
  void numbers(std::string_view key, const std::vector<double>& v) {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + toml_float(v[i]);
    raw(key, out + "]");
  }
  std::string take() { return std::move(text_); }

 private:
  std::string text_;
};

}  // namespace

std::string case_to_toml(const CaseSpec& s) {
  Writer w;
  w.table("case");
  w.str("name", s.name);
  w.str("description", s.description);

  w.table("domain");
  if (!s.domain_auto) {
    w.point("min", s.domain_min);
    w.point("max", s.domain_max);
  }
  w.str("periodic", to_string(s.periodic));

  w.table("physics");
  w.point("gravity", s.gravity);
  w.num("rho0", s.rho0);
  w.num("gamma", s.gamma);
  w.num("coef_sound", s.coef_sound);
  w.num("h_swl", s.h_swl);
  w.num("artificial_viscosity", s.artificial_viscosity);
  w.boolean("wall_artificial_viscosity", s.wall_artificial_viscosity);
  w.boolean("wall_density_diffusion", s.wall_density_diffusion);
  w.num("xsph_epsilon", s.xsph_epsilon);
  w.str("density_diffusion", to_string(s.density_diffusion));
  w.num("delta_sph", s.delta_sph);
  w.num("laminar_viscosity", s.laminar_viscosity);
  w.str("turbulence", to_string(s.turbulence));
  w.table("physics.monaghan_kos");
  w.num("wall_viscosity", s.mk_wall_viscosity);
  w.num("bed_level", s.mk_bed_level);

  w.table("numerics");
  w.num("dx", s.dx);
  w.num("h_over_dx", s.h_over_dx);
  w.str("kernel", to_string(s.kernel));
  w.str("integrator", to_string(s.integrator));
  w.str("precision", to_string(s.precision));
  w.str("walls", to_string(s.walls));
  w.num("cfl", s.cfl);
  w.num("dt_max", s.dt_max);
  w.num("dt_min", s.dt_min);
  w.integer("sort_every", s.sort_every);
  w.integer("verlet_euler_every", s.verlet_euler_every);
  w.integer("wall_layers", s.wall_layers);
  w.num("wall_density_floor", s.wall_density_floor);
  w.str("wall_density", to_string(s.wall_density));
  w.str("density_filter", to_string(s.density_filter));
  w.integer("filter_every", s.filter_every);
  w.str("volume_correction", to_string(s.volume_correction));
  w.integer("volume_correction_every", s.volume_correction_every);
  w.num("volume_correction_blend", s.volume_correction_blend);
  w.num("max_fluid_loss", s.max_fluid_loss);
  w.str("density_out", to_string(s.density_out));
  w.num("max_particles", s.max_particles);
  w.num("max_memory_gb", s.max_memory_gb);
  w.table("numerics.beeman");
  w.str("position", to_string(s.beeman_position));
  w.str("start", to_string(s.beeman_start));
  w.table("numerics.refinement");
  w.integer("coarse_ratio", s.refine_coarse_ratio);
  w.num("x_min", s.refine_x_min);
  w.num("x_max", s.refine_x_max);

  w.table("time");
  w.num("end", s.t_end);
  w.num("output_interval", s.output_interval);
  w.num("series_interval", s.series_interval);
  w.num("progress_interval", s.progress_interval);
  w.num("average_from", s.average_from);
  w.num("checkpoint_interval", s.checkpoint_interval);
  w.num("checkpoint_wall_interval", s.checkpoint_wall_interval);

  for (const FluidBlock& f : s.fluid) {
    w.array_table("fluid");
    w.str("shape", to_string(f.shape));
    if (f.shape == ShapeKind::box) {
      w.point("min", f.min);
      w.point("max", f.max);
    } else {
      w.points("vertices", f.vertices);
    }
    w.str("lattice", to_string(f.lattice));
    w.num("surface", f.surface);
    w.point("velocity", f.velocity);
  }
  for (const WallBlock& b : s.walls_geom) {
    w.array_table("wall");
    w.str("shape", to_string(b.shape));
    if (b.shape == ShapeKind::box) {
      w.point("min", b.min);
      w.point("max", b.max);
      w.boolean("open_top", b.open_top);
    } else {
      w.points("points", b.points);
    }
    w.str("fluid_side", to_string(b.fluid_side));
    w.point("velocity", b.velocity);
  }
  for (const Probe& p : s.probes) {
    w.array_table("probe");
    w.str("kind", to_string(p.kind));
    w.str("name", p.name);
    w.point("at", p.at);
  }
  if (s.flume) {
    const Flume& f = *s.flume;
    w.table("flume");
    w.num("length", f.length);
    w.num("wall_height", f.wall_height);
    w.num("bed_slope", f.bed_slope);
    w.num("initial_depth", f.initial_depth);
    w.num("jump_start", f.jump_start);
    w.str("lattice", to_string(f.lattice));
    w.str("end", to_string(f.end));
    if (f.reservoir) {
      w.table("flume.reservoir");
      w.num("length", f.reservoir->length);
      w.num("depth", f.reservoir->depth);
    }
    if (f.sluice_gate) {
      w.table("flume.sluice_gate");
      w.num("x", f.sluice_gate->x);
      w.num("thickness", f.sluice_gate->thickness);
      if (f.sluice_gate->opening_times.empty()) {
        w.num("opening", f.sluice_gate->opening);
      } else {
        w.numbers("opening_times", f.sluice_gate->opening_times);
        w.numbers("openings", f.sluice_gate->openings);
      }
    }
    if (f.weir) {
      w.table("flume.weir");
      w.num("x", f.weir->x);
      w.num("crest", f.weir->crest);
      w.num("thickness", f.weir->thickness);
    }
    if (f.tailgate) {
      w.table("flume.tailgate");
      w.num("x", f.tailgate->x);
      w.num("height", f.tailgate->height);
      w.num("thickness", f.tailgate->thickness);
      w.num("hold_depth", f.tailgate->hold_depth);
      w.num("depth_gauge_x", f.tailgate->depth_gauge_x);
      w.num("hold_toe_at", f.tailgate->hold_toe_at);
      w.num("response_time", f.tailgate->response_time);
      w.num("min_height", f.tailgate->min_height);
      w.num("max_height", f.tailgate->max_height);
    }
    if (f.obstacle) {
      w.table("flume.obstacle");
      w.num("x", f.obstacle->x);
      w.num("thickness", f.obstacle->thickness);
      w.num("height", f.obstacle->height);
    }
    if (f.porous) {
      w.table("flume.porous");
      w.num("x", f.porous->x);
      w.num("length", f.porous->length);
      w.num("height", f.porous->height);
      w.num("diameter", f.porous->diameter);
      w.integer("rows", f.porous->rows);
      w.num("porosity", f.porous->porosity);
      w.num("porosity_tolerance", f.porous->porosity_tolerance);
      w.str("layout", to_string(f.porous->layout));
    }
    if (f.inlet) {
      w.table("flume.inlet");
      w.num("depth", f.inlet->depth);
      w.num("velocity", f.inlet->velocity);
      w.num("length", f.inlet->length);
      w.num("hold_toe_at", f.inlet->hold_toe_at);
      w.num("toe_response_time", f.inlet->toe_response_time);
      w.boolean("gate", f.inlet->gate);
      w.num("ramp_time", f.inlet->ramp_time);
    }
    if (f.outlet) {
      w.table("flume.outlet");
      w.num("depth", f.outlet->depth);
      w.num("belanger_fraction", f.outlet->belanger_fraction);
      w.num("length", f.outlet->length);
      w.num("hold_toe_at", f.outlet->hold_toe_at);
      w.num("toe_response_time", f.outlet->toe_response_time);
    }
  }
  if (s.jump) {
    const JumpDiagnosticsSpec& j = *s.jump;
    w.table("jump");
    if (j.x_range) w.point("x_range", *j.x_range);
    w.num("bin", j.bin);
    if (j.y1_section) w.point("y1_section", *j.y1_section);
    if (j.y2_section) w.point("y2_section", *j.y2_section);
    w.numbers("gauges", j.gauges);
    w.numbers("velocity_stations", j.velocity_stations);
    w.numbers("discharge_sections", j.discharge_sections);
    w.boolean("stop_when_steady", j.stop_when_steady);
    w.num("steady_window", j.steady_window);
  }
  return w.take();
}

}  // namespace froude
