// Vertical rigid-body motion of a named wall body (a sluice gate on a schedule, an adjusted
// tailgate): its offset from the position it was built at, prescribed at times (linear between,
// held outside), or set during the run by a controller within [offset_min, offset_max].
#pragma once
#include <string>
#include <vector>

namespace froude::geometry {

struct BodyMotion {
  std::string body;
  std::vector<double> times, offsets;  // prescribed; empty when controlled
  bool controlled = false;
  double offset_min = 0.0, offset_max = 0.0;
  // The prescribed offset at time t.
  double offset_at(double t) const {
    if (times.empty()) return 0.0;
    if (t <= times.front()) return offsets.front();
    for (std::size_t k = 1; k < times.size(); ++k)
      if (t <= times[k]) {
        const double w = (t - times[k - 1]) / (times[k] - times[k - 1]);
        return offsets[k - 1] + w * (offsets[k] - offsets[k - 1]);
      }
    return offsets.back();
  }
};

}  // namespace froude::geometry
