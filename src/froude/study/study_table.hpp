// The study's table of results: one row per case, gathered from the case's plan and its run folder
// (summary.json, bed_shear.csv), written as study.csv (with study_columns.csv: each column's unit and
// meaning) and study.json; and the call of scripts/froude_plot.py that draws the figures and report.
#pragma once
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "froude/case/case.hpp"
#include "froude/io/json.hpp"
#include "froude/study/study.hpp"

namespace froude::study {

struct CasePlan {
  CaseSpec spec;                       // the case as run
  std::size_t n_fluid = 0, n_wall = 0; // at t = 0
  double dt = 0.0, steps = 0.0;        // first time step (s) and t_end / dt
  double estimate_s = 0.0;             // estimated wall time (s)
  double porosity_fluid = std::nan("");  // fluid volume fraction in the array's region at t = 0
};

struct CaseRecord {
  std::string status = "pending";      // pending, running, completed, unstable, interrupted, failed
  int exit_code = 0;
  double wall_s = std::nan("");
  bool resumed = false;                // complete from an earlier run of the study
};

// A case's plan: built once (the same build as the run's) for its counts, its first time step and the
// fluid it starts with in the array's region; estimate_s is left for the caller.
CasePlan plan_case(const CaseSpec& spec);
// Throughput on this machine: steps of the case at `threads` threads, timed (at least 5 steps and 1 s,
// at most 400 steps), in particle-steps per second of wall time (fluid + wall particles); `how` says so.
double measure_throughput(const CaseSpec& spec, int threads, std::string& how);
std::string format_duration(double seconds);  // "45 s", "12 min", "3.5 h"

// One case's row: the column names of study_columns() in order, numbers or text.
io::Json case_row(const StudySpec& study, std::size_t index, const CasePlan& plan, const CaseRecord& rec,
                  const std::filesystem::path& case_dir);

struct Column {
  std::string name, unit, meaning;
};
std::vector<Column> study_columns(const StudySpec& study);

// Writes study.csv, study_columns.csv and study.json into `out` (atomically), from every case's row.
void write_study_table(const StudySpec& study, const std::vector<CasePlan>& plans, const std::vector<CaseRecord>& rec,
                       const std::filesystem::path& out);

// Runs the plotting script (python3 with matplotlib) on a study or run folder: `what` is "study" or
// "run". Returns false, with a message on stderr, when it is missing or fails; the results stay.
bool draw_figures(const std::string& what, const std::filesystem::path& dir);
inline bool draw_study_figures(const std::filesystem::path& dir) { return draw_figures("study", dir); }

}  // namespace froude::study
