#include "froude/engine/run.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "froude/case/parse.hpp"
#include "froude/core/error.hpp"
#include "froude/io/atomic_file.hpp"
#include "froude/io/fnv_hash.hpp"
#include "froude/io/csv.hpp"
#include "froude/io/json.hpp"
#include "froude/io/vtk.hpp"
#include "froude/engine/checkpoint.hpp"
#include "froude/engine/output_folder.hpp"
#include "froude/engine/run_summary.hpp"
#include "froude/engine/simulation.hpp"

namespace froude {

namespace fs = std::filesystem;

std::string resolved_case_toml(const CaseSpec& spec, const DerivedValues& d, const std::string& extra_derived) {
  std::string s = "# froude resolved case: every input value with its default, then the derived values.\n";
  s += case_to_toml(spec);
  s += "\n# Derived at set-up (not an input; ignored when this file is read back as a case).\n[derived]\n";
  s += fmt::format("h = {:.10g}  # m, smoothing length = h_over_dx * dx\n", d.h);
  s += fmt::format("kernel_support = {:.10g}  # m, 2 h\n", d.support);
  s += fmt::format("g = {:.10g}  # m/s^2\n", d.g);
  s += fmt::format("h_swl = {:.10g}  # m, reference depth\n", d.h_swl);
  s += fmt::format("c0 = {:.10g}  # m/s, coef_sound * sqrt(g h_swl)\n", d.c0);
  s += fmt::format("B = {:.10g}  # Pa, c0^2 rho0 / gamma\n", d.B);
  s += fmt::format("fluid_particles = {}\n", d.n_fluid);
  s += fmt::format("wall_particles = {}\n", d.n_wall);
  s += fmt::format("wall_layers = {}\n", d.wall_layers);
  if (d.refinement) {
    const auto& r = *d.refinement;
    s += fmt::format("refinement_window = [{:.10g}, {:.10g}]  # m, the fine window on the coarse lattice's cell boundaries\n",
                     r.x_min, r.x_max);
    s += fmt::format("refinement_dx_coarse = {:.10g}  # m\n", r.dx_coarse);
    s += fmt::format("fluid_particles_fine = {}\n", r.n_fine);
    s += fmt::format("fluid_particles_coarse = {}\n", r.n_coarse);
  }
  s += fmt::format("fluid_removed_overlap = {}  # lattice points dropped for sitting on a wall\n",
                   d.fluid_removed_overlap);
  s += fmt::format("fluid_mass_min = {:.10g}  # kg/m\n", d.mass_min);
  s += fmt::format("fluid_mass_max = {:.10g}  # kg/m\n", d.mass_max);
  s += fmt::format("wall_mass = {:.10g}  # kg/m\n", d.wall_mass);
  s += fmt::format("dt_acoustic_bound = {:.10g}  # s, cfl h / c0 (advisory)\n", d.dt_acoustic_bound);
  s += fmt::format("dt_initial = {:.10g}  # s, first time step\n", d.dt_initial);
  s += fmt::format("memory_estimate_gb = {:.4g}  # GB before building: {}\n", d.memory_estimated / 1e9, d.memory_detail);
  s += extra_derived;
  return s;
}

namespace {

std::string status_name(RunStatus s) {
  switch (s) {
    case RunStatus::completed: return "completed";
    case RunStatus::interrupted: return "interrupted";
    case RunStatus::unstable: return "unstable";
  }
  return "?";
}

void write_frame(Simulation& sim, const fs::path& dir, io::PvdCollection& pvd, int index) {
  const auto& f = sim.engine().fluid();
  const auto& w = sim.engine().walls();
  const std::size_t nf = f.size(), nw = w.size(), n = nf + nw;
  std::vector<double> pts(3 * n, 0.0);
  io::PointArray vel{"velocity", 3, std::vector<float>(3 * n, 0.0f)};
  io::PointArray rho{"density", 1, std::vector<float>(n)};
  io::PointArray prs{"pressure", 1, std::vector<float>(n)};
  io::IntPointArray kind{"kind", std::vector<std::int32_t>(n)};  // 0 fluid, 1 wall
  io::IntPointArray id{"id", std::vector<std::int32_t>(n)};
  for (std::size_t i = 0; i < nf; ++i) {
    pts[3 * i] = f.x[i][0];
    pts[3 * i + 1] = f.x[i][1];
    vel.values[3 * i] = static_cast<float>(f.v[i][0]);
    vel.values[3 * i + 1] = static_cast<float>(f.v[i][1]);
    rho.values[i] = static_cast<float>(f.rho[i]);
    prs.values[i] = static_cast<float>(f.p[i]);
    kind.values[i] = 0;
    id.values[i] = static_cast<std::int32_t>(f.id[i]);
  }
  for (std::size_t k = 0; k < nw; ++k) {
    const std::size_t i = nf + k;
    pts[3 * i] = w.x[k][0];
    pts[3 * i + 1] = w.x[k][1];
    rho.values[i] = static_cast<float>(w.rho[k]);
    prs.values[i] = static_cast<float>(w.p[k]);
    kind.values[i] = 1;
    id.values[i] = static_cast<std::int32_t>(w.id[k]);
  }
  const std::string name = fmt::format("frames/frame_{:05d}.vtp", index);
  io::write_vtp(dir / name, pts, {vel, rho, prs}, {kind, id});
  pvd.add(sim.time(), name);
}

// The next time of an output schedule (0, interval, 2 interval, ...) after t: `next` advanced by
// whole intervals. An interval lost in rounding against `next` would never advance: validate_case
// keeps intervals above the time step's floor, and this stops a code-built case that is not.
void advance_schedule(double& next, double interval, double t, const char* key) {
  do {
    const double later = next + interval;
    if (!(later > next))
      throw Error(fmt::format("{} = {:.3g} s is lost in rounding at t = {:.6g} s: the output schedule cannot advance",
                              key, interval, next));
    next = later;
  } while (next <= t);
}

// The time loop and the outputs of run_case, after the folder is prepared; `js` is the summary so far,
// `cp` the checkpoint to continue from (null: from the start), `hash` the case's (case_hash).
RunResult run_loop(const CaseSpec& spec, Simulation& sim, RunObserver* observer, const RunOptions& opt, io::Json& js,
                   const Checkpoint* cp, std::uint64_t hash);

// A resumed run: the frames from index `first` on are rewritten, so older ones there go.
void remove_frames_from(const fs::path& frames_dir, int first) {
  std::error_code ec;
  if (!fs::is_directory(frames_dir, ec)) return;
  std::vector<fs::path> doomed;
  for (fs::directory_iterator it(frames_dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string n = it->path().filename().string();
    int k = -1;
    if (n.size() == 15 && n.starts_with("frame_") && n.ends_with(".vtp") && std::sscanf(n.c_str(), "frame_%5d.vtp", &k) == 1 &&
        k >= first)
      doomed.push_back(it->path());
  }
  for (const auto& f : doomed) fs::remove(f, ec);
}

}  // namespace

RunResult run_case(const CaseSpec& spec, const RunOptions& opt, const RunSetup& setup) {
  if (!opt.resume) check_output_folder(opt.out_dir, opt.existing);  // UsageError before anything is built or written
  Simulation sim(spec, setup.scene);  // CaseError propagates before anything is written
  const DerivedValues& d = sim.derived();
  const std::unique_ptr<RunObserver> observer = setup.observer ? setup.observer(sim) : nullptr;
  const fs::path dir = opt.out_dir;
  const std::string resolved = resolved_case_toml(spec, d, setup.derived_toml);
  const std::uint64_t hash = case_hash(resolved);
  std::optional<Checkpoint> cp;
  if (opt.resume)
    cp = read_checkpoint(dir, hash);  // UsageError before anything is written
  else if (opt.existing == ExistingRun::replace)
    clear_run_files(dir);  // no file of an older run survives
  remove_run_temporaries(dir);  // left by a killed run
  fs::create_directories(dir / "frames");
  if (opt.on_warning) {
    for (const auto& w : d.warnings) opt.on_warning(w);
    if (cp && cp->header.threads != omp_get_max_threads())
      opt.on_warning(fmt::format("--threads: the checkpoint was written by a run with {} thread(s), this one has {}: "
                                 "summary.json's \"threads\" differs from an uninterrupted run's",
                                 cp->header.threads, omp_get_max_threads()));
  }
  if (!cp) io::write_file_atomic(dir / "resolved.toml", resolved);
  // summary.json at once, "running": a run killed from now on leaves no stale summary of another run.
  io::Json js = summary_head(sim, omp_get_max_threads());
  js["resolved_fnv1a64"] = io::fnv1a64_hex(resolved);  // `froude analyse` checks that the files belong together
  io::write_json_file(dir / "summary.json", js);
  try {
    return run_loop(spec, sim, observer.get(), opt, js, cp ? &*cp : nullptr, hash);
  } catch (const std::exception& e) {
    // An error during the run (a full disk, ...): the summary says so, if it can still be written.
    js["status"] = "failed";
    js["message"] = e.what();
    try {
      io::write_json_file(dir / "summary.json", js);
    } catch (const std::exception&) {
    }
    throw;
  }
}

double remaining_wall_seconds(double elapsed_s, double t_started, double t_now, double t_end) {
  const double done = t_now - t_started;
  if (!(done > 0.0) || !(elapsed_s > 0.0)) return 0.0;
  return elapsed_s * std::max(t_end - t_now, 0.0) / done;
}

RunResult resume_run(const fs::path& run_dir, RunOptions opt, const std::function<RunSetup(const CaseSpec&)>& setup_for) {
  const fs::path resolved = run_dir / "resolved.toml";
  std::error_code ec;
  if (!fs::is_regular_file(resolved, ec))
    throw UsageError(fmt::format("'{}' holds no run to resume (no resolved.toml)", run_dir.string()));
  if (!fs::is_regular_file(run_dir / kCheckpointFile, ec)) read_checkpoint(run_dir, 0);  // the "no checkpoint" message
  const CaseSpec spec = parse_case_file(resolved.string(), {});
  opt.out_dir = run_dir;
  opt.resume = true;
  return run_case(spec, opt, setup_for ? setup_for(spec) : RunSetup{});
}

namespace {

RunResult run_loop(const CaseSpec& spec, Simulation& sim, RunObserver* observer, const RunOptions& opt, io::Json& js,
                   const Checkpoint* cp, std::uint64_t hash) {
  using clock = std::chrono::steady_clock;
  const fs::path dir = opt.out_dir;
  RunProgress pg;  // the schedules, frame counter and averages of this driver (saved in checkpoints)
  pg.frames = opt.frames;
  pg.next_checkpoint = spec.checkpoint_interval > 0.0 ? spec.checkpoint_interval : 1e300;

  std::vector<std::string> cols = {"time", "steps", "dt", "fluid_particles", "mass", "kinetic_energy",
                                   "potential_energy", "mechanical_energy"};
  for (const auto& p : spec.probes) cols.push_back(p.name);
  if (observer)
    for (const auto& c : observer->columns()) cols.push_back(c);
  // Wall shear: the viscous force of the fluid on each wall particle, time-averaged from
  // time.average_from, written to wall_shear.csv at the end (when there is wall friction).
  const bool shear = sim.engine().walls().size() > 0 &&
                     (spec.laminar_viscosity > 0.0 || spec.walls == WallKind::monaghan_kos);
  pg.shear_sum.assign(shear ? sim.engine().walls().size() : 0, Vec2{});
  std::vector<io::PvdCollection::Entry> frames_so_far;
  if (cp) {  // the state, schedules and averages at the checkpoint; the files cut back to it
    restore_checkpoint(*cp, sim, observer, pg);
    for (std::size_t k = 0; k < pg.frame_times.size(); ++k) frames_so_far.push_back({pg.frame_times[k], pg.frame_files[k]});
    remove_frames_from(dir / "frames", pg.frame);
  }
  const bool frames = pg.frames;
  auto& next_frame = pg.next_frame;
  auto& next_row = pg.next_row;
  auto& next_surface = pg.next_surface;
  io::CsvSeries series = cp ? io::CsvSeries(dir / "series.csv", cols, pg.series_bytes) : io::CsvSeries(dir / "series.csv", cols);
  // The observer's rows at every output time (time.output_interval), frames or not (a flume's: the
  // instantaneous free-surface profile, one row per bin).
  std::optional<io::CsvSeries> surface;
  const std::string surface_file = observer ? observer->output_file() : std::string();
  if (!surface_file.empty() && cp)
    surface.emplace(dir / surface_file, observer->output_columns(), pg.surface_bytes);
  else if (!surface_file.empty())
    surface.emplace(dir / surface_file, observer->output_columns());
  auto write_surface = [&] {
    pg.last_surface_time = sim.time();
    for (const auto& r : observer->output_rows(sim)) surface->row(r);
  };
  io::PvdCollection pvd = cp ? io::PvdCollection(dir / "frames.pvd", frames_so_far) : io::PvdCollection(dir / "frames.pvd");

  RunResult res;
  res.out_dir = dir;
  auto write_row = [&] {
    pg.last_row_time = sim.time();
    if (shear && sim.time() >= spec.average_from) {
      const auto f = sim.engine().wall_viscous_forces();
      const auto& ids = sim.engine().walls().id;  // by wall id: moving gates re-sort the wall storage
      for (std::size_t k = 0; k < f.size(); ++k) pg.shear_sum[static_cast<std::size_t>(ids[k])] += f[k];
      ++pg.shear_samples;
    }
    const double ek = sim.kinetic_energy(), ep = sim.potential_energy();
    std::vector<double> row = {sim.time(), static_cast<double>(sim.steps()), sim.dt(),
                               static_cast<double>(sim.engine().fluid().size()), sim.total_mass(), ek, ep, ek + ep};
    for (double v : sim.probe_values()) row.push_back(v);
    if (observer) {
      for (double v : observer->sample(sim, sim.time() >= spec.average_from)) row.push_back(v);
      observer->control(sim);
    }
    series.row(row);
  };
  auto outputs_due = [&](bool force) {
    if (surface && (force || sim.time() >= next_surface - 1e-12)) {
      write_surface();
      if (spec.output_interval > 0.0)
        advance_schedule(next_surface, spec.output_interval, sim.time(), "time.output_interval");
      else
        next_surface = 1e300;
    }
    if (frames && (force || sim.time() >= next_frame - 1e-12)) {
      write_frame(sim, dir, pvd, pg.frame++);
      if (spec.output_interval > 0.0)
        advance_schedule(next_frame, spec.output_interval, sim.time(), "time.output_interval");
      else
        next_frame = 1e300;
    }
    if (force || sim.time() >= next_row - 1e-12) {
      write_row();
      advance_schedule(next_row, spec.series_interval, sim.time(), "time.series_interval");
    }
  };

  const auto t_start = clock::now();
  const double t_started = sim.time();  // 0, or the checkpoint's time on a resume
  auto last_progress = t_start, last_checkpoint = t_start;
  const double wall_before = pg.wall_seconds;  // this run's wall time before the checkpoint it resumed from
  // A checkpoint between two steps: the state, the driver's schedules and the files' lengths now;
  // then summary.json, still "running", with the time reached.
  auto checkpoint = [&](clock::time_point now) {
    pg.frame_times.clear();
    pg.frame_files.clear();
    for (const auto& e : pvd.entries()) {
      pg.frame_times.push_back(e.time);
      pg.frame_files.push_back(e.file);
    }
    pg.series_bytes = series.bytes();
    pg.surface_bytes = surface ? surface->bytes() : 0;
    pg.wall_seconds = wall_before + std::chrono::duration<double>(now - t_start).count();
    write_checkpoint(dir, hash, omp_get_max_threads(), sim, observer, pg);
    last_checkpoint = now;
    io::Json running = js;
    running["time"] = sim.time();
    running["steps"] = static_cast<long long>(sim.steps());
    io::Json c = io::Json::object();
    c["file"] = std::string(kCheckpointFile);
    c["time"] = sim.time();
    c["steps"] = static_cast<long long>(sim.steps());
    running["checkpoint"] = c;
    io::write_json_file(dir / "summary.json", running);
  };
  if (!cp) outputs_due(true);
  double steady_stop = std::nan("");  // the time the observer ended the run at (a flume's jump.stop_when_steady)
  // Particle-steps since this start or resume: the fluid particles of every step summed (a flume's count changes
  // as its basin fills), for the time-to-solution figure.
  double particle_steps = 0.0;
  try {
    while (sim.time() < spec.t_end) {
      if (opt.stop && opt.stop->load()) {
        res.status = RunStatus::interrupted;
        checkpoint(clock::now());  // before the final outputs below: the state as the last step left it
        break;
      }
      sim.step();
      particle_steps += static_cast<double>(sim.engine().fluid_count());
      outputs_due(false);
      if (observer && observer->stop_due()) {  // its goal reached (a flume's jump.stop_when_steady: steady, toe on target)
        steady_stop = sim.time();
        break;
      }
      const auto now = clock::now();
      if (sim.time() < spec.t_end) {
        const bool sim_due = sim.time() >= pg.next_checkpoint - 1e-12;
        if (sim_due) advance_schedule(pg.next_checkpoint, spec.checkpoint_interval, sim.time(), "time.checkpoint_interval");
        if (sim_due || (spec.checkpoint_wall_interval > 0.0 &&
                        std::chrono::duration<double>(now - last_checkpoint).count() >= spec.checkpoint_wall_interval))
          checkpoint(now);
      }
      if (opt.progress && std::chrono::duration<double>(now - last_progress).count() >= spec.progress_interval) {
        last_progress = now;
        const double el = std::chrono::duration<double>(now - t_start).count();
        const double frac = sim.time() / spec.t_end;
        const double rate = particle_steps / el;
        const double eta = remaining_wall_seconds(el, t_started, sim.time(), spec.t_end);
        std::printf("t = %.4f / %.4f s (%5.1f %%)  steps %lld  dt %.3g s  %.3g particle-steps/s  ETA %.0f s\n",
                    sim.time(), spec.t_end, 100.0 * frac, static_cast<long long>(sim.steps()), sim.dt(), rate, eta);
        std::fflush(stdout);
      }
    }
  } catch (const SimulationError& e) {
    res.status = RunStatus::unstable;
    res.message = e.what();
  }
  // Final state (also on interruption or instability: the state at the stop, as a diagnosis aid).
  if (frames && (res.status != RunStatus::completed || pvd.entries().empty() ||
                 pvd.entries().back().time < sim.time()))
    write_frame(sim, dir, pvd, pg.frame++);
  if (pg.last_row_time < sim.time()) write_row();
  if (surface && pg.last_surface_time < sim.time()) write_surface();

  for (const auto& w : {sim.buffer_wall_warning(), sim.density_out_warning()}) {  // a run's own named warnings
    if (!w) continue;
    js["warnings"].push_back(*w);  // the head's list (summary_head)
    if (opt.on_warning) opt.on_warning(*w);
  }
  const double wall = wall_before + std::chrono::duration<double>(clock::now() - t_start).count();
  res.t = sim.time();
  res.steps = sim.steps();
  res.sweeps = sim.engine().sweeps();
  res.n_fluid = sim.engine().fluid().size();
  res.n_wall = sim.engine().walls().size();
  res.removed = sim.engine().removed_total();
  res.wall_seconds = wall;
  const double session_wall = wall - wall_before;
  res.particle_steps_per_s = session_wall > 0 ? particle_steps / session_wall : 0.0;
  res.kinetic = sim.kinetic_energy();
  res.potential = sim.potential_energy();
  res.mass = sim.total_mass();
  res.mass_initial = sim.initial_mass();
  res.mass_left_domain = sim.engine().mass_lost();
  res.left_domain_by = sim.domain_loss_text();

  if (shear && pg.shear_samples > 0) {
    // One row a wall particle: its point on the wall surface, the surface normal, and the mean force
    // (N per metre of wall-particle depth); summed along a wall and divided by its length, the
    // tangential part is the wall shear stress tau_w (Pa).
    const auto& w = sim.engine().walls();
    io::CsvSeries ws(dir / "wall_shear.csv", {"id", "x", "z", "nx", "nz", "force_x", "force_z", "force_tangential"});
    for (std::size_t k = 0; k < w.size(); ++k) {
      const Vec2 n = w.normal[k];
      const Vec2 xs = spec.walls == WallKind::dynamic ? w.x[k] + w.db_minus[k] * n : w.x[k];
      const Vec2 f = pg.shear_sum[static_cast<std::size_t>(w.id[k])] * (1.0 / static_cast<double>(pg.shear_samples));
      ws.row({static_cast<double>(w.id[k]), xs[0], xs[1], n[0], n[1], f[0], f[1], f[0] * n[1] - f[1] * n[0]});
    }
  }

  js["status"] = status_name(res.status);
  if (!res.message.empty()) js["message"] = res.message;
  js["time"] = res.t;
  js["t_end"] = spec.t_end;
  if (std::isfinite(steady_stop)) js["stopped_when_steady"] = steady_stop;  // before time.end: the observer's stop
  js["steps"] = static_cast<long long>(res.steps);
  js["sweeps"] = static_cast<long long>(res.sweeps);
  js["fluid_particles"] = res.n_fluid;
  js["particles_removed"] = res.removed;
  add_domain_loss(sim, js);
  js["wall_seconds"] = wall;
  js["particle_steps_per_second"] = res.particle_steps_per_s;
  js["particle_sweeps_per_second"] =
      res.steps > 0 ? res.particle_steps_per_s * static_cast<double>(res.sweeps) / static_cast<double>(res.steps) : 0.0;
  js["neighbour_search_seconds"] = sim.engine().neighbour_seconds();
  js["force_sweep_seconds"] = sim.engine().sweep_seconds();
  js["mass_initial"] = res.mass_initial;
  js["mass_final"] = res.mass;
  js["kinetic_energy"] = res.kinetic;
  js["potential_energy"] = res.potential;
  io::Json probes = io::Json::object();
  const auto pv = sim.probe_values();
  for (std::size_t k = 0; k < spec.probes.size(); ++k) probes[spec.probes[k].name] = pv[k];
  js["probes"] = probes;
  if (spec.volume_correction != VolumeCorrection::none) {
    // The volume correction's work (filters/volume_correction.hpp): how many particles it reached and
    // the mean gap it found, (s/kappa - rho)/rho, before each correction.
    const auto vt = sim.engine().volume_totals();
    io::Json vc = io::Json::object();
    vc["applications"] = static_cast<long long>(vt.applications);
    vc["mean_corrected"] = vt.applications ? vt.corrected / static_cast<double>(vt.applications) : 0.0;
    vc["mean_gap"] = vt.corrected > 0 ? vt.gap_sum / vt.corrected : 0.0;
    vc["kappa"] = sim.engine().params().volume.kappa;
    js["volume_correction"] = vc;
  }
  ObserverSummary end;
  if (observer) {
    end = observer->finish(sim, dir, status_name(res.status), steady_stop);
    js[end.key] = end.block;
    res.report = end.report;
    res.report_detail = end.report_detail;
  }
  io::Json files = io::Json::object();
  files["resolved_case"] = "resolved.toml";
  files["series"] = "series.csv";
  if (frames) files["frames"] = "frames.pvd";
  if (shear && pg.shear_samples > 0) files["wall_shear"] = "wall_shear.csv";
  for (const auto& [name, file] : end.files) files[name] = file;
  js["files"] = files;
  // The rows each CSV file got, and the last series time: `froude analyse` refuses files cut short or
  // from another run.
  io::Json rows = io::Json::object();
  rows["series.csv"] = series.rows();
  for (const auto& [name, n] : end.rows) rows[name] = n;
  js["file_rows"] = rows;
  js["series_time_last"] = pg.last_row_time;
  js["units"] = summary_units(js, spec);
  io::write_json_file(dir / "summary.json", js);
  // A completed run needs no checkpoint (and a resume of it would have nothing to do); an interrupted
  // or unstable run keeps its last one.
  if (res.status == RunStatus::completed) {
    std::error_code ec;
    fs::remove(dir / kCheckpointFile, ec);
  }
  res.summary = js;
  return res;
}

}  // namespace

}  // namespace froude
