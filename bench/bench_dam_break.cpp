// Throughput benchmark (issue: engine performance). The 2D dam break: a 1 m x 2 m column in a
// 4 m x 3 m tank, dp = 0.01 m (20,000 fluid particles), Wendland C2, h = 1.41 dp, artificial
// viscosity, dynamic walls. Reports particle-steps per second (fluid particles x time steps / wall
// time: the time to solution, both schemes taking the same dt here) and particle-sweeps per second
// (symplectic makes two force sweeps a step, verlet one) at 1 and 2 threads, and the share of the
// time spent in the neighbour search (cell-list builds and re-sorting).
// BM_PorousFlume: the seed's porous flume (below), uniform and with variable resolution.
// Run: build/froude_bench   (FROUDE_CASE_DIR overrides where cases/ is found; --benchmark_filter=DamBreak
// or =PorousFlume for one of them)
#include <benchmark/benchmark.h>
#include <omp.h>

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "froude/case/parse.hpp"
#include "froude/engine/simulation.hpp"
#include "froude/flume/flume_scene.hpp"

namespace {

std::string case_path() {
  const char* dir = std::getenv("FROUDE_CASE_DIR");
  return std::string(dir ? dir : FROUDE_CASE_DIR) + "/dam_break_2d.toml";
}

// The process's resident memory now, bytes (/proc/self/statm, second field: resident pages).
double resident_bytes() {
  std::ifstream in("/proc/self/statm");
  double size = 0.0, resident = 0.0;
  in >> size >> resident;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE));
}

void BM_DamBreakSweeps(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  omp_set_num_threads(threads);
  const std::string integrator = state.range(1) == 0 ? "symplectic" : state.range(1) == 1 ? "beeman" : "verlet";
  const std::string precision = state.range(2) == 0 ? "double" : "mixed";
  froude::CaseSpec spec = froude::parse_case_file(
      case_path(), {"numerics.dx=0.01", "numerics.h_over_dx=1.41", "numerics.integrator=" + integrator,
                    "physics.artificial_viscosity=0.05", "numerics.precision=" + precision});
  spec.probes.clear();
  const double rss0 = resident_bytes();
  froude::Simulation sim(spec);
  for (int k = 0; k < 100; ++k) sim.step();  // leave the start-up transient (the column begins to fall)
  // Memory per particle (fluid and wall): the resident memory the simulation added, measured. Only the
  // first benchmark's figure is clean (later ones reuse memory the allocator kept).
  const double rss_per_particle =
      (resident_bytes() - rss0) / static_cast<double>(sim.engine().fluid().size() + sim.engine().walls().size());
  const auto sweeps0 = sim.engine().sweeps();
  const auto steps0 = sim.steps();
  const double neigh0 = sim.engine().neighbour_seconds();
  const double t0 = omp_get_wtime();
  for (auto _ : state) sim.step();
  const double wall = omp_get_wtime() - t0;
  const double sweeps = static_cast<double>(sim.engine().sweeps() - sweeps0);
  const double n = static_cast<double>(sim.engine().fluid().size());
  state.counters["fluid_particles"] = n;
  state.counters["particle_steps_per_s"] = benchmark::Counter(n * static_cast<double>(sim.steps() - steps0) / wall);
  state.counters["particle_sweeps_per_s"] = benchmark::Counter(n * sweeps / wall);
  state.counters["per_thread"] = benchmark::Counter(n * sweeps / wall / threads);
  state.counters["resident_B_per_particle"] = rss_per_particle;
  state.counters["neighbour_share_%"] = 100.0 * (sim.engine().neighbour_seconds() - neigh0) / wall;
  state.SetLabel(integrator + ", " + precision + ", " + std::to_string(threads) + " thread(s)");
}

// The seed's porous flume (cases/porous_jump.toml: q = 10.96 m^2/s, F1 = 3.5, the porosity-0.85 array of
// 0.16 m cylinders, dx = 0.024 m, about 400,000 fluid particles) for a few hundred steps: the cost of
// the case the variable-resolution work is for, per step and per sweep, with the neighbour search's
// share and the memory per particle.
void BM_PorousFlume(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  omp_set_num_threads(threads);
  const std::string integrator = state.range(1) == 0 ? "symplectic" : "verlet";
  const int ratio = static_cast<int>(state.range(2));
  const std::string precision = state.range(3) == 0 ? "double" : "mixed";
  const char* dir = std::getenv("FROUDE_CASE_DIR");
  // The flume as benchmarked since its first figures: no gate over the inflow, V1 from the start (the
  // case's ramp would time a slower stream), so that the figures of docs/performance.md compare.
  std::vector<std::string> over = {"numerics.integrator=" + integrator, "numerics.precision=" + precision,
                                   "flume.inlet.gate=false", "flume.inlet.ramp_time=0"};
  // Variable resolution: fine (dx = 0.024 m) up to 25 m (the inlet's stream, the array at 13.88-17.88 m
  // and the jump), coarse_ratio x dx in the tailwater beyond.
  if (ratio > 1) over.insert(over.end(), {"numerics.refinement.coarse_ratio=" + std::to_string(ratio),
                                          "numerics.refinement.x_max=25"});
  froude::CaseSpec spec =
      froude::parse_case_file(std::string(dir ? dir : FROUDE_CASE_DIR) + "/porous_jump.toml", over);
  spec.probes.clear();
  const double rss0 = resident_bytes();
  froude::Simulation sim = froude::flume_simulation(spec);
  for (int k = 0; k < 20; ++k) sim.step();
  const double rss_per_particle =
      (resident_bytes() - rss0) / static_cast<double>(sim.engine().fluid().size() + sim.engine().walls().size());
  const auto sweeps0 = sim.engine().sweeps();
  const auto steps0 = sim.steps();
  const double neigh0 = sim.engine().neighbour_seconds(), t_sim0 = sim.time();
  const double t0 = omp_get_wtime();
  for (auto _ : state) sim.step();
  const double wall = omp_get_wtime() - t0;
  const double n = static_cast<double>(sim.engine().fluid().size());
  const double steps = static_cast<double>(sim.steps() - steps0);
  state.counters["fluid_particles"] = n;
  state.counters["particle_steps_per_s"] = benchmark::Counter(n * steps / wall);
  state.counters["particle_sweeps_per_s"] = benchmark::Counter(n * static_cast<double>(sim.engine().sweeps() - sweeps0) / wall);
  state.counters["resident_B_per_particle"] = rss_per_particle;
  state.counters["neighbour_share_%"] = 100.0 * (sim.engine().neighbour_seconds() - neigh0) / wall;
  // Wall hours for the seed's 30 s at this pace (the time step as in these steps).
  state.counters["hours_for_30s"] = (30.0 / ((sim.time() - t_sim0) / steps)) * (wall / steps) / 3600.0;
  state.SetLabel(integrator + (ratio > 1 ? ", refined x" + std::to_string(ratio) : std::string()) + ", " + precision +
                 ", " + std::to_string(threads) + " thread(s)");
}

}  // namespace

BENCHMARK(BM_PorousFlume)
    ->ArgsProduct({{1, 2}, {0, 1}, {1, 4}, {0, 1}})
    ->Iterations(100)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK(BM_DamBreakSweeps)
    ->ArgsProduct({{1, 2}, {0, 2}, {0, 1}})
    ->Iterations(400)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
