// The output folder of a run: which files a run writes there, whether a folder holds a previous run,
// and the clean-up before a new run (the previous run's files when it is replaced, the temporaries
// that a killed run left behind).
#pragma once
#include <cstddef>
#include <filesystem>
#include <string_view>

namespace froude {

// What run_case does when the output folder holds a previous run (any of kRunFiles, or a frame):
// replace it (its files are deleted first; the library's default), or refuse with a UsageError and
// touch nothing (the command line without --overwrite).
enum class ExistingRun { replace, refuse };

// Every file a run may write in its folder, besides frames/frame_NNNNN.vtp. A new output file must be
// added here (tests/unit/test_output_folder.cpp checks a flume run's folder against this list).
inline constexpr std::string_view kRunFiles[] = {
    "resolved.toml",    "summary.json",    "series.csv",            "frames.pvd",           "wall_shear.csv",
    "jump_profile.csv", "bed_shear.csv",   "velocity_profiles.csv", "surface_profiles.csv", "wall_forces_mean.csv",
    "checkpoint.bin"};

// True when `dir` holds a file of kRunFiles or a frame (frames/frame_*.vtp).
bool holds_run(const std::filesystem::path& dir);

// Deletes the files of a previous run in `dir` (kRunFiles and the frames; other files stay). Returns
// how many were deleted.
std::size_t clear_run_files(const std::filesystem::path& dir);

// Deletes the temporaries of atomic writes (io/atomic_file: NAME.tmp.PID) of run files in `dir` and
// dir/frames, which a killed run can leave. Returns how many were deleted.
std::size_t remove_run_temporaries(const std::filesystem::path& dir);

// Before a run: throws UsageError when `existing` is refuse and `dir` holds a run (nothing touched).
void check_output_folder(const std::filesystem::path& dir, ExistingRun existing);

}  // namespace froude
