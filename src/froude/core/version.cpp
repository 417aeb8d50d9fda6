#include "froude/core/version.hpp"

// Both are set by CMakeLists.txt (FROUDE_GIT_COMMIT on this file only, so that a new commit
// recompiles one file); the fallbacks keep a build without them working.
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
