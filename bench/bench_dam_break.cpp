// Throughput benchmark (issue: engine performance). The 2D dam break: a 1 m x 2 m column in a
// 4 m x 3 m tank, dp = 0.01 m (20,000 fluid particles), Wendland C2, h = 1.41 dp, artificial
// viscosity, dynamic walls. Reports particle-sweeps per second (fluid particles x force sweeps /
// wall time; every integrator makes two sweeps a step) at 1 and 2 threads, and the share of the
// time spent in the neighbour search (cell-list builds and re-sorting).
// Run: build/froude_bench   (FROUDE_CASE_DIR overrides where cases/ is found)
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cstdlib>
#include <string>

#include "froude/case/parse.hpp"
#include "froude/sim/simulation.hpp"

namespace {

std::string case_path() {
  const char* dir = std::getenv("FROUDE_CASE_DIR");
  return std::string(dir ? dir : FROUDE_CASE_DIR) + "/dam_break_2d.toml";
}

void BM_DamBreakSweeps(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  omp_set_num_threads(threads);
  const std::string integrator = state.range(1) == 0 ? "symplectic" : "beeman";
  froude::CaseSpec spec = froude::parse_case_file(
      case_path(), {"numerics.dx=0.01", "numerics.h_over_dx=1.41", "numerics.integrator=" + integrator,
                    "physics.artificial_viscosity=0.05"});
  spec.probes.clear();
  froude::Simulation sim(spec);
  for (int k = 0; k < 100; ++k) sim.step();  // leave the start-up transient (the column begins to fall)
  const auto sweeps0 = sim.engine().sweeps();
  const double neigh0 = sim.engine().neighbour_seconds();
  const double t0 = omp_get_wtime();
  for (auto _ : state) sim.step();
  const double wall = omp_get_wtime() - t0;
  const double sweeps = static_cast<double>(sim.engine().sweeps() - sweeps0);
  const double n = static_cast<double>(sim.engine().fluid().size());
  state.counters["fluid_particles"] = n;
  state.counters["particle_sweeps_per_s"] = benchmark::Counter(n * sweeps / wall);
  state.counters["per_thread"] = benchmark::Counter(n * sweeps / wall / threads);
  state.counters["neighbour_share_%"] = 100.0 * (sim.engine().neighbour_seconds() - neigh0) / wall;
  state.SetLabel(integrator + ", " + std::to_string(threads) + " thread(s)");
}

}  // namespace

BENCHMARK(BM_DamBreakSweeps)
    ->ArgsProduct({{1, 2}, {0}})
    ->Iterations(400)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
