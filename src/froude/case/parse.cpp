// TOML -> CaseSpec: --set overrides applied to the TOML tree, and the conversion into the plain-data
// spec (the schema is in schema.hpp; the [flume] and [jump] readers in parse_flume.cpp). Range and
// cross checks are in validate.cpp.
#include "froude/case/parse.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "froude/case/case_limits.hpp"
#include "froude/case/schema.hpp"

namespace froude {
namespace {

using namespace case_detail;  // the readers' helpers, the schema's tables and key lists

// ---- overrides ------------------------------------------------------------------------------------

std::string_view trim(std::string_view s) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

struct PathSegment {
  std::string name;
  std::vector<std::size_t> indices;
};

// "fluid[0].max" -> {fluid [0]}, {max}. Names are TOML bare keys.
std::vector<PathSegment> split_path(std::string_view path, std::string_view override_text) {
  const auto bad = [&](std::string_view why) {
    return CaseError(std::string(path),
                     fmt::format("malformed key path ({}) in --set \"{}\"", why, override_text));
  };
  const auto name_char = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  };
  std::vector<PathSegment> segments;
  std::size_t i = 0;
  while (true) {
    PathSegment seg;
    while (i < path.size() && name_char(path[i])) seg.name += path[i++];
    if (seg.name.empty()) throw bad("expected a key name");
    while (i < path.size() && path[i] == '[') {
      std::size_t j = ++i, index = 0;
      while (i < path.size() && path[i] >= '0' && path[i] <= '9') {
        if (index > 1'000'000) throw bad("index too large");
        index = index * 10 + static_cast<std::size_t>(path[i++] - '0');
      }
      if (i == j || i >= path.size() || path[i] != ']') throw bad("expected [index]");
      ++i;
      seg.indices.push_back(index);
    }
    segments.push_back(std::move(seg));
    if (i == path.size()) return segments;
    if (path[i] != '.') throw bad(fmt::format("unexpected '{}'", path[i]));
    ++i;
  }
}

// The override value as a one-entry table {v = value}: a TOML value, else a bare string.
toml::table parse_override_value(std::string_view text) {
  try {
    const std::string doc = "v = " + std::string(text) + "\n";
    toml::table t = toml::parse(std::string_view(doc), std::string_view("--set"));
    if (t.size() == 1 && t.contains("v")) return t;
  } catch (const toml::parse_error&) {
  }
  toml::table t;
  t.insert("v", std::string(text));
  return t;
}

void assign_in_table(toml::table& table, const std::string& name, toml::table& holder) {
  holder.get("v")->visit([&](auto& value) { table.insert_or_assign(name, std::move(value)); });
}

void assign_in_array(toml::array& array, std::size_t index, toml::table& holder) {
  holder.get("v")->visit([&](auto& value) {
    array.replace(array.cbegin() + static_cast<std::ptrdiff_t>(index), std::move(value));
  });
}

void apply_override(toml::table& root, std::string_view text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos)
    throw CaseError("", fmt::format("--set \"{}\": expected key.path=value", text));
  const std::string_view path = trim(text.substr(0, eq));
  const std::vector<PathSegment> segments = split_path(path, text);
  toml::table holder = parse_override_value(trim(text.substr(eq + 1)));
  const std::string context = fmt::format("(in --set \"{}\")", text);

  toml::table* table = &root;
  int section = kRoot;
  std::string key;  // the path walked so far
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const PathSegment& seg = segments[s];
    const bool last = s + 1 == segments.size();
    const std::span<const KeyDef> keys = section_keys(section);
    key = join_key(key, seg.name);
    const KeyDef* def = find_key(keys, seg.name);
    if (!def) throw CaseError(key, fmt::format("unknown key; allowed keys: {} {}", key_list(keys), context));
    if (def->child == kDerived)
      throw CaseError(key, fmt::format("is output only (derived values) and cannot be set {}", context));

    if (seg.indices.empty()) {
      if (last) {
        assign_in_table(*table, seg.name, holder);
        return;
      }
      if (def->table_array)
        throw CaseError(key,
                        fmt::format("is an array of tables; give an index, e.g. {}[0] {}", key, context));
      if (def->child < 0) throw CaseError(key, fmt::format("is a value, not a table {}", context));
      if (!table->contains(seg.name)) table->insert(seg.name, toml::table{});
      toml::node* node = table->get(seg.name);
      if (!node->is_table()) throw_type(key, "a table", *node);
      table = node->as_table();
      section = def->child;
      continue;
    }

    toml::node* node = table->get(seg.name);
    if (!node)
      throw CaseError(index_key(key, seg.indices[0]),
                      fmt::format("index is out of range; the case has no {} entries {}", key, context));
    for (std::size_t k = 0; k < seg.indices.size(); ++k) {
      toml::array* array = node->as_array();
      if (!array) throw_type(key, "an array", *node);
      const std::size_t index = seg.indices[k];
      if (index >= array->size())
        throw CaseError(index_key(key, index),
                        fmt::format("index is out of range; {} has {} element{} {}", key, array->size(),
                                    array->size() == 1 ? "" : "s", context));
      key = index_key(key, index);
      if (last && k + 1 == seg.indices.size()) {
        assign_in_array(*array, index, holder);
        return;
      }
      node = array->get(index);
    }
    if (!def->table_array || seg.indices.size() != 1)
      throw CaseError(key, fmt::format("is a value, not a table {}", context));
    table = node->as_table();
    if (!table) throw_type(key, "a table", *node);
    section = def->child;
  }
}

// ---- conversion -----------------------------------------------------------------------------------

void read_physics(const Reader& top, CaseSpec& s) {
  const Reader r(top.table("physics"), "physics");
  r.allow(kPhysicsKeys);
  r.read("gravity", s.gravity);
  r.read("rho0", s.rho0);
  r.read("gamma", s.gamma);
  r.read("coef_sound", s.coef_sound);
  r.read("h_swl", s.h_swl);
  r.read("artificial_viscosity", s.artificial_viscosity);
  r.read("xsph_epsilon", s.xsph_epsilon);
  r.read("wall_artificial_viscosity", s.wall_artificial_viscosity);
  r.read("wall_density_diffusion", s.wall_density_diffusion);
  r.read_enum("density_diffusion", s.density_diffusion);
  r.read("delta_sph", s.delta_sph);
  r.read("laminar_viscosity", s.laminar_viscosity);
  r.read_enum("turbulence", s.turbulence);
  const Reader mk(r.table("monaghan_kos"), r.key("monaghan_kos"));
  mk.allow(kMonaghanKosKeys);
  mk.read("wall_viscosity", s.mk_wall_viscosity);
  mk.read("bed_level", s.mk_bed_level);
}

void read_numerics(const Reader& top, CaseSpec& s) {
  const Reader r(top.table("numerics"), "numerics");
  r.allow(kNumericsKeys);
  r.require("dx", "the particle spacing in m");
  r.read("dx", s.dx);
  r.read("h_over_dx", s.h_over_dx);
  r.read_enum("kernel", s.kernel);
  r.read_enum("integrator", s.integrator);
  r.read_enum("precision", s.precision);
  r.read_enum("walls", s.walls);
  r.read("cfl", s.cfl);
  r.read("dt_max", s.dt_max);
  r.read("dt_min", s.dt_min);
  r.read("sort_every", s.sort_every, case_limits::sort_every);
  r.read("verlet_euler_every", s.verlet_euler_every, case_limits::verlet_euler_every);
  r.read("wall_layers", s.wall_layers, case_limits::wall_layers);
  r.read("wall_density_floor", s.wall_density_floor);
  r.read_enum("wall_density", s.wall_density);
  r.read_enum("density_filter", s.density_filter);
  r.read("filter_every", s.filter_every, case_limits::filter_every);
  r.read_enum("volume_correction", s.volume_correction);
  r.read("volume_correction_every", s.volume_correction_every, case_limits::volume_correction_every);
  r.read("volume_correction_blend", s.volume_correction_blend);
  r.read("max_fluid_loss", s.max_fluid_loss);
  r.read_enum("density_out", s.density_out);
  r.read("max_particles", s.max_particles);
  r.read("max_memory_gb", s.max_memory_gb);
  const Reader b(r.table("beeman"), r.key("beeman"));
  b.allow(kBeemanKeys);
  b.read_enum("position", s.beeman_position);
  b.read_enum("start", s.beeman_start);
  const Reader rf(r.table("refinement"), r.key("refinement"));
  rf.allow(kRefinementKeys);
  rf.read("coarse_ratio", s.refine_coarse_ratio, case_limits::refine_coarse_ratio);
  rf.read("x_min", s.refine_x_min);
  rf.read("x_max", s.refine_x_max);
}

FluidBlock read_fluid(const Reader& r) {
  r.allow(kFluidKeys);
  FluidBlock f;
  r.read_enum("shape", f.shape, std::span<const EnumName<ShapeKind>>(enum_tables::fluid_shape));
  if (f.shape == ShapeKind::box) {
    r.forbid("vertices", "shape \"box\" (give min and max)");
    r.require("min", "shape \"box\" needs min and max");
    r.require("max", "shape \"box\" needs min and max");
    r.read("min", f.min);
    r.read("max", f.max);
  } else {
    r.forbid("min", "shape \"polygon\" (give vertices)");
    r.forbid("max", "shape \"polygon\" (give vertices)");
    r.require("vertices", "shape \"polygon\" needs vertices = [[x, z], ...]");
    r.read("vertices", f.vertices);
  }
  r.read_enum("lattice", f.lattice);
  r.read("surface", f.surface);
  r.read("velocity", f.velocity);
  return f;
}

WallBlock read_wall(const Reader& r) {
  r.allow(kWallKeys);
  WallBlock w;
  r.read_enum("shape", w.shape);
  r.read("velocity", w.velocity);
  const std::string what = fmt::format("shape \"{}\"", to_string(w.shape));
  if (w.shape == ShapeKind::box) {
    r.forbid("points", what + " (give min and max)");
    r.require("min", "shape \"box\" needs min and max");
    r.require("max", "shape \"box\" needs min and max");
    r.read("min", w.min);
    r.read("max", w.max);
    r.read("open_top", w.open_top);
    r.read_enum("fluid_side", w.fluid_side, std::span<const EnumName<FluidSide>>(enum_tables::closed_side));
  } else {
    r.forbid("min", what + " (give points)");
    r.forbid("max", what + " (give points)");
    r.forbid("open_top", what + " (only a box has an open top)");
    r.require("points", what + " needs points = [[x, z], ...]");
    r.read("points", w.points);
    if (w.shape == ShapeKind::polygon) {
      r.read_enum("fluid_side", w.fluid_side, std::span<const EnumName<FluidSide>>(enum_tables::closed_side));
    } else {
      w.fluid_side = FluidSide::left;  // polyline default
      r.read_enum("fluid_side", w.fluid_side, std::span<const EnumName<FluidSide>>(enum_tables::open_side));
    }
  }
  return w;
}

Probe read_probe(const Reader& r) {
  r.allow(kProbeKeys);
  Probe p;
  r.read_enum("kind", p.kind);
  r.require("name", "the column name in series.csv");
  r.read("name", p.name);
  r.read("at", p.at);
  return p;
}

CaseSpec convert(const toml::table& root) {
  CaseSpec s;
  const Reader top(&root, "");
  top.allow(kRootKeys);
  (void)top.table("derived");  // must be a table; its contents are ignored

  const Reader c(top.table("case"), "case");
  c.allow(kCaseKeys);
  c.read("name", s.name);
  c.read("description", s.description);

  const Reader d(top.table("domain"), "domain");
  d.allow(kDomainKeys);
  if (!top.has("flume")) {  // a flume derives its domain when none is given
    d.require("min", "the domain is required: [domain] min = [x, z], max = [x, z]");
    d.require("max", "the domain is required: [domain] min = [x, z], max = [x, z]");
  } else if (d.has("min") != d.has("max")) {
    d.require("min", "give both domain.min and domain.max, or neither (the flume's extent)");
    d.require("max", "give both domain.min and domain.max, or neither (the flume's extent)");
  }
  d.read("min", s.domain_min);
  d.read("max", s.domain_max);
  d.read_enum("periodic", s.periodic);

  read_physics(top, s);
  read_numerics(top, s);

  const Reader t(top.table("time"), "time");
  t.allow(kTimeKeys);
  t.require("end", "the end time in s");
  t.read("end", s.t_end);
  t.read("output_interval", s.output_interval);
  t.read("series_interval", s.series_interval);
  t.read("progress_interval", s.progress_interval);
  t.read("average_from", s.average_from);
  t.read("checkpoint_interval", s.checkpoint_interval);
  t.read("checkpoint_wall_interval", s.checkpoint_wall_interval);

  read_flume(top, s);
  read_jump(top, s);
  if (s.flume && !d.has("min")) s.domain_auto = true;
  const auto fluids = top.table_array("fluid");
  if (fluids.empty() && !s.flume) throw CaseError("fluid", "at least one [[fluid]] block (or a [flume]) is required");
  for (std::size_t i = 0; i < fluids.size(); ++i)
    s.fluid.push_back(read_fluid(Reader(fluids[i], index_key("fluid", i))));
  const auto walls = top.table_array("wall");
  for (std::size_t i = 0; i < walls.size(); ++i)
    s.walls_geom.push_back(read_wall(Reader(walls[i], index_key("wall", i))));
  const auto probes = top.table_array("probe");
  for (std::size_t i = 0; i < probes.size(); ++i)
    s.probes.push_back(read_probe(Reader(probes[i], index_key("probe", i))));
  return s;
}

}  // namespace

CaseSpec parse_case_string(std::string_view toml_text, const std::vector<std::string>& overrides,
                           std::string_view source_name) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& e) {
    throw CaseError("", fmt::format("{}:{}:{}: TOML syntax error: {}", source_name, e.source().begin.line,
                                    e.source().begin.column, e.description()));
  }
  for (const std::string& o : overrides) apply_override(root, o);
  CaseSpec spec = convert(root);
  validate_case(spec);
  return spec;
}

CaseSpec parse_case_file(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw CaseError("", fmt::format("case file \"{}\" is a directory", path));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CaseError("", fmt::format("cannot open case file \"{}\": {}", path, std::strerror(errno)));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw CaseError("", fmt::format("cannot read case file \"{}\"", path));
  return parse_case_string(text.str(), overrides, path);
}

}  // namespace froude
