// Checks of a case's geometry before its particles are built (by `froude check` and before a run),
// for what would otherwise lose or add fluid without a word. Errors (CaseError with the key path):
//   - a wall outside the domain (fluid along it would leave and be removed);
//   - fluid blocks that overlap (coincident or interleaved particles: extra mass);
//   - a [[wall]] that runs through a [[fluid]] block (fluid on its dry side starts outside its container);
//   - pressure and depth probes outside the domain.
// Named warnings ("key: text"), printed by check and run and listed in summary.json:
//   - a fluid block outside every container when the case has containers (boxes or polygons with
//     the fluid inside, open-top tanks): it starts in the open.
// A layer above adds its own checks of the shapes it adds (Scene::check; a flume's:
// flume/flume_checks.hpp).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "froude/case/case.hpp"

namespace froude::geometry {

// `spec` as built (a scene's shapes appended: its first `user_fluid` fluid blocks and `user_walls`
// walls are the case file's; errors in the scene's name `scene_key`, Scene::key). Throws CaseError;
// appends warnings.
void check_case_geometry(const CaseSpec& spec, std::size_t user_fluid, std::size_t user_walls,
                         std::vector<std::string>& warnings, const std::string& scene_key = "scene");

}  // namespace froude::geometry
