// Error types. CaseError carries the key path of a case-file value; UsageError is a refused request
// (exit code 2, like a case error); SimulationError carries a diagnosis of an unstable run (where,
// when, which quantity).
#pragma once
#include <stdexcept>
#include <string>

namespace froude {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A case-file problem: `key` is the dotted path ("numerics.cfl", "fluid[1].min").
struct CaseError : Error {
  std::string key;
  CaseError(std::string key_path, const std::string& what)
      : Error(key_path.empty() ? what : key_path + ": " + what), key(std::move(key_path)) {}
};

// A request the program refuses before doing anything, as it refuses a bad case (exit code 2): an
// output folder that holds a previous run, without --overwrite.
struct UsageError : Error {
  using Error::Error;
};

// A stop request (Ctrl-C) honoured before the run started (core/stop.hpp): nothing was written; exit
// code 130, as an interrupted run.
struct Interrupted : Error {
  using Error::Error;
};

// Input files of a finished run that are missing, malformed or do not belong together (`froude
// analyse`): exit code 2, the message names the file.
struct RunFolderError : Error {
  using Error::Error;
};

// A run that went unstable or cannot continue.
struct SimulationError : Error {
  using Error::Error;
};

}  // namespace froude
