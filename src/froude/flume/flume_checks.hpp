// Checks of a flume case's geometry once its [flume] is expanded, after the engine's own
// (engine/geometry/case_checks.hpp). Errors (CaseError with the key path):
//   - the flume's extent outside a given domain (fluid along it would leave and be removed);
//   - jump gauges, velocity stations, discharge and y1/y2 sections and the analysis range outside
//     the flume.
// Named warnings ("key: text"):
//   - a sluice gate whose opening is at or above the reservoir's depth (it holds nothing back).
#pragma once
#include <string>
#include <vector>

#include "froude/case/case.hpp"
#include "froude/flume/flume.hpp"

namespace froude::geometry {

// `spec` as built (the flume's shapes appended, the domain set), `flume` its expanded layout.
void check_flume_geometry(const CaseSpec& spec, const FlumeLayout& flume, std::vector<std::string>& warnings);

}  // namespace froude::geometry
