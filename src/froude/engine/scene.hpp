// What a layer above the engine adds to a case before the particles are built (the flume layer's
// expanded [flume], flume/flume_scene.hpp): plain geometry and boundary data, nothing of what it
// stands for. The engine builds the case's own shapes and these alike.
//   walls, fluid    shapes appended after the case's own (wall bodies named: WallSet::body)
//   domain          the domain box when the case leaves [domain] out (CaseSpec::domain_auto)
//   expected_speed  the largest speed the flow is expected to reach: without physics.h_swl the
//                   reference depth grows to V^2 / g, so that c0 = coef sqrt(g h_swl) >= coef V
//   bed_slots       x ranges cut out of the wall body `slot_body` after building (a gate slides there)
//   motions         vertical rigid-body motions of named bodies (scheduled or controlled)
//   open            the inlet/outlet buffers (SphParams::open)
//   check           the layer's own geometry checks (after the engine's: named errors, warnings)
#pragma once
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "froude/case/case.hpp"
#include "froude/engine/geometry/body_motion.hpp"
#include "froude/engine/sph_system.hpp"

namespace froude {

struct Scene {
  std::vector<WallBlock> walls;
  std::vector<FluidBlock> fluid;
  std::optional<std::array<Point2, 2>> domain;  // {min, max}, used when the case's domain is automatic
  double expected_speed = 0.0;                  // m/s (0: none)
  std::vector<std::array<double, 2>> bed_slots;
  std::string slot_body = "channel";
  std::vector<geometry::BodyMotion> motions;
  OpenBoundaryParams open;
  // Key paths that name the inlet and outlet buffers in warnings ("flume.inlet").
  std::string inlet_key = "inlet", outlet_key = "outlet";
  // How the particle estimate names the scene's shapes ("the flume": "the flume's water", "the flume's
  // channel"); and the key an over-budget case should change when the layer finds one of its lengths
  // out of proportion (size_key, with size_detail: "value 1e+05 m (1e+05 wall heights)"); empty:
  // numerics.dx.
  std::string label = "the scene";
  std::string key = "scene";  // the case key its shapes come from, for errors ("flume")
  std::string size_key, size_detail;
  // Called with the case as built (the scene's shapes appended, the domain set) after the engine's
  // own geometry checks; throws CaseError, appends named warnings ("key: text").
  std::function<void(const CaseSpec&, std::vector<std::string>&)> check;
  bool empty() const { return walls.empty() && fluid.empty() && !domain && motions.empty() && !open.inlet && !open.outlet; }
};

}  // namespace froude
