#include "froude/engine/refinement/refined_setup.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "froude/core/error.hpp"
#include "froude/engine/refinement/coupled_engine.hpp"

namespace froude {

namespace {

template <class Set, class Keep>
void clip(Set& set, Keep&& keep_x) {
  std::vector<char> keep(set.size());
  for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = keep_x(set.x[i][0]) ? 1 : 0;
  set.compact(keep);
}

}  // namespace

std::unique_ptr<EngineBase<2>> build_refined_engine(const CaseSpec& spec, const SphParams<2>& p_fine,
                                                    const EngineOptions& opt, geometry::BuiltParticles fine,
                                                    const BuildParticles& build, const MakeParams& make_params,
                                                    RefinedInfo& info) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double dx_c = spec.dx * spec.refine_coarse_ratio;
  CaseSpec cs = spec;
  cs.dx = dx_c;
  const double h_c = spec.h_over_dx * cs.dx;
  geometry::BuiltParticles coarse = build(cs, h_c);
  // Each end moves to the nearest cell boundary of the coarse lattice there (the coarse particle
  // nearest to it in x, +- half a spacing); the fine lattice, built from the same origins, shares it.
  auto snap = [&](double X) {
    double best = X, dist = inf;
    for (const auto& x : coarse.fluid.x)
      if (std::abs(x[0] - X) < dist) dist = std::abs(x[0] - X), best = x[0];
    if (!(dist < inf)) return X;
    const double edge = best - 0.5 * dx_c;
    return edge + std::round((X - edge) / dx_c) * dx_c;
  };
  const double x_min = spec.refine_x_min ? snap(*spec.refine_x_min) : -inf;
  const double x_max = spec.refine_x_max ? snap(*spec.refine_x_max) : inf;
  const char* key_min = "numerics.refinement.x_min";
  const char* key_max = "numerics.refinement.x_max";
  if (!(x_min > spec.domain_min[0]) && !(x_max < spec.domain_max[0]))
    throw CaseError(spec.refine_x_min ? key_min : key_max,
                    fmt::format("the window covers the whole domain [{:.6g}, {:.6g}] m in x: no interface to couple",
                                spec.domain_min[0], spec.domain_max[0]));
  SphParams<2> pc = make_params(cs.dx, h_c, coarse.walls);
  SphParams<2> pf = p_fine;
  const double Lf = coupling_buffer_depth(spec.dx, 2.0 * pf.h), Lc = coupling_buffer_depth(cs.dx, 2.0 * h_c);

  {
    // The inlet and the outlet belong to the domain that holds their whole buffer, clear of the
    // coupling's buffers on both sides.
    const OpenBoundaryParams& ob = p_fine.open;
    const double clear = coupling_buffer_depth(spec.dx, 2.0 * pf.h) + coupling_buffer_depth(dx_c, 2.0 * h_c);
    auto check_clear = [&](bool on, double lo, double hi, const std::string& what) {
      if (!on) return;
      for (const auto& [X, key] : {std::pair{x_min, key_min}, std::pair{x_max, key_max}})
        if (std::isfinite(X) && X > lo - clear && X < hi + clear)
          throw CaseError(key, fmt::format("the window's end at {:.6g} m is within {:.4g} m (both coupling buffers) "
                                           "of the {} [{:.6g}, {:.6g}] m; move it clear",
                                           X, clear, what, lo, hi));
    };
    check_clear(ob.inlet, ob.in_x_lo, ob.in_x_hi, "inlet buffer");
    check_clear(ob.outlet, ob.out_x_start, std::min(ob.out_x_end, spec.domain_max[0]), "outlet buffer");
    // Every named wall body but the channel (its bed and side walls run through both domains) lies in
    // one domain: a body cut by an interface would be two bodies, each moved and loaded apart.
    for (std::size_t b = 0; b < fine.bodies.size(); ++b) {
      if (fine.bodies[b].empty() || fine.bodies[b] == "channel") continue;
      double lo = inf, hi = -inf;
      for (std::size_t k = 0; k < fine.walls.size(); ++k)
        if (fine.walls.body[k] == static_cast<std::int32_t>(b)) {
          lo = std::min(lo, fine.walls.x[k][0]);
          hi = std::max(hi, fine.walls.x[k][0]);
        }
      check_clear(lo <= hi, lo, hi, fmt::format("wall body \"{}\"", fine.bodies[b]));
    }
    const bool in_fine = ob.in_x_lo >= x_min && ob.in_x_hi <= x_max;
    const bool out_fine = ob.out_x_start >= x_min && ob.out_x_start <= x_max;
    pf.open.inlet = ob.inlet && in_fine;
    pc.open.inlet = ob.inlet && !in_fine;
    pf.open.outlet = ob.outlet && out_fine;
    pc.open.outlet = ob.outlet && !out_fine;
    // An inlet in the coarse reach feeds rows of the coarse spacing (engine.cpp rounds its depth to
    // them): a depth that is not a whole number of them would change the inflow's discharge unsaid.
    const double rows = ob.in_depth / dx_c;
    if (pc.open.inlet && std::abs(rows - std::round(rows)) > 1e-6) {
      const bool upstream = ob.in_x_hi <= x_min;
      throw CaseError(upstream ? key_min : key_max,
                      fmt::format("the inlet's buffer lies in the coarse reach, where its depth {:.6g} m is not a whole "
                                  "number of coarse spacings ({:.6g} m): let the window hold the inlet (leave {} out) "
                                  "or choose a coarse_ratio whose spacing divides the depth",
                                  ob.in_depth, dx_c, upstream ? "x_min" : "x_max"));
    }
  }
  for (auto* p : {&pf, &pc}) {
    p->open.coupled = true;
    p->open.interior_lo = x_min;
    p->open.interior_hi = x_max;
    p->open.interior_inside = p == &pf;
    p->open.hold_margin = 2.0 * p->h;
  }

  // Each domain keeps its interior and its buffers; its walls reach one kernel support further.
  const double sf = 2.0 * pf.h, sc = 2.0 * h_c;
  clip(fine.fluid, [&](double x) { return x >= x_min - Lf && x < x_max + Lf; });
  clip(fine.walls, [&](double x) { return x >= x_min - Lf - sf && x < x_max + Lf + sf; });
  clip(coarse.fluid, [&](double x) { return x < x_min + Lc || x >= x_max - Lc; });
  clip(coarse.walls, [&](double x) { return x < x_min + Lc + sc || x >= x_max - Lc - sc; });
  for (auto* w : {&fine.walls, &coarse.walls})
    for (std::size_t k = 0; k < w->size(); ++k) w->id[k] = static_cast<std::int64_t>(k);
  // The sets were built for the whole domain: give back what the cut left unused.
  fine.fluid.shrink(), fine.walls.shrink(), coarse.fluid.shrink(), coarse.walls.shrink();
  // The fine domain lies inside the window: its grid covers only that reach, never periodic in x.
  pf.periodic[0] = false;
  pf.grid_lo[0] = std::max(pf.grid_lo[0], x_min - Lf - 2.0 * sf);
  pf.grid_hi[0] = std::min(pf.grid_hi[0], x_max + Lf + 2.0 * sf);
  if (fine.fluid.size() == 0)
    throw CaseError(key_min, fmt::format("the window [{:.6g}, {:.6g}] m holds no fluid", x_min, x_max));

  info = {x_min, x_max, dx_c, 0, 0};
  CouplingLayout lay;
  lay.x_min = x_min;
  lay.x_max = x_max;
  lay.dx_fine = spec.dx;
  lay.dx_coarse = cs.dx;
  lay.buffer_fine = Lf;
  lay.buffer_coarse = Lc;
  lay.eos = pf.eos;
  lay.z_top = spec.domain_max[1];
  for (std::size_t i = 0; i < coarse.fluid.size(); ++i) {
    const double x = coarse.fluid.x[i][0];
    info.n_coarse += x < x_min || x >= x_max;
  }
  info.n_fine = 0;
  for (std::size_t i = 0; i < fine.fluid.size(); ++i) {
    const double x = fine.fluid.x[i][0];
    info.n_fine += x >= x_min && x < x_max;
  }
  auto ef = make_engine(spec.kernel, pf, opt, std::move(fine.fluid), std::move(fine.walls));
  auto ec = make_engine(spec.kernel, pc, opt, std::move(coarse.fluid), std::move(coarse.walls));
  return make_coupled_engine(std::move(ef), std::move(ec), lay);
}

}  // namespace froude
