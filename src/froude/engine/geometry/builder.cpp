#include "froude/engine/geometry/builder.hpp"

#include <algorithm>
#include <cmath>

#include "froude/core/error.hpp"
#include "froude/core/stop.hpp"
#include "froude/engine/geometry/polyline.hpp"
#include "froude/engine/neighbors/cell_list.hpp"

namespace froude::geometry {

namespace {

Vec2 P(const Point2& p) { return Vec2{{p[0], p[1]}}; }

std::vector<Vec2> block_polygon(const FluidBlock& b) {
  if (b.shape == ShapeKind::box)
    return {P(b.min), Vec2{{b.max[0], b.min[1]}}, P(b.max), Vec2{{b.min[0], b.max[1]}}};
  std::vector<Vec2> poly;
  for (const auto& v : b.vertices) poly.push_back(P(v));
  return poly;
}

void bounds(const std::vector<Vec2>& pts, Vec2& lo, Vec2& hi) {
  lo = Vec2{{1e300, 1e300}};
  hi = Vec2{{-1e300, -1e300}};
  for (const auto& p : pts)
    for (int d = 0; d < 2; ++d) {
      lo[d] = std::min(lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
}

double block_surface(const FluidBlock& b) {
  Vec2 lo, hi;
  bounds(block_polygon(b), lo, hi);
  return b.surface ? *b.surface : hi[1];
}

// A wall shape as a polyline with the fluid on its left (or both sides).
struct WallLine {
  Polyline line;
  bool both = false;
};

WallLine wall_line(const WallBlock& w) {
  WallLine out;
  std::vector<Vec2> pts;
  if (w.shape == ShapeKind::box) {
    if (w.open_top) {  // a tank: down the left side, along the bed, up the right side
      out.line.pts = {Vec2{{w.min[0], w.max[1]}}, P(w.min), Vec2{{w.max[0], w.min[1]}}, P(w.max)};
      out.line.closed = false;
    } else {
      out.line.pts = {P(w.min), Vec2{{w.max[0], w.min[1]}}, P(w.max), Vec2{{w.min[0], w.max[1]}}};
      out.line.closed = true;
    }
  } else {
    for (const auto& p : w.points) out.line.pts.push_back(P(p));
    out.line.closed = w.shape == ShapeKind::polygon;
  }
  bool left = true;
  switch (w.fluid_side) {
    case FluidSide::left: left = true; break;
    case FluidSide::right: left = false; break;
    case FluidSide::both: out.both = true; break;
    case FluidSide::inside:
    case FluidSide::outside: {
      // Counter-clockwise closed curves have their inside on the left. An open-top box runs
      // clockwise round its interior from the top-left corner, so its inside is on the left too.
      const bool ccw = !out.line.closed || signed_area(out.line.pts) > 0.0;
      const bool inside = w.fluid_side == FluidSide::inside;
      left = ccw == inside;
      break;
    }
  }
  if (!left && !out.both) std::reverse(out.line.pts.begin(), out.line.pts.end());
  return out;
}

}  // namespace

double reference_depth(const CaseSpec& spec) {
  if (spec.h_swl) return *spec.h_swl;
  double H = 0.0;
  for (const auto& b : spec.fluid) {
    Vec2 lo, hi;
    bounds(block_polygon(b), lo, hi);
    H = std::max(H, block_surface(b) - lo[1]);
  }
  return H;
}

BuiltParticles build_particles(const CaseSpec& spec, const TaitEos& eos, double h) {
  BuiltParticles out;
  const double dx = spec.dx;
  const double g = std::max(0.0, -spec.gravity[1]);  // the vertical (downward) part of gravity sets the hydrostatic start
  const double rho0 = eos.rho0;
  auto hydrostatic_rho = [&](double depth) { return depth > 0.0 ? eos.density(rho0 * g * depth) : rho0; };

  // Walls.
  std::vector<Vec2> wx;
  std::vector<Vec2> wn;
  std::vector<double> dbm, dbp;
  std::vector<char> two;
  std::vector<Vec2> wv;
  std::vector<std::int32_t> wb;
  out.bodies = {""};
  auto body_index = [&](const std::string& name) {
    for (std::size_t b = 0; b < out.bodies.size(); ++b)
      if (out.bodies[b] == name) return static_cast<std::int32_t>(b);
    out.bodies.push_back(name);
    return static_cast<std::int32_t>(out.bodies.size() - 1);
  };
  std::vector<Polyline> solids;  // closed walls with the fluid outside: no fluid starts inside them
  const bool mk = spec.walls == WallKind::monaghan_kos;
  // Enough layers to cover the kernel support 2h (the tolerance keeps 2h/dx = 3 + round-off at 3).
  const int layers = spec.wall_layers > 0 ? spec.wall_layers : static_cast<int>(std::ceil(2.0 * h / dx - 1e-9));
  out.wall_layers = mk ? 1 : layers;
  for (const auto& w : spec.walls_geom) {
    poll_stop("set-up (building the walls)");
    const WallLine wl = wall_line(w);
    const std::int32_t body = body_index(w.body);
    if (wl.line.closed && w.fluid_side == FluidSide::outside) solids.push_back(wl.line);
    if (mk) {  // one chain on the line (seed-methods 2.1)
      const auto pts = resample(wl.line, dx);
      const auto normals = chain_left_normals(pts, wl.line.closed);
      const std::size_t n = pts.size();
      for (std::size_t k = 0; k < n; ++k) {
        wx.push_back(pts[k]);
        wn.push_back(normals[k]);
        const bool has_prev = wl.line.closed || k > 0, has_next = wl.line.closed || k + 1 < n;
        const double d_prev = has_prev ? norm(pts[k] - pts[(k + n - 1) % n]) : norm(pts[(k + 1) % n] - pts[k]);
        const double d_next = has_next ? norm(pts[(k + 1) % n] - pts[k]) : d_prev;
        dbm.push_back(d_prev);
        dbp.push_back(d_next);
        two.push_back(wl.both ? 1 : 0);
        wv.push_back(P(w.velocity));
      }
    } else {  // dynamic boundary: layers at (k + 1/2) dx on the dry side, or centred when wet both sides
      const double area0 = wl.line.closed ? signed_area(wl.line.pts) : 0.0;
      for (int k = 0; k < layers; ++k) {
        const double off = wl.both ? (k - 0.5 * (layers - 1)) * dx : -(k + 0.5) * dx;
        const Polyline layer = offset(wl.line, off);
        // A closed body thinner than the layers: an inward offset past its middle turns inside out
        // (opposite orientation) or collapses; the layers that fit already fill it.
        if (wl.line.closed) {
          const double a = signed_area(layer.pts);
          if (a * area0 <= 0.0 || std::abs(a) < 0.25 * dx * dx) break;
        }
        const auto pts = resample(layer, dx);
        const auto normals = chain_left_normals(pts, layer.closed);  // towards the fluid (one-sided walls)
        for (std::size_t q = 0; q < pts.size(); ++q) {
          wx.push_back(pts[q]);
          wn.push_back(wl.both ? Vec2{} : normals[q]);
          // Distance behind the wall surface (dynamic walls keep it in db_minus, for the no-slip extrapolation).
          dbm.push_back(wl.both ? 0.0 : -off);
          dbp.push_back(dx);
          two.push_back(0);
          wv.push_back(P(w.velocity));
        }
      }
    }
    wb.resize(wx.size(), body);
  }

  // Fluid lattices.
  std::vector<Vec2> fx, fv;
  std::vector<double> frho, fm;
  for (const auto& b : spec.fluid) {
    const auto poly = block_polygon(b);
    Vec2 lo, hi;
    bounds(poly, lo, hi);
    const double zs = block_surface(b);
    const int nx = static_cast<int>(std::lround((hi[0] - lo[0]) / dx));
    const int nz = static_cast<int>(std::lround((hi[1] - lo[1]) / dx));
    const bool bcc = b.lattice == Lattice::staggered;
    const double per_cell = bcc ? 2.0 : 1.0;
    for (int iz = 0; iz < nz; ++iz) {
      poll_stop("set-up (building the fluid particles)");
      for (int ix = 0; ix < nx; ++ix)
        for (int s = 0; s < (bcc ? 2 : 1); ++s) {
          const double o = bcc ? (s == 0 ? 0.25 : 0.75) : 0.5;
          const Vec2 p{{lo[0] + (ix + o) * dx, lo[1] + (iz + o) * dx}};
          if (b.shape == ShapeKind::polygon && !point_in_polygon(poly, p)) continue;
          const double rho = hydrostatic_rho(zs - p[1]);
          fx.push_back(p);
          fv.push_back(P(b.velocity));
          frho.push_back(rho);
          fm.push_back(rho * dx * dx / per_cell);
        }
    }
  }

  // Drop fluid points that sit on a wall particle (closer than 0.2 dx), and those inside a solid body
  // or within 0.45 dx of its outline (cylinders do not align with the lattice).
  std::vector<char> keep(fx.size(), 1);
  constexpr std::size_t kPollEvery = 1 << 16;  // particles between stop polls
  for (const auto& sol : solids)
    for (std::size_t i = 0; i < fx.size(); ++i) {
      if (i % kPollEvery == 0) poll_stop("set-up (fluid inside solids)");
      if (keep[i] && (point_in_polygon(sol.pts, fx[i]) || distance_to(sol, fx[i]) < 0.45 * dx)) keep[i] = 0;
    }
  if (!wx.empty() && !fx.empty()) {
    Vec2 lo, hi;
    std::vector<Vec2> all = wx;
    all.insert(all.end(), fx.begin(), fx.end());
    bounds(all, lo, hi);
    CellList<2> cl(lo - Vec2{{dx, dx}}, hi + Vec2{{dx, dx}}, dx);
    cl.build(wx);
    const double lim2 = 0.04 * dx * dx;
    for (std::size_t i = 0; i < fx.size(); ++i) {
      if (i % kPollEvery == 0) poll_stop("set-up (fluid on walls)");
      cl.for_each_candidate(fx[i], [&](std::uint32_t j) {
        if (norm2(fx[i] - wx[j]) < lim2) keep[i] = 0;
      });
    }
  }

  auto& F = out.fluid;
  std::size_t nf = 0;
  for (char k : keep) nf += k ? 1 : 0;
  out.fluid_removed_overlap = fx.size() - nf;
  F.resize(nf);
  for (std::size_t i = 0, j = 0; i < fx.size(); ++i) {
    if (!keep[i]) continue;
    F.x[j] = fx[i];
    F.v[j] = fv[i];
    F.vmove[j] = fv[i];
    F.rho[j] = frho[i];
    F.mass[j] = fm[i];
    F.id[j] = static_cast<std::int64_t>(j);
    ++j;
  }

  // Wall densities: hydrostatic below the surface of a fluid block over them (dynamic walls), so the
  // start is in equilibrium; rho0 elsewhere. Masses rho0 dx^2 (seed-methods 7.4).
  auto& W = out.walls;
  W.resize(wx.size());
  const double reach = (layers + 1) * dx;
  for (std::size_t k = 0; k < wx.size(); ++k) {
    if (k % kPollEvery == 0) poll_stop("set-up (wall densities)");
    W.x[k] = wx[k];
    W.v[k] = wv[k];
    W.normal[k] = wn[k];
    W.db_minus[k] = dbm[k];
    W.db_plus[k] = dbp[k];
    W.two_sided[k] = two[k];
    W.body[k] = wb[k];
    W.mass[k] = rho0 * dx * dx;
    double rho = rho0;
    if (!mk)
      for (const auto& b : spec.fluid) {
        Vec2 lo, hi;
        bounds(block_polygon(b), lo, hi);
        // Under or over the block (a bed), or beside it within the wall thickness (a side wall); not
        // the bed beyond a free edge of the block, where the fluid's pressure falls to zero.
        const bool below = wx[k][0] >= lo[0] && wx[k][0] <= hi[0];
        const bool beside = wx[k][1] >= lo[1] && wx[k][1] <= hi[1] &&
                            ((wx[k][0] < lo[0] && wx[k][0] >= lo[0] - reach) ||
                             (wx[k][0] > hi[0] && wx[k][0] <= hi[0] + reach));
        if (below || beside) rho = std::max(rho, hydrostatic_rho(block_surface(b) - wx[k][1]));
      }
    W.rho[k] = rho;
    W.id[k] = static_cast<std::int64_t>(k);
  }
  if (F.size() == 0) throw CaseError("fluid", "the fluid blocks produce no particles at this dx");
  return out;
}

}  // namespace froude::geometry
