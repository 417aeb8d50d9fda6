// Atomic file replacement: the content goes to a temporary file beside the target
// ("<file>.tmp.<pid>"), which is flushed, closed and then renamed over the target. A reader (or a
// killed run) therefore sees either the old file or the complete new one under the final name,
// never a partial write. `durable` also forces the data to the disk (fsync of the file before the
// rename, and of the folder after it), so that a power loss keeps the old or the new file too.
#pragma once
#include <filesystem>
#include <string_view>

namespace froude::io {

// Writes `content` to `file` atomically (see above). The folder must exist. Throws froude::Error
// naming the path and the system error on failure; the temporary file is removed in that case.
void write_file_atomic(const std::filesystem::path& file, std::string_view content, bool durable = false);

}  // namespace froude::io
