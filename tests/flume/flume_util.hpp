// Helpers of the whole-flume tests (tests/flume, in CI) and the long validation runs (tests/validation,
// scripts/validate.sh): run a case through run_case as `froude run` does and read summary.json's numbers.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <string>

#include "froude/flume/jump.hpp"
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

// The volume-corrected free jump at dx = 1/30 m with the given integrator, against the references of
// tests/flume (HydraulicJump.VolumeCorrectionKeepsTheTailwaterCompact, where they are stated).
inline void volume_corrected_free_jump(const std::string& integrator) {
  const CaseSpec spec = load_case("free_jump_inlet.toml", {"numerics.dx=0.0333333333333",
                                                                 "numerics.volume_correction=\"summation\"",
                                                                 "numerics.integrator=" + integrator,
                                                                 "jump.stop_when_steady=true", "jump.steady_window=6"});
  const io::Json s = run(spec, "free_vc_" + integrator);
  const io::Json& j = obj(s, "jump");
  // jump.stop_when_steady: the run ends at the first series sample where the window [12 s, t], at least
  // 6 s long, is steady by the report's test (outflow/inflow within 3 %, toe drift below 0.05 sqrt(g y1),
  // the toe within 2 y1 of its target), before time.end = 24 s; the report's verdict agrees.
  const double stopped = num(s, {"stopped_when_steady"});
  EXPECT_GE(stopped, spec.average_from + 6.0 - 1e-9);
  EXPECT_LT(stopped, spec.t_end);
  EXPECT_TRUE(j.find("steady") && j.find("steady")->as_bool());
  EXPECT_NEAR(num(j, {"surface_over_mass_y2"}), 1.0, 0.02);
  EXPECT_NEAR(num(j, {"surface_over_mass_y1"}), 1.0, 0.05);
  const io::Json& mb = obj(j, "momentum_balance");
  EXPECT_NEAR(num(mb, {"planes_residual"}) / num(mb, {"planes_S1"}), 0.0, 0.01)
      << "+- " << num(mb, {"planes_residual_stderr"});
  const io::Json& m = obj(j, "mass_balance");
  EXPECT_NEAR(num(m, {"window_out_over_in"}), 1.0, 0.03);
  EXPECT_NEAR(num(m, {"identity_error"}), 0.0, 1e-9 * num(m, {"held"}));
  const double F1 = num(j, {"F1"});
  measured(("VolumeCorrectedFreeJump/" + integrator).c_str(), "y2/y1 / Belanger - 1",
                 num(j, {"y2_over_y1"}) / diagnostics::belanger_ratio(F1) - 1.0, "0 +- 0.05");
  EXPECT_NEAR(num(j, {"y2_over_y1"}) / diagnostics::belanger_ratio(F1) - 1.0, 0.0, 0.05);
  // The basin's energy loss, inflow to tailwater, against the conservation of specific energy
  // E = y + q^2/(2 g y^2) outside the jump (Chow 1959, section 3-1): along the frictionless, gradually
  // varied subcritical tailwater E stays the y2 section's, within 1 % at the outlet's gauge (measured
  // +0.4 %); along the supercritical approach it can only fall (the artificial viscosity dissipates:
  // measured E1 3.9 % below the inlet's), so the basin loses at least what the jump does.
  const double E2 = num(j, {"E2"}), Et = num(j, {"basin_E_tailwater"});
  measured(("VolumeCorrectedFreeJump/" + integrator).c_str(), "tailwater E at the outlet's gauge / E2 - 1", Et / E2 - 1.0,
           "0 +- 0.01");
  EXPECT_NEAR(Et / E2, 1.0, 0.01);
  EXPECT_LE(num(j, {"E1"}), num(j, {"basin_E_in"}));
  EXPECT_GE(num(j, {"basin_EL_over_E_in"}), num(j, {"EL_over_E1"}));
  // The correction's own account: it reached the tailwater (most of the fluid) and left a small gap.
  const io::Json& vc = obj(s, "volume_correction");
  EXPECT_GT(num(vc, {"mean_corrected"}), 0.5 * num(s, {"fluid_particles"}));
  EXPECT_LT(std::abs(num(vc, {"mean_gap"})), 0.02);
}

}  // namespace froude::test
