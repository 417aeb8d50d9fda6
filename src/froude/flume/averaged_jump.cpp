#include "froude/flume/averaged_jump.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <span>

#include "froude/flume/jump_report.hpp"

namespace froude {

namespace d = diagnostics;
using jump_json::json_num;
using jump_json::pair;

// A section whose depth-form momentum function M(y) differs from the measured flux S by more than this
// is not uniform and hydrostatic, so the depth form of the momentum balance does not apply there.
constexpr double kUniformSection = 0.02;

d::Bins jump_bins(const CaseSpec& spec, double basin_x0, double basin_x1) {
  const JumpDiagnosticsSpec js = spec.jump ? *spec.jump : JumpDiagnosticsSpec{};
  const double x0 = js.x_range ? (*js.x_range)[0] : basin_x0, x1 = js.x_range ? (*js.x_range)[1] : basin_x1;
  return d::Bins::cover(x0, x1, js.bin > 0.0 ? js.bin : 2.0 * spec.dx);
}

d::JumpOptions jump_options(const CaseSpec& spec, double g) {
  d::JumpOptions o;
  o.g = g;
  o.rho = spec.rho0;
  if (spec.jump && spec.jump->y1_section) o.y1_section = d::Range{(*spec.jump->y1_section)[0], (*spec.jump->y1_section)[1]};
  if (spec.jump && spec.jump->y2_section) o.y2_section = d::Range{(*spec.jump->y2_section)[0], (*spec.jump->y2_section)[1]};
  if (spec.flume && spec.flume->obstacle) o.obstacles.push_back({spec.flume->obstacle->x, spec.flume->obstacle->x + spec.flume->obstacle->thickness});
  if (spec.flume && spec.flume->porous && spec.flume->porous->porosity < 1.0)
    o.obstacles.push_back({spec.flume->porous->x, spec.flume->porous->x + spec.flume->porous->length});
  return o;
}

namespace {
// The control volume's force: the mean streamwise force on every wall particle with xa <= x <= xb
// (obstacle, array, bed), N/m.
double wall_force_between(const AveragedProfile& p, double xa, double xb) {
  double F = 0.0;
  for (std::size_t k = 0; k < p.wall_x.size() && k < p.wall_fx.size(); ++k)
    if (p.wall_x[k] >= xa && p.wall_x[k] <= xb) F += p.wall_fx[k];
  return F;
}
// Every bin of the section (centre in it) with a near-uniform velocity profile: the Boussinesq beta =
// A y / q_s^2 at most kUniformBeta (A, q_s the bin's mean advective flux and discharge; bins without a
// finite depth are skipped). The roller's backflow over a wandering toe raises beta; the pressure's
// deficit is left to the report's warning, since a stream a few dx deep shows one at any section (the
// kernel's truncation at the free surface). True where the flux split is not measured.
bool uniform_velocity_profile(const AveragedProfile& p, std::span<const double> x, d::Range sec) {
  if (p.S_advective.size() != p.bins.n || p.discharge.size() != p.bins.n) return true;
  for (std::size_t i = 0; i < p.bins.n; ++i) {
    if (x[i] < sec.lo || x[i] > sec.hi) continue;
    const double y = p.depth[i], A = p.S_advective[i], qs = p.discharge[i];
    if (!std::isfinite(y) || !(y > 0.0) || !std::isfinite(A) || !std::isfinite(qs) || qs == 0.0) continue;
    if (A * y / (qs * qs) > kUniformBeta) return false;
  }
  return true;
}
}  // namespace

FluxResiduals flux_residuals(const AveragedProfile& p, double xa, double xb, double rho) {
  FluxResiduals r;
  r.F_over_rho = wall_force_between(p, xa, xb) / rho;
  const auto a = p.bins.index(xa), b = p.bins.index(xb);
  if (!a || !b) return r;
  if (p.S.size() == p.bins.n) r.S = p.S[*a] - p.S[*b] - r.F_over_rho;
  if (p.S_planes.size() == p.bins.n) r.planes = p.S_planes[*a] - p.S_planes[*b] - r.F_over_rho;
  return r;
}

AveragedJump analyse_averaged(const AveragedProfile& p, double q, d::JumpOptions o) {
  // The automatic y1 section ends two standard deviations of the toe's motion upstream of the mean toe
  // (at least one y1), so that the oscillating roller does not enter it, or earlier where the averaged
  // profile leaves its upstream plateau (JumpOptions::plateau_rise).
  if (p.toe_spread > 0.0 && std::isfinite(p.y1_mean) && p.y1_mean > 0.0)
    o.y1_gap = std::max(o.y1_gap, 2.0 * p.toe_spread / p.y1_mean);
  const auto x = p.bins.centres();
  AveragedJump r;
  r.a = d::analyse_jump(x, p.depth, q, o, p.u_s);
  if (!r.a.depths_found) return r;
  // y1 in uniform supercritical flow: where a bin of the automatic section shows the toe's excursions in
  // its velocity profile (Boussinesq beta above kUniformBeta, the report's test, jump_report.hpp), the
  // section moves upstream, bin by bin, to the first span of the same length whose every bin passes;
  // if none does, it stays, and the report warns.
  if (!o.y1_section) {
    const d::Range s0 = r.a.y1_section;
    const double len = s0.hi - s0.lo;
    const double lo_min = o.range ? o.range->lo : x.front();
    double hi = s0.hi;
    bool moved = false;
    while (!uniform_velocity_profile(p, x, {hi - len, hi})) {
      hi -= p.bins.width;
      if (hi - len < lo_min) break;
      moved = true;
    }
    if (moved && hi - len >= lo_min) {
      o.y1_end_max = hi;
      r.a = d::analyse_jump(x, p.depth, q, o, p.u_s);
      if (!r.a.depths_found) return r;
    }
  }
  // The control-volume force: every wall particle between the section middles (obstacle, array, bed).
  const double xa = 0.5 * (r.a.y1_section.lo + r.a.y1_section.hi), xb = 0.5 * (r.a.y2_section.lo + r.a.y2_section.hi);
  r.xa = xa;
  r.xb = xb;
  o.obstacle_force = wall_force_between(p, xa, xb);
  r.a = d::analyse_jump(x, p.depth, q, o, p.u_s);
  // Flux form of the momentum balance between the section middles.
  if (r.a.depths_found && p.S.size() == p.bins.n) {
    if (auto b = p.bins.index(xa)) r.S1 = p.S[*b];
    if (auto b = p.bins.index(xb)) r.S2 = p.S[*b];
  }
  if (r.a.depths_found && p.S_planes.size() == p.bins.n) {
    if (auto b = p.bins.index(xa)) r.P1 = p.S_planes[*b];
    if (auto b = p.bins.index(xb)) r.P2 = p.S_planes[*b];
  }
  if (r.a.depths_found && p.volume_depth.size() == p.bins.n) {
    r.y1_volume = d::section_mean(x, p.volume_depth, r.a.y1_section);
    r.y2_volume = d::section_mean(x, p.volume_depth, r.a.y2_section);
  }
  if (r.a.depths_found && p.mass_depth.size() == p.bins.n) {
    r.y1_mass = d::section_mean(x, p.mass_depth, r.a.y1_section);
    r.y2_mass = d::section_mean(x, p.mass_depth, r.a.y2_section);
  }
  if (r.a.depths_found && p.S_advective.size() == p.bins.n && p.discharge.size() == p.bins.n && p.S.size() == p.bins.n) {
    r.S1_section = d::section_mean(x, p.S, r.a.y1_section);
    r.S2_section = d::section_mean(x, p.S, r.a.y2_section);
    r.A1 = d::section_mean(x, p.S_advective, r.a.y1_section);
    r.A2 = d::section_mean(x, p.S_advective, r.a.y2_section);
    r.q1_section = d::section_mean(x, p.discharge, r.a.y1_section);
    r.q2_section = d::section_mean(x, p.discharge, r.a.y2_section);
  }
  return r;
}

void jump_summary(const AveragedJump& r, double q, double toe_mean, double toe_spread, double c_toe, double g,
                  io::Json& js, std::string& report) {
  const d::JumpAnalysis& a = r.a;
  js["toe_found"] = a.toe_found;
  js["depths_found"] = a.depths_found;
  if (!a.message.empty()) js["message"] = a.message;
  js["x_toe"] = json_num(a.x_toe);
  js["x_toe_spread"] = json_num(toe_spread);
  // A toe that wanders to the gate and back: the time-averaged profile's toe (x_toe) can stand metres
  // from the instantaneous toe's mean (the seed's case at porosity 0.68: 6.1 m against 1.8 m).
  js["x_toe_instantaneous"] = json_num(toe_mean);
  js["y1"] = json_num(a.y1);
  js["y1_section"] = pair(a.y1_section.lo, a.y1_section.hi);
  js["y2"] = json_num(a.y2);
  js["y2_section"] = pair(a.y2_section.lo, a.y2_section.hi);
  js["q"] = json_num(q);
  js["V1"] = json_num(a.V1);
  js["F1"] = json_num(a.F1);
  js["y2_over_y1"] = json_num(a.y2 / a.y1);
  js["y2_over_y1_belanger"] = json_num(a.Y_B);
  js["belanger_deviation"] = json_num(a.belanger_deviation);
  // The toe's drift c over the window (least squares); a jump moving at c is steady in its own frame,
  // where Belanger applies with (V1 - c)/sqrt(g y1).
  const double Y_moving = a.depths_found && std::isfinite(c_toe) ? d::belanger_ratio_moving(a.V1, a.y1, c_toe, g) : std::nan("");
  js["toe_velocity"] = json_num(c_toe);
  js["y2_over_y1_belanger_moving"] = json_num(Y_moving);
  js["belanger_moving_deviation"] = json_num(a.y2 / a.y1 / Y_moving - 1.0);
  js["E1"] = json_num(a.E1);
  js["E2"] = json_num(a.E2);
  js["EL_over_E1"] = json_num(a.EL_over_E1);
  js["EL_over_E1_belanger"] = json_num(a.EL_over_E1_belanger);
  js["jump_length"] = json_num(a.Lj);
  js["jump_length_over_y2"] = json_num(a.Lj / a.y2);
  js["roller_length"] = json_num(a.Lr);
  const double S1 = r.S1, S2 = r.S2;
  io::Json mb = io::Json::object();
  mb["M"] = json_num(a.M);
  mb["F_over_rho"] = json_num(a.F_over_rho);
  mb["residual"] = json_num(a.momentum_residual);
  mb["closure"] = json_num(a.momentum_closure);
  mb["residual_over_S1"] = json_num(a.momentum_residual_rel);
  mb["flux_S1"] = json_num(S1);
  mb["flux_S2"] = json_num(S2);
  mb["flux_residual"] = json_num(S1 - S2 - a.F_over_rho);
  mb["flux_residual_over_S1"] = json_num((S1 - S2 - a.F_over_rho) / S1);
  mb["flux_residual_stderr"] = json_num(r.flux_residual_stderr);
  // The depth form's momentum functions at the sections, M(y) = g y^2/2 + q^2/y (validation-references 1.8),
  // M = M(y1) - M(y2): beside the measured fluxes they show which section breaks the depth form's
  // assumption of uniform velocity and hydrostatic pressure (there M(y) != S).
  const double M1 = a.depths_found ? d::momentum_function(a.y1, q, g) : std::nan("");
  const double M2 = a.depths_found ? d::momentum_function(a.y2, q, g) : std::nan("");
  mb["depth_M1"] = json_num(M1);
  mb["depth_M2"] = json_num(M2);
  const double dev1 = M1 / S1 - 1.0, dev2 = M2 / S2 - 1.0;
  mb["section1_depth_vs_flux"] = json_num(dev1);
  mb["section2_depth_vs_flux"] = json_num(dev2);
  // The method-of-planes flux (SphSystem::plane_stress_x plus the advected momentum): the momentum the
  // discrete fluid carries through each section, so P1 - P2 - F/rho is the discrete momentum conservation
  // of the control volume (steady window); beside it S1 and M(y) show what the particle-pressure
  // estimator and the depth formula miss.
  const double P1 = r.P1, P2 = r.P2;
  const bool planes = std::isfinite(P1) && std::isfinite(P2);
  if (planes) {
    mb["planes_S1"] = P1;
    mb["planes_S2"] = P2;
    mb["planes_residual"] = json_num(P1 - P2 - a.F_over_rho);
    mb["planes_residual_over_F"] = json_num((P1 - P2 - a.F_over_rho) / a.F_over_rho);
    mb["planes_residual_stderr"] = json_num(r.planes_residual_stderr);
    mb["section1_depth_vs_planes"] = json_num(M1 / P1 - 1.0);
    mb["section2_depth_vs_planes"] = json_num(M2 / P2 - 1.0);
  }
  // The depth form with the clear-water depth y_V = sum V_i / w of each bin (the water's volume per unit
  // bed area, the "equivalent clear-water depth" of aerated open-channel flow, Chanson 2009, Eur. J. Mech.
  // B 28:191; Wood 1991, Air entrainment in free-surface flows): an integral of the column that a rough,
  // wavy or splashing surface does not lift, where the surface depth (the top particle + dx/2, a maximum
  // over the bin) does. Against the surface depth it also shows SPH's volume error: downstream of a
  // roller the particles stand wider apart than their continuity densities say (docs/validation.md:
  // y_V/y 0.945 in the free jump's tailwater at y1/dx = 5).
  const double y1v = r.y1_volume, y2v = r.y2_volume;
  const bool volume = std::isfinite(y1v) && std::isfinite(y2v);
  const double Mv1 = volume ? d::momentum_function(y1v, q, g) : std::nan("");
  const double Mv2 = volume ? d::momentum_function(y2v, q, g) : std::nan("");
  if (volume) {
    mb["volume_y1"] = y1v;
    mb["volume_y2"] = y2v;
    mb["volume_M"] = json_num(Mv1 - Mv2);
    mb["volume_residual"] = json_num(Mv1 - Mv2 - a.F_over_rho);
    mb["volume_residual_over_F"] = json_num((Mv1 - Mv2 - a.F_over_rho) / a.F_over_rho);
    if (planes) {
      mb["section1_volume_vs_planes"] = json_num(Mv1 / P1 - 1.0);
      mb["section2_volume_vs_planes"] = json_num(Mv2 / P2 - 1.0);
    }
  }
  // The depth form's error at each section, split exactly: S - M(y) = (S - A - g y^2/2) + (A - q^2/y), the
  // pressure's departure from hydrostatic plus the velocity profile's, with A = sum V u^2 / w the flux's
  // advective part, section means. beta = A y / q_s^2 (q_s the section's measured discharge) is the
  // Boussinesq momentum coefficient (Chow 1959, Open-Channel Hydraulics, section 2-7 and its Table 2-1:
  // 1 for a uniform profile, 1.03-1.07 in regular channels). The depth form with the measured beta,
  // M_beta = g (y1^2 - y2^2)/2 + q^2 (beta1/y1 - beta2/y2) (the momentum principle with beta, Chow 1959,
  // section 3-7), keeps the hydrostatic pressure and takes the velocity profile from the run: what is left
  // of its residual is the pressure's share.
  const bool split = a.depths_found && std::isfinite(r.A1) && std::isfinite(r.A2) && std::isfinite(r.q1_section) &&
                     std::isfinite(r.q2_section) && std::isfinite(r.S1_section) && std::isfinite(r.S2_section);
  const double beta1 = split ? r.A1 * a.y1 / (r.q1_section * r.q1_section) : std::nan("");
  const double beta2 = split ? r.A2 * a.y2 / (r.q2_section * r.q2_section) : std::nan("");
  const double hyd1 = 0.5 * g * a.y1 * a.y1, hyd2 = 0.5 * g * a.y2 * a.y2;
  const double Mb = split ? hyd1 - hyd2 + q * q * (beta1 / a.y1 - beta2 / a.y2) : std::nan("");
  if (split) {
    mb["beta1"] = json_num(beta1);
    mb["beta2"] = json_num(beta2);
    mb["pressure_over_hydrostatic1"] = json_num((r.S1_section - r.A1) / hyd1);
    mb["pressure_over_hydrostatic2"] = json_num((r.S2_section - r.A2) / hyd2);
    mb["section1_pressure_error"] = json_num(r.S1_section - r.A1 - hyd1);
    mb["section2_pressure_error"] = json_num(r.S2_section - r.A2 - hyd2);
    mb["section1_profile_error"] = json_num(r.A1 - q * q / a.y1);
    mb["section2_profile_error"] = json_num(r.A2 - q * q / a.y2);
    mb["beta_M"] = json_num(Mb);
    mb["beta_residual"] = json_num(Mb - a.F_over_rho);
    mb["beta_residual_over_F"] = json_num((Mb - a.F_over_rho) / a.F_over_rho);
    mb["beta_residual_over_S1"] = json_num((Mb - a.F_over_rho) / M1);
  }
  // Belanger with the measured beta (no force): the sequent-depth ratio momentum conservation asks of a
  // jump with these velocity profiles; for a free jump, the reference that does not take beta = 1.
  const double Y_beta = split ? d::belanger_ratio_beta(a.F1, beta1, beta2) : std::nan("");
  if (split) {
    js["y2_over_y1_belanger_beta"] = json_num(Y_beta);
    js["belanger_beta_deviation"] = json_num(a.y2 / a.y1 / Y_beta - 1.0);
  }
  js["momentum_balance"] = mb;
  // The mass depth y_m = sum m_i / (rho0 w): the depth of the section's water at the reference density (its
  // weight per unit bed area over rho0 g). Against the surface depth it is the column's volume error that
  // the particles' own volumes cannot show (they are what is in error): y/y_m - 1 is the fraction of
  // the column the water does not fill (docs/validation.md; numerics.volume_correction).
  const bool mass = std::isfinite(r.y1_mass) && std::isfinite(r.y2_mass);
  if (mass) {
    js["mass_y1"] = r.y1_mass;
    js["mass_y2"] = r.y2_mass;
    js["surface_over_mass_y1"] = json_num(a.y1 / r.y1_mass);
    js["surface_over_mass_y2"] = json_num(a.y2 / r.y2_mass);
  }

  if (!a.depths_found) {
    report += fmt::format("  no jump found: {}\n", a.message);
    return;
  }
  report += fmt::format("  toe at x = {:.3f} m (instantaneous {:.3f} +- {:.3f}); y1 = {:.4f} m, y2 = {:.4f} m, q = {:.4f} m^2/s\n",
                        a.x_toe, toe_mean, toe_spread, a.y1, a.y2, q);
  report += fmt::format("  sections: y1 over [{:.3f}, {:.3f}] m, y2 over [{:.3f}, {:.3f}] m\n", a.y1_section.lo,
                        a.y1_section.hi, a.y2_section.lo, a.y2_section.hi);
  report += fmt::format("  F1 = {:.3f}   y2/y1 = {:.3f}  (Belanger {:.3f}, {:+.1f} %)\n", a.F1, a.y2 / a.y1, a.Y_B,
                        100.0 * a.belanger_deviation);
  if (std::isfinite(Y_moving))
    report += fmt::format("  toe drift {:+.4f} m/s over the window: Belanger in the toe's frame {:.3f} ({:+.1f} %)\n", c_toe,
                          Y_moving, 100.0 * (a.y2 / a.y1 / Y_moving - 1.0));
  report += fmt::format("  E_L/E1 = {:.3f}  (Belanger {:.3f});  jump length {:.3f} m = {:.2f} y2\n", a.EL_over_E1,
                        a.EL_over_E1_belanger, a.Lj, a.Lj / a.y2);
  report += fmt::format("  momentum balance: M = {:.4g} m^3/s^2, F/rho = {:.4g}, residual {:.3g} ({:+.1f} % of S1",
                        a.M, a.F_over_rho, a.momentum_residual, 100.0 * a.momentum_residual_rel);
  report += std::abs(a.F_over_rho) > 0.05 * std::abs(a.M) || std::abs(a.F_over_rho) > 1e-12
                ? fmt::format(", closure {:+.1f} %)\n", 100.0 * a.momentum_closure)
                : ")\n";
  // "+- e": the standard error from the window's batches, where measured.
  auto pm = [](double e) { return std::isfinite(e) ? fmt::format(" +- {:.2g}", e) : std::string(); };
  report += fmt::format("  momentum flux sum V(p/rho + u^2): S1 = {:.4g}, S2 = {:.4g} m^3/s^2, S1 - S2 - F/rho = {:.3g}{} "
                        "({:+.1f} % of S1)\n", S1, S2, S1 - S2 - a.F_over_rho, pm(r.flux_residual_stderr),
                        100.0 * (S1 - S2 - a.F_over_rho) / S1);
  report += fmt::format("  depth form at the sections: M(y1) = {:.4g} ({:+.1f} % of S1), M(y2) = {:.4g} ({:+.1f} % of S2)"
                        "{}\n", M1, 100.0 * dev1, M2, 100.0 * dev2,
                        std::abs(dev1) > kUniformSection || std::abs(dev2) > kUniformSection
                            ? "; a section is not uniform and hydrostatic: trust the flux form"
                            : "");
  if (planes)
    report += fmt::format("  momentum flux through the planes (pair forces + advection): S1 = {:.4g}, S2 = {:.4g} m^3/s^2, "
                          "S1 - S2 - F/rho = {:.3g}{} ({:+.1f} % of F/rho); M(y1) {:+.1f} %, M(y2) {:+.1f} % of them\n",
                          P1, P2, P1 - P2 - a.F_over_rho, pm(r.planes_residual_stderr), 100.0 * (P1 - P2 - a.F_over_rho) / a.F_over_rho,
                          100.0 * (M1 / P1 - 1.0), 100.0 * (M2 / P2 - 1.0));
  if (volume)
    report += fmt::format("  depth form with the clear-water depth sum V/w: y1 = {:.4f} m, y2 = {:.4f} m, M = {:.4g} m^3/s^2, "
                          "M - F/rho = {:.3g} ({:+.1f} % of F/rho){}\n", y1v, y2v, Mv1 - Mv2, Mv1 - Mv2 - a.F_over_rho,
                          100.0 * (Mv1 - Mv2 - a.F_over_rho) / a.F_over_rho,
                          planes ? fmt::format("; M(y1) {:+.1f} %, M(y2) {:+.1f} % of the planes' fluxes", 100.0 * (Mv1 / P1 - 1.0),
                                               100.0 * (Mv2 / P2 - 1.0))
                                 : std::string());
  if (split)
    report += fmt::format("  velocity profile and pressure at the sections: beta1 = {:.4f}, beta2 = {:.4f}; pressure over "
                          "hydrostatic {:.4f}, {:.4f}; depth form with beta: M = {:.4g} m^3/s^2, M - F/rho = {:.3g} "
                          "({:+.1f} % of F/rho, {:+.1f} % of S1); Belanger with beta {:.3f} (y2/y1 {:+.1f} %)\n", beta1, beta2,
                          (r.S1_section - r.A1) / hyd1, (r.S2_section - r.A2) / hyd2, Mb, Mb - a.F_over_rho,
                          100.0 * (Mb - a.F_over_rho) / a.F_over_rho, 100.0 * (Mb - a.F_over_rho) / M1,
                          Y_beta, 100.0 * (a.y2 / a.y1 / Y_beta - 1.0));
  if (mass)
    report += fmt::format("  mass depth sum m/(rho0 w): y1 = {:.4f} m, y2 = {:.4f} m; the surface depth stands {:+.1f} %, "
                          "{:+.1f} % above it\n", r.y1_mass, r.y2_mass, 100.0 * (a.y1 / r.y1_mass - 1.0),
                          100.0 * (a.y2 / r.y2_mass - 1.0));
}

}  // namespace froude
