// A [flume] description -> walls, fluid blocks and open-boundary zones. The hydraulic features of
// the seed (sections 3-4, Figs. 2-4) are named in the case file and expand here into the generic
// shapes the particle builder already knows:
//   channel      one wall line: (left end wall, if a reservoir) + bed (z_b(x) = -slope x) + (right end wall,
//                unless an outlet); body "channel"
//   reservoir    fluid block upstream of the gate, still water of the given depth (hydrostatic start)
//   sluice_gate  a box from `opening` above the bed to the wall top, body "gate"
//   weir / tailgate / obstacle   boxes standing on the bed, bodies "weir", "tailgate", "obstacle"
//   porous       a staggered cylinder array (flume/porous.hpp), closed circles, body "porous"
//   inlet        a buffer upstream of x = 0 where particles move at V1 with depth y1 (engine/engine.cpp),
//                filled at the start with the supercritical stream up to `jump_start`
//   outlet       a buffer at the downstream end moving at q / y_t; the basin downstream of `jump_start`
//                starts at the tailwater depth y_t
// Solid bodies are closed shapes with the fluid outside (dynamic walls: layers inside; Monaghan-Kos:
// one chain on the outline, the bed side left out so that it does not double the bed's chain).
#pragma once
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "froude/case/case.hpp"
#include "froude/engine/geometry/body_motion.hpp"

namespace froude::geometry {

struct FlumeLayout {
  std::vector<WallBlock> walls;
  std::vector<FluidBlock> fluid;
  // Open boundaries (zero-length when absent).
  bool inlet = false, outlet = false;
  double in_x_lo = 0.0, in_x_hi = 0.0, in_depth = 0.0, in_velocity = 0.0;
  double in_step_x = 0.0;              // m, the start's step from y1 to the tailwater (flume.jump_start or its default)
  double in_ramp_time = 0.0;           // s, flume.inlet.ramp_time: the inflow starts at in_start_velocity
  double in_start_velocity = 0.0;      // m/s, V_a (= in_velocity without a ramp)
  double out_x_start = 0.0, out_x_end = 0.0, out_depth = 0.0, out_velocity = 0.0;
  double q = 0.0;                      // m^2/s, discharge per unit width of the inlet (0 = not prescribed)
  double x_min = 0.0, x_max = 0.0;     // extent of the flume's walls and fluid
  double z_min = 0.0, z_max = 0.0;
  double basin_x0 = 0.0, basin_x1 = 0.0;  // range for the jump analysis (between buffers / gate and end)
  double gate_x = 0.0;                 // downstream face of the gate (0 without one)
  // Porous array as built.
  int cylinders = 0, cylinder_rows = 0;
  double porosity_target = 1.0, porosity_geometric = 1.0, porosity_particles = 1.0;
  double cylinder_pitch_x = 0.0, cylinder_pitch_z = 0.0, cylinder_min_gap = 0.0;
  double expected_speed = 0.0;         // m/s, largest speed the flow is expected to reach (for c0)
  std::vector<BodyMotion> motions;     // moving bodies
  // A moving tailgate slides in a slot of the bed: channel wall particles with x inside these ranges
  // are removed after building (the gate's own particles fill the slot).
  std::vector<std::array<double, 2>> bed_slots;
  double gate_opening0 = 0.0;          // the sluice gate's opening as built (t = 0)
  double tailgate_height0 = 0.0;       // the tailgate's height as built
};

// Bed elevation of the flume at x.
inline double bed_z(const Flume& f, double x) { return -f.bed_slope * x; }

// Expand the flume. `h` is the smoothing length, `g` = |gravity| (the inlet's F1 for the default
// tailwater); errors are CaseErrors under "flume.".
FlumeLayout expand_flume(const Flume& flume, WallKind walls, double dx, double h, double g);

}  // namespace froude::geometry
