// Helpers of the whole-flume tests (tests/flume, in CI) and the long validation runs (tests/validation,
// scripts/validate.sh): run a case through run_case as `froude run` does and read summary.json's numbers.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <string>

#include "froude/io/json.hpp"
#include "froude/sim/run.hpp"

namespace froude::test {


inline io::Json run(const CaseSpec& spec, const std::string& tag, RunResult* out = nullptr) {
  RunOptions o;
  o.out_dir = std::filesystem::temp_directory_path() / ("froude_vjump_" + tag);
  o.progress = false;
  o.frames = false;
  RunResult r = run_case(spec, o);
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

}  // namespace froude::test
