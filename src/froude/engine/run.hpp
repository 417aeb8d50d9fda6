// The run driver: a Simulation plus its output folder. Writes resolved.toml (the case echoed with
// every default, then the derived values), VTK frames and their .pvd collection, series.csv and
// summary.json (first with "status": "running", again at every checkpoint, then at the end); writes
// checkpoints (engine/checkpoint.hpp) and continues from one (resume); prints progress lines; stops
// cleanly on a stop request (Ctrl-C) or instability, keeping what it wrote. Every file is written
// atomically or row by row (whole rows only), so nothing is half-written.
#pragma once
#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "froude/case/case.hpp"
#include "froude/io/json.hpp"
#include "froude/engine/output_folder.hpp"
#include "froude/engine/run_observer.hpp"
#include "froude/engine/scene.hpp"

namespace froude {

struct RunOptions {
  std::filesystem::path out_dir = "out";
  bool progress = true;                      // progress lines on stdout
  bool frames = true;                        // VTK frames
  const std::atomic<bool>* stop = nullptr;   // set asynchronously (signal handler) to stop the run
  // A previous run in out_dir: replaced (its files deleted first) or refused (UsageError, nothing
  // touched; the command line without --overwrite).
  ExistingRun existing = ExistingRun::replace;
  // Continue the run in out_dir from its checkpoint (engine/checkpoint.hpp) instead of starting: `spec`
  // must be the folder's resolved.toml (resume_run reads it); frames as the checkpoint says.
  bool resume = false;
  // Called with each named warning ("key: text"): the set-up's before the run starts, the run's own
  // (wall particles only the buffers meet, out of bounds) after it.
  std::function<void(const std::string&)> on_warning;
};

enum class RunStatus { completed, interrupted, unstable };

struct RunResult {
  RunStatus status = RunStatus::completed;
  std::string message;           // diagnosis when unstable
  std::string report;            // the observer's report (a flume's: flume/jump_report.hpp), as printed at the end
  std::string report_detail;     // the observer's every diagnostic line (the momentum balance's forms, ...), for --verbose
  double t = 0.0;
  std::int64_t steps = 0, sweeps = 0;
  std::size_t n_fluid = 0, n_wall = 0, removed = 0;
  double wall_seconds = 0.0;
  double particle_steps_per_s = 0.0;
  double kinetic = 0.0, potential = 0.0, mass = 0.0, mass_initial = 0.0;
  double mass_left_domain = 0.0;  // kg/m removed by the domain box (not through an outlet)
  std::string left_domain_by;     // by side: "z min 0.3 kg/m (12 particles)", or "none"
  std::filesystem::path out_dir;
  io::Json summary;              // what summary.json holds
};

// What a layer above adds to a run (the flume layer's: flume/flume_run.hpp): the scene the Simulation
// is built with, lines for resolved.toml's [derived] table, and the observer, made once the
// Simulation is built (null: none).
struct RunSetup {
  Scene scene;
  std::string derived_toml;
  std::function<std::unique_ptr<RunObserver>(const Simulation&)> observer;
};

// Runs the case to t_end. Throws UsageError when the folder holds a run and options.existing is
// refuse, CaseError when the case cannot be built (nothing is written then); returns status unstable
// with a diagnosis when the run blows up (output so far kept). Leftover temporaries of a killed run
// in the folder are deleted at the start.
RunResult run_case(const CaseSpec& spec, const RunOptions& options, const RunSetup& setup = {});

// `froude run --resume RUN_DIR`: the case from RUN_DIR/resolved.toml, run_case with options.resume,
// options.out_dir = run_dir and the setup `setup_for` gives for the case (none: an empty one). Throws UsageError when the folder holds no resolved.toml or no
// checkpoint, or when the checkpoint does not belong to this case or build.
RunResult resume_run(const std::filesystem::path& run_dir, RunOptions options,
                     const std::function<RunSetup(const CaseSpec&)>& setup_for = {});

// The progress line's ETA (s of wall time): the simulated time left at the pace of this start or
// resume, `elapsed_s` of wall time for the simulated time from `t_started` to `t_now`. Zero before
// any simulated time has passed. (The time since t = 0 over the wall time since a resume read low
// and grew as a resumed run went on.)
double remaining_wall_seconds(double elapsed_s, double t_started, double t_now, double t_end);

// The resolved case as TOML: case_to_toml(spec) then a [derived] table (ignored when read back),
// ending with `extra_derived` (a setup's derived_toml).
std::string resolved_case_toml(const CaseSpec& spec, const struct DerivedValues& derived,
                               const std::string& extra_derived = "");

}  // namespace froude
