#include "froude/flume/reanalyse.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "froude/case/parse.hpp"
#include "froude/core/error.hpp"
#include "froude/flume/jump.hpp"
#include "froude/io/csv.hpp"
#include "froude/io/fnv_hash.hpp"
#include "froude/io/json_read.hpp"
#include "froude/flume/averaged_jump.hpp"
#include "froude/engine/simulation.hpp"
#include "froude/flume/flume_scene.hpp"

namespace froude {

namespace d = diagnostics;
namespace fs = std::filesystem;

namespace {

// Two times the run wrote with 10 significant digits (CSV) and 17 (JSON): equal within the CSV's rounding.
bool same_time(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)}); }

// A CSV file of the run, every column it needs present; errors name the file.
class RunCsv {
 public:
  RunCsv(const fs::path& dir, const char* name, const char* why) : name_(name) {
    const auto f = dir / name;
    if (!fs::exists(f))
      throw RunFolderError(fmt::format("'{}' has no {} ({}); is it the output folder of a finished flume run?",
                                       dir.string(), name, why));
    try {
      t_ = io::read_csv(f);
    } catch (const Error& e) {
      throw RunFolderError(fmt::format("{}: {}", name, e.what()));
    }
  }
  const std::vector<double>& col(const char* c) const {
    if (!t_.has(c)) throw RunFolderError(fmt::format("{}: no column '{}' (a file of another kind, or cut short)", name_, c));
    return t_.col(c);
  }
  bool has(const char* c) const { return t_.has(c); }
  std::size_t rows() const { return t_.rows(); }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  io::CsvTable t_;
};

std::string read_text(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The file's data rows against summary.json's file_rows (runs written before it lack the record).
void check_rows(const io::Json* summary, const RunCsv& f) {
  const double want = io::number_at(summary, {"file_rows", f.name().c_str()});
  if (!std::isfinite(want)) return;
  if (static_cast<double>(f.rows()) != want)
    throw RunFolderError(fmt::format("{} has {} data rows; the run wrote {} (summary.json file_rows): the file was cut "
                                     "short, edited or comes from another run",
                                     f.name(), f.rows(), want));
}

}  // namespace

Reanalysis reanalyse_run(const fs::path& dir, const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) {
    const std::string key = o.substr(0, o.find('='));
    if (key != "jump.y1_section" && key != "jump.y2_section")
      throw CaseError(key, "cannot be changed by analyse, which re-reads the run's averages; allowed: jump.y1_section, "
                           "jump.y2_section (run the case again for any other key)");
  }
  Reanalysis out;
  const auto resolved = dir / "resolved.toml";
  if (!fs::exists(resolved))
    throw RunFolderError(fmt::format("'{}' has no resolved.toml; is it the output folder of a froude run?", dir.string()));

  // summary.json: the run's record of what it wrote (checked first: a resolved.toml of another run is
  // refused before its case is built).
  io::Json summary;
  const io::Json* sum = nullptr;
  if (fs::exists(dir / "summary.json")) {
    try {
      summary = io::read_json_file(dir / "summary.json");
    } catch (const Error& e) {
      throw RunFolderError(fmt::format("summary.json: {}", e.what()));
    }
    if (summary.kind() != io::Json::Kind::Object) throw RunFolderError("summary.json: not a JSON object");
    sum = &summary;
    const io::Json* st = summary.find("status");
    const std::string status = st && st->kind() == io::Json::Kind::String ? st->as_string() : std::string("?");
    if (status == "running" || status == "failed")
      throw RunFolderError(fmt::format("summary.json: status '{}': the run did not finish (killed, or stopped by an "
                                       "error), so the averages are not its own",
                                       status));
    if (status != "completed")
      out.warnings.push_back(fmt::format("summary.json: status '{}': the averages are over the run up to its stop", status));
    const io::Json* h = summary.find("resolved_fnv1a64");
    if (h && h->kind() == io::Json::Kind::String) {
      if (io::fnv1a64_hex(read_text(resolved)) != h->as_string())
        throw RunFolderError("resolved.toml is not the file this run wrote (its FNV-1a hash differs from summary.json's "
                             "resolved_fnv1a64): edited, or from another run");
    } else {
      out.warnings.push_back("summary.json has no resolved_fnv1a64 (a run of an older version): resolved.toml and the "
                             "CSV rows cannot be checked against the run's record");
    }
  } else {
    out.warnings.push_back("no summary.json: cannot check that the files belong to one run");
  }

  CaseSpec spec;
  try {
    (void)parse_case_file(resolved.string(), {});
  } catch (const CaseError& e) {
    throw RunFolderError(fmt::format("resolved.toml: {}", e.what()));
  }
  spec = parse_case_file(resolved.string(), overrides);  // now only the overrides can be wrong
  if (!spec.flume) throw RunFolderError(fmt::format("'{}' is not a flume run (its case has no [flume]): no jump to analyse", dir.string()));
  if (sum) {
    const io::Json* name = summary.find("case");
    if (name && name->kind() == io::Json::Kind::String && name->as_string() != spec.name)
      throw RunFolderError(fmt::format("summary.json is of case '{}', resolved.toml of case '{}': not one run",
                                       name->as_string(), spec.name));
  }

  // The run's bins, as JumpMonitor builds them; the profile file must have one row per bin.
  const FlumeScene flume = flume_scene(spec);
  const Simulation sim(spec, flume.scene);
  if (sum) {
    const double nw = io::number_at(sum, {"wall_particles"});
    if (std::isfinite(nw) && nw != static_cast<double>(sim.derived().n_wall))
      throw RunFolderError(fmt::format("summary.json has {} wall particles; the case in resolved.toml builds {}: not one run",
                                       nw, sim.derived().n_wall));
  }
  const auto& L = *flume.layout;
  AveragedProfile p;
  p.bins = jump_bins(spec, L.basin_x0, L.basin_x1);
  const RunCsv prof(dir, "jump_profile.csv", "the time-averaged profile, written at the end of a flume run");
  check_rows(sum, prof);
  if (prof.rows() != p.bins.n || std::abs(prof.col("x")[0] - p.bins.centre(0)) > 1e-6 * p.bins.width)
    throw RunFolderError(fmt::format("jump_profile.csv has {} rows from x = {}, the case's bins are {} from x = {}",
                                     prof.rows(), prof.rows() ? prof.col("x")[0] : 0.0, p.bins.n, p.bins.centre(0)));
  p.depth = prof.col("depth_mean");
  p.u_s = prof.col("surface_u_mean");
  p.S = prof.col("momentum_flux_mean");
  if (prof.has("momentum_flux_planes_mean")) p.S_planes = prof.col("momentum_flux_planes_mean");  // older runs lack it
  if (prof.has("volume_depth_mean")) p.volume_depth = prof.col("volume_depth_mean");  // older runs lack it
  if (prof.has("mass_depth_mean")) p.mass_depth = prof.col("mass_depth_mean");
  if (prof.has("momentum_flux_advective_mean")) p.S_advective = prof.col("momentum_flux_advective_mean");
  p.discharge = prof.col("discharge_mean");
  const RunCsv wf(dir, "wall_forces_mean.csv",
                  "the mean wall forces, written at the end of a flume run by this version; older runs lack it: run the case again");
  check_rows(sum, wf);
  // One row a wall particle, whatever the record says: a file with rows missing changes F/rho.
  if (wf.rows() != sim.derived().n_wall)
    throw RunFolderError(fmt::format("wall_forces_mean.csv has {} rows; the case in resolved.toml builds {} wall particles "
                                     "(one row each): the file was cut short or comes from another run",
                                     wf.rows(), sim.derived().n_wall));
  p.wall_x = wf.col("x");
  p.wall_fx = wf.col("fx_mean");

  // The window's samples (series rows from time.average_from on): the toe's spread and drift, y1's mean,
  // the inflow velocity when a control moved it.
  const RunCsv ser(dir, "series.csv", "the time series");
  check_rows(sum, ser);
  const auto& time = ser.col("time");
  const auto& toe_col = ser.col("jump_toe");
  const auto& y1_col = ser.col("jump_y1");
  for (std::size_t i = 0; i < time.size(); ++i)
    if (!std::isfinite(time[i]) || (i > 0 && !(time[i] > time[i - 1])))
      throw RunFolderError(fmt::format("series.csv: row {} has time {} after {}: the times must increase (rows of two "
                                       "runs, or edited)",
                                       i + 1, time[i], i > 0 ? time[i - 1] : 0.0));
  if (sum && !time.empty()) {
    const double last = io::number_at(sum, {"series_time_last"});
    if (std::isfinite(last) && !same_time(last, time.back()))
      throw RunFolderError(fmt::format("series.csv ends at t = {} s; the run's last row was at t = {} s (summary.json "
                                       "series_time_last): cut short or from another run",
                                       time.back(), last));
  }
  d::RunningStats toe, y1, vin;
  d::LinearTrend trend;
  const std::vector<double>* vin_col = ser.has("inlet_velocity") ? &ser.col("inlet_velocity") : nullptr;
  double t_first = std::nan(""), t_last = std::nan("");
  std::size_t n = 0;
  for (std::size_t i = 0; i < ser.rows(); ++i) {
    const double t = time[i];
    if (!(t >= spec.average_from)) continue;
    if (n++ == 0) t_first = t;
    t_last = t;
    const double xt = toe_col[i], yv = y1_col[i];
    if (std::isfinite(xt)) toe.add(xt);
    trend.add(t, xt);
    if (std::isfinite(yv)) y1.add(yv);
    if (vin_col && std::isfinite((*vin_col)[i])) vin.add((*vin_col)[i]);
  }
  if (n == 0) throw RunFolderError(fmt::format("series.csv has no sample at or after time.average_from = {} s", spec.average_from));
  if (sum) {
    const double samples = io::number_at(sum, {"jump", "samples"});
    const io::Json* jb = summary.find("jump");
    const io::Json* jw = jb ? jb->find("window") : nullptr;
    const bool pair = jw && jw->kind() == io::Json::Kind::Array && jw->size() == 2;
    const double w0 = pair ? io::number_at(&jw->at(0), {}) : std::nan("");
    const double w1 = pair ? io::number_at(&jw->at(1), {}) : std::nan("");
    if (std::isfinite(samples) && samples != static_cast<double>(n))
      throw RunFolderError(fmt::format("series.csv has {} samples from time.average_from = {} s; the run averaged {} "
                                       "(summary.json jump.samples): the averages and the series are not of one run",
                                       n, spec.average_from, samples));
    if (std::isfinite(w0) && std::isfinite(w1) && !(same_time(w0, t_first) && same_time(w1, t_last)))
      throw RunFolderError(fmt::format("series.csv's averaging window is t = {}..{} s; the run's was {}..{} s "
                                       "(summary.json jump.window): not one run",
                                       t_first, t_last, w0, w1));
  }
  p.toe_spread = toe.count() > 1 ? toe.stddev() : 0.0;
  p.toe_mean = toe.count() ? toe.mean() : std::nan("");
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

  out.json = io::Json::object();
  out.report = fmt::format("hydraulic jump re-analysed from {} (averages over {} samples, t = {:.3g}..{:.3g} s):\n", dir.string(), n,
                           t_first, t_last);
  jump_summary(r, q, p.toe_mean, p.toe_spread, trend.slope(), o.g, out.json, out.report);
  out.json["q_source"] = q_source;
  out.json["samples"] = static_cast<double>(n);
  return out;
}

}  // namespace froude
