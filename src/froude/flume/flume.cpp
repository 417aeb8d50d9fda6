#include "froude/flume/flume.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "froude/core/error.hpp"
#include "froude/flume/jump.hpp"
#include "froude/flume/porous.hpp"

namespace froude::geometry {

namespace {

// Thickness of a wall feature: the given one, or the kernel support rounded up to whole dx. Dynamic
// walls thinner than the support let fluid on its two sides interact through it.
double feature_thickness(double given, WallKind walls, double dx, double h, const std::string& key) {
  const double support = 2.0 * h;
  const double auto_t = std::max(1.0, std::ceil(support / dx - 1e-9)) * dx;
  if (given <= 0.0) return walls == WallKind::dynamic ? auto_t : dx;
  if (walls == WallKind::dynamic && given < support - 1e-9)
    throw CaseError(key, fmt::format("value {:.4g} m is thinner than the kernel support 2h = {:.4g} m: fluid on its "
                                     "two sides would interact through it; allowed >= {:.4g} m with dynamic walls "
                                     "(or 0 for {:.4g} m, or numerics.walls = \"monaghan_kos\")",
                                     given, support, support, auto_t));
  return given;
}

// A block standing on the bed from x to x + t, height above the bed.
WallBlock bed_block(const Flume& f, double x, double t, double height, WallKind walls, const std::string& body) {
  WallBlock w;
  w.body = body;
  const double zb = std::max(bed_z(f, x), bed_z(f, x + t));
  if (walls == WallKind::dynamic) {  // closed box, layers inside, fluid outside
    w.shape = ShapeKind::box;
    w.min = {x, std::min(bed_z(f, x), bed_z(f, x + t))};
    w.max = {x + t, zb + height};
    w.fluid_side = FluidSide::outside;
  } else {  // Monaghan-Kos: up, across the top, down; the bed's own chain closes it
    w.shape = ShapeKind::polyline;
    w.points = {{x, bed_z(f, x)}, {x, zb + height}, {x + t, zb + height}, {x + t, bed_z(f, x + t)}};
    w.fluid_side = FluidSide::left;
  }
  return w;
}

FluidBlock fluid_strip(const Flume& f, double x0, double x1, double depth, double u, Lattice lattice) {
  FluidBlock b;
  b.lattice = lattice;
  b.velocity = {u, 0.0};
  if (f.bed_slope == 0.0) {
    b.shape = ShapeKind::box;
    b.min = {x0, 0.0};
    b.max = {x1, depth};
  } else {  // along the bed, horizontal surface at z = depth + z_b(x0)
    b.shape = ShapeKind::polygon;
    const double zs = bed_z(f, x0) + depth;
    b.vertices = {{x0, bed_z(f, x0)}, {x1, bed_z(f, x1)}, {x1, zs}, {x0, zs}};
    b.surface = zs;
  }
  return b;
}

}  // namespace

FlumeLayout expand_flume(const Flume& f, WallKind walls, double dx, double h, double g) {
  FlumeLayout L;
  L.z_min = 1e300;  // lowered by a tailgate slot, then by the bed's ends
  const double support = 2.0 * h;
  if (f.reservoir && f.inlet) throw CaseError("flume.inlet", "a flume has either a reservoir or an inlet, not both");
  if (f.reservoir && !f.sluice_gate)
    throw CaseError("flume.reservoir", "a reservoir needs a [flume.sluice_gate] to hold it");
  if ((f.inlet || f.outlet) && f.bed_slope != 0.0)
    throw CaseError("flume.bed_slope", "must be 0 with an inlet or outlet (the buffers are horizontal)");
  if (f.outlet && !f.inlet) throw CaseError("flume.outlet", "an outlet needs a [flume.inlet] (the discharge q)");

  const double buffer_default = std::ceil((support + dx) / dx - 1e-9) * dx;
  // Upstream end.
  double x_left = 0.0;
  double gate_t = 0.0, gate_x = 0.0;
  if (f.sluice_gate) {
    gate_x = f.sluice_gate->x;
    gate_t = feature_thickness(f.sluice_gate->thickness, walls, dx, h, "flume.sluice_gate.thickness");
    // With a schedule, the largest opening must be resolved (a closed gate, opening 0, is allowed).
    const auto& os = f.sluice_gate->openings;
    const double omax = os.empty() ? f.sluice_gate->opening : *std::max_element(os.begin(), os.end());
    const std::string okey = os.empty() ? "flume.sluice_gate.opening" : "flume.sluice_gate.openings";
    if (!(omax >= 3.0 * dx))
      throw CaseError(okey, fmt::format("value {:.4g} m is under-resolved: at least 3 particle spacings (3 dx = {:.4g} m) "
                                        "are needed; use numerics.dx <= {:.4g}",
                                        omax, 3 * dx, omax / 3));
    if (!(omax < f.wall_height))
      throw CaseError("flume.sluice_gate.opening", fmt::format("value {:.4g} m must be below flume.wall_height = {:.4g} m",
                                                               f.sluice_gate->opening, f.wall_height));
  }
  L.gate_x = f.sluice_gate ? gate_x + gate_t : 0.0;
  // The gate stands in the flume, upstream of the basin's end (a gate past it holds no basin: the
  // water would fall off the bed).
  if (f.sluice_gate && !(L.gate_x < f.length))
    throw CaseError("flume.sluice_gate.x", fmt::format("value {:.4g} m puts the gate (to x = {:.4g} m) at or past the basin's "
                                                       "end flume.length = {:.4g} m; allowed x < {:.4g} m",
                                                       gate_x, L.gate_x, f.length, f.length - gate_t));
  double in_len = 0.0;
  if (f.reservoir) {
    x_left = gate_x - f.reservoir->length;
    if (f.reservoir->depth > f.wall_height)
      throw CaseError("flume.reservoir.depth", fmt::format("value {:.4g} m is above flume.wall_height = {:.4g} m",
                                                           f.reservoir->depth, f.wall_height));
  } else if (f.inlet) {
    in_len = f.inlet->length > 0.0 ? std::ceil(f.inlet->length / dx - 1e-9) * dx : buffer_default;
    if (in_len < support)
      throw CaseError("flume.inlet.length", fmt::format("value {:.4g} m is shorter than the kernel support 2h = {:.4g} m",
                                                        f.inlet->length, support));
    if (!(f.inlet->depth >= 3.0 * dx))
      throw CaseError("flume.inlet.depth", fmt::format("value {:.4g} m is under-resolved: at least 3 dx = {:.4g} m; "
                                                       "use numerics.dx <= {:.4g}", f.inlet->depth, 3 * dx,
                                                       f.inlet->depth / 3));
    if (std::abs(f.inlet->depth / dx - std::round(f.inlet->depth / dx)) > 1e-6)
      throw CaseError("flume.inlet.depth", fmt::format("value {:.6g} m must be a whole number of particle spacings "
                                                       "(numerics.dx = {:.6g} m)", f.inlet->depth, dx));
    x_left = -in_len;
  }

  // Downstream end.
  double out_len = 0.0;
  if (f.outlet) out_len = f.outlet->length > 0.0 ? std::ceil(f.outlet->length / dx - 1e-9) * dx : buffer_default;
  const double x_right = f.length + out_len;

  // Channel: end walls and bed as one line, fluid on its left.
  WallBlock ch;
  ch.shape = ShapeKind::polyline;
  ch.fluid_side = FluidSide::left;
  ch.body = "channel";
  const double top = f.wall_height;
  if (f.reservoir) {
    ch.points.push_back({x_left, bed_z(f, x_left) + top});
    ch.points.push_back({x_left, bed_z(f, x_left)});
  } else {
    const double xb = x_left - support - dx;  // the bed runs on under the inlet buffer's first columns
    ch.points.push_back({xb, bed_z(f, xb)});
  }
  if (f.outlet) {
    const double xe = x_right + support + dx;
    ch.points.push_back({xe, bed_z(f, xe)});
  } else if (f.end == FlumeEnd::open) {  // the bed stops; what falls off is removed below it
    ch.points.push_back({f.length, bed_z(f, f.length)});
  } else {
    ch.points.push_back({f.length, bed_z(f, f.length)});
    ch.points.push_back({f.length, bed_z(f, f.length) + top});
  }
  L.walls.push_back(ch);

  if (f.inlet && f.inlet->gate) {
    // The inflow under a sluice gate's lip (flume.inlet.gate): a wall over the inlet's buffer from the
    // stream's surface y1 up to the wall height, its downstream face at x = 0, so that water pushed
    // upstream by the roller meets a gate, as in the seed's flumes, instead of leaving over the inflow.
    WallBlock gw;
    gw.shape = ShapeKind::box;
    gw.fluid_side = FluidSide::outside;
    gw.body = "inlet_gate";
    gw.min = {x_left, bed_z(f, x_left) + f.inlet->depth};
    gw.max = {0.0, bed_z(f, 0.0) + top};
    L.walls.push_back(gw);
  }
  if (f.sluice_gate) {
    WallBlock gw;
    gw.shape = ShapeKind::box;
    gw.fluid_side = FluidSide::outside;
    gw.body = "gate";
    const SluiceGate& sg = *f.sluice_gate;
    L.gate_opening0 = sg.openings.empty() ? sg.opening : sg.openings.front();
    gw.min = {gate_x, bed_z(f, gate_x) + L.gate_opening0};
    gw.max = {gate_x + gate_t, bed_z(f, gate_x) + top};
    L.walls.push_back(gw);
    if (!sg.opening_times.empty()) {  // rigid vertical motion by the schedule's offsets
      BodyMotion m;
      m.body = "gate";
      m.times = sg.opening_times;
      double lo = 0.0, hi = 0.0;
      for (double o : sg.openings) {
        m.offsets.push_back(o - L.gate_opening0);
        lo = std::min(lo, m.offsets.back());
        hi = std::max(hi, m.offsets.back());
      }
      m.offset_min = lo;
      m.offset_max = hi;
      L.motions.push_back(m);
    }
  }
  auto check_in_basin = [&](double x, double t, const std::string& key) {
    if (!(x >= L.gate_x && x + t <= f.length))
      throw CaseError(key, fmt::format("the feature [{:.4g}, {:.4g}] m is not inside the basin [{:.4g}, {:.4g}] m", x,
                                       x + t, L.gate_x, f.length));
  };
  double x_end_fill = f.length;  // fill of the initial basin water stops at a weir
  if (f.weir) {
    const double t = feature_thickness(f.weir->thickness, walls, dx, h, "flume.weir.thickness");
    check_in_basin(f.weir->x, t, "flume.weir.x");
    L.walls.push_back(bed_block(f, f.weir->x, t, f.weir->crest, walls, "weir"));
    x_end_fill = f.weir->x;
  }
  if (f.tailgate) {
    const double t = feature_thickness(f.tailgate->thickness, walls, dx, h, "flume.tailgate.thickness");
    check_in_basin(f.tailgate->x, t, "flume.tailgate.x");
    const Tailgate& tg = *f.tailgate;
    L.tailgate_height0 = tg.height;
    WallBlock b = bed_block(f, tg.x, t, tg.height, walls, "tailgate");
    if (tg.hold_depth || tg.hold_toe_at) {
      // A plate that slides vertically in a slot of the bed: it reaches a support (and a spacing)
      // below the bed at its highest position, and the bed is cut where it passes.
      const double hmax = tg.max_height > 0.0 ? tg.max_height : f.wall_height;
      const double below = support + dx + (hmax - tg.height);
      const double zlo = std::min(bed_z(f, tg.x), bed_z(f, tg.x + t)) - below;
      if (b.shape == ShapeKind::box) {
        b.min[1] = zlo;
      } else {  // Monaghan-Kos chain: down both faces into the slot
        b.points.front()[1] = zlo;
        b.points.back()[1] = zlo;
      }
      L.bed_slots.push_back({tg.x, tg.x + t});
      BodyMotion m;
      m.body = "tailgate";
      m.controlled = true;
      m.offset_min = tg.min_height - tg.height;
      m.offset_max = hmax - tg.height;
      L.motions.push_back(m);
      L.z_min = std::min(L.z_min, zlo);
    }
    L.walls.push_back(b);
    x_end_fill = std::min(x_end_fill, tg.x);
  }
  if (f.obstacle) {
    check_in_basin(f.obstacle->x, f.obstacle->thickness, "flume.obstacle.x");
    if (walls == WallKind::dynamic && f.obstacle->thickness < support - 1e-9)
      throw CaseError("flume.obstacle.thickness",
                      fmt::format("value {:.4g} m is thinner than the kernel support 2h = {:.4g} m; use a finer "
                                  "numerics.dx (<= {:.4g}) or Monaghan-Kos walls",
                                  f.obstacle->thickness, support, f.obstacle->thickness / (2 * h / dx)));
    L.walls.push_back(bed_block(f, f.obstacle->x, f.obstacle->thickness, f.obstacle->height, walls, "obstacle"));
  }
  if (f.porous && f.porous->porosity == 0.0) {
    // Porosity 0: the seed's solid block, the array's outline filled (body "porous", so that the
    // force on it is reported as the array's).
    const PorousArray& p = *f.porous;
    check_in_basin(p.x, p.length, "flume.porous.x");
    L.walls.push_back(bed_block(f, p.x, p.length, p.height, walls, "porous"));
    L.porosity_target = 0.0;
    L.porosity_geometric = 0.0;
    L.porosity_particles = 0.0;
  } else if (f.porous && f.porous->porosity < 1.0) {
    const PorousArray& p = *f.porous;
    check_in_basin(p.x, p.length, "flume.porous.x");
    CylinderArraySpec cs{p.x, p.length, bed_z(f, p.x), p.height, p.diameter, p.rows, p.porosity,
                         p.porosity_tolerance, p.layout};
    const CylinderArray arr = design_cylinder_array(cs, dx, "flume.porous");
    for (const auto& c : arr.centres) {
      const Polyline circ = circle_polygon(c, 0.5 * arr.diameter, dx);  // wall particles every ~dx
      WallBlock w;
      w.shape = ShapeKind::polygon;
      w.fluid_side = FluidSide::outside;
      w.body = "porous";
      for (const auto& v : circ.pts) w.points.push_back({v[0], v[1]});
      L.walls.push_back(w);
    }
    L.cylinders = static_cast<int>(arr.centres.size());
    L.cylinder_rows = arr.rows;
    L.porosity_target = p.porosity;
    L.porosity_geometric = arr.porosity_achieved;
    L.porosity_particles = lattice_porosity(arr, p.x, p.length, bed_z(f, p.x), p.height, dx);
    L.cylinder_pitch_x = arr.pitch_longitudinal;
    L.cylinder_pitch_z = arr.pitch_transverse;
    L.cylinder_min_gap = arr.min_gap;
  }

  // Fluid.
  if (f.reservoir) {
    FluidBlock b = fluid_strip(f, x_left, gate_x, f.reservoir->depth, 0.0, f.lattice);
    if (f.bed_slope != 0.0) {  // surface at the gate's bed + depth
      const double zs = bed_z(f, gate_x) + f.reservoir->depth;
      b.vertices = {{x_left, bed_z(f, x_left)}, {gate_x, bed_z(f, gate_x)}, {gate_x, zs}, {x_left, zs}};
      b.surface = zs;
    }
    L.fluid.push_back(b);
  }
  if (f.inlet) {
    const double y1 = f.inlet->depth, V1 = f.inlet->velocity;
    L.q = y1 * V1;
    const double F1 = V1 / std::sqrt(g * y1);
    // The tailwater: given, or Belanger's conjugate depth (validation-references 1.1) times the
    // case's fraction (an obstacle at the toe takes part of the momentum that depth would hold back).
    double yt = f.outlet && f.outlet->depth > 0.0 ? f.outlet->depth
                : y1 * diagnostics::belanger_ratio(F1) * (f.outlet ? f.outlet->belanger_fraction : 1.0);
    const double x_given = f.jump_start ? *f.jump_start : 0.3 * f.length;
    if (!(x_given >= 0.0 && x_given <= f.length))
      throw CaseError("flume.jump_start", fmt::format("value {:.4g} m is outside the basin [0, {:.4g}] m", x_given, f.length));
    // On the stream's lattice (whole spacings from x_left), so that the two blocks meet a spacing apart:
    // between lattice points the stream's last column and the tailwater's first stood dx/2 apart, and
    // verlet's start blew up there (jump_start 1.45 m at dx = 0.02 m: 0.485 rho0 at 0.14 s).
    const double x_jump = std::min(f.length, x_left + std::round((x_given - x_left) / dx) * dx);
    L.inlet = true;
    L.in_x_lo = x_left;
    L.in_x_hi = 0.0;
    L.in_depth = y1;
    L.in_velocity = V1;
    L.in_step_x = x_jump;
    L.expected_speed = V1;
    if (f.outlet) yt = std::max(3.0, std::round(yt / dx)) * dx;  // whole particle spacings, so that the fill matches it
    // The gentler start (flume.inlet.ramp_time): the stream starts at V_a, whose conjugate depth is the
    // starting tailwater, so that the start's step is a jump at rest (Belanger solved for F:
    // F_a^2 = ((2 y_t/y1 + 1)^2 - 1) / 8, validation-references 1.1), within [sqrt(g y1), V1]; the
    // tailwater moves with its discharge V_a y1 (the conjugate start of Federico et al. 2012), and
    // Simulation::step raises V to V1 over the ramp.
    double Va = V1;
    if (f.inlet->ramp_time > 0.0 && f.outlet) {
      const double r = 2.0 * yt / y1 + 1.0;
      Va = std::min(F1, std::max(1.0, std::sqrt((r * r - 1.0) / 8.0))) * std::sqrt(g * y1);
    }
    L.in_ramp_time = f.inlet->ramp_time;
    L.in_start_velocity = Va;
    const double q_start = Va * y1;
    FluidBlock sup = fluid_strip(f, x_left, x_jump, y1, Va, Lattice::square);
    L.fluid.push_back(sup);
    if (f.outlet) {
      L.outlet = true;
      L.out_x_start = f.length;
      L.out_x_end = x_right;
      L.out_depth = yt;
      L.out_velocity = q_start / yt;
      if (x_jump < f.length) L.fluid.push_back(fluid_strip(f, x_jump, x_right, yt, q_start / yt, Lattice::square));
    }
  }
  if (f.initial_depth > 0.0) {
    const double x0 = f.inlet ? L.in_step_x : L.gate_x;  // below an inlet: the step, on the stream's lattice
    // Below an inlet the basin water moves at q / initial_depth, so that the start is mass-consistent
    // with the inflow (Federico et al. 2012's conjugate start); water at rest would meet the stream as a
    // bore and drive the jump upstream in the first seconds. Behind a gate (no inlet) it starts at rest.
    const double u0 = f.inlet ? L.q / f.initial_depth : 0.0;
    if (x_end_fill > x0) L.fluid.push_back(fluid_strip(f, x0, x_end_fill, f.initial_depth, u0, f.lattice));
  }
  if (L.fluid.empty()) throw CaseError("flume", "the flume holds no water: give a reservoir, an inlet or initial_depth");

  if (f.end == FlumeEnd::open) {  // particles past the end of the bed (and a support below it) leave: mass out
    L.outlet = true;
    L.out_x_start = 1e300;  // no buffer
    L.out_x_end = f.length + support;
  }
  L.basin_x0 = f.inlet ? 0.0 : L.gate_x;
  L.basin_x1 = f.length;
  L.x_min = f.reservoir ? x_left : x_left - support - dx;
  L.x_max = f.outlet ? x_right + support + dx : f.end == FlumeEnd::open ? f.length + support + dx : f.length;
  L.z_min = std::min(L.z_min, std::min(bed_z(f, L.x_min), bed_z(f, L.x_max)));
  L.z_max = std::max(bed_z(f, L.x_min), bed_z(f, L.x_max)) + top;
  for (const auto& m : L.motions) L.z_max = std::max(L.z_max, std::max(bed_z(f, L.x_min), bed_z(f, L.x_max)) + top + m.offset_max);
  return L;
}

}  // namespace froude::geometry
