#include "froude/flume/flume_checks.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>

#include "froude/core/error.hpp"
#include "froude/flume/jump.hpp"

namespace froude::geometry {

namespace {

// The flume's extent inside a given domain along its non-periodic axes (by more than a rounding
// tolerance, 1e-9 of the domain's extent).
void check_extent(const CaseSpec& s, const FlumeLayout& L) {
  if (s.domain_auto) return;
  const std::array<bool, 2> per = {s.periodic == Periodicity::x || s.periodic == Periodicity::xz,
                                   s.periodic == Periodicity::z || s.periodic == Periodicity::xz};
  auto outside = [&](const Point2& p) {
    for (std::size_t d = 0; d < 2; ++d) {
      const double tol = 1e-9 * (s.domain_max[d] - s.domain_min[d]);
      if (!per[d] && (p[d] < s.domain_min[d] - tol || p[d] > s.domain_max[d] + tol)) return true;
    }
    return false;
  };
  const Point2 lo{L.x_min, L.z_min}, hi{L.x_max, L.z_max};
  if (outside(lo) || outside(hi))
    throw CaseError(outside(lo) ? "domain.min" : "domain.max",
                    fmt::format("the flume's extent [{:.6g}, {:.6g}] x [{:.6g}, {:.6g}] m is not inside the domain "
                                "[{:.6g}, {:.6g}] x [{:.6g}, {:.6g}]; enlarge the domain, or leave [domain] out (the "
                                "flume's extent)",
                                lo[0], hi[0], lo[1], hi[1], s.domain_min[0], s.domain_max[0], s.domain_min[1],
                                s.domain_max[1]));
}

void check_jump_positions(const CaseSpec& s, const FlumeLayout& L) {
  if (!s.jump) return;
  const JumpDiagnosticsSpec& j = *s.jump;
  auto check_x = [&](const std::string& key, double x) {
    if (!(x >= L.x_min && x <= L.x_max))
      throw CaseError(key, fmt::format("x = {:.6g} m is outside the flume [{:.6g}, {:.6g}] m", x, L.x_min, L.x_max));
  };
  auto check_list = [&](const char* key, const std::vector<double>& xs) {
    for (std::size_t i = 0; i < xs.size(); ++i) check_x(fmt::format("{}[{}]", key, i), xs[i]);
  };
  check_list("jump.gauges", j.gauges);
  check_list("jump.velocity_stations", j.velocity_stations);
  check_list("jump.discharge_sections", j.discharge_sections);
  auto check_pair = [&](const char* key, const std::optional<Point2>& r) {
    if (!r) return;
    check_x(fmt::format("{}[0]", key), (*r)[0]);
    check_x(fmt::format("{}[1]", key), (*r)[1]);
  };
  check_pair("jump.x_range", j.x_range);
  check_pair("jump.y1_section", j.y1_section);
  check_pair("jump.y2_section", j.y2_section);
}

void warn_flume(const Flume& f, std::vector<std::string>& warnings) {
  if (f.reservoir && f.sluice_gate) {
    const auto& g = *f.sluice_gate;
    const double opening = g.openings.empty() ? g.opening : g.openings.front();
    if (opening >= f.reservoir->depth)
      warnings.push_back(fmt::format("{}: the gate's opening {:.6g} m is at or above the reservoir's depth "
                                     "flume.reservoir.depth = {:.6g} m: it holds nothing back (the start is a dam break)",
                                     g.openings.empty() ? "flume.sluice_gate.opening" : "flume.sluice_gate.openings[0]",
                                     opening, f.reservoir->depth));
  }
}

// An inlet flume's basin past the toe (its target, else the initial step): shorter than about 9 of
// Belanger's conjugate depths, the outlet's drain sits in the jump's reach and biases it. Measured on
// cases/free_jump_inlet.toml (studies/basin_length.toml, docs/validation.md, the shortest basin):
// y2/y1 against Belanger's -0.04 % at 10 y2 past the toe, -2.6 % at 7.8 y2, -5.1 % at 6 y2, -13.8 %
// at 4.5 y2.
constexpr double kShortestBasinY2 = 9.0;
void warn_short_basin(const Flume& f, const FlumeLayout& L, double g, std::vector<std::string>& warnings) {
  if (!L.inlet || !L.outlet || !(L.in_depth > 0.0) || !(g > 0.0)) return;
  const char* key = f.jump_start ? "flume.jump_start" : "flume.jump_start's default, 0.3 flume.length";
  double toe = L.in_step_x;
  if (f.outlet && f.outlet->hold_toe_at) toe = *f.outlet->hold_toe_at, key = "flume.outlet.hold_toe_at";
  if (f.inlet && f.inlet->hold_toe_at) toe = *f.inlet->hold_toe_at, key = "flume.inlet.hold_toe_at";
  const double F1 = std::abs(L.in_velocity) / std::sqrt(g * L.in_depth);
  const double y2 = L.in_depth * diagnostics::belanger_ratio(F1);
  const double past = f.length - toe;
  if (!(y2 > 0.0) || past >= kShortestBasinY2 * y2) return;
  warnings.push_back(fmt::format(
      "flume.length = {:.6g} m leaves {:.3g} m = {:.2g} y2 from the toe's target ({} = {:.6g} m) to the outlet "
      "(Belanger's y2 = {:.3g} m at the inlet's F1 = {:.3g}). A free jump is about 6 y2 long; an outlet this close "
      "takes part of its momentum, so y2/y1 reads low and E_L/E1 high (measured: -5 % and +3 points at 6 y2, -14 % "
      "and +7 points at 4.5 y2; docs/validation.md, the shortest basin). For a free jump's numbers set flume.length "
      ">= {:.3g} m ({:.0f} y2) and move jump.gauges, velocity_stations and discharge_sections with it; with an "
      "obstacle or array the length it needs has not been measured",
      f.length, past, past / y2, key, toe, y2, F1, toe + kShortestBasinY2 * y2, kShortestBasinY2));
}

// An inlet's stream fewer than 5 particle spacings deep: there the jump's stance changes with round-off.
// Measured on cases/free_jump_inlet.toml (docs/validation.md, the free jump with the volume
// correction): at y1/dx = 3 y2/y1 lay -2.6 % to -10.7 % from Belanger over 12 runs that differ in
// small details (cfl 0.19 or 0.2, the start's step, double or mixed precision), and 2 never became
// steady (the toe stuck on a bed-density bump); at y1/dx = 5 (6 runs without the correction) -1.3 % to
// -2.7 %.
constexpr double kShallowestInflowDx = 5.0;
void warn_shallow_inflow(const CaseSpec& spec, const FlumeLayout& L, std::vector<std::string>& warnings) {
  if (!L.inlet || !(spec.dx > 0.0) || L.in_depth >= kShallowestInflowDx * spec.dx * (1.0 - 1e-9)) return;
  warnings.push_back(fmt::format(
      "flume.inlet.depth = {:.6g} m is {:.2g} particle spacings deep (numerics.dx = {:.6g} m): below {:.0f} the "
      "stream's toe can stick on the bed's particles and the jump's numbers change with round-off (measured with the "
      "volume correction at 3: y2/y1 -2.6 % to -10.7 % from Belanger over 12 runs, 2 never steady; without it at 5: "
      "-1.3 % to -2.7 % over 6; docs/validation.md). "
      "For a jump's numbers set numerics.dx <= {:.6g} m",
      L.in_depth, L.in_depth / spec.dx, spec.dx, kShallowestInflowDx, L.in_depth / kShallowestInflowDx));
}

}  // namespace

void check_flume_geometry(const CaseSpec& spec, const FlumeLayout& flume, std::vector<std::string>& warnings) {
  check_extent(spec, flume);
  check_jump_positions(spec, flume);
  if (spec.flume) {
    warn_flume(*spec.flume, warnings);
    warn_short_basin(*spec.flume, flume, std::hypot(spec.gravity[0], spec.gravity[1]), warnings);
    warn_shallow_inflow(spec, flume, warnings);
  }
}

}  // namespace froude::geometry
