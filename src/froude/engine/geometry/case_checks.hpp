// Checks of a case's geometry before its particles are built (by `froude check` and before a run),
// for what would otherwise lose or add fluid without a word. Errors (CaseError with the key path):
//   - a wall, or a flume's extent, outside the domain (fluid along it would leave and be removed);
//   - fluid blocks that overlap (coincident or interleaved particles: extra mass);
//   - a [[wall]] that runs through a [[fluid]] block (fluid on its dry side starts outside its container);
//   - pressure and depth probes outside the domain; jump gauges, velocity stations, discharge and
//     y1/y2 sections and the analysis range outside the flume.
// Named warnings ("key: text"), printed by check and run and listed in summary.json:
//   - a fluid block outside every container when the case has containers (boxes or polygons with
//     the fluid inside, open-top tanks): it starts in the open;
//   - a sluice gate whose opening is at or above the reservoir's depth (it holds nothing back).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "froude/case/case.hpp"
#include "froude/flume/flume.hpp"

namespace froude::geometry {

// `spec` with its flume expanded (its first `user_fluid` fluid blocks and `user_walls` walls are the
// case file's); `flume` is the expanded layout when there is one. Throws CaseError; appends warnings.
void check_case_geometry(const CaseSpec& spec, std::size_t user_fluid, std::size_t user_walls,
                         const FlumeLayout* flume, std::vector<std::string>& warnings);

}  // namespace froude::geometry
