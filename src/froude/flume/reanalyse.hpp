// `froude analyse RUN_DIR`: the jump analysis of a finished flume run again, from the averages the run
// wrote (jump_profile.csv, wall_forces_mean.csv, series.csv, resolved.toml), with other y1 / y2 sections
// if asked (--set jump.y1_section=[a,b], jump.y2_section=...), without running it again. The same
// function as at the end of the run (analyse_averaged) reads the same averages, so with the run's own
// sections it gives the summary's numbers (to the CSV files' 10 significant digits).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "froude/io/json.hpp"

namespace froude {

struct Reanalysis {
  io::Json json;       // the summary's jump keys, for these sections
  std::string report;  // the lines the command line prints
  std::vector<std::string> warnings;  // what could not be checked, or a run that did not complete
};

// The inputs are checked to belong to one run before anything is analysed: resolved.toml's FNV-1a hash
// against summary.json's, each CSV file's data rows against summary.json's file_rows, the wall forces'
// rows against the wall particles the case builds, series.csv's times increasing and its last time and
// the averaging window's samples and times against the summary's.
// Throws CaseError for an override of another key than jump.y1_section / jump.y2_section (or a bad value),
// RunFolderError for a folder whose files are missing, malformed, cut short or not of one run (naming
// the file and what is wrong).
Reanalysis reanalyse_run(const std::filesystem::path& dir, const std::vector<std::string>& overrides);

}  // namespace froude
