// A case run as `froude run` runs it: the engine's run driver (engine/run.hpp) with, for a [flume],
// the flume's scene (flume/flume_scene.hpp), its [derived] lines and its observer: the JumpMonitor
// (samples, time averages, the toe and depth controllers, surface_profiles.csv, the files and the
// summary's "jump" block at the end) and the engineer's report (flume/jump_report.hpp).
#pragma once
#include <filesystem>

#include "froude/case/case.hpp"
#include "froude/engine/run.hpp"

namespace froude {

// The setup of a case's run: empty without a [flume]. Throws CaseError when the flume cannot be expanded.
RunSetup flume_run_setup(const CaseSpec& spec);

// run_case / resume_run with the flume's setup.
RunResult run_flume_case(const CaseSpec& spec, const RunOptions& options);
RunResult resume_flume_run(const std::filesystem::path& run_dir, RunOptions options);

}  // namespace froude
