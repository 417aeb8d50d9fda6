#include "froude/flume/jump_report.hpp"

#include <fmt/format.h>

#include <initializer_list>

#include "froude/flume/jump.hpp"
#include "froude/io/json_read.hpp"

namespace froude {
namespace {

double num(const io::Json* j, std::initializer_list<const char*> path) { return io::number_at(j, path); }

std::string f3(double v) { return std::isfinite(v) ? fmt::format("{:.3g}", v) : "n/a"; }
std::string f4(double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : "n/a"; }

}  // namespace

JumpContext jump_context(const CaseSpec& s) {
  JumpContext c;
  c.g = std::hypot(s.gravity[0], s.gravity[1]);
  // Laminar viscosity at the wall, Monaghan-Kos wall friction, or the SPS stress next to the bed.
  c.bed_shear_modelled =
      s.laminar_viscosity > 0.0 || s.walls == WallKind::monaghan_kos || s.turbulence == Turbulence::sps;
  if (s.refine_coarse_ratio > 1) {
    if (s.refine_x_min) c.fine_x_min = *s.refine_x_min;
    if (s.refine_x_max) c.fine_x_max = *s.refine_x_max;
  }
  if (!s.flume) return c;
  const Flume& f = *s.flume;
  if (f.inlet) c.F1_asked = f.inlet->velocity / std::sqrt(c.g * f.inlet->depth);
  if (f.outlet && f.outlet->hold_toe_at) c.toe_target = *f.outlet->hold_toe_at;
  if (f.tailgate && f.tailgate->hold_toe_at) c.toe_target = *f.tailgate->hold_toe_at;
  if (f.inlet && f.inlet->hold_toe_at) c.toe_target = *f.inlet->hold_toe_at;
  if (f.porous) {
    c.porosity_asked = f.porous->porosity;
    c.array_x = f.porous->x;
    c.array_length = f.porous->length;
  } else if (f.obstacle) {
    c.porosity_asked = 0.0;
    c.array_x = f.obstacle->x;
    c.array_length = f.obstacle->thickness;
  }
  return c;
}

JumpVerdict judge_jump(const io::Json& j, const JumpContext& c) {
  JumpVerdict v;
  const double y1 = num(&j, {"y1"}), F1 = num(&j, {"F1"}), x_toe = num(&j, {"x_toe"});
  const double out_in = num(&j, {"mass_balance", "window_out_over_in"}), drift = num(&j, {"toe_velocity"});
  // No jump found in the averaged profile (summary's depths_found false): nothing stands to be steady,
  // whatever the window's books say (a roller drowned at the gate can hold them).
  const io::Json* found = j.find("depths_found");
  const bool jump_found = !found || found->kind() != io::Json::Kind::Bool || found->as_bool();
  v.steady = jump_found && c.status == "completed" && steady_window(out_in, drift, y1, c.g);
  auto& w = v.warnings;
  if (c.status != "completed") w.push_back("run " + c.status);
  const double samples = num(&j, {"samples"});
  if (!(samples >= kMinSamples))
    w.push_back(fmt::format("only {} samples in the averaging window (at least {}: time.average_from, time.series_interval)",
                            f3(samples), kMinSamples));
  if (const io::Json* m = j.find("message"); m && m->kind() == io::Json::Kind::String) w.push_back(m->as_string());
  if (!v.steady && jump_found && c.status == "completed")
    w.push_back(fmt::format("not steady: outflow/inflow {} over the window, toe drift {} m/s (run longer or average later)",
                            f4(out_in), f3(drift)));
  if (std::isfinite(c.toe_target) && std::isfinite(x_toe) && std::isfinite(y1) &&
      std::abs(x_toe - c.toe_target) > kToeTolerance_y1 * y1)
    w.push_back(fmt::format("toe at {} m, off its target {} m", f3(x_toe), f3(c.toe_target)));
  if (c.porosity_asked < 1.0 && std::isfinite(c.array_x) && std::isfinite(x_toe) && std::isfinite(y1) &&
      (x_toe < c.array_x - kToeTolerance_y1 * y1 || x_toe > c.array_x + c.array_length))
    w.push_back(fmt::format("toe off the array ({} m; the array spans {}-{} m)", f3(x_toe), f3(c.array_x),
                            f3(c.array_x + c.array_length)));
  if (std::isfinite(F1) && std::isfinite(c.F1_asked) && std::abs(F1 / c.F1_asked - 1.0) > kF1Tolerance)
    w.push_back(fmt::format("measured F1 {} is {:+.0f} % from the inflow's {}", f3(F1), 100.0 * (F1 / c.F1_asked - 1.0),
                            f3(c.F1_asked)));
  const double beta1 = num(&j, {"momentum_balance", "beta1"}), p1 = num(&j, {"momentum_balance", "pressure_over_hydrostatic1"});
  if ((std::isfinite(beta1) && beta1 > kUniformBeta) || (std::isfinite(p1) && p1 < kUniformPressure))
    w.push_back(fmt::format("the y1 section is not in uniform supercritical flow (beta1 = {}, pressure {} of hydrostatic): "
                            "y1 and F1 are unreliable; set jump.y1_section upstream of the toe",
                            f3(beta1), f3(p1)));
  // The jump outside the window where variable resolution is verified: the roller's end (else the jump's)
  // kRollerMargin_y2 y2 short of the window's downstream end, the toe's wander inside its upstream end.
  const double y2 = num(&j, {"y2"}), spread = num(&j, {"x_toe_spread"});
  const double Lr = num(&j, {"roller_length"}), Lj = num(&j, {"jump_length"});
  const double reach = x_toe + (std::isfinite(Lr) ? Lr : Lj);
  const auto near_fine_end = [&](double x) {
    return std::isfinite(c.fine_x_max) && std::isfinite(x) && std::isfinite(y2) && x + kRollerMargin_y2 * y2 > c.fine_x_max;
  };
  if (near_fine_end(reach))
    w.push_back(fmt::format("the {} reaches {} m, within {} y2 of the fine window's end at {} m "
                            "(numerics.refinement.x_max): variable resolution is verified with the roller inside it",
                            std::isfinite(Lr) ? "roller" : "jump (no roller found)", f3(reach), f3(kRollerMargin_y2),
                            f3(c.fine_x_max)));
  // The obstacle's lee outside the window: its end kRollerMargin_y2 y2 short of the window's end. With the
  // porous check's interface 0.3 m (1.2 y2) past its array, E_L/E1 moved 0.8 of the uniform run's spread,
  // 34 times as far as with the lee inside (docs/validation.md, the interface in the array's lee).
  const double array_end = c.array_x + c.array_length;
  if (c.porosity_asked < 1.0 && near_fine_end(array_end))
    w.push_back(fmt::format("the obstacle's lee (its end at {} m) lies within {} y2 of the fine window's end at {} m "
                            "(numerics.refinement.x_max): variable resolution is verified with the lee inside it",
                            f3(array_end), f3(kRollerMargin_y2), f3(c.fine_x_max)));
  if (std::isfinite(c.fine_x_min) && std::isfinite(x_toe) && x_toe - (std::isfinite(spread) ? spread : 0.0) < c.fine_x_min)
    w.push_back(fmt::format("the toe ({} m) wanders upstream of the fine window's start at {} m "
                            "(numerics.refinement.x_min): variable resolution is verified with the toe inside it",
                            f3(x_toe), f3(c.fine_x_min)));
  // A toe control held at a limit of its range for most of the window cannot bring the toe to its
  // target: at the low end with an obstacle, the obstacle (not the tailwater) sets where the jump stands.
  const double lo = num(&j, {"toe_control_at_low_limit"}), hi = num(&j, {"toe_control_at_high_limit"});
  const io::Json* tc = j.find("toe_control");
  const bool outlet = tc && tc->kind() == io::Json::Kind::String && tc->as_string() == "outlet";
  if (std::isfinite(lo) && lo > kControlLimitShare)
    w.push_back(fmt::format("the toe control stayed at its lower limit for {:.0f} % of the window ({}): the {} cannot "
                            "bring the toe to its target{}",
                            100.0 * lo,
                            outlet ? fmt::format("tailwater {} of its start", f3(kOutletDepthMin))
                                   : fmt::format("V1 {} of the case's", f3(kInletVelocityMin)),
                            outlet ? "tailwater" : "inflow",
                            outlet && c.porosity_asked < 1.0 ? "; the obstacle forces the jump upstream of it (docs/study-results.md)"
                                                             : ""));
  if (std::isfinite(hi) && hi > kControlLimitShare)
    w.push_back(fmt::format("the toe control stayed at its upper limit for {:.0f} % of the window ({}): start it {}",
                            100.0 * hi,
                            outlet ? fmt::format("tailwater {} of its start", f3(kOutletDepthMax))
                                   : fmt::format("V1 {} of the case's", f3(kInletVelocityMax)),
                            outlet ? "higher (flume.outlet.depth or belanger_fraction)" : "from a higher flume.inlet.froude"));
  // A tailwater below the critical depth y_c = (q^2/g)^(1/3) (Chow 1959, section 3-2) is not a
  // subcritical tailwater: the basin's outflow is supercritical there, and the outlet no longer holds
  // the jump (the toe control, at its floor, can drive y_t below y_c).
  const double yt = num(&j, {"basin_tailwater_depth"}), qj = num(&j, {"q"});
  const double yc = qj > 0.0 ? diagnostics::critical_depth(qj, c.g) : std::nan("");
  if (std::isfinite(yt) && std::isfinite(yc) && yt < yc)
    w.push_back(fmt::format("the tailwater ({} m) is below the critical depth ({} m): the basin's outflow is "
                            "supercritical and the outlet does not hold the jump",
                            f3(yt), f3(yc)));
  if (!c.bed_shear_modelled)
    w.push_back("bed shear unavailable: no modelled stress (physics.laminar_viscosity, physics.turbulence = \"sps\"); "
                "bed_shear.csv's tau_av_mean is what the artificial viscosity transmits (numerical)");
  return v;
}

std::string engineer_report(const io::Json& j, const JumpContext& c, const JumpVerdict& v) {
  const io::Json* win = j.find("window");
  double t0 = std::nan(""), t1 = std::nan("");
  if (win && win->kind() == io::Json::Kind::Array && win->size() == 2) {
    t0 = win->at(0).kind() == io::Json::Kind::Number ? win->at(0).as_number() : t0;
    t1 = win->at(1).kind() == io::Json::Kind::Number ? win->at(1).as_number() : t1;
  }
  std::string r = fmt::format("hydraulic jump, averaged over {} samples (t = {}..{} s):\n", f3(num(&j, {"samples"})), f3(t0), f3(t1));
  const double ratio = num(&j, {"y2_over_y1"}), YB = num(&j, {"y2_over_y1_belanger"}), y2 = num(&j, {"y2"});
  r += fmt::format("  inflow   F1 = {} (inflow {}), y1 = {} m, V1 = {} m/s, q = {} m^2/s\n", f3(num(&j, {"F1"})),
                   f3(c.F1_asked), f4(num(&j, {"y1"})), f3(num(&j, {"V1"})), f3(num(&j, {"q"})));
  r += fmt::format("  depths   y2 = {} m, y2/y1 = {} (Belanger {}: {})\n", f4(y2), f3(ratio), f3(YB),
                   std::isfinite(ratio / YB) ? fmt::format("{:+.1f} %", 100.0 * (ratio / YB - 1.0)) : "n/a");
  const double basin = num(&j, {"basin_EL_over_E_in"});
  r += fmt::format("  energy   E_L/E1 = {} (a free jump at this F1: {}){}\n", f3(num(&j, {"EL_over_E1"})),
                   f3(num(&j, {"EL_over_E1_belanger"})),
                   std::isfinite(basin) ? fmt::format("; the basin, inflow to tailwater: {}", f3(basin)) : std::string());
  const double Lj = num(&j, {"jump_length"});
  r += fmt::format("  length   L_j = {} m = {} y2 (classical free jump about 6 y2); roller {} m\n", f3(Lj), f3(Lj / y2),
                   f3(num(&j, {"roller_length"})));
  // The time-averaged profile's toe, and the instantaneous toe's mean and spread (metres apart when it
  // wanders to the gate and back).
  r += fmt::format("  toe      x = {} m (instantaneous {} +- {} m)", f3(num(&j, {"x_toe"})),
                   f3(num(&j, {"x_toe_instantaneous"})), f3(num(&j, {"x_toe_spread"})));
  r += std::isfinite(c.toe_target) ? fmt::format(", held at {} m", f3(c.toe_target)) : std::string();
  r += std::isfinite(c.array_x) ? fmt::format(" (array {}-{} m)\n", f3(c.array_x), f3(c.array_x + c.array_length)) : "\n";
  if (const io::Json* p = j.find("porous")) {
    const double built = num(p, {"porosity_geometric"}), n = num(p, {"cylinders"});
    r += n > 0 ? fmt::format("  array    porosity {} built (asked {}): {} cylinders in {} staggered rows\n", f3(built),
                             f3(c.porosity_asked), f3(n), f3(num(p, {"rows"})))
               : fmt::format("  array    porosity {}: a solid block\n", f3(built));
  }
  const double stopped = num(&j, {"stopped_when_steady"});
  r += fmt::format("  steady   {} (outflow/inflow {}, toe drift {} m/s){}\n", v.steady ? "yes" : "no",
                   f4(num(&j, {"mass_balance", "window_out_over_in"})), f3(num(&j, {"toe_velocity"})),
                   std::isfinite(stopped) ? fmt::format("; run ended once steady, t = {} s", f3(stopped)) : "");
  for (const auto& w : v.warnings) r += "  warning: " + w + "\n";
  return r;
}

}  // namespace froude
