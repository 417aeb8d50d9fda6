#include "froude/flume/flume_scene.hpp"

#include <fmt/format.h>

#include <cmath>
#include <memory>

#include "froude/flume/flume_checks.hpp"

namespace froude {
namespace {
// A basin (or reservoir) longer than this many wall heights is taken for a mistyped length (the seed's
// basin is 125 m under 10 m walls: 12.5 wall heights).
constexpr double kMaxLengthOverHeight = 1000.0;
}  // namespace

FlumeScene flume_scene(const CaseSpec& in) {
  FlumeScene out;
  if (!in.flume) return out;
  // The engine's h and g (engine/simulation.cpp), computed alike.
  const double g = std::hypot(in.gravity[0], in.gravity[1]);
  const double h = in.h_over_dx * in.dx;
  const double support = 2.0 * h;
  out.layout = geometry::expand_flume(*in.flume, in.walls, in.dx, h, g);
  const geometry::FlumeLayout& L = *out.layout;
  Scene& s = out.scene;
  s.walls = L.walls;
  s.fluid = L.fluid;
  // The domain, when not given: the flume's extent with a margin of two kernel supports, and room
  // above the walls for splashes.
  const double m = 2.0 * support + in.dx;
  s.domain = std::array<Point2, 2>{Point2{L.x_min - m, L.z_min - m},
                                   Point2{L.x_max + m, L.z_max + 0.5 * in.flume->wall_height + m}};
  s.expected_speed = L.expected_speed;
  s.bed_slots = L.bed_slots;
  s.slot_body = "channel";
  s.motions = L.motions;
  s.open.inlet = L.inlet;
  s.open.in_x_lo = L.in_x_lo;
  s.open.in_x_hi = L.in_x_hi;
  s.open.in_z_bed = 0.0;
  s.open.in_depth = L.in_depth;
  s.open.in_velocity = L.in_start_velocity;  // V1, or V_a with a ramp (Simulation::step takes it to V1)
  if (L.in_ramp_time > 0.0) s.open.in_ramp_time = L.in_ramp_time, s.open.in_ramp_to = L.in_velocity;
  s.open.outlet = L.outlet;
  s.open.out_x_start = L.out_x_start;
  s.open.out_x_end = L.out_x_end;
  s.open.out_velocity = L.out_velocity;
  s.inlet_key = "flume.inlet";
  s.outlet_key = "flume.outlet";
  s.label = "the flume";
  s.key = "flume";
  // A length out of proportion: an over-budget case names it, not numerics.dx.
  const Flume& f = *in.flume;
  const double reservoir = f.reservoir ? f.reservoir->length : 0.0;
  if (f.length > kMaxLengthOverHeight * f.wall_height || reservoir > kMaxLengthOverHeight * f.wall_height) {
    const bool basin = f.length > kMaxLengthOverHeight * f.wall_height;
    const double len = basin ? f.length : reservoir;
    s.size_key = basin ? "flume.length" : "flume.reservoir.length";
    s.size_detail = fmt::format("value {:.6g} m ({:.3g} wall heights; a flume is rarely more than a few tens)", len,
                                len / f.wall_height);
  }
  auto layout = std::make_shared<const geometry::FlumeLayout>(L);
  s.check = [layout](const CaseSpec& built, std::vector<std::string>& warnings) {
    geometry::check_flume_geometry(built, *layout, warnings);
  };
  return out;
}

Simulation flume_simulation(const CaseSpec& spec) { return Simulation(spec, flume_scene(spec).scene); }

std::string flume_derived_toml(const CaseSpec& spec, const FlumeScene& flume) {
  std::string s;
  if (flume.layout && flume.layout->outlet)
    s += fmt::format("outlet_depth = {:.10g}  # m, the tailwater built: flume.outlet.depth (0: Belanger's conjugate of "
                     "the inflow x flume.outlet.belanger_fraction) rounded to whole dx\n", flume.layout->out_depth);
  if (spec.flume && spec.flume->inlet) {
    const auto& in = *spec.flume->inlet;
    const double g = std::hypot(spec.gravity[0], spec.gravity[1]);
    s += fmt::format("inlet_froude = {:.10g}  # F1 of the inlet as built, V1 / sqrt(g y1)\n", in.velocity / std::sqrt(g * in.depth));
  }
  return s;
}

}  // namespace froude
