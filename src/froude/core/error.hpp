// Error types. CaseError carries the key path of a case-file value; SimulationError carries a
// diagnosis of an unstable run (where, when, which quantity).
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

// A run that went unstable or cannot continue.
struct SimulationError : Error {
  using Error::Error;
};

}  // namespace froude
