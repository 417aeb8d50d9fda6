// froude: the command-line program. `froude run CASE.toml` runs a case; `froude check CASE.toml`
// validates it and prints the resolved case without running; `froude analyse RUN_DIR` analyses a
// finished flume run's averages again, with other y1 / y2 sections if asked; `froude keys [TABLE]`
// prints the case keys (type, default, unit, allowed values, meaning).
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <omp.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "froude/case/key_reference.hpp"
#include "froude/case/parse.hpp"
#include "froude/core/error.hpp"
#include "froude/core/stop.hpp"
#include "froude/core/version.hpp"
#include "froude/io/json.hpp"
#include "froude/flume/reanalyse.hpp"
#include "froude/engine/run.hpp"
#include "froude/engine/simulation.hpp"
#include "froude/flume/flume_run.hpp"
#include "froude/study/study.hpp"
#include "froude/study/study_table.hpp"

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

// Ctrl-C and SIGTERM set the stop flag, which the set-up's loops (core/stop.hpp), the time loop and the
// study's loop honour.
void catch_stop_signals() {
  froude::set_stop_flag(&g_stop);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

// A stop request before the run started: nothing was written.
int interrupted(const froude::Interrupted& e) {
  std::fprintf(stderr, "%s: stopped, nothing written\n", e.what());
  return 130;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "froude: weakly compressible SPH for hydraulic jumps (2D).\n"
      "Case files are TOML in SI units; `froude keys` lists every key (docs/case-reference.md)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("froude ") + froude::version_string());

  std::string case_file, out_dir;
  int threads = 0;
  std::vector<std::string> overrides;
  bool no_frames = false, quiet = false, verbose = false, overwrite = false;

  auto* run = app.add_subcommand("run",
                                 "Run a case. Writes resolved.toml, frames/*.vtp + frames.pvd (open in ParaView), "
                                 "series.csv and summary.json to the output folder.\n"
                                 "Ctrl-C stops after writing the current state and a checkpoint (exit code 130); "
                                 "--resume RUN_DIR continues it.");
  // A case file that cannot be read is a case error (exit 2, from parse_case_file), so no
  // CLI::ExistingFile check here.
  std::string resume_dir;
  run->add_option("case", case_file, "case file (TOML); not with --resume");
  run->add_option("--resume", resume_dir,
                  "continue the run in this folder from its checkpoint.bin (the case is its resolved.toml; "
                  "the result is the uninterrupted run's, bit for bit, with the same --threads)");
  run->add_option("--out,-o", out_dir, "output folder (default: runs/<case name>)");
  run->add_option("--threads,-t", threads, "OpenMP threads (default: all cores)")->check(CLI::Range(1, 1024));
  run->add_option("--set,-s", overrides,
                  "override a case key, e.g. --set numerics.dx=0.02 --set numerics.integrator=beeman "
                  "--set fluid[0].max=[1.0,2.0]; repeatable")
      ->allow_extra_args(false);
  run->add_flag("--no-frames", no_frames, "skip VTK frames (series and summary only)");
  run->add_flag("--quiet,-q", quiet, "no progress lines");
  run->add_flag("--verbose,-v", verbose, "flumes: also print every diagnostic of the jump (the momentum balance's forms, "
                                         "the sections, the volume and mass depths); all are in summary.json");
  run->add_flag("--overwrite", overwrite,
                "replace a previous run in the output folder (its files are deleted first); without it, a "
                "folder that holds a run is refused (exit code 2)");

  auto* check = app.add_subcommand("check", "Validate a case and print the resolved case (defaults and derived "
                                            "values) without running it.");
  check->add_option("case", case_file, "case file (TOML)")->required();
  check->add_option("--set,-s", overrides, "override a case key (as for run)")->allow_extra_args(false);
  bool estimate = false;
  check->add_flag("--estimate", estimate, "also estimate the run's cost on this machine: steps from the first time "
                                          "step, wall time from about a second of steps timed here (--threads)");
  check->add_option("--threads,-t", threads, "OpenMP threads for --estimate (default: all cores)")->check(CLI::Range(1, 1024));

  std::string run_dir, json_out;
  auto* analyse = app.add_subcommand("analyse", "Analyse a finished flume run's averages again (jump_profile.csv, "
                                                "wall_forces_mean.csv, series.csv), without running it: the jump's "
                                                "characteristics and momentum balance, with other sections if asked.");
  analyse->add_option("run_dir", run_dir, "output folder of a flume run")->required()->check(CLI::ExistingDirectory);
  analyse->add_option("--set,-s", overrides, "jump.y1_section=[a,b] or jump.y2_section=[a,b] (m); repeatable")
      ->allow_extra_args(false);
  analyse->add_option("--json", json_out, "also write the analysis as JSON to this file");

  std::string study_file, study_out;
  int jobs = 0;
  bool plan = false, no_plots = false;
  auto* study = app.add_subcommand("study", "Run a study: a base case over factors (case key paths with lists of values), "
                                            "each case in its own folder, then study.csv / study.json, the figures and "
                                            "report.html. Resumable: complete cases are not run again.");
  study->add_option("study", study_file, "study file (TOML)")->required()->check(CLI::ExistingFile);
  study->add_option("--jobs,-j", jobs, "cases run at once (default: cores / threads)")->check(CLI::Range(1, 1024));
  study->add_option("--threads,-t", threads, "OpenMP threads per case (default 1, or cores / jobs)")->check(CLI::Range(1, 1024));
  study->add_option("--out,-o", study_out, "output folder (default: runs/<study name>)");
  study->add_flag("--plan", plan, "print each case's particle counts, steps and estimated wall time; run nothing");
  study->add_flag("--no-plots", no_plots, "skip the figures and report.html");

  std::string plot_dir;
  auto* plot = app.add_subcommand("plot", "Draw a run's figures (depth profile with the array, sections, toe and "
                                          "Belanger's y2; particle snapshot; bed shear; velocity profiles) into "
                                          "RUN_DIR/figures, or a study's figures and report.html.");
  plot->add_option("dir", plot_dir, "a run's or a study's output folder")->required()->check(CLI::ExistingDirectory);

  std::string keys_table;
  bool markdown = false;
  auto* keys = app.add_subcommand("keys", "Print the case keys: type, default, unit, allowed values and meaning, "
                                          "for one table (e.g. physics, flume.inlet, fluid) and its sub-tables, or all.");
  keys->add_option("table", keys_table, "a table of the case (default: all)");
  keys->add_flag("--markdown", markdown, "print every table as Markdown (docs/case-reference.md)");

  // Usage errors (an unknown flag, a missing argument) exit with 2, like a case error; --help and
  // --version exit with 0.
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }

  if (keys->parsed()) {
    if (markdown) {
      if (!keys_table.empty()) {
        std::fprintf(stderr, "error: --markdown prints every table; give no TABLE\n");
        return 2;
      }
      std::cout << froude::key_reference_markdown();
      return 0;
    }
    if (const auto text = froude::key_reference_text(keys_table)) {
      std::cout << *text;
      return 0;
    }
    std::string allowed;
    for (const std::string& t : froude::case_tables()) allowed += (allowed.empty() ? "" : ", ") + t;
    std::fprintf(stderr, "error: unknown table \"%s\"; allowed tables: %s\n", keys_table.c_str(), allowed.c_str());
    return 2;
  }
  if (plot->parsed()) {
    const bool is_study = std::filesystem::exists(std::filesystem::path(plot_dir) / "study.csv");
    return froude::study::draw_figures(is_study ? "study" : "run", plot_dir) ? 0 : 1;
  }
  if (study->parsed()) {
    try {
      const froude::study::StudySpec spec = froude::study::parse_study_file(study_file);
      froude::study::StudyOptions so;
      so.out_dir = study_out;
      so.jobs = jobs;
      so.threads = threads;
      so.plan_only = plan;
      so.plots = !no_plots;
      so.froude_exe = std::filesystem::read_symlink("/proc/self/exe");
      so.stop = &g_stop;
      catch_stop_signals();
      return froude::study::run_study(spec, so);
    } catch (const froude::Interrupted& e) {
      return interrupted(e);
    } catch (const froude::CaseError& e) {
      std::fprintf(stderr, "error in study %s: %s\n", study_file.c_str(), e.what());
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return 1;
    }
  }

  if (analyse->parsed()) {
    try {
      const froude::Reanalysis r = froude::reanalyse_run(run_dir, overrides);
      for (const auto& w : r.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
      std::printf("%s", r.report.c_str());
      if (!json_out.empty()) froude::io::write_json_file(json_out, r.json);
      return 0;
    } catch (const froude::CaseError& e) {
      std::fprintf(stderr, "error in --set: %s\n", e.what());
      return 2;
    } catch (const froude::RunFolderError& e) {
      std::fprintf(stderr, "error in run folder %s: %s\n", run_dir.c_str(), e.what());
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return 1;
    }
  }

  if (run->parsed() && resume_dir.empty() == case_file.empty()) {
    std::fprintf(stderr, "error: froude run needs a case file, or --resume RUN_DIR (not both)\n");
    return 2;
  }
  if (run->parsed() && !resume_dir.empty() && (!overrides.empty() || !out_dir.empty() || no_frames || overwrite)) {
    std::fprintf(stderr, "error: --resume continues the run as it was set up: no --set, --out, --no-frames or "
                         "--overwrite\n");
    return 2;
  }
  const bool resume = run->parsed() && !resume_dir.empty();
  if (resume && !std::filesystem::is_regular_file(std::filesystem::path(resume_dir) / "resolved.toml")) {
    std::fprintf(stderr, "error: '%s' holds no run to resume (no resolved.toml)\n", resume_dir.c_str());
    return 2;
  }
  try {
    catch_stop_signals();
    const froude::CaseSpec spec =
        froude::parse_case_file(resume ? (std::filesystem::path(resume_dir) / "resolved.toml").string() : case_file,
                                overrides);
    if (resume) case_file = (std::filesystem::path(resume_dir) / "resolved.toml").string();
    if (check->parsed()) {
      const froude::RunSetup setup = froude::flume_run_setup(spec);
      froude::Simulation sim(spec, setup.scene);
      for (const auto& w : sim.derived().warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
      std::cout << froude::resolved_case_toml(spec, sim.derived(), setup.derived_toml);
      if (estimate) {
        // On stderr, so that stdout stays a case file.
        const froude::DerivedValues& d = sim.derived();
        const double steps = std::ceil(spec.t_end / d.dt_initial);
        std::string how;
        const int t = threads > 0 ? threads : omp_get_max_threads();
        const double rate = froude::study::measure_throughput(spec, t, how);
        std::fprintf(stderr, "estimate: %zu fluid + %zu wall particles, about %.3g steps (dt %.3g s at the start), "
                     "about %s on %d thread(s) (%s)\n", d.n_fluid, d.n_wall, steps, d.dt_initial,
                     froude::study::format_duration(steps * static_cast<double>(d.n_fluid + d.n_wall) / rate).c_str(), t,
                     how.c_str());
        std::fprintf(stderr, "estimate: memory about %.3g GB (%s; limit numerics.max_memory_gb = %.6g)\n",
                     d.memory_estimated / 1e9, d.memory_detail.c_str(), spec.max_memory_gb);
      }
      return 0;
    }
    if (threads > 0) omp_set_num_threads(threads);
    froude::RunOptions opt;
    opt.out_dir = out_dir.empty() ? std::filesystem::path("runs") / spec.name : std::filesystem::path(out_dir);
    opt.progress = !quiet;
    opt.frames = !no_frames;
    opt.stop = &g_stop;
    opt.existing = overwrite ? froude::ExistingRun::replace : froude::ExistingRun::refuse;
    if (resume) opt.out_dir = resume_dir;  // before the first line: a resumed run writes where it ran, not runs/<case>
    std::printf("froude %s: case '%s', %d thread(s), %s %s\n", froude::version_string().c_str(), spec.name.c_str(),
                omp_get_max_threads(), resume ? "resuming the run in" : "output in", opt.out_dir.string().c_str());
    std::fflush(stdout);
    opt.on_warning = [](const std::string& w) { std::fprintf(stderr, "warning: %s\n", w.c_str()); };
    const froude::RunResult r = resume ? froude::resume_flume_run(resume_dir, opt) : froude::run_flume_case(spec, opt);
    std::printf("\n%s: t = %.4g s in %lld steps, %.1f s wall, %zu fluid + %zu wall particles, %.3g particle-steps/s\n",
                r.status == froude::RunStatus::completed     ? "completed"
                : r.status == froude::RunStatus::interrupted ? "interrupted"
                                                             : "UNSTABLE",
                r.t, static_cast<long long>(r.steps), r.wall_seconds, r.n_fluid, r.n_wall, r.particle_steps_per_s);
    std::printf("mass %.6g kg/m (initial %.6g, %zu particles left the domain: %.4g kg/m, %s); kinetic %.4g J/m, "
                "potential %.4g J/m\n",
                r.mass, r.mass_initial, r.removed, r.mass_left_domain, r.left_domain_by.c_str(), r.kinetic, r.potential);
    if (verbose && !r.report_detail.empty()) std::printf("%s", r.report_detail.c_str());
    if (!r.report.empty()) std::printf("%s", r.report.c_str());
    std::printf("output: %s (summary.json, series.csv, frames.pvd, resolved.toml)\n", r.out_dir.string().c_str());
    if (r.status == froude::RunStatus::unstable) {
      std::fprintf(stderr, "error: %s\n", r.message.c_str());
      return 3;
    }
    return r.status == froude::RunStatus::interrupted ? 130 : 0;
  } catch (const froude::Interrupted& e) {
    return interrupted(e);
  } catch (const froude::CaseError& e) {
    std::fprintf(stderr, "error in case %s: %s\n", case_file.c_str(), e.what());
    return 2;
  } catch (const froude::UsageError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
