// The study layer: `froude study STUDY.toml` runs a base case over factors (case key paths with lists
// of values), one run folder per case, and gathers each case's jump characteristics into study.csv and
// study.json, from which scripts/froude_plot.py draws the seed's figures and report.html. It uses the
// flume layer only through its results: the case layer (parse_case_file, the same overrides and
// validation as `--set`), `froude run` as a child process per case, and the files a run writes
// (summary.json, bed_shear.csv). It may include every layer (study/LAYER.md): case/, io/, flume/ and engine/ (the
// plan's particle counts and throughput); nothing below includes it.
//
// A study file (TOML):
//   [study]
//   name = "porosity_quick"                  # the output folder's default name: runs/<name>
//   description = "..."
//   base_case = "../cases/porous_jump.toml"  # relative to the study file
//   combine = "grid"                         # "grid": every combination of [factors]; "list": [[combination]]
//   hold_toe_at = "array_face"               # "array_face" (default), "case" (as the base case has it) or x in m
//   departures = "..."                       # how the study departs from the seed (shown in the report)
//   [factors]
//   "flume.porous.porosity" = [0, 0.68, 0.85, 1]
//   "flume.inlet.froude" = [2.5, 3.5, 4.5]
//   [set]                                    # overrides for every case, as --set
//   "time.end" = 20.0
//   [[override]]                             # more overrides for the cases whose factors match `where`
//   where = { "flume.porous.porosity" = 0.68 }
//   set = { "numerics.dx" = 0.0125 }
//   [[combination]]                          # combine = "list": the factor values of one case
//   "flume.porous.porosity" = 0.85
//   "flume.inlet.froude" = 3.5
#pragma once
#include <atomic>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "froude/case/case.hpp"

namespace froude::study {

struct StudyCase {
  std::string id;                                           // folder name under cases/
  std::vector<std::pair<std::string, std::string>> factors; // key path, value as TOML text
  std::vector<double> factor_numbers;                       // the value as a number (NaN if not numeric)
  std::vector<std::string> overrides;                       // "key=value", applied in order
};

enum class ToeTarget { array_face, case_value, position };

struct StudySpec {
  std::string name, description, departures;
  std::filesystem::path file;       // the study file
  std::filesystem::path base_case;  // resolved against the study file's folder
  std::vector<std::string> factor_keys;
  ToeTarget toe = ToeTarget::array_face;
  double toe_x = 0.0;               // m, for ToeTarget::position
  std::vector<StudyCase> cases;
};

// Reads and checks a study file. Every problem is a CaseError naming the study key
// ("study.combine", "factors.\"flume.inlet.froude\"", "override[1].where") or, for a case that the case
// layer refuses, the case key path with the study case named in the message. Each case is parsed and
// validated here (not built: building is the plan's and the run's).
StudySpec parse_study_file(const std::filesystem::path& file);

// The case of one study entry: the base case with the entry's overrides, validated; with the toe
// target applied (see hold_toe_at above: the tailwater starts from the base case's outlet depth, or
// Belanger's conjugate depth where that is 0, and the outlet, or the tailgate, holds the toe there).
CaseSpec case_spec(const StudySpec& study, const StudyCase& c);

struct StudyOptions {
  std::filesystem::path out_dir;       // default runs/<study name>
  int jobs = 0, threads = 0;           // 0: jobs x threads = the machine's cores
  bool plan_only = false;
  bool plots = true;                   // run scripts/froude_plot.py at the end
  std::filesystem::path froude_exe;    // the program to run cases with (`froude run`)
  const std::atomic<bool>* stop = nullptr;
};

// Plans (prints the table of cases with their particle counts, steps and wall-time estimates) and,
// unless plan_only, runs the cases not already complete, writes study.csv / study_columns.csv /
// study.json, and draws the figures and report. Returns the exit code: 0 every case completed,
// 3 some case failed or went unstable, 130 interrupted.
int run_study(const StudySpec& study, const StudyOptions& options);

}  // namespace froude::study
