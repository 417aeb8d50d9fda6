#include "froude/engine/checkpoint.hpp"

#include <fmt/format.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "froude/core/error.hpp"
#include "froude/core/version.hpp"
#include "froude/io/atomic_file.hpp"
#include "froude/engine/run_observer.hpp"
#include "froude/engine/simulation.hpp"

namespace froude {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'F', 'R', 'O', 'U', 'D', 'E', 'C', 'K'};

std::uint64_t fnv1a(std::string_view s) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

std::uint64_t case_hash(std::string_view resolved_toml) { return fnv1a(resolved_toml); }

void write_checkpoint(const fs::path& dir, std::uint64_t hash, int threads, Simulation& sim, RunObserver* observer,
                      RunProgress& progress) {
  io::BinaryWriter payload;
  payload(progress);
  bool has_observer = observer != nullptr;
  payload(has_observer);
  sim.save_state(payload);
  if (observer) observer->save_state(payload);

  io::BinaryWriter file;
  file.raw(kMagic, sizeof kMagic);
  std::uint32_t format = kCheckpointFormat;
  std::string version = version_string();
  double t = sim.time();
  std::int64_t steps = sim.steps();
  std::uint64_t size = payload.bytes().size(), check = fnv1a(payload.bytes());
  file(format, version, hash, threads, t, steps, size, check);
  file.raw(payload.bytes().data(), payload.bytes().size());
  io::write_file_atomic(dir / kCheckpointFile, file.bytes(), /*durable=*/true);
}

Checkpoint read_checkpoint(const fs::path& dir, std::uint64_t hash) {
  const fs::path file = dir / kCheckpointFile;
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw UsageError(fmt::format("no checkpoint to resume from in '{}' ({} is missing: the run wrote none, "
                                 "or it completed); run the case again without --resume",
                                 dir.string(), std::string(kCheckpointFile)));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string bytes = ss.str();
  const std::string where = "checkpoint '" + file.string() + "': ";
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw UsageError(where + "not a froude checkpoint");
  Checkpoint cp;
  std::uint64_t size = 0, check = 0;
  try {
    io::BinaryReader r(std::string_view(bytes).substr(sizeof kMagic));
    std::uint32_t format = 0;
    r(format);
    if (format != kCheckpointFormat)
      throw UsageError(where + fmt::format("format version {}, this build reads version {}", format, kCheckpointFormat));
    CheckpointHeader& h = cp.header;
    r(h.version, h.case_hash, h.threads, h.time, h.steps, size, check);
    if (size > bytes.size()) throw Error("the payload is longer than the file");
    cp.payload.resize(size);
    r.raw(cp.payload.data(), size);
    if (!r.at_end()) throw Error("bytes after the payload");
  } catch (const UsageError&) {
    throw;
  } catch (const Error& e) {
    throw UsageError(where + e.what());
  }
  if (fnv1a(cp.payload) != check) throw UsageError(where + "its payload is corrupt (checksum mismatch)");
  if (cp.header.version != version_string())
    throw UsageError(where + fmt::format("written by froude {}, this is froude {}: a checkpoint resumes with the "
                                         "build that wrote it",
                                         cp.header.version, version_string()));
  if (cp.header.case_hash != hash)
    throw UsageError(where + "its case differs from the folder's resolved.toml (the file was changed, or the "
                             "case resolves differently in this build)");
  return cp;
}

void restore_checkpoint(const Checkpoint& cp, Simulation& sim, RunObserver* observer, RunProgress& progress) {
  try {
    io::BinaryReader r(cp.payload);
    r(progress);
    bool has_observer = false;
    r(has_observer);
    if (has_observer != (observer != nullptr)) throw Error("the run's observer (a flume's monitor) does not match the case");
    sim.load_state(r);
    if (observer) observer->load_state(r);
    if (!r.at_end()) throw Error("bytes left after the state (another case's checkpoint?)");
    if (progress.frame_times.size() != progress.frame_files.size()) throw Error("frame list corrupt");
  } catch (const Error& e) {
    throw UsageError(std::string("checkpoint: cannot restore the state: ") + e.what());
  }
}

}  // namespace froude
