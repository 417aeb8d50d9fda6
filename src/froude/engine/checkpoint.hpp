// Checkpoints of a run (time.checkpoint_interval, time.checkpoint_wall_interval, a stop request):
// RUN_DIR/checkpoint.bin holds the whole state between two steps, so that `froude run --resume
// RUN_DIR` continues exactly as the uninterrupted run would have: every particle array of the fluid
// and wall sets in its storage order (doubles bit for bit), time, step count, the next time step,
// the integrator's state, the open boundaries and moving bodies, the mass counters, the flume's
// averages and controllers (the run's observer, engine/run_observer.hpp), and the run driver's schedules and file lengths
// (RunProgress). Written atomically (temporary file, fsync, rename): a run killed at any moment
// leaves the previous checkpoint or the new one.
//
// Layout: the magic "FROUDECK", the format version (uint32), a header (froude's version string, the
// FNV-1a hash of resolved.toml, the thread count, time, steps, the payload's length and FNV-1a
// hash), then the payload (RunProgress, the Simulation, the observer's state). Numbers are stored as the
// machine's bytes: a checkpoint is read back by the same build on the same kind of machine.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "froude/core/vec.hpp"
#include "froude/io/binary_archive.hpp"

namespace froude {

class Simulation;
class RunObserver;

inline constexpr std::string_view kCheckpointFile = "checkpoint.bin";
inline constexpr std::uint32_t kCheckpointFormat = 1;

// The run driver's own state (engine/run.cpp): output schedules, frame counter and the frames so far,
// the wall-shear averages, the lengths of the row-by-row files at the checkpoint, wall time so far.
struct RunProgress {
  bool frames = true;  // VTK frames written (the run's --no-frames)
  int frame = 0;       // next frame index
  double next_frame = 0.0, next_row = 0.0, last_row_time = -1.0, next_surface = 0.0, last_surface_time = -1.0;
  double next_checkpoint = 0.0;  // simulated time of the next checkpoint (time.checkpoint_interval)
  std::vector<Vec<2>> shear_sum;
  long long shear_samples = 0;
  std::vector<double> frame_times;  // frames.pvd's entries
  std::vector<std::string> frame_files;
  long long series_bytes = 0, surface_bytes = 0;  // series.csv, surface_profiles.csv (0: none)
  double wall_seconds = 0.0;  // wall time of the run before this resume
  template <class Ar>
  void checkpoint_state(Ar& ar) {
    ar(frames, frame, next_frame, next_row, last_row_time, next_surface, last_surface_time, next_checkpoint,
       shear_sum, shear_samples, frame_times, frame_files, series_bytes, surface_bytes, wall_seconds);
  }
};

struct CheckpointHeader {
  std::string version;          // version_string() of the build that wrote it
  std::uint64_t case_hash = 0;  // case_hash(resolved.toml)
  int threads = 0;              // OpenMP threads of the run
  double time = 0.0;
  std::int64_t steps = 0;
};

// FNV-1a 64-bit hash of the resolved case's text (resolved.toml).
std::uint64_t case_hash(std::string_view resolved_toml);

// Writes dir/checkpoint.bin atomically and durably. `observer` is null for a run without one.
void write_checkpoint(const std::filesystem::path& dir, std::uint64_t hash, int threads, Simulation& sim,
                      RunObserver* observer, RunProgress& progress);

// A checkpoint read from dir/checkpoint.bin, its header checked against this build and the case.
struct Checkpoint {
  CheckpointHeader header;
  std::string payload;
};
// Throws UsageError (the command line's exit 2) when there is no checkpoint, it is not one, its
// format or froude version differs from this build's, its payload is corrupt, or its case hash
// differs from `hash` (resolved.toml was changed).
Checkpoint read_checkpoint(const std::filesystem::path& dir, std::uint64_t hash);

// Restores the state into a Simulation (and its observer) built from the same case.
void restore_checkpoint(const Checkpoint& cp, Simulation& sim, RunObserver* observer, RunProgress& progress);

}  // namespace froude
