cmake_minimum_required(VERSION 3.25)
project(froude VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FROUDE_WERROR "Treat warnings as errors (developer build)" OFF)
option(FROUDE_SANITIZE "Build with address + undefined-behaviour sanitizers" OFF)
option(FROUDE_NATIVE "Optimise for the build machine (-march=native)" OFF)
option(FROUDE_BUILD_TESTS "Build the test suite" ON)
option(FROUDE_BUILD_BENCH "Build the benchmark" ON)

# Dependencies: Debian packages only (scripts/install-deps.sh installs them).
find_package(tomlplusplus 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)

add_library(froude_warnings INTERFACE)
target_compile_options(froude_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${FROUDE_WERROR}>:-Werror>)
add_library(froude_flags INTERFACE)
if(FROUDE_SANITIZE)
  target_compile_options(froude_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(froude_flags INTERFACE -fsanitize=address,undefined)
endif()
if(FROUDE_NATIVE)
  target_compile_options(froude_flags INTERFACE -march=native)
endif()

file(GLOB_RECURSE FROUDE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/froude/*.cpp)
add_library(froude_lib STATIC ${FROUDE_SOURCES})
# The mixed-precision pair loop is vectorised: its square root must not set errno and its selects
# must not keep floating-point traps (froude reads neither); its 16 float lanes fill one AVX-512
# register (GCC prefers 256-bit vectors unless told).
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/froude/engine/mixed_pairs.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-mprefer-vector-width=512")
target_include_directories(froude_lib PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(froude_lib PUBLIC tomlplusplus::tomlplusplus fmt::fmt OpenMP::OpenMP_CXX froude_flags
  PRIVATE froude_warnings)
target_compile_definitions(froude_lib PUBLIC FROUDE_VERSION="${PROJECT_VERSION}")
# Figures and the study report: scripts/froude_plot.py under Debian's python3 with python3-matplotlib
# (scripts/install-deps.sh); `froude plot` and `froude study` call it (FROUDE_PYTHON and
# FROUDE_PLOT_SCRIPT in the environment override these at run time).
set(FROUDE_PYTHON "/usr/bin/python3" CACHE FILEPATH "python3 with matplotlib, for the figures")
target_compile_definitions(froude_lib PRIVATE FROUDE_PYTHON="${FROUDE_PYTHON}"
  FROUDE_PLOT_SCRIPT="${CMAKE_SOURCE_DIR}/scripts/froude_plot.py")
# The commit this build comes from, taken at every build (not only at configure time): `git describe
# --always --dirty` when the source is a git checkout (.git is a folder, or a file in a worktree),
# else "unknown" (a tarball). cmake/write_commit.cmake rewrites the header only when it changed, so
# a new commit recompiles one file (src/froude/core/version.cpp).
find_package(Git QUIET)
set(FROUDE_COMMIT_HEADER "${CMAKE_BINARY_DIR}/generated/froude_commit.hpp")
add_custom_target(froude_commit ALL
  COMMAND "${CMAKE_COMMAND}" -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${FROUDE_COMMIT_HEADER} -DGIT=${GIT_EXECUTABLE}
          -P "${CMAKE_SOURCE_DIR}/cmake/write_commit.cmake"
  BYPRODUCTS "${FROUDE_COMMIT_HEADER}" VERBATIM)
add_dependencies(froude_lib froude_commit)
target_include_directories(froude_lib PRIVATE "${CMAKE_BINARY_DIR}/generated")

add_executable(froude apps/froude.cpp)
target_link_libraries(froude PRIVATE froude_lib CLI11::CLI11 froude_warnings)

if(FROUDE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(froude_bench bench/bench_dam_break.cpp)
  target_link_libraries(froude_bench PRIVATE froude_lib benchmark::benchmark froude_warnings)
  target_compile_definitions(froude_bench PRIVATE FROUDE_CASE_DIR="${CMAKE_SOURCE_DIR}/cases")
endif()

if(FROUDE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
