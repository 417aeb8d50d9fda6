// [flume] and [jump] -> CaseSpec: the hydraulic features (reservoir, sluice gate, weir, tailgate,
// obstacle, porous array, inlet, outlet) and the jump diagnostics' sections. Range and cross checks
// are in validate.cpp.
#include <fmt/format.h>

#include <cmath>

#include "froude/case/case_limits.hpp"
#include "froude/case/schema.hpp"

namespace froude::case_detail {
namespace {

template <class T, class F>
void read_feature(const Reader& parent, std::string_view name, std::span<const KeyDef> keys, std::optional<T>& out,
                  F&& fill) {
  if (!parent.has(name)) return;
  const Reader r(parent.table(name), parent.key(name));
  r.allow(keys);
  T v;
  fill(r, v);
  out = v;
}

}  // namespace

void read_flume(const Reader& top, CaseSpec& s) {
  if (!top.has("flume")) return;
  const Reader r(top.table("flume"), "flume");
  r.allow(kFlumeKeys);
  Flume f;
  r.require("length", "the basin length in m");
  r.read("length", f.length);
  r.read("wall_height", f.wall_height);
  r.read("bed_slope", f.bed_slope);
  r.read("initial_depth", f.initial_depth);
  r.read("jump_start", f.jump_start);
  r.read_enum("lattice", f.lattice);
  r.read_enum("end", f.end);
  read_feature(r, "reservoir", kReservoirKeys, f.reservoir, [](const Reader& t, Reservoir& v) {
    t.require("length", "the reservoir length upstream of the gate, m");
    t.require("depth", "the still-water depth, m");
    t.read("length", v.length);
    t.read("depth", v.depth);
  });
  read_feature(r, "sluice_gate", kGateKeys, f.sluice_gate, [](const Reader& t, SluiceGate& v) {
    t.read("x", v.x);
    t.read("thickness", v.thickness);
    t.read("opening_times", v.opening_times);
    t.read("openings", v.openings);
    if (v.opening_times.empty() && v.openings.empty()) {
      t.require("opening", "the gap under the gate, m (or a schedule: opening_times and openings)");
      t.read("opening", v.opening);
    } else {
      if (t.has("opening"))
        throw CaseError(t.key("opening"), "give either a fixed opening or a schedule (opening_times, openings), not both");
      t.require("opening_times", "the schedule's times, s (with openings)");
      t.require("openings", "the gap under the gate at each of opening_times, m");
      v.opening = v.openings.back();
    }
  });
  read_feature(r, "weir", kWeirKeys, f.weir, [](const Reader& t, Weir& v) {
    t.require("x", "the weir's upstream face, m");
    t.require("crest", "the crest height above the bed, m");
    t.read("x", v.x);
    t.read("crest", v.crest);
    t.read("thickness", v.thickness);
  });
  read_feature(r, "tailgate", kTailgateKeys, f.tailgate, [](const Reader& t, Tailgate& v) {
    t.require("x", "the tailgate's upstream face, m");
    t.require("height", "the tailgate height above the bed, m");
    t.read("x", v.x);
    t.read("height", v.height);
    t.read("thickness", v.thickness);
    t.read("hold_depth", v.hold_depth);
    t.read("depth_gauge_x", v.depth_gauge_x);
    t.read("hold_toe_at", v.hold_toe_at);
    t.read("response_time", v.response_time);
    t.read("min_height", v.min_height);
    t.read("max_height", v.max_height);
  });
  read_feature(r, "obstacle", kObstacleKeys, f.obstacle, [](const Reader& t, Obstacle& v) {
    t.read("x", v.x);
    t.read("thickness", v.thickness);
    t.read("height", v.height);
  });
  read_feature(r, "porous", kPorousKeys, f.porous, [](const Reader& t, PorousArray& v) {
    t.require("porosity", "the target porosity phi = 1 - V_s/V_t, [0, 1] (0: a solid block of the outline, 1: no obstacle)");
    t.read("x", v.x);
    t.read("length", v.length);
    t.read("height", v.height);
    t.read("diameter", v.diameter);
    t.read("rows", v.rows, case_limits::porous_rows);
    t.read("porosity", v.porosity);
    t.read("porosity_tolerance", v.porosity_tolerance);
    t.read_enum("layout", v.layout);
  });
  const double g = std::hypot(s.gravity[0], s.gravity[1]);
  read_feature(r, "inlet", kInletKeys, f.inlet, [g, dx = s.dx](const Reader& t, Inlet& v) {
    t.read("length", v.length);
    t.read("hold_toe_at", v.hold_toe_at);
    t.read("toe_response_time", v.toe_response_time);
    t.read("gate", v.gate);
    t.read("ramp_time", v.ramp_time);
    const int given = (t.has("depth") ? 1 : 0) + (t.has("velocity") ? 1 : 0) + (t.has("froude") ? 1 : 0) +
                      (t.has("discharge") ? 1 : 0);
    if (given != 2 || (t.has("velocity") && !t.has("depth")))
      throw CaseError(t.key("depth"), "give the depth (y1, m) and one of velocity (V1, m/s), froude (F1 = "
                                      "V1/sqrt(g y1)) and discharge (q = V1 y1, m^2/s); or discharge and froude "
                                      "(the seed's study: q fixed, F1 varied, y1 = (q / (F1 sqrt g))^(2/3))");
    if (!t.has("depth")) {  // q and F1 given: y1 from q = F1 sqrt(g) y1^(3/2)
      double q = 0.0, F = 0.0;
      t.read("discharge", q);
      t.read("froude", F);
      check_range(t.key("discharge"), q, case_limits::positive_value);
      check_range(t.key("froude"), F, case_limits::inlet_froude);
      v.depth = std::pow(q / (F * std::sqrt(g)), 2.0 / 3.0);
      // The inlet's columns hold whole particles: y1 is taken to the nearest multiple of dx (at least
      // one) and q is kept, so V1 = q / y1 and the built F1 = q / (sqrt(g) y1^1.5) differs from the
      // asked one by 1.5 times y1's rounding ([derived] inlet_froude in resolved.toml gives it).
      if (dx > 0.0) v.depth = std::max(1.0, std::round(v.depth / dx)) * dx;
      v.velocity = q / v.depth;
      return;
    }
    t.read("depth", v.depth);
    check_range(t.key("depth"), v.depth, positive());
    if (t.has("velocity")) t.read("velocity", v.velocity);
    if (t.has("froude")) {
      double F = 0.0;
      t.read("froude", F);
      check_range(t.key("froude"), F, case_limits::inlet_froude);
      v.velocity = F * std::sqrt(g * v.depth);
    }
    if (t.has("discharge")) {
      double q = 0.0;
      t.read("discharge", q);
      check_range(t.key("discharge"), q, case_limits::positive_value);
      v.velocity = q / v.depth;
    }
  });
  read_feature(r, "outlet", kOutletKeys, f.outlet, [](const Reader& t, Outlet& v) {
    t.read("depth", v.depth);
    t.read("belanger_fraction", v.belanger_fraction);
    t.read("length", v.length);
    t.read("hold_toe_at", v.hold_toe_at);
    t.read("toe_response_time", v.toe_response_time);
  });
  s.flume = f;
}

void read_jump(const Reader& top, CaseSpec& s) {
  if (!top.has("jump")) return;
  const Reader r(top.table("jump"), "jump");
  r.allow(kJumpKeys);
  JumpDiagnosticsSpec j;
  r.read("x_range", j.x_range);
  r.read("bin", j.bin);
  r.read("y1_section", j.y1_section);
  r.read("y2_section", j.y2_section);
  r.read("gauges", j.gauges);
  r.read("velocity_stations", j.velocity_stations);
  r.read("discharge_sections", j.discharge_sections);
  r.read("stop_when_steady", j.stop_when_steady);
  r.read("steady_window", j.steady_window);
  s.jump = j;
}

}  // namespace froude::case_detail
