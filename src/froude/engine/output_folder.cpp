#include "froude/engine/output_folder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <system_error>
#include <vector>

#include "froude/core/error.hpp"

namespace froude {

namespace fs = std::filesystem;

namespace {

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// A frame's name: frame_ + digits + .vtp (engine/run.cpp writes frame_NNNNN.vtp).
bool is_frame_name(std::string_view name) {
  constexpr std::string_view pre = "frame_", suf = ".vtp";
  return name.size() > pre.size() + suf.size() && name.starts_with(pre) && name.ends_with(suf) &&
         all_digits(name.substr(pre.size(), name.size() - pre.size() - suf.size()));
}

bool is_run_file_name(std::string_view name) {
  return std::find(std::begin(kRunFiles), std::end(kRunFiles), name) != std::end(kRunFiles);
}

// NAME.tmp.PID where NAME passes `is_output` (the temporary of an atomic write, io/atomic_file.cpp).
template <class Pred>
bool is_temporary_of(std::string_view name, Pred is_output) {
  const std::size_t at = name.rfind(".tmp.");
  return at != std::string_view::npos && all_digits(name.substr(at + 5)) && is_output(name.substr(0, at));
}

// The regular files directly in `dir` (none when it does not exist).
std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec)) out.push_back(it->path());
  return out;
}

std::size_t remove_all_of(const std::vector<fs::path>& files) {
  std::size_t n = 0;
  for (const auto& f : files) {
    std::error_code ec;
    if (fs::remove(f, ec)) ++n;
    if (ec) throw Error(fmt::format("cannot delete '{}' from the output folder: {}", f.string(), ec.message()));
  }
  return n;
}

}  // namespace

bool holds_run(const fs::path& dir) {
  for (const auto& f : files_in(dir))
    if (is_run_file_name(f.filename().string())) return true;
  for (const auto& f : files_in(dir / "frames"))
    if (is_frame_name(f.filename().string())) return true;
  return false;
}

std::size_t clear_run_files(const fs::path& dir) {
  std::vector<fs::path> doomed;
  for (const auto& f : files_in(dir))
    if (is_run_file_name(f.filename().string())) doomed.push_back(f);
  for (const auto& f : files_in(dir / "frames"))
    if (is_frame_name(f.filename().string())) doomed.push_back(f);
  return remove_all_of(doomed);
}

std::size_t remove_run_temporaries(const fs::path& dir) {
  std::vector<fs::path> doomed;
  for (const auto& f : files_in(dir))
    if (is_temporary_of(f.filename().string(), is_run_file_name)) doomed.push_back(f);
  for (const auto& f : files_in(dir / "frames"))
    if (is_temporary_of(f.filename().string(), is_frame_name)) doomed.push_back(f);
  return remove_all_of(doomed);
}

void check_output_folder(const fs::path& dir, ExistingRun existing) {
  if (existing == ExistingRun::refuse && holds_run(dir))
    throw UsageError(fmt::format("the output folder '{}' holds a previous run (summary.json, series.csv, frames, ...); "
                                 "give another folder with --out, or --overwrite to replace that run",
                                 dir.string()));
}

}  // namespace froude
