// Shared helpers for the verification tests: load shipped cases, run a Simulation to a time.
#pragma once
#include <omp.h>

#include <string>
#include <vector>

#include "froude/case/parse.hpp"
#include "froude/engine/simulation.hpp"

namespace froude::test {

inline std::string case_file(const std::string& name) { return std::string(FROUDE_SOURCE_DIR) + "/cases/" + name; }
inline std::string shared_file(const std::string& rel) { return std::string(FROUDE_SHARED_DIR) + "/" + rel; }

inline CaseSpec load_case(const std::string& name, const std::vector<std::string>& overrides = {}) {
  return parse_case_file(case_file(name), overrides);
}

// Advance to time t, calling f(sim) after every step.
template <class F>
void run_until(Simulation& sim, double t, F&& f) {
  while (sim.time() < t - 1e-12) {
    sim.step();
    f(sim);
  }
}
inline void run_until(Simulation& sim, double t) {
  run_until(sim, t, [](Simulation&) {});
}

}  // namespace froude::test
