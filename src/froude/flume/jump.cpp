// Hydraulic-jump diagnostics (definitions in jump.hpp; theory in shared/docs/validation-references.md section 1).
#include "froude/flume/jump.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace froude::diagnostics {

namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("froude::diagnostics: ") + what);
}

bool kept(Mask keep, std::size_t i) { return keep.empty() || keep[i] != 0; }

void check_particles(std::span<const Vec2> pos, std::span<const Vec2> vel, Mask keep) {
  require(vel.size() == pos.size(), "velocities and positions differ in size");
  require(keep.empty() || keep.size() == pos.size(), "mask and positions differ in size");
}

// One particle of a bin: height above the bed and horizontal velocity.
struct Sample {
  double s, u;
  bool solid = false;  // an obstacle's wall particle: bridges the column, never its top
  double x = 0.0;
};

// The connected column of one bin (definition in jump.hpp): sorted upwards, taken from the bed while every
// gap is <= max_gap dx; depth = s_top + dx/2, u_s = mean u over s >= s_top - top_band dx.
SurfacePoint column_surface(std::vector<Sample>& col, double bed_z, const SurfaceSpec& spec) {
  std::sort(col.begin(), col.end(), [](const Sample& a, const Sample& b) { return a.s < b.s; });
  const double gap = spec.max_gap * spec.dx;
  double reach = 0.0;  // the bed, then the highest particle taken
  std::size_t n = 0, top = 0;
  int fluid = 0;
  for (const Sample& c : col) {
    if (c.s > reach + gap) break;
    reach = std::max(reach, c.s);
    ++n;
    if (!c.solid) {
      top = n;  // one past the highest fluid particle so far
      ++fluid;
    }
  }
  if (fluid == 0) return {kNaN, kNaN, kNaN, 0};
  const double s_top = col[top - 1].s;
  double su = 0.0;
  int nu = 0;
  for (std::size_t k = top; k-- > 0 && col[k].s >= s_top - spec.top_band * spec.dx;) {
    if (col[k].solid) continue;
    su += col[k].u;
    ++nu;
  }
  const double depth = s_top + 0.5 * spec.dx;
  return {bed_z + depth, depth, su / nu, fluid};
}

double median_finite(std::vector<double> v) {
  std::erase_if(v, [](double a) { return !std::isfinite(a); });
  if (v.empty()) return kNaN;
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m), v.end());
  const double hi = v[m];
  if (v.size() % 2 == 1) return hi;
  return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m)));
}

// Finite depths on bin centres inside [r.lo, r.hi].
std::vector<double> values_in(std::span<const double> x, std::span<const double> d, Range r) {
  std::vector<double> out;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i] >= r.lo && x[i] <= r.hi && std::isfinite(d[i])) out.push_back(d[i]);
  return out;
}

// First bin i in [from, to) with pred(d[i]) true for i .. i+persist-1 (clipped at `to`); x interpolated linearly
// to the crossing of `level` between bin i-1 and i when bin i-1 is finite and below it. NaN if none.
template <class Pred>
double first_crossing(std::span<const double> x, std::span<const double> d, std::size_t from, std::size_t to,
                      int persist, double level, Pred pred) {
  for (std::size_t i = from; i < to; ++i) {
    bool holds = true;
    for (std::size_t k = i; k < std::min(to, i + static_cast<std::size_t>(std::max(persist, 1))); ++k)
      holds = holds && std::isfinite(d[k]) && pred(d[k]);
    if (!holds) continue;
    if (i > from && std::isfinite(d[i - 1]) && !pred(d[i - 1]) && d[i] != d[i - 1])
      return x[i - 1] + (level - d[i - 1]) / (d[i] - d[i - 1]) * (x[i] - x[i - 1]);
    return x[i];
  }
  return kNaN;
}

std::size_t first_at_or_after(std::span<const double> x, double xv) {
  return static_cast<std::size_t>(std::lower_bound(x.begin(), x.end(), xv) - x.begin());
}

void note(std::string& msg, const std::string& what) {
  if (!msg.empty()) msg += "; ";
  msg += what;
}

}  // namespace

double section_mean(std::span<const double> x, std::span<const double> d, Range r) {
  const std::vector<double> v = values_in(x, d, r);
  if (v.empty()) return kNaN;
  double s = 0.0;
  for (double a : v) s += a;
  return s / static_cast<double>(v.size());
}

// ---------------------------------------------------------------------------------------------------------
Bins Bins::cover(double x0, double x1, double width) {
  require(width > 0.0 && x1 > x0, "bins need width > 0 and x1 > x0");
  // n = ceil((x1 - x0)/width), less 1e-9 of a bin so that an exact multiple is not rounded up by round-off.
  return {x0, width, static_cast<std::size_t>(std::ceil((x1 - x0) / width - 1e-9))};
}

std::vector<double> Bins::centres() const {
  std::vector<double> c(n);
  for (std::size_t i = 0; i < n; ++i) c[i] = centre(i);
  return c;
}

std::optional<std::size_t> Bins::index(double x) const {
  const double k = std::floor((x - x0) / width);
  if (!(k >= 0.0) || k >= static_cast<double>(n)) return std::nullopt;
  return static_cast<std::size_t>(k);
}

SurfaceProfile surface_profile(std::span<const Vec2> positions, std::span<const Vec2> velocities,
                               const Bins& bins, const SurfaceSpec& spec, Mask keep) {
  check_particles(positions, velocities, keep);
  require(spec.dx > 0.0, "surface profile needs dx > 0");
  std::vector<std::vector<Sample>> col(bins.n);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (!kept(keep, i)) continue;
    const Vec2& p = positions[i];
    if (const auto b = bins.index(p[0])) col[*b].push_back({p[1] - spec.bed.z(p[0]), velocities[i][0], false, p[0]});
  }
  for (const Vec2& p : spec.solids)
    if (const auto b = bins.index(p[0])) col[*b].push_back({p[1] - spec.bed.z(p[0]), 0.0, true, p[0]});
  SurfaceProfile out{bins, bins.centres(), {}, {}, {}, {}};
  auto put = [&out](const SurfacePoint& sp) {
    out.eta.push_back(sp.eta), out.depth.push_back(sp.depth), out.u_s.push_back(sp.u_s), out.count.push_back(sp.count);
  };
  std::vector<Sample> wide;
  for (std::size_t b = 0; b < bins.n; ++b) {
    // In a reach of another spacing (variable resolution's coarse reach): that spacing's gap and top, and
    // the particles within one spacing of the bin's centre (or the bin, if wider): a window one spacing
    // wide misses rows of a stretched or sheared lattice, which cut the column short.
    const double s_dx = spec.dx_at(out.x[b]);
    if (s_dx != spec.dx) {
      SurfaceSpec local = spec;
      local.dx = s_dx;
      local.coarse_dx = 0.0;
      const double half = std::max(s_dx, 0.5 * bins.width);
      const auto reach = static_cast<std::ptrdiff_t>(std::ceil(half / bins.width));
      wide.clear();
      for (std::ptrdiff_t k = -reach; k <= reach; ++k) {
        const std::ptrdiff_t j = static_cast<std::ptrdiff_t>(b) + k;
        if (j < 0 || j >= static_cast<std::ptrdiff_t>(bins.n)) continue;
        for (const Sample& c : col[static_cast<std::size_t>(j)])
          if (std::abs(c.x - out.x[b]) < half && spec.dx_at(c.x) == s_dx) wide.push_back(c);  // this reach's only
      }
      put(column_surface(wide, spec.bed.z(out.x[b]), local));
      continue;
    }
    put(column_surface(col[b], spec.bed.z(out.x[b]), spec));
  }
  return out;
}

SurfacePoint depth_gauge(std::span<const Vec2> positions, std::span<const Vec2> velocities, double x,
                         const SurfaceSpec& spec, Mask keep) {
  const double s_dx = spec.dx_at(x);
  SurfaceSpec local = spec;
  local.dx = s_dx;
  local.coarse_dx = 0.0;
  const SurfaceProfile p = surface_profile(positions, velocities, Bins{x - s_dx, 2.0 * s_dx, 1}, local, keep);
  return {p.eta[0], p.depth[0], p.u_s[0], p.count[0]};
}

// ---------------------------------------------------------------------------------------------------------
// Welford (1962): mean_n = mean_{n-1} + (v - mean_{n-1})/n, M2_n = M2_{n-1} + (v - mean_{n-1})(v - mean_n).
void RunningStats::add(double v) {
  if (std::isnan(v)) return;
  ++n_;
  const double d = v - mean_;
  mean_ += d / static_cast<double>(n_);
  m2_ += d * (v - mean_);
}
double RunningStats::mean() const { return n_ == 0 ? kNaN : mean_; }
double RunningStats::stddev() const {  // population: sqrt(M2 / n)
  return n_ == 0 ? kNaN : std::sqrt(std::max(m2_, 0.0) / static_cast<double>(n_));
}

void ProfileAverager::add(std::span<const double> sample) {
  if (samples_ == 0) bins_.assign(sample.size(), RunningStats{});
  require(sample.size() == bins_.size(), "profile sample size differs from the first sample");
  for (std::size_t i = 0; i < sample.size(); ++i) bins_[i].add(sample[i]);
  ++samples_;
}
std::vector<double> ProfileAverager::mean() const {
  std::vector<double> v;
  for (const RunningStats& b : bins_) v.push_back(b.mean());
  return v;
}
std::vector<double> ProfileAverager::stddev() const {
  std::vector<double> v;
  for (const RunningStats& b : bins_) v.push_back(b.stddev());
  return v;
}
std::vector<std::size_t> ProfileAverager::count() const {
  std::vector<std::size_t> v;
  for (const RunningStats& b : bins_) v.push_back(b.count());
  return v;
}

// ---------------------------------------------------------------------------------------------------------
// Least-squares slope of x(t); times are taken relative to the first sample for conditioning.
void LinearTrend::add(double t, double x) {
  if (!std::isfinite(t) || !std::isfinite(x)) return;
  if (n_ == 0) t0_ = t;
  const double u = t - t0_;
  ++n_;
  st_ += u;
  sx_ += x;
  stt_ += u * u;
  stx_ += u * x;
}

double LinearTrend::slope() const {
  if (n_ < 2) return kNaN;
  const double n = static_cast<double>(n_);
  const double d = n * stt_ - st_ * st_;
  return d > 0.0 ? (n * stx_ - st_ * sx_) / d : kNaN;
}

// Belanger in the frame of a toe moving at c (the flow is steady there).
double belanger_ratio_moving(double V1, double y1, double c, double g) {
  return belanger_ratio((V1 - c) / std::sqrt(g * y1));
}

// The momentum balance with the Boussinesq coefficients and hydrostatic pressure (Chow 1959, section 3-7),
// g y1^2/2 + beta1 q^2/y1 = g y2^2/2 + beta2 q^2/y2, over g y1^2 with Y = y2/y1 and F1^2 = q^2/(g y1^3):
// (Y^2 - 1)/2 = F1^2 (beta1 - beta2/Y), i.e. f(Y) = Y^3 - a Y + b = 0 with a = 1 + 2 F1^2 beta1,
// b = 2 F1^2 beta2 (for beta1 = beta2 = 1 it factors as (Y - 1)(Y^2 + Y - 2 F1^2): Belanger). f > 0 for
// Y >= sqrt(a) and f is convex for Y > 0, so Newton from sqrt(a) falls monotonically to the largest root,
// the subcritical conjugate; none if f's minimum at sqrt(a/3) is above zero.
double belanger_ratio_beta(double F1, double beta1, double beta2) {
  if (!(F1 > 0.0 && beta1 > 0.0 && beta2 > 0.0)) return kNaN;
  const double a = 1.0 + 2.0 * F1 * F1 * beta1, b = 2.0 * F1 * F1 * beta2;
  const double ym = std::sqrt(a / 3.0);
  if (ym * ym * ym - a * ym + b > 0.0) return kNaN;
  double Y = std::sqrt(a);
  for (int k = 0; k < 200; ++k) {
    const double step = (Y * Y * Y - a * Y + b) / (3.0 * Y * Y - a);
    Y -= step;
    if (std::abs(step) <= 1e-15 * Y) break;
  }
  return Y;
}

// Critical flow over the crest (Henderson 1966, sections 2.3, 6.5): E(y) = y + q^2/(2 g y^2) upstream
// equals P + E_c, E_c = 1.5 y_c the least specific energy that passes q.
double weir_crest_for_depth(double y, double q, double g) {
  if (!(q > 0.0)) return y;
  return specific_energy(y, q, g) - 1.5 * critical_depth(q, g);
}

// Belanger sequent-depth ratio (validation-references 1.2; Chow 1959 eq. 3-21): Y = (sqrt(1 + 8 F1^2) - 1)/2.
double belanger_ratio(double F1) { return 0.5 * (std::sqrt(1.0 + 8.0 * F1 * F1) - 1.0); }
// Relative head loss in F1 only (validation-references 1.2 [D], E1 = y1 (1 + F1^2/2)):
// dE/E1 = (Y - 1)^3 / (4 Y (1 + F1^2/2)).
double belanger_loss_ratio(double F1) {
  const double Y = belanger_ratio(F1);
  return std::pow(Y - 1.0, 3) / (4.0 * Y * (1.0 + 0.5 * F1 * F1));
}
// Specific energy per unit weight (rectangular channel): E = y + q^2/(2 g y^2).
double specific_energy(double y, double q, double g) { return y + q * q / (2.0 * g * y * y); }
// Classical jump head loss (validation-references 1.2, pe-calc): dE = (y2 - y1)^3/(4 y1 y2).
double head_loss(double y1, double y2) { return std::pow(y2 - y1, 3) / (4.0 * y1 * y2); }
// Momentum function per unit width and unit density: S = g y^2/2 + q^2/y.
double momentum_function(double y, double q, double g) { return 0.5 * g * y * y + q * q / y; }
// Control-volume momentum balance (validation-references 1.8): F/rho = g(y1^2 - y2^2)/2 + q^2 (1/y1 - 1/y2).
double momentum_defect(double y1, double y2, double q, double g) {
  return 0.5 * g * (y1 * y1 - y2 * y2) + q * q * (1.0 / y1 - 1.0 / y2);
}

JumpAnalysis analyse_jump(std::span<const double> x, std::span<const double> depth, double q,
                          const JumpOptions& o, std::span<const double> u_s) {
  require(depth.size() == x.size(), "depth and x differ in size");
  require(u_s.empty() || u_s.size() == x.size(), "u_s and x differ in size");
  require(!x.empty() && std::is_sorted(x.begin(), x.end()), "x must be non-empty and increasing");
  JumpAnalysis r;
  const Range range = o.range.value_or(Range{x.front(), x.back()});
  const std::size_t ia = first_at_or_after(x, range.lo);
  const std::size_t ib = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), range.hi) - x.begin());
  const double part = o.ref_fraction * (range.hi - range.lo);

  // Reference depths: medians (robust to the odd splash) over the sections or the ends of the range.
  r.y1_ref = median_finite(values_in(x, depth, o.y1_section.value_or(Range{range.lo, range.lo + part})));
  r.y2_ref = median_finite(values_in(x, depth, o.y2_section.value_or(Range{range.hi - part, range.hi})));
  if (!std::isfinite(r.y1_ref) || !std::isfinite(r.y2_ref)) {
    note(r.message, "no finite depth in the upstream or downstream reference part");
  } else if (r.y2_ref < o.min_ratio * r.y1_ref) {
    note(r.message, "no jump in range: y2_ref/y1_ref below min_ratio");
  } else {
    // Toe: first persistent rise above y1_ref + toe_rise (y2_ref - y1_ref).
    const double level = r.y1_ref + o.toe_rise * (r.y2_ref - r.y1_ref);
    r.x_toe = first_crossing(x, depth, ia, ib, o.persist, level, [level](double d) { return d > level; });
    r.toe_found = std::isfinite(r.x_toe);
    if (!r.toe_found) note(r.message, "no persistent rise above the toe level in range");
  }

  // Sequent depths: explicit sections, or windows tied to the toe and the jump end.
  const auto jump_end = [&](double y1, double y2) {
    const double level = y1 + o.end_rise * (y2 - y1);
    return first_crossing(x, depth, first_at_or_after(x, r.x_toe), ib, o.persist, level,
                          [level](double d) { return d >= level; });
  };
  if (o.y1_section) {
    r.y1_section = *o.y1_section;
  } else if (r.toe_found) {
    double lo = range.lo, hi = std::min(r.x_toe - o.y1_gap * r.y1_ref, o.y1_end_max);
    if (o.plateau_rise > 0.0) {
      // The upstream plateau, looked for within 2 (y1_gap + y1_length) y1_ref of the toe: from the first bin
      // at or below its level to the first persistent rise above it.
      const double level = r.y1_ref + o.plateau_rise * (r.y2_ref - r.y1_ref);
      std::size_t i0 = std::max(ia, first_at_or_after(x, r.x_toe - 2.0 * (o.y1_gap + o.y1_length) * r.y1_ref));
      while (i0 < ib && !(std::isfinite(depth[i0]) && depth[i0] <= level)) ++i0;
      if (i0 < ib) {
        const double xp = first_crossing(x, depth, i0, ib, o.persist, level, [level](double d) { return d > level; });
        if (std::isfinite(xp) && xp < hi && xp - x[i0] >= r.y1_ref) {
          lo = std::max(lo, x[i0]);
          hi = xp;
        }
      }
    }
    r.y1_section = {std::max(lo, hi - o.y1_length * r.y1_ref), hi};
  }
  if (o.y1_section || r.toe_found) r.y1 = section_mean(x, depth, r.y1_section);
  if (o.y2_section) {
    r.y2_section = *o.y2_section;
    r.y2 = section_mean(x, depth, r.y2_section);
  } else if (r.toe_found && std::isfinite(r.y1)) {
    double xe = jump_end(r.y1, r.y2_ref);  // provisional end, with y2_ref for y2
    for (const Range& ob : o.obstacles)     // past an obstacle that the section would start on or reach
      if (std::isfinite(xe) && ob.hi > xe && ob.lo < xe + o.y2_length * r.y2_ref) xe = ob.hi;
    if (std::isfinite(xe)) {
      r.y2_section = {xe, std::min(range.hi, xe + o.y2_length * r.y2_ref)};
      r.y2 = section_mean(x, depth, r.y2_section);
    }
  }
  r.depths_found = std::isfinite(r.y1) && std::isfinite(r.y2) && r.y1 > 0.0 && r.y2 > 0.0;
  if (!r.depths_found) {
    note(r.message, r.toe_found ? "y1 or y2 not found: the sections hold no averaged depth (set jump.y1_section / jump.y2_section)"
                                : "y1 or y2 not found: no toe in the averaged profile (no rise from a supercritical stream)");
    return r;
  }

  // Jump end and length.
  if (r.toe_found) {
    r.x_end = jump_end(r.y1, r.y2);
    r.end_found = std::isfinite(r.x_end);
    if (r.end_found) r.Lj = r.x_end - r.x_toe;
    else note(r.message, "depth never reaches y1 + end_rise (y2 - y1) downstream of the toe");
  }

  // Roller: last reverse surface flow in [x_toe, x_end + margin Lj], then its zero crossing.
  if (r.toe_found && !u_s.empty()) {
    const double lim = r.end_found ? r.x_end + o.roller_margin * r.Lj : range.hi;
    std::optional<std::size_t> last;
    for (std::size_t i = first_at_or_after(x, r.x_toe); i < ib && x[i] <= lim; ++i)
      if (std::isfinite(u_s[i]) && u_s[i] < 0.0) last = i;
    if (last) {
      const std::size_t j = *last;
      r.x_roller_end = (j + 1 < x.size() && std::isfinite(u_s[j + 1]))
                           ? x[j] + (0.0 - u_s[j]) / (u_s[j + 1] - u_s[j]) * (x[j + 1] - x[j])
                           : x[j];
      r.Lr = r.x_roller_end - r.x_toe;
      r.roller_found = true;
    }
  }
  if (r.toe_found && !r.roller_found) note(r.message, u_s.empty() ? "no surface velocity given: no roller length"
                                                   : "no surface reverse flow downstream of the toe");

  // Continuity V = q/y; Froude F = V/sqrt(g y); specific energy; losses; Belanger; momentum.
  const double g = o.g;
  r.V1 = q / r.y1;
  r.V2 = q / r.y2;
  r.F1 = r.V1 / std::sqrt(g * r.y1);
  r.F2 = r.V2 / std::sqrt(g * r.y2);
  r.E1 = specific_energy(r.y1, q, g);
  r.E2 = specific_energy(r.y2, q, g);
  r.EL = r.E1 - r.E2;
  r.EL_over_E1 = r.EL / r.E1;
  r.Y_B = belanger_ratio(r.F1);
  r.belanger_deviation = (r.y2 / r.y1) / r.Y_B - 1.0;
  r.EL_over_E1_belanger = belanger_loss_ratio(r.F1);
  r.head_loss_classical = head_loss(r.y1, r.y2);
  r.M = momentum_defect(r.y1, r.y2, q, g);
  r.F_over_rho = o.obstacle_force / o.rho;
  r.momentum_residual = r.M - r.F_over_rho;
  const double scale = std::max(std::abs(r.M), std::abs(r.F_over_rho));
  r.momentum_closure = scale > 0.0 ? r.momentum_residual / scale : 0.0;
  r.momentum_residual_rel = r.momentum_residual / momentum_function(r.y1, q, g);
  return r;
}

// ---------------------------------------------------------------------------------------------------------
VelocityProfile velocity_profile(std::span<const Vec2> positions, std::span<const Vec2> velocities,
                                 const VelocityProfileSpec& spec, Mask keep) {
  check_particles(positions, velocities, keep);
  require(spec.dz > 0.0 && spec.dx > 0.0, "velocity profile needs dz > 0 and dx > 0");
  const double hw = spec.half_width.value_or(spec.dx), zb = spec.bed.z(spec.x_s);
  std::vector<std::size_t> sel;
  double top = 0.0;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (!kept(keep, i) || std::abs(positions[i][0] - spec.x_s) > hw) continue;
    sel.push_back(i);
    top = std::max(top, positions[i][1] - zb + 0.5 * spec.dx);
  }
  const double height = spec.height.value_or(top);
  const auto n = height > 0.0 ? static_cast<std::size_t>(std::ceil(height / spec.dz - 1e-9)) : std::size_t{0};
  VelocityProfile out{std::vector<double>(n), std::vector<double>(n, 0.0), std::vector<double>(n, 0.0),
                      std::vector<int>(n, 0)};
  for (std::size_t i : sel) {
    const double k = std::floor((positions[i][1] - zb) / spec.dz);
    if (!(k >= 0.0) || k >= static_cast<double>(n)) continue;
    const auto b = static_cast<std::size_t>(k);
    out.u[b] += velocities[i][0];
    out.w[b] += velocities[i][1];
    ++out.count[b];
  }
  for (std::size_t b = 0; b < n; ++b) {
    out.z[b] = zb + (static_cast<double>(b) + 0.5) * spec.dz;
    const double c = out.count[b];
    out.u[b] = c > 0 ? out.u[b] / c : kNaN;
    out.w[b] = c > 0 ? out.w[b] / c : kNaN;
  }
  return out;
}

// q = (1/Delta) sum_i V_i u_i phi_i with V_i = m_i/rho_i (the particle volume per unit width) and phi_i the overlap
// of [x_i - dx/2, x_i + dx/2] with the slab, over dx (jump.hpp).
double discharge(std::span<const Vec2> positions, std::span<const Vec2> velocities, std::span<const double> masses,
                 std::span<const double> densities, double x_s, double dx, std::optional<double> slab_width,
                 Mask keep) {
  check_particles(positions, velocities, keep);
  require(masses.size() == positions.size() && densities.size() == positions.size(),
          "masses/densities and positions differ in size");
  require(dx > 0.0, "discharge needs dx > 0");
  const double delta = slab_width.value_or(2.0 * dx);
  require(delta > 0.0, "discharge needs a slab width > 0");
  const double lo = x_s - 0.5 * delta, hi = x_s + 0.5 * delta;
  double q = 0.0;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (!kept(keep, i)) continue;
    const double xi = positions[i][0];
    const double phi = std::max(0.0, std::min(hi, xi + 0.5 * dx) - std::max(lo, xi - 0.5 * dx)) / dx;
    if (phi > 0.0) q += masses[i] / densities[i] * velocities[i][0] * phi;
  }
  return q / delta;
}

// tau_b(bin) = sum f_t / bin width (force per unit width over a bed length: N/m / m = Pa).
std::vector<double> bed_shear_profile(std::span<const WallForceRow> rows, const Bins& bins) {
  std::vector<double> sum(bins.n, 0.0);
  std::vector<bool> hit(bins.n, false);
  for (const WallForceRow& row : rows)
    if (const auto b = bins.index(row.x)) {
      sum[*b] += row.f_t;
      hit[*b] = true;
    }
  for (std::size_t b = 0; b < bins.n; ++b) sum[b] = hit[b] ? sum[b] / bins.width : kNaN;
  return sum;
}

std::vector<double> near_bed_stress_profile(std::span<const NearBedRow> rows, const Bins& bins, const Bed& bed,
                                            double layer) {
  std::vector<double> sum(bins.n, 0.0), n(bins.n, 0.0);
  for (const NearBedRow& row : rows) {
    const double above = row.z - bed.z(row.x);
    if (above < 0.0 || above >= layer) continue;
    if (const auto b = bins.index(row.x)) {
      sum[*b] += row.tau;
      n[*b] += 1.0;
    }
  }
  for (std::size_t b = 0; b < bins.n; ++b) sum[b] = n[b] > 0.0 ? sum[b] / n[b] : kNaN;
  return sum;
}

}  // namespace froude::diagnostics
