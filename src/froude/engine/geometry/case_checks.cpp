#include "froude/engine/geometry/case_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "froude/core/error.hpp"
#include "froude/engine/geometry/polyline.hpp"

namespace froude::geometry {

namespace {

Vec2 P(const Point2& p) { return Vec2{{p[0], p[1]}}; }

std::string fmt_xz(const Vec2& p) { return fmt::format("({:.6g}, {:.6g})", p[0], p[1]); }

// The block's outline as a polygon (a box counter-clockwise from its lower-left corner).
std::vector<Vec2> block_outline(const FluidBlock& b) {
  if (b.shape == ShapeKind::box) return {P(b.min), Vec2{{b.max[0], b.min[1]}}, P(b.max), Vec2{{b.min[0], b.max[1]}}};
  std::vector<Vec2> out;
  for (const auto& v : b.vertices) out.push_back(P(v));
  return out;
}

struct Box {
  Vec2 lo{{1e300, 1e300}}, hi{{-1e300, -1e300}};
  void add(const Vec2& p) {
    for (int d = 0; d < 2; ++d) lo[d] = std::min(lo[d], p[d]), hi[d] = std::max(hi[d], p[d]);
  }
  bool contains(const Vec2& p) const { return p[0] >= lo[0] && p[0] <= hi[0] && p[1] >= lo[1] && p[1] <= hi[1]; }
};

Box box_of(const std::vector<Vec2>& pts) {
  Box b;
  for (const auto& p : pts) b.add(p);
  return b;
}

// A wall's line: the points as written (a box as its corners; an open-top box without the top side).
Polyline wall_polyline(const WallBlock& w) {
  Polyline l;
  if (w.shape == ShapeKind::box) {
    if (w.open_top) {
      l.pts = {Vec2{{w.min[0], w.max[1]}}, P(w.min), Vec2{{w.max[0], w.min[1]}}, P(w.max)};
    } else {
      l.pts = {P(w.min), Vec2{{w.max[0], w.min[1]}}, P(w.max), Vec2{{w.min[0], w.max[1]}}};
      l.closed = true;
    }
  } else {
    for (const auto& p : w.points) l.pts.push_back(P(p));
    l.closed = w.shape == ShapeKind::polygon;
  }
  return l;
}

// The key of the wall's k-th point in the case file (wall[i].min / .max for a box).
std::string wall_point_key(const WallBlock& w, std::size_t i, const Vec2& p) {
  if (w.shape != ShapeKind::box) {
    for (std::size_t k = 0; k < w.points.size(); ++k)
      if (w.points[k][0] == p[0] && w.points[k][1] == p[1]) return fmt::format("wall[{}].points[{}]", i, k);
    return fmt::format("wall[{}].points", i);
  }
  return fmt::format("wall[{}].{}", i, p[0] == w.min[0] && p[1] == w.min[1] ? "min" : "max");
}

// Walls (their lines, the surface the fluid sees) must lie inside the domain along its non-periodic axes.
void check_inside_domain(const CaseSpec& s, std::size_t user_walls) {
  const std::array<bool, 2> per = {s.periodic == Periodicity::x || s.periodic == Periodicity::xz,
                                   s.periodic == Periodicity::z || s.periodic == Periodicity::xz};
  const std::string dom = fmt::format("[{:.6g}, {:.6g}] x [{:.6g}, {:.6g}]", s.domain_min[0], s.domain_max[0],
                                      s.domain_min[1], s.domain_max[1]);
  // Outside by more than a rounding tolerance (1e-9 of the domain's extent).
  auto outside = [&](const Vec2& p) {
    for (int d = 0; d < 2; ++d) {
      const double tol = 1e-9 * (s.domain_max[d] - s.domain_min[d]);
      if (!per[static_cast<std::size_t>(d)] && (p[d] < s.domain_min[d] - tol || p[d] > s.domain_max[d] + tol)) return true;
    }
    return false;
  };
  for (std::size_t i = 0; i < user_walls; ++i) {
    const WallBlock& w = s.walls_geom[i];
    for (const Vec2& p : wall_polyline(w).pts)
      if (outside(p))
        throw CaseError(wall_point_key(w, i, p),
                        fmt::format("the wall reaches {}, outside the domain {}: fluid along it would leave the domain "
                                    "and be removed; enlarge domain.min / domain.max or shorten the wall",
                                    fmt_xz(p), dom));
  }
}

std::string fluid_key(std::size_t i, std::size_t user_fluid, const std::string& scene_key) {
  return i < user_fluid ? fmt::format("fluid[{}]", i) : scene_key;
}

// Lattice points of block j (the builder's: (i + o) dx from the block's lower-left corner) that lie
// inside block i, more than dx/4 from its outline: particles that would coincide or interleave.
void check_overlaps(const CaseSpec& s, std::size_t user_fluid, const std::string& scene_key) {
  const double dx = s.dx;
  std::vector<std::vector<Vec2>> outlines;
  std::vector<Box> boxes;
  for (const auto& b : s.fluid) {
    outlines.push_back(block_outline(b));
    boxes.push_back(box_of(outlines.back()));
  }
  for (std::size_t j = 1; j < s.fluid.size(); ++j) {
    const FluidBlock& b = s.fluid[j];
    const Box& bj = boxes[j];
    const int nx = static_cast<int>(std::lround((bj.hi[0] - bj.lo[0]) / dx));
    const int nz = static_cast<int>(std::lround((bj.hi[1] - bj.lo[1]) / dx));
    const bool bcc = b.lattice == Lattice::staggered;
    for (std::size_t i = 0; i < j; ++i) {
      const Box& bi = boxes[i];
      if (bi.hi[0] <= bj.lo[0] || bj.hi[0] <= bi.lo[0] || bi.hi[1] <= bj.lo[1] || bj.hi[1] <= bi.lo[1]) continue;
      const Polyline edge{outlines[i], true};
      std::size_t count = 0;
      Vec2 first{};
      for (int iz = 0; iz < nz; ++iz)
        for (int ix = 0; ix < nx; ++ix)
          for (int k = 0; k < (bcc ? 2 : 1); ++k) {
            const double o = bcc ? (k == 0 ? 0.25 : 0.75) : 0.5;
            const Vec2 p{{bj.lo[0] + (ix + o) * dx, bj.lo[1] + (iz + o) * dx}};
            if (!bi.contains(p)) continue;
            if (b.shape == ShapeKind::polygon && !point_in_polygon(outlines[j], p)) continue;
            if (!point_in_polygon(outlines[i], p) || distance_to(edge, p) <= 0.25 * dx) continue;
            if (count++ == 0) first = p;
          }
      if (count > 0)
        throw CaseError(fluid_key(j, user_fluid, scene_key),
                        fmt::format("overlaps {}: {} of its particles would start inside it (the first at {}), "
                                    "coincident with or between that block's particles, adding their mass twice; "
                                    "make the blocks adjoin without overlapping",
                                    fluid_key(i, user_fluid, scene_key), count, fmt_xz(first)));
    }
  }
}

// A one-sided [[wall]] (not fluid_side "both", not a solid with the fluid outside) must not run
// through a [[fluid]] block: its points more than dx/2 inside a block mean fluid on the wall's dry
// side. Sampled along each segment every dx/2.
void check_walls_through_fluid(const CaseSpec& s, std::size_t user_fluid, std::size_t user_walls) {
  const double dx = s.dx;
  for (std::size_t wi = 0; wi < user_walls; ++wi) {
    const WallBlock& w = s.walls_geom[wi];
    const Polyline line = wall_polyline(w);
    if (w.fluid_side == FluidSide::both || (line.closed && w.fluid_side == FluidSide::outside)) continue;
    const std::size_t n = line.pts.size(), nseg = line.closed ? n : n - 1;
    for (std::size_t fi = 0; fi < user_fluid; ++fi) {
      const std::vector<Vec2> poly = block_outline(s.fluid[fi]);
      const Box box = box_of(poly);
      const Polyline edge{poly, true};
      for (std::size_t k = 0; k < nseg; ++k) {
        const Vec2 a = line.pts[k], b = line.pts[(k + 1) % n];
        const int m = std::max(1, static_cast<int>(std::ceil(norm(b - a) / (0.5 * dx))));
        for (int q = 0; q <= m; ++q) {
          const Vec2 p = a + (static_cast<double>(q) / m) * (b - a);
          if (!box.contains(p) || !point_in_polygon(poly, p) || distance_to(edge, p) <= 0.5 * dx) continue;
          throw CaseError(fmt::format("fluid[{}]", fi),
                          fmt::format("wall[{}] runs through the block (at {}): the fluid on the wall's dry side "
                                      "would start outside its container; keep the block on the wall's fluid side",
                                      wi, fmt_xz(p)));
        }
      }
    }
  }
}

// Containers of the case's [[wall]]s: boxes and polygons with the fluid inside, open-top tanks.
void warn_outside_containers(const CaseSpec& s, std::size_t user_fluid, std::size_t user_walls,
                             std::vector<std::string>& warnings) {
  std::vector<std::vector<Vec2>> containers;
  for (std::size_t i = 0; i < user_walls; ++i) {
    const WallBlock& w = s.walls_geom[i];
    if (w.fluid_side != FluidSide::inside || w.shape == ShapeKind::polyline) continue;
    Polyline l = wall_polyline(w);
    containers.push_back(l.pts);  // an open-top tank: the box itself
  }
  if (containers.empty()) return;
  for (std::size_t fi = 0; fi < user_fluid; ++fi) {
    const Box b = box_of(block_outline(s.fluid[fi]));
    const Vec2 c = 0.5 * (b.lo + b.hi);
    const bool held = std::any_of(containers.begin(), containers.end(),
                                  [&](const auto& poly) { return point_in_polygon(poly, c); });
    if (!held)
      warnings.push_back(fmt::format("fluid[{}]: its centre {} is outside every container (the walls with "
                                     "fluid_side = \"inside\"): it starts in the open",
                                     fi, fmt_xz(c)));
  }
}

void check_probes(const CaseSpec& s) {
  for (std::size_t i = 0; i < s.probes.size(); ++i) {
    const Probe& p = s.probes[i];
    const bool x_in = p.at[0] >= s.domain_min[0] && p.at[0] <= s.domain_max[0];
    const bool z_in = p.at[1] >= s.domain_min[1] && p.at[1] <= s.domain_max[1];
    // pressure: the point; depth: the gauge's x (at[1] is its bed level); front: only a height
    const bool bad = (p.kind == ProbeKind::pressure && !(x_in && z_in)) || (p.kind == ProbeKind::depth && !x_in);
    if (bad)
      throw CaseError(fmt::format("probe[{}].at", i),
                      fmt::format("{} probe \"{}\" at ({:.6g}, {:.6g}) is outside the domain [{:.6g}, {:.6g}] x "
                                  "[{:.6g}, {:.6g}]: it would read nothing",
                                  p.kind == ProbeKind::pressure ? "pressure" : "depth", p.name, p.at[0], p.at[1],
                                  s.domain_min[0], s.domain_max[0], s.domain_min[1], s.domain_max[1]));
  }
}

}  // namespace

void check_case_geometry(const CaseSpec& spec, std::size_t user_fluid, std::size_t user_walls,
                         std::vector<std::string>& warnings, const std::string& scene_key) {
  check_inside_domain(spec, user_walls);
  check_overlaps(spec, user_fluid, scene_key);
  check_walls_through_fluid(spec, user_fluid, user_walls);
  check_probes(spec);
  warn_outside_containers(spec, user_fluid, user_walls, warnings);
}

}  // namespace froude::geometry
