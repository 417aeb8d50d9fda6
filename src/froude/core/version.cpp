#include "froude/core/version.hpp"

// FROUDE_VERSION is set by CMakeLists.txt; FROUDE_GIT_COMMIT comes from the header the build writes
// each time (cmake/write_commit.cmake), which only this file includes, so that a new commit recompiles
// one file. The fallbacks keep a build without them working.
#if __has_include("froude_commit.hpp")
#include "froude_commit.hpp"
#endif
#ifndef FROUDE_VERSION
#define FROUDE_VERSION "unknown"
#endif
#ifndef FROUDE_GIT_COMMIT
#define FROUDE_GIT_COMMIT "unknown"
#endif

namespace froude {

const char* version() { return FROUDE_VERSION; }
const char* git_commit() { return FROUDE_GIT_COMMIT; }
std::string version_string() { return std::string(version()) + " (commit " + git_commit() + ")"; }

}  // namespace froude
