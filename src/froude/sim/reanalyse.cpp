#include "froude/sim/reanalyse.hpp"

#include <fmt/format.h>

#include <cmath>

#include "froude/case/parse.hpp"
#include "froude/core/error.hpp"
#include "froude/diagnostics/jump.hpp"
#include "froude/io/csv.hpp"
#include "froude/sim/averaged_jump.hpp"
#include "froude/sim/simulation.hpp"

namespace froude {

namespace d = diagnostics;

namespace {

io::CsvTable read_run_csv(const std::filesystem::path& dir, const char* name, const char* why) {
  const auto f = dir / name;
  if (!std::filesystem::exists(f))
    throw Error(fmt::format("'{}' has no {} ({}); is it the output folder of a finished flume run?", dir.string(), name, why));
  return io::read_csv(f);
}

}  // namespace

Reanalysis reanalyse_run(const std::filesystem::path& dir, const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) {
    const std::string key = o.substr(0, o.find('='));
    if (key != "jump.y1_section" && key != "jump.y2_section")
      throw CaseError(key, "cannot be changed by analyse, which re-reads the run's averages; allowed: jump.y1_section, "
                           "jump.y2_section (run the case again for any other key)");
  }
  const auto resolved = dir / "resolved.toml";
  if (!std::filesystem::exists(resolved))
    throw Error(fmt::format("'{}' has no resolved.toml; is it the output folder of a froude run?", dir.string()));
  const CaseSpec spec = parse_case_file(resolved.string(), overrides);
  if (!spec.flume) throw Error(fmt::format("'{}' is not a flume run (its case has no [flume]): no jump to analyse", dir.string()));

  // The run's bins, as JumpMonitor builds them; the profile file must have one row per bin.
  const Simulation sim(spec);
  const auto& L = *sim.derived().flume;
  AveragedProfile p;
  p.bins = jump_bins(spec, L.basin_x0, L.basin_x1);
  const auto prof = read_run_csv(dir, "jump_profile.csv", "the time-averaged profile, written at the end of a flume run");
  if (prof.rows() != p.bins.n || std::abs(prof.col("x")[0] - p.bins.centre(0)) > 1e-6 * p.bins.width)
    throw Error(fmt::format("'{}': jump_profile.csv has {} rows from x = {}, the case's bins are {} from x = {}",
                            dir.string(), prof.rows(), prof.rows() ? prof.col("x")[0] : 0.0, p.bins.n, p.bins.centre(0)));
  p.depth = prof.col("depth_mean");
  p.u_s = prof.col("surface_u_mean");
  p.S = prof.col("momentum_flux_mean");
  if (prof.has("momentum_flux_planes_mean")) p.S_planes = prof.col("momentum_flux_planes_mean");  // older runs lack it
  if (prof.has("volume_depth_mean")) p.volume_depth = prof.col("volume_depth_mean");  // older runs lack it
  if (prof.has("mass_depth_mean")) p.mass_depth = prof.col("mass_depth_mean");
  if (prof.has("momentum_flux_advective_mean")) p.S_advective = prof.col("momentum_flux_advective_mean");
  p.discharge = prof.col("discharge_mean");
  const auto wf = read_run_csv(dir, "wall_forces_mean.csv", "the mean wall forces, written at the end of a flume run by this version; older runs lack it: run the case again");
  p.wall_x = wf.col("x");
  p.wall_fx = wf.col("fx_mean");

  // The window's samples (series rows from time.average_from on): the toe's spread and drift, y1's mean,
  // the inflow velocity when a control moved it.
  const auto ser = read_run_csv(dir, "series.csv", "the time series");
  d::RunningStats toe, y1, vin;
  d::LinearTrend trend;
  const bool has_vin = ser.has("inlet_velocity");
  double t_first = std::nan(""), t_last = std::nan("");
  std::size_t n = 0;
  for (std::size_t i = 0; i < ser.rows(); ++i) {
    const double t = ser.col("time")[i];
    if (!(t >= spec.average_from)) continue;
    if (n++ == 0) t_first = t;
    t_last = t;
    const double xt = ser.col("jump_toe")[i], yv = ser.col("jump_y1")[i];
    if (std::isfinite(xt)) toe.add(xt);
    trend.add(t, xt);
    if (std::isfinite(yv)) y1.add(yv);
    if (has_vin && std::isfinite(ser.col("inlet_velocity")[i])) vin.add(ser.col("inlet_velocity")[i]);
  }
  if (n == 0) throw Error(fmt::format("'{}': series.csv has no sample at or after time.average_from = {} s", dir.string(), spec.average_from));
  p.toe_spread = toe.count() > 1 ? toe.stddev() : 0.0;
  p.y1_mean = y1.count() ? y1.mean() : std::nan("");

  const d::JumpOptions o = jump_options(spec, sim.derived().g);
  // q: the inlet's (the window's mean inflow if a control moved it), or the averaged discharge in the bin at
  // the y1 section's middle (the run itself averages the instantaneous discharge there, at its own section).
  double q = L.q;
  std::string q_source = "inlet";
  if (L.q > 0.0 && vin.count()) {
    q = vin.mean() * L.in_depth;
    q_source = "inlet (mean over the window)";
  } else if (!(L.q > 0.0)) {
    const AveragedJump first = analyse_averaged(p, 1.0, o);
    q = std::nan("");
    if (first.a.depths_found)
      if (auto b = p.bins.index(0.5 * (first.a.y1_section.lo + first.a.y1_section.hi))) q = p.discharge[*b];
    q_source = "averaged discharge at the y1 section's middle";
  }
  const AveragedJump r = analyse_averaged(p, q, o);

  Reanalysis out;
  out.json = io::Json::object();
  out.report = fmt::format("hydraulic jump re-analysed from {} (averages over {} samples, t = {:.3g}..{:.3g} s):\n", dir.string(), n,
                           t_first, t_last);
  jump_summary(r, q, p.toe_spread, trend.slope(), o.g, out.json, out.report);
  out.json["q_source"] = q_source;
  out.json["samples"] = static_cast<double>(n);
  return out;
}

}  // namespace froude
