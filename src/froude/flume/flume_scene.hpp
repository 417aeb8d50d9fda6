// A [flume] case handed to the engine: the flume expanded (flume/flume.hpp) into the plain Scene the
// engine builds (engine/scene.hpp: walls with body names, fluid blocks, the domain, the inlet/outlet
// buffers, the moving bodies and the tailgate's bed slot, the flume's own geometry checks), and the
// lines it adds to resolved.toml's [derived] table.
#pragma once
#include <optional>
#include <string>

#include "froude/case/case.hpp"
#include "froude/engine/scene.hpp"
#include "froude/engine/simulation.hpp"
#include "froude/flume/flume.hpp"

namespace froude {

struct FlumeScene {
  std::optional<geometry::FlumeLayout> layout;  // none without a [flume]
  Scene scene;                                  // empty without a [flume]
};

// Expands spec.flume with the case's h = h_over_dx dx and g = |gravity|; errors are CaseErrors under
// "flume.". Without a [flume]: an empty FlumeScene.
FlumeScene flume_scene(const CaseSpec& spec);

// The case's Simulation, its [flume] (if any) expanded: what `froude check`, the study's plan and
// `froude analyse` build.
Simulation flume_simulation(const CaseSpec& spec);

// resolved.toml's [derived] lines of a flume (the tailwater built, the inlet's F1); "" without one.
std::string flume_derived_toml(const CaseSpec& spec, const FlumeScene& flume);

}  // namespace froude
