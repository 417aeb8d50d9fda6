#include "froude/study/study_table.hpp"

#include <fmt/format.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <initializer_list>

#include "froude/core/error.hpp"
#include "froude/io/atomic_file.hpp"
#include "froude/io/csv.hpp"
#include "froude/io/json_read.hpp"
#include "froude/flume/jump_report.hpp"

namespace froude::study {
namespace {

namespace fs = std::filesystem;

double num(const io::Json* j, std::initializer_list<const char*> path) { return io::number_at(j, path); }

std::string fmt_num(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : "nan"; }

// A CSV field: quoted when it holds a comma, a quote or a line break (RFC 4180).
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// The value a case asked for a key: the last override naming it, else NaN.
double asked(const StudyCase& c, std::string_view key) {
  double v = std::nan("");
  for (const auto& o : c.overrides)
    if (o.size() > key.size() && o.compare(0, key.size(), key) == 0 && o[key.size()] == '=') {
      char* end = nullptr;
      const std::string text = o.substr(key.size() + 1);
      const double x = std::strtod(text.c_str(), &end);
      if (end != text.c_str()) v = x;
    }
  return v;
}

}  // namespace

std::vector<Column> study_columns(const StudySpec& study) {
  std::vector<Column> c = {{"case", "-", "case id (folder under cases/)"},
                           {"status", "-", "pending, running, completed, unstable, interrupted or failed"},
                           {"steady", "-", "yes: outflow/inflow over the window within 3 % and toe drift below 0.05 sqrt(g y1)"}};
  for (const auto& k : study.factor_keys) c.push_back({k, "as the case key", "study factor"});
  const std::vector<Column> rest = {
      {"porosity_asked", "-", "porosity of the case (flume.porous.porosity; 0 solid block, 1 no obstacle)"},
      {"porosity_built", "-", "porosity of the built array, 1 - N pi D^2 / (4 L H) (seed eq. 18)"},
      {"porosity_fluid", "-", "fluid particles in the array's region at t = 0 over its lattice sites (the walls' particle gap included)"},
      {"F1_asked", "-", "inflow Froude number asked (flume.inlet.froude, or V1/sqrt(g y1) of the inlet)"},
      {"F1", "-", "Froude number measured at the y1 section, time-averaged"},
      {"F1_spread", "-", "standard deviation of F1 over the averaging window"},
      {"y1", "m", "supercritical depth at the y1 section, time-averaged"},
      {"y2", "m", "subcritical depth at the y2 section, time-averaged"},
      {"y2_over_y1", "-", "conjugate depth ratio"},
      {"y2_over_y1_spread", "-", "its standard deviation over the window"},
      {"y2_over_y1_belanger", "-", "Belanger's ratio (sqrt(1 + 8 F1^2) - 1)/2 at the measured F1"},
      {"EL_over_E1", "-", "energy loss (E1 - E2)/E1, E = y + V^2/(2g)"},
      {"EL_over_E1_spread", "-", "its standard deviation over the window"},
      {"EL_over_E1_belanger", "-", "the free jump's loss at Belanger's ratio"},
      {"basin_EL_over_E_in", "-", "the basin's loss (E_in - E_t)/E_in from the inlet to the tailwater at the outlet's gauge, "
                                  "with or without a free jump (a submerged or drowned one too)"},
      {"jump_length", "m", "jump length L_j (toe to the end of the surface's rise)"},
      {"roller_length", "m", "roller length L_r"},
      {"Lj_over_y2", "-", "L_j / y2 (about 6 for a classical free jump)"},
      {"x_toe", "m", "toe of the time-averaged depth profile"},
      {"x_toe_instantaneous", "m", "the instantaneous toe's mean over the window"},
      {"x_toe_spread", "m", "the instantaneous toe's standard deviation over the window"},
      {"toe_target", "m", "where the toe control holds the toe"},
      {"array_x", "m", "upstream face of the array or block"},
      {"array_length", "m", "its length along the flow"},
      {"tau_up_max", "Pa", "largest |modelled bed shear| (laminar + SPS, bed_shear.csv tau_model_mean) between the y1 section and the array"},
      {"tau_up_mean", "Pa", "mean bed shear there"},
      {"tau_down_max", "Pa", "largest |bed shear| between the array's end and the y2 section"},
      {"tau_down_mean", "Pa", "mean bed shear there"},
      {"fluid_particles", "-", "fluid particles at t = 0"},
      {"wall_particles", "-", "wall particles"},
      {"wall_seconds", "s", "wall time of the run"},
      {"warnings", "-", "what should not be trusted in this row, separated by ';'"}};
  c.insert(c.end(), rest.begin(), rest.end());
  return c;
}

io::Json case_row(const StudySpec& study, std::size_t index, const CasePlan& plan, const CaseRecord& rec,
                  const fs::path& dir) {
  const StudyCase& c = study.cases[index];
  const CaseSpec& s = plan.spec;
  io::Json summary;
  if (fs::exists(dir / "summary.json")) try {
      summary = io::read_json_file(dir / "summary.json");
    } catch (const Error&) {
    }
  const io::Json* j = summary.find("jump");
  io::Json row = io::Json::object();
  std::vector<std::string> warn;
  row["case"] = c.id;
  row["status"] = rec.status;
  for (std::size_t f = 0; f < c.factors.size(); ++f)
    row[c.factors[f].first] = std::isfinite(c.factor_numbers[f]) ? io::Json(c.factor_numbers[f]) : io::Json(c.factors[f].second);

  double phi = 1.0, ax = std::nan(""), alen = std::nan("");
  if (s.flume && s.flume->porous) {
    phi = s.flume->porous->porosity;
    ax = s.flume->porous->x;
    alen = s.flume->porous->length;
  } else if (s.flume && s.flume->obstacle) {
    phi = 0.0;
    ax = s.flume->obstacle->x;
    alen = s.flume->obstacle->thickness;
  }
  const double g = std::hypot(s.gravity[0], s.gravity[1]);
  double F1_asked = asked(c, "flume.inlet.froude");
  if (!std::isfinite(F1_asked) && s.flume && s.flume->inlet)
    F1_asked = s.flume->inlet->velocity / std::sqrt(g * s.flume->inlet->depth);
  double toe_target = std::nan("");
  if (s.flume && s.flume->outlet && s.flume->outlet->hold_toe_at) toe_target = *s.flume->outlet->hold_toe_at;
  if (s.flume && s.flume->tailgate && s.flume->tailgate->hold_toe_at) toe_target = *s.flume->tailgate->hold_toe_at;
  if (s.flume && s.flume->inlet && s.flume->inlet->hold_toe_at) toe_target = *s.flume->inlet->hold_toe_at;

  const double y2 = num(j, {"y2"}), x_toe = num(j, {"x_toe"});
  row["porosity_asked"] = phi;
  const double built = num(j, {"porous", "porosity_geometric"});
  row["porosity_built"] = std::isfinite(built) ? built : phi;
  row["porosity_fluid"] = plan.porosity_fluid;
  row["F1_asked"] = F1_asked;
  for (const char* k : {"F1", "F1_spread", "y1", "y2", "y2_over_y1", "y2_over_y1_spread", "y2_over_y1_belanger", "EL_over_E1",
                        "EL_over_E1_spread", "EL_over_E1_belanger", "basin_EL_over_E_in", "jump_length", "roller_length"})
    row[k] = num(j, {k});
  row["Lj_over_y2"] = num(j, {"jump_length"}) / y2;
  row["x_toe"] = x_toe;
  row["x_toe_instantaneous"] = num(j, {"x_toe_instantaneous"});
  row["x_toe_spread"] = num(j, {"x_toe_spread"});
  row["toe_target"] = toe_target;
  row["array_x"] = ax;
  row["array_length"] = alen;

  // Bed shear upstream of the array (from the y1 section's start) and downstream (to the y2 section's end).
  double up_max = std::nan(""), up_mean = std::nan(""), dn_max = std::nan(""), dn_mean = std::nan("");
  if (fs::exists(dir / "bed_shear.csv") && std::isfinite(ax)) try {
      const auto t = io::read_csv(dir / "bed_shear.csv");
      // From the y1 section's start (else the flume's start) to the y2 section's end (else its end).
      auto section_end = [&](const char* key, std::size_t k, double def) {
        const io::Json* a = j ? j->find(key) : nullptr;
        if (!a || a->kind() != io::Json::Kind::Array || a->size() != 2) return def;
        const io::Json& e = a->at(k);
        return e.kind() == io::Json::Kind::Number ? e.as_number() : def;
      };
      const double from = section_end("y1_section", 0, 0.0);
      const double hi = section_end("y2_section", 1, s.flume ? s.flume->length : 1e300);
      const auto& x = t.col("x");
      // The modelled bed shear (laminar + SPS, flume/jump_monitor.cpp); older runs have only the laminar part.
      const auto& tau = t.has("tau_model_mean") ? t.col("tau_model_mean") : t.col("tau_b_mean");
      double a_max = 0, a_sum = 0, b_max = 0, b_sum = 0;
      int na = 0, nb = 0;
      bool any = false;
      for (std::size_t i = 0; i < x.size(); ++i) {
        if (!std::isfinite(tau[i])) continue;
        any = any || tau[i] != 0.0;
        if (x[i] >= from && x[i] < ax) {
          a_max = std::max(a_max, std::abs(tau[i]));
          a_sum += tau[i];
          ++na;
        } else if (x[i] > ax + alen && x[i] <= hi) {
          b_max = std::max(b_max, std::abs(tau[i]));
          b_sum += tau[i];
          ++nb;
        }
      }
      if (any) {
        if (na) up_max = a_max, up_mean = a_sum / na;
        if (nb) dn_max = b_max, dn_mean = b_sum / nb;
      }
    } catch (const Error& e) {
      warn.push_back(std::string("bed_shear.csv unreadable: ") + e.what());
    }
  row["tau_up_max"] = up_max;
  row["tau_up_mean"] = up_mean;
  row["tau_down_max"] = dn_max;
  row["tau_down_mean"] = dn_mean;
  row["fluid_particles"] = plan.n_fluid;
  row["wall_particles"] = plan.n_wall;
  const double ws = num(&summary, {"wall_seconds"});
  row["wall_seconds"] = std::isfinite(ws) ? ws : rec.wall_s;

  // Steady or not and the warnings: the same judgement as the run's report (flume/jump_report.hpp).
  JumpContext jc = jump_context(s);
  jc.status = rec.status;
  static const io::Json empty = io::Json::object();
  JumpVerdict v = judge_jump(j ? *j : empty, jc);
  if (rec.status == "pending" || rec.status == "running") v.warnings.clear();
  row["steady"] = v.steady ? "yes" : "no";
  warn.insert(warn.end(), v.warnings.begin(), v.warnings.end());
  std::string w;
  for (const auto& x : warn) w += (w.empty() ? "" : "; ") + x;
  row["warnings"] = w;
  return row;
}

void write_study_table(const StudySpec& study, const std::vector<CasePlan>& plans, const std::vector<CaseRecord>& rec,
                       const fs::path& out) {
  const auto cols = study_columns(study);
  std::string csv, units = "name,unit,meaning\n";
  for (std::size_t k = 0; k < cols.size(); ++k) {
    csv += k ? "," : ""; csv += csv_field(cols[k].name);
    units += csv_field(cols[k].name) + "," + csv_field(cols[k].unit) + "," + csv_field(cols[k].meaning) + "\n";
  }
  csv += "\n";
  io::Json js = io::Json::object();
  js["study"] = study.name;
  js["description"] = study.description;
  js["departures"] = study.departures;
  js["base_case"] = study.base_case.string();
  js["version"] = FROUDE_VERSION;
  io::Json fk = io::Json::array();
  for (const auto& k : study.factor_keys) fk.push_back(k);
  js["factors"] = fk;
  io::Json u = io::Json::object();
  for (const auto& c : cols) u[c.name] = c.unit;
  js["units"] = u;
  io::Json rows = io::Json::array();
  for (std::size_t i = 0; i < study.cases.size(); ++i) {
    const io::Json row = case_row(study, i, plans[i], rec[i], out / "cases" / study.cases[i].id);
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const io::Json* v = row.find(cols[k].name);
      std::string f = "nan";
      if (v && v->kind() == io::Json::Kind::Number) f = fmt_num(v->as_number());
      else if (v && v->kind() == io::Json::Kind::String) f = csv_field(v->as_string());
      csv += k ? "," : ""; csv += f;
    }
    csv += "\n";
    rows.push_back(row);
  }
  js["cases"] = rows;
  io::write_file_atomic(out / "study.csv", csv);
  io::write_file_atomic(out / "study_columns.csv", units);
  io::write_json_file(out / "study.json", js);
}

bool draw_figures(const std::string& what, const fs::path& dir) {
  const char* py = std::getenv("FROUDE_PYTHON");
  const char* script = std::getenv("FROUDE_PLOT_SCRIPT");
  const std::string python = py ? py : FROUDE_PYTHON;
  const std::string plot = script ? script : FROUDE_PLOT_SCRIPT;
  if (!fs::exists(plot)) {
    std::fprintf(stderr, "warning: no figures: the plotting script %s is missing (set FROUDE_PLOT_SCRIPT)\n", plot.c_str());
    return false;
  }
  auto quote = [](const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
  };
  const std::string cmd = quote(python) + " " + quote(plot) + " " + what + " " + quote(dir.string());
  const int rc = std::system(cmd.c_str());
  const int status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;  // -1: killed by a signal
  if (status == 2) {  // the script's "bad input": its message names the file; the other figures are made
    std::fprintf(stderr, "warning: some figures not drawn (the message above names what they need)\n");
    return false;
  }
  if (rc != 0) {
    std::fprintf(stderr, "warning: figures not drawn (%s exited with %d; it needs python3-matplotlib: scripts/install-deps.sh)\n",
                 plot.c_str(), WIFEXITED(rc) ? status : rc);
    return false;
  }
  return true;
}

}  // namespace froude::study
