// The study driver: plan (particle counts, steps and wall time per case), the cases run as child
// processes (`froude run`, jobs at a time, each in its own folder), resumption, progress, and the
// table of results (study_table.cpp).
#include <fcntl.h>
#include <fmt/format.h>
#include <omp.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "froude/case/parse.hpp"
#include "froude/core/error.hpp"
#include "froude/core/stop.hpp"
#include "froude/io/atomic_file.hpp"
#include "froude/io/json_read.hpp"
#include "froude/engine/checkpoint.hpp"
#include "froude/engine/simulation.hpp"
#include "froude/flume/flume_scene.hpp"
#include "froude/study/study.hpp"
#include "froude/study/study_table.hpp"

namespace froude::study {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return {};
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string duration(double s) {
  if (!std::isfinite(s)) return "?";
  if (s < 90) return fmt::format("{:.0f} s", s);
  if (s < 5400) return fmt::format("{:.0f} min", s / 60);
  return fmt::format("{:.1f} h", s / 3600);
}

}  // namespace

CasePlan plan_case(const CaseSpec& spec) {
  CasePlan p;
  p.spec = spec;
  Simulation sim = flume_simulation(p.spec);
  const DerivedValues& d = sim.derived();
  p.n_fluid = d.n_fluid;
  p.n_wall = d.n_wall;
  p.dt = d.dt_initial;
  p.steps = std::ceil(p.spec.t_end / d.dt_initial);
  // The porosity the fluid sees: fluid particles (each dx^2 of water) inside the array's region at
  // t = 0 over the region's area; it includes the gap the walls' particles leave. NaN when the start's
  // water does not cover the region.
  const auto& f = sim.spec().flume;
  if (f && (f->porous || f->obstacle)) {
    const double x0 = f->porous ? f->porous->x : f->obstacle->x;
    const double len = f->porous ? f->porous->length : f->obstacle->thickness;
    const double hgt = f->porous ? f->porous->height : f->obstacle->height;
    const double zb = -f->bed_slope * x0;
    const auto& fl = sim.engine().fluid();
    std::size_t inside = 0;
    double top = -1e300;
    for (std::size_t i = 0; i < fl.size(); ++i) {
      const double x = fl.x[i][0], z = fl.x[i][1];
      if (x < x0 || x >= x0 + len) continue;
      top = std::max(top, z);
      if (z >= zb && z < zb + hgt) ++inside;
    }
    // Over the lattice sites of the region (the flume's square lattice has its centres at (k + 1/2) dx
    // from x = 0 and from the bed), so that a region without obstacles gives exactly 1.
    const double dx = p.spec.dx;
    auto sites = [dx](double a, double b) { return std::ceil(b / dx - 0.5 - 1e-9) - std::ceil(a / dx - 0.5 - 1e-9); };
    const double n_sites = sites(x0, x0 + len) * sites(0.0, hgt);
    p.porosity_fluid = top + 0.5 * dx >= zb + hgt && n_sites > 0 ? static_cast<double>(inside) / n_sites : std::nan("");
  }
  return p;
}

std::string format_duration(double s) { return duration(s); }

double measure_throughput(const CaseSpec& spec, int threads, std::string& how) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  int steps = 0;
  double el = 0.0, n = 0.0;
  try {
    Simulation sim = flume_simulation(spec);
    sim.step();  // the first step builds the neighbour lists' storage
    const auto t0 = Clock::now();
    while (steps < 400 && (steps < 5 || el < 1.0)) {
      poll_stop("the throughput measurement");
      sim.step();
      ++steps;
      el = std::chrono::duration<double>(Clock::now() - t0).count();
    }
    n = static_cast<double>(sim.derived().n_fluid + sim.derived().n_wall);
  } catch (...) {
    omp_set_num_threads(saved);
    throw;
  }
  omp_set_num_threads(saved);
  const double rate = n * steps / el;
  how = fmt::format("measured here: {} steps of case '{}' ({:.0f} particles) on {} thread(s), {:.3g} particle-steps/s",
                    steps, spec.name, n, threads, rate);
  return rate;
}

namespace {

struct Running {
  std::size_t index;
  pid_t pid;
  Clock::time_point start;
};

pid_t spawn(const fs::path& exe, const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid < 0) throw Error("study: fork failed");
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    std::vector<char*> argv;
    std::string e = exe.string();
    argv.push_back(e.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(e.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

}  // namespace

int run_study(const StudySpec& study, const StudyOptions& opt) {
  const int cores = std::max(1u, std::thread::hardware_concurrency());
  int jobs = opt.jobs, threads = opt.threads;
  if (jobs <= 0 && threads <= 0) {
    threads = 1;
    jobs = cores;
  } else if (jobs <= 0) {
    jobs = std::max(1, cores / threads);
  } else if (threads <= 0) {
    threads = std::max(1, cores / jobs);
  }
  jobs = std::min<int>(jobs, static_cast<int>(study.cases.size()));
  if (jobs * threads > cores)
    std::printf("warning: %d jobs x %d threads > %d cores: the cases will slow each other\n", jobs, threads, cores);
  const fs::path out = opt.out_dir.empty() ? fs::path("runs") / study.name : opt.out_dir;

  // Plan: every case built once (counts, steps), the throughput measured on the smallest.
  std::vector<CasePlan> plans;
  for (const auto& c : study.cases) plans.push_back(plan_case(case_spec(study, c)));
  std::size_t smallest = 0;
  for (std::size_t i = 0; i < plans.size(); ++i)
    if (plans[i].n_fluid + plans[i].n_wall < plans[smallest].n_fluid + plans[smallest].n_wall) smallest = i;
  std::string how;
  const double rate = measure_throughput(plans[smallest].spec, threads, how);
  double total = 0.0, longest = 0.0;
  std::printf("study '%s': %zu cases from %s, %d job(s) x %d thread(s)\n", study.name.c_str(), study.cases.size(),
              study.base_case.string().c_str(), jobs, threads);
  std::printf("  %-34s %9s %9s %10s %10s %10s\n", "case", "fluid", "wall", "dt (s)", "steps", "est. wall");
  for (std::size_t i = 0; i < plans.size(); ++i) {
    auto& p = plans[i];
    p.estimate_s = p.steps * static_cast<double>(p.n_fluid + p.n_wall) / rate;
    total += p.estimate_s;
    longest = std::max(longest, p.estimate_s);
    std::printf("  %-34s %9zu %9zu %10.3g %10.3g %10s\n", study.cases[i].id.c_str(), p.n_fluid, p.n_wall, p.dt, p.steps,
                duration(p.estimate_s).c_str());
  }
  const double span = std::max(total / jobs, longest);
  std::printf("  total: %s of case time, about %s with %d job(s) (throughput %s; steps from the first time step)\n",
              duration(total).c_str(), duration(span).c_str(), jobs, how.c_str());
  std::size_t early = 0;
  for (const auto& p : plans) early += p.spec.jump && p.spec.jump->stop_when_steady ? 1 : 0;
  if (early > 0)
    std::printf("  %zu case(s) with jump.stop_when_steady end once steady: for them these are the longest, to time.end\n",
                early);
  std::fflush(stdout);
  if (opt.plan_only) return 0;

  fs::create_directories(out / "cases");
  io::write_file_atomic(out / "study.toml", read_text(study.file));
  std::vector<CaseRecord> rec(study.cases.size());
  std::vector<std::size_t> todo;
  // Cases interrupted with a checkpoint of the same case continue from it (`froude run --resume`).
  std::vector<char> resume(study.cases.size(), 0);
  for (std::size_t i = 0; i < study.cases.size(); ++i) {
    const fs::path file = out / "cases" / (study.cases[i].id + ".toml");
    const fs::path dir = out / "cases" / study.cases[i].id;
    const std::string text = case_to_toml(plans[i].spec);
    bool done = false;
    if (read_text(file) == text && fs::exists(dir / "summary.json")) {
      try {
        const io::Json s = io::read_json_file(dir / "summary.json");
        const io::Json* st = s.find("status");
        done = st && st->kind() == io::Json::Kind::String && st->as_string() == "completed";
      } catch (const Error&) {
      }
    }
    if (!done && read_text(file) == text && fs::exists(dir / kCheckpointFile) && fs::exists(dir / "resolved.toml"))
      resume[i] = 1;
    if (!done) io::write_file_atomic(file, text);
    rec[i].status = done ? "completed" : "pending";
    rec[i].resumed = done;
    if (!done) todo.push_back(i);
  }
  if (todo.size() < study.cases.size())
    std::printf("  %zu case(s) already complete for the same case: not run again\n", study.cases.size() - todo.size());
  write_study_table(study, plans, rec, out);

  double est_left = 0.0;
  for (std::size_t i : todo) est_left += plans[i].estimate_s;
  std::vector<Running> running;
  std::size_t next = 0, finished = 0;
  double est_done = 0.0, real_done = 0.0;
  const auto t0 = Clock::now();
  auto last_progress = t0;
  bool stopping = false;
  while ((!stopping && next < todo.size()) || !running.empty()) {
    const bool stop_now = opt.stop && opt.stop->load();
    if (stop_now && !stopping) {
      stopping = true;
      std::printf("study: stopping: each running case writes its state and stops\n");
      for (const auto& r : running) kill(r.pid, SIGINT);
    }
    while (!stopping && next < todo.size() && static_cast<int>(running.size()) < jobs) {
      const std::size_t i = todo[next++];
      const fs::path dir = out / "cases" / study.cases[i].id;
      std::vector<std::string> args = {"run", "--resume", dir.string(), "--threads", std::to_string(threads), "--quiet"};
      if (!resume[i]) {
        fs::remove_all(dir);  // an interrupted or failed earlier attempt
        args = {"run", (out / "cases" / (study.cases[i].id + ".toml")).string(), "--out",
                dir.string(), "--threads", std::to_string(threads), "--quiet"};
      } else {
        std::printf("study: case %s continues from its checkpoint\n", study.cases[i].id.c_str());
      }
      running.push_back({i, spawn(opt.froude_exe, args, out / "cases" / (study.cases[i].id + ".log")), Clock::now()});
      rec[i].status = "running";
    }
    int wstatus = 0;
    const pid_t pid = waitpid(-1, &wstatus, WNOHANG);
    if (pid > 0) {
      auto it = std::find_if(running.begin(), running.end(), [&](const Running& r) { return r.pid == pid; });
      if (it != running.end()) {
        const std::size_t i = it->index;
        const int code = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + WTERMSIG(wstatus);
        if (code == 2 && resume[i] && !stopping) {  // a checkpoint it refused (another build): run the case afresh
          std::printf("study: case %s: its checkpoint was refused (see its log); running it from the start\n",
                      study.cases[i].id.c_str());
          resume[i] = 0;
          running.erase(it);
          todo.push_back(i);
          continue;
        }
        rec[i].status = code == 0 ? "completed" : code == 3 ? "unstable" : code == 130 ? "interrupted" : "failed";
        rec[i].exit_code = code;
        rec[i].wall_s = std::chrono::duration<double>(Clock::now() - it->start).count();
        running.erase(it);
        ++finished;
        if (code == 0) {
          est_done += plans[i].estimate_s;
          real_done += rec[i].wall_s;
        }
        est_left -= plans[i].estimate_s;
        std::printf("study: case %s %s after %s\n", study.cases[i].id.c_str(), rec[i].status.c_str(),
                    duration(rec[i].wall_s).c_str());
        std::fflush(stdout);
        write_study_table(study, plans, rec, out);
      }
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last_progress).count() >= 10.0 && !running.empty()) {
      last_progress = now;
      // ETA: the plan's estimates of what is left, scaled by how the finished cases compared with theirs.
      const double scale = est_done > 0.0 ? real_done / est_done : 1.0;
      double left = 0.0;
      for (const auto& r : running)
        left += std::max(0.0, plans[r.index].estimate_s * scale - std::chrono::duration<double>(now - r.start).count());
      for (std::size_t k = next; k < todo.size(); ++k) left += plans[todo[k]].estimate_s * scale;
      std::printf("study: %zu done, %zu running, %zu left; %s elapsed, ETA %s\n",
                  study.cases.size() - todo.size() + finished, running.size(), todo.size() - next,
                  duration(std::chrono::duration<double>(now - t0).count()).c_str(), duration(left / jobs).c_str());
      std::fflush(stdout);
    }
  }
  write_study_table(study, plans, rec, out);
  std::printf("study: results in %s (study.csv, study_columns.csv, study.json)\n", out.string().c_str());
  std::fflush(stdout);
  if (opt.plots && !stopping) draw_study_figures(out);

  int failed = 0, interrupted = 0;
  for (const auto& r : rec) {
    failed += (r.status == "failed" || r.status == "unstable");
    interrupted += (r.status == "interrupted" || r.status == "pending");
  }
  if (stopping || interrupted) return 130;
  return failed ? 3 : 0;
}

}  // namespace froude::study
