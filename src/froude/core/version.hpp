// The program's version and the commit it was built from (taken when CMake configured the build:
// `git describe --always --dirty`, "unknown" for a build outside a git checkout, e.g. a tarball).
#pragma once
#include <string>

namespace froude {

const char* version();          // the project version, e.g. "0.1.0"
const char* git_commit();       // e.g. "4511a76" or "4511a76-dirty"; "unknown" without git
std::string version_string();   // "0.1.0 (commit 4511a76)", as --version and summary.json give it

}  // namespace froude
