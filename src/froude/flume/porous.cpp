#include "froude/flume/porous.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "froude/core/error.hpp"

namespace froude::geometry {
namespace {

constexpr double kRelEps = 1e-9;  // rounding slack in the gap and tolerance comparisons

// One candidate layout: `rows` rows, n per even row, its count, porosity and smallest clearance.
struct Layout {
  int rows = 0, n = 0, count = 0;
  double s_l = 0.0, s_t = 0.0, porosity = 1.0, min_gap = 0.0;
  double z_first = 0.0;  // the first cylinder of an even row, above the bed
};

Layout evaluate(const CylinderArraySpec& s, int rows, int n) {
  Layout c{rows, n, (rows + 1) / 2 * n + rows / 2 * (n - 1), s.length / rows, s.height / n, 1.0, 0.0, 0.0};
  const double d = s.diameter, r = 0.5 * d;
  c.porosity = 1.0 - c.count * std::numbers::pi * d * d / (4.0 * s.length * s.height);
  double edge = 0.5 * c.s_t - r;  // even rows to bed and top
  double ends = 0.5 * c.s_l - r;  // first and last rows to the region's ends
  c.z_first = 0.5 * c.s_t;
  if (s.layout == PorousLayout::even_gaps) {
    const double gap = (s.height - n * d) / (n + 1);
    c.s_t = d + gap;
    c.z_first = gap + r;
    edge = gap;
    // The region's ends are not walls: the end rows need only lie inside it (no clearance to resolve).
    if (ends >= 0.0) ends = std::numeric_limits<double>::infinity();
  }
  double g = std::min(ends, edge);
  if (n >= 2) g = std::min(g, c.s_t - d);                  // neighbours in a row
  if (n >= 2 && rows >= 2) g = std::min(g, std::hypot(c.s_l, 0.5 * c.s_t) - d);  // adjacent rows
  if (rows >= 3) g = std::min(g, 2.0 * c.s_l - d);          // rows two apart (same z)
  c.min_gap = g;
  return c;
}

// Every non-overlapping staggered layout (smallest clearance > 0) with the given rows (or
// 2..kMaxAutoRows). A staggered array has at least two rows and two cylinders in an even row (one less
// in an odd row): with one, the odd rows are empty and the "array" is a single line of cylinders.
std::vector<Layout> candidates(const CylinderArraySpec& s) {
  std::vector<Layout> out;
  const int r_lo = s.rows > 0 ? s.rows : 2, r_hi = s.rows > 0 ? s.rows : kMaxAutoRows;
  const int n_hi = static_cast<int>(std::floor(s.height / s.diameter)) + 1;
  for (int rows = std::max(r_lo, 2); rows <= r_hi; ++rows)
    for (int n = 2; n <= n_hi; ++n)
      if (Layout c = evaluate(s, rows, n); c.min_gap > 0.0) out.push_back(c);
  return out;
}

// a better than b for the target: closer porosity, then the seed's 6 rows, then the larger gap.
bool better(const Layout& a, const Layout& b, double target) {
  const double ea = std::abs(a.porosity - target), eb = std::abs(b.porosity - target);
  if (std::abs(ea - eb) > 1e-12) return ea < eb;
  if ((a.rows == kSeedCylinderRows) != (b.rows == kSeedCylinderRows)) return a.rows == kSeedCylinderRows;
  return a.min_gap > b.min_gap;
}

std::optional<Layout> best_of(const std::vector<Layout>& cs, double target, auto&& keep) {
  std::optional<Layout> best;
  for (const Layout& c : cs)
    if (keep(c) && (!best || better(c, *best, target))) best = c;
  return best;
}

// v rounded down to 3 significant digits, so that "dx <= v" is safe as printed.
double round_down3(double v) {
  const double scale = std::pow(10.0, 2 - std::floor(std::log10(v)));
  return std::floor(v * scale) / scale;
}

std::string layout_str(const Layout& c) {
  return fmt::format("{} rows of {}/{} cylinders (even/odd rows, N = {}), porosity {:.4g}, smallest gap {:.3g} m", c.rows, c.n, c.n - 1,
                     c.count, c.porosity, c.min_gap);
}

}  // namespace

CylinderArray design_cylinder_array(const CylinderArraySpec& s, double dx, const std::string& key_prefix) {
  const auto key = [&](const char* name) { return key_prefix.empty() ? std::string(name) : key_prefix + "." + name; };
  const auto positive = [&](const char* name, double v) {
    if (!(std::isfinite(v) && v > 0.0)) throw CaseError(key(name), fmt::format("{} must be > 0 (got {})", name, v));
  };
  positive("length", s.length);
  positive("height", s.height);
  positive("diameter", s.diameter);
  if (!(std::isfinite(dx) && dx > 0.0))
    throw CaseError("numerics.dx", fmt::format("the particle spacing must be > 0 (got {})", dx));
  if (s.diameter >= std::min(s.length, s.height))
    throw CaseError(key("diameter"), fmt::format("diameter {:.4g} m does not fit in the {:.4g} m x {:.4g} m region",
                                                 s.diameter, s.length, s.height));
  if (s.rows < 0 || s.rows == 1)
    throw CaseError(key("rows"),
                    fmt::format("rows must be 0 (choose) or >= 2 (a staggered array has at least two rows); got {}", s.rows));
  if (!(s.porosity > 0.0 && s.porosity <= 1.0))
    throw CaseError(key("porosity"), fmt::format("porosity {} must be in (0, 1] for a cylinder array (the flume builds "
                                                 "porosity 0 as a solid block of the array's outline)",
                                                 s.porosity));
  if (!(s.porosity_tolerance >= 0.0 && s.porosity_tolerance < 1.0))
    throw CaseError(key("porosity_tolerance"),
                    fmt::format("porosity_tolerance must be in [0, 1); got {}", s.porosity_tolerance));

  CylinderArray a;
  a.diameter = s.diameter;
  a.porosity_target = s.porosity;
  a.required_gap = kMinGapInDx * dx;
  if (s.porosity == 1.0) {  // no obstacle
    a.min_gap = std::numeric_limits<double>::infinity();
    return a;
  }

  const std::vector<Layout> all = candidates(s);
  const double target = s.porosity, tol = s.porosity_tolerance + kRelEps;
  const auto resolved = [&](const Layout& c) { return c.min_gap >= a.required_gap * (1.0 - kRelEps); };
  const auto reaches = [&](const Layout& c) { return std::abs(c.porosity - target) <= tol; };
  const std::optional<Layout> best = best_of(all, target, resolved);

  if (!best || !reaches(*best)) {
    const std::string rows_str =
        s.rows > 0 ? fmt::format("{} rows", s.rows) : fmt::format("2 to {} rows", kMaxAutoRows);
    std::string msg = fmt::format(
        "porosity {:.4g} (+/- {:.3g}) cannot be reached by a staggered array ({} of at least 2 cylinders, one less "
        "in odd rows) of D = {:.4g} m cylinders in a {:.4g} m x {:.4g} m region: ",
        target, s.porosity_tolerance, rows_str, s.diameter, s.length, s.height);
    double lo = 1.0, hi = 0.0;
    for (const Layout& c : all)
      if (resolved(c)) lo = std::min(lo, c.porosity), hi = std::max(hi, c.porosity);
    if (best)
      msg += fmt::format("achievable range with gaps >= 3 dx ({:.3g} m) is [{:.3f}, {:.3f}], closest {}", a.required_gap,
                         lo, hi, layout_str(*best));
    else
      msg += fmt::format("no layout has all gaps >= 3 dx ({:.3g} m)", a.required_gap);
    // The layout reaching the target that is resolved at the largest dx.
    std::optional<Layout> fix;
    for (const Layout& c : all)
      if (reaches(c) && (!fix || c.min_gap > fix->min_gap)) fix = c;
    if (fix)
      msg += fmt::format("; {} would reach it with gaps resolved at dx <= {:.3g} m (gap / 3)", layout_str(*fix),
                         round_down3(fix->min_gap / kMinGapInDx));
    else if (const auto closest = best_of(all, target, [](const Layout&) { return true; }))
      msg += fmt::format("; no such layout reaches it at any dx (closest {}): use {}a smaller diameter or a "
                         "different porosity",
                         layout_str(*closest), s.rows > 0 ? "more rows (rows = 0 searches them), " : "");
    throw CaseError(key("porosity"), msg);
  }

  const Layout& c = *best;
  a.rows = c.rows;
  a.per_row = c.n;
  a.pitch_longitudinal = c.s_l;
  a.pitch_transverse = c.s_t;
  a.porosity_achieved = c.porosity;
  a.min_gap = c.min_gap;
  a.centres.reserve(static_cast<std::size_t>(c.count));
  for (int i = 0; i < c.rows; ++i) {
    const double x = s.x0 + (i + 0.5) * c.s_l;
    if (i % 2 == 0)
      for (int k = 0; k < c.n; ++k) a.centres.push_back(Vec2{{x, s.z_bed + c.z_first + k * c.s_t}});
    else
      for (int k = 1; k < c.n; ++k) a.centres.push_back(Vec2{{x, s.z_bed + c.z_first + (k - 0.5) * c.s_t}});
  }
  return a;
}

std::string describe(const CylinderArray& a) {
  if (a.centres.empty()) return fmt::format("no cylinders (porosity {:.4g})", a.porosity_achieved);
  return fmt::format(
      "{} staggered rows of {}/{} cylinders (N = {}, D = {:.4g} m), S_L x S_T = {:.4g} x {:.4g} m ({:.3g} D x "
      "{:.3g} D), porosity {:.4f} (target {:.4g}), smallest gap {:.3g} m (>= {:.3g} m)",
      a.rows, a.per_row, a.per_row - 1, a.centres.size(), a.diameter, a.pitch_longitudinal, a.pitch_transverse,
      a.pitch_longitudinal / a.diameter, a.pitch_transverse / a.diameter, a.porosity_achieved, a.porosity_target,
      a.min_gap, a.required_gap);
}

Polyline circle_polygon(const Vec2& centre, double radius, double spacing) {
  if (!(radius > 0.0 && spacing > 0.0))
    throw Error(fmt::format("circle_polygon: radius ({}) and spacing ({}) must be > 0", radius, spacing));
  const int m = std::max(8, static_cast<int>(std::lround(2.0 * std::numbers::pi * radius / spacing)));
  Polyline p{{}, true};
  p.pts.reserve(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k) {
    const double t = 2.0 * std::numbers::pi * k / m;
    p.pts.push_back(centre + radius * Vec2{{std::cos(t), std::sin(t)}});
  }
  return p;
}

std::vector<Polyline> cylinder_polygons(const CylinderArray& a, double spacing) {
  std::vector<Polyline> out;
  out.reserve(a.centres.size());
  for (const Vec2& c : a.centres) out.push_back(circle_polygon(c, 0.5 * a.diameter, spacing));
  return out;
}

double lattice_porosity(const CylinderArray& a, double x0, double length, double z_bed, double height, double dx) {
  if (!(dx > 0.0)) throw Error(fmt::format("lattice_porosity: dx must be > 0 (got {})", dx));
  const long nx = std::lround(length / dx), nz = std::lround(height / dx);
  if (nx <= 0 || nz <= 0) return 1.0;
  // Solid weight of each lattice point: 0 outside, 1 on a circle (half solid), 2 inside.
  std::vector<unsigned char> solid(static_cast<std::size_t>(nx * nz), 0);
  const double r = 0.5 * a.diameter, r2 = r * r;
  for (const Vec2& c : a.centres) {
    const long i_lo = std::max(0L, static_cast<long>(std::floor((c[0] - r - x0) / dx - 0.5)));
    const long i_hi = std::min(nx - 1, static_cast<long>(std::ceil((c[0] + r - x0) / dx - 0.5)));
    const long j_lo = std::max(0L, static_cast<long>(std::floor((c[1] - r - z_bed) / dx - 0.5)));
    const long j_hi = std::min(nz - 1, static_cast<long>(std::ceil((c[1] + r - z_bed) / dx - 0.5)));
    for (long i = i_lo; i <= i_hi; ++i)
      for (long j = j_lo; j <= j_hi; ++j) {
        const double ddx = x0 + (static_cast<double>(i) + 0.5) * dx - c[0];
        const double ddz = z_bed + (static_cast<double>(j) + 0.5) * dx - c[1];
        const double e = ddx * ddx + ddz * ddz - r2;
        const unsigned char w = std::abs(e) <= kRelEps * r2 ? 1 : (e < 0.0 ? 2 : 0);
        unsigned char& s = solid[static_cast<std::size_t>(i * nz + j)];
        s = std::max(s, w);
      }
  }
  double solid_sum = 0.0;
  for (unsigned char s : solid) solid_sum += 0.5 * s;
  return 1.0 - solid_sum / static_cast<double>(nx * nz);
}

}  // namespace froude::geometry
