// Helpers of the whole-flume tests (tests/flume, in CI) and the long validation runs (tests/validation,
// scripts/validate.sh): run a case through run_case as `froude run` does and read summary.json's numbers.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

#include "froude/flume/jump.hpp"
#include "froude/io/csv.hpp"
#include "froude/io/json.hpp"
#include "froude/engine/run.hpp"
#include "froude/flume/flume_run.hpp"
#include "../verification/verification_util.hpp"

namespace froude::test {


inline io::Json run(const CaseSpec& spec, const std::string& tag, RunResult* out = nullptr) {
  RunOptions o;
  o.out_dir = std::filesystem::temp_directory_path() / ("froude_vjump_" + tag);
  o.progress = false;
  o.frames = false;
  RunResult r = run_flume_case(spec, o);
  EXPECT_EQ(r.status, RunStatus::completed) << r.message;
  std::printf("%s", r.report.c_str());
  if (out) *out = r;
  return r.summary;
}

inline double num(const io::Json& j, std::initializer_list<const char*> path) {
  const io::Json* p = &j;
  for (const char* k : path) {
    p = p->find(k);
    if (!p) {
      ADD_FAILURE() << "summary.json has no " << k;
      return std::nan("");
    }
  }
  return p->is_null() ? std::nan("") : p->as_number();
}

// A member table of the summary; a missing one fails the test instead of crashing it.
inline const io::Json& obj(const io::Json& j, const char* key) {
  static const io::Json empty = io::Json::object();
  const io::Json* p = j.find(key);
  if (!p) {
    ADD_FAILURE() << "summary.json has no " << key;
    return empty;
  }
  return *p;
}


// One line the validation script (scripts/validate.sh) collects into docs/validation.md:
// "measured: <test>: <what> = <value> (<reference>)".
inline void measured(const char* test, const char* what, double value, const char* reference) {
  std::printf("measured: %s: %s = %.4g (%s)\n", test, what, value, reference);
}


// The books of a refined flume (numerics.refinement): held = initial + in - out - lost + created at the
// interface, to round-off; and the interface creates at most a particle of debt per coarse row (the
// exchange hands whole particles over: engine/refinement/coupled_engine.cpp), |interface| <= rows x the
// coarse particle's mass, rows = wall_height / dx_coarse.
inline void expect_refined_books(const io::Json& mass_balance, const CaseSpec& spec, double dx_coarse) {
  EXPECT_NEAR(num(mass_balance, {"identity_error"}), 0.0, 1e-9 * num(mass_balance, {"held"}));
  const double rows = std::ceil(spec.flume->wall_height / dx_coarse);
  EXPECT_LE(std::abs(num(mass_balance, {"interface"})), rows * spec.rho0 * dx_coarse * dx_coarse * 1.01)
      << num(mass_balance, {"interface"});
}

// The free jump of cases/free_jump_inlet.toml (y1/dx = 5) with the given integrator, against the
// references and tolerances stated at HydraulicJump.FreeJumpInletAgainstBelanger
// (tests/validation/test_long_flumes.cpp). With stop_when_steady the run ends at the first series
// sample where the window [12 s, t], at least 6 s long, is steady by the report's test (before
// time.end = 24 s); over that shorter window the method-of-planes residual's batch standard error is
// about twice the full window's (0.8-1.5 % of S1 against 0.6-1.0 %, measured), so its bound is 2 %
// instead of 1 % of S1.
// name: the test's, for its measured() lines.
inline void free_jump_against_belanger(const std::string& name, const std::string& integrator, bool stop_when_steady) {
  std::vector<std::string> sets = {"numerics.integrator=\"" + integrator + "\""};
  if (stop_when_steady) {
    sets.push_back("jump.stop_when_steady=true");
    sets.push_back("jump.steady_window=6");
  }
  const CaseSpec spec = load_case("free_jump_inlet.toml", sets);
  RunResult r;
  const io::Json s = run(spec, "free_" + integrator, &r);
  const io::Json& j = obj(s, "jump");
  const double F1 = num(j, {"F1"}), ratio = num(j, {"y2_over_y1"});
  const double Y = diagnostics::belanger_ratio(F1);
  measured(name.c_str(), "F1", F1, "case 3.5, within 10 %");
  measured(name.c_str(), "y2/y1 over Belanger - 1", ratio / Y - 1.0, "within 0.05");
  measured(name.c_str(), "E_L/E1 - Belanger's", num(j, {"EL_over_E1"}) - diagnostics::belanger_loss_ratio(F1),
           "within 0.05");
  EXPECT_NEAR(F1, 3.5, 0.35);
  EXPECT_NEAR(ratio / Y - 1.0, 0.0, 0.05) << "y2/y1 = " << ratio << ", Belanger " << Y;
  EXPECT_NEAR(num(j, {"EL_over_E1"}), diagnostics::belanger_loss_ratio(F1), 0.05);
  const io::Json& mb = obj(j, "momentum_balance");
  EXPECT_NEAR(num(j, {"belanger_beta_deviation"}), 0.0, 0.05)
      << "beta1 = " << num(mb, {"beta1"}) << ", beta2 = " << num(mb, {"beta2"});
  EXPECT_NEAR(num(mb, {"flux_residual_over_S1"}), 0.0, 0.05);
  EXPECT_NEAR(num(mb, {"planes_residual"}) / num(mb, {"planes_S1"}), 0.0, stop_when_steady ? 0.02 : 0.01)
      << "+- " << num(mb, {"planes_residual_stderr"});
  EXPECT_NEAR(num(mb, {"volume_y2"}) / num(j, {"y2"}), 1.0, 0.08);
  EXPECT_NEAR(num(mb, {"volume_y1"}) / num(j, {"y1"}), 1.0, 0.03);
  const io::Json& m = obj(j, "mass_balance");
  EXPECT_NEAR(num(m, {"window_out_over_in"}), 1.0, 0.03);
  EXPECT_LT(std::abs(num(j, {"toe_velocity"})), 0.05);
  EXPECT_NEAR(num(m, {"identity_error"}), 0.0, 1e-9 * num(m, {"held"}));
  if (stop_when_steady) {
    const double stopped = num(s, {"stopped_when_steady"});
    EXPECT_GE(stopped, spec.average_from + 6.0 - 1e-9);
    EXPECT_LT(stopped, spec.t_end);
    EXPECT_TRUE(j.find("steady") && j.find("steady")->as_bool());
  }
  const auto t = io::read_csv(r.out_dir / "jump_profile.csv");
  const auto& x = t.col("x");
  const auto& q = t.col("discharge_mean");
  const double q_in = spec.flume->inlet->depth * num(j, {"inlet_velocity_mean"});
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::abs(x[i] - 0.5) < 0.011) {
      EXPECT_NEAR(q[i] / q_in, 1.0, 0.01) << "x = " << x[i];
    }
}

}  // namespace froude::test
