#include "froude/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <system_error>

#include "froude/core/error.hpp"

namespace froude::io {

namespace {

[[noreturn]] void fail(const std::string& what, const std::filesystem::path& path, int err) {
  throw Error(what + " '" + path.string() + "': " + std::strerror(err));
}

}  // namespace

void write_file_atomic(const std::filesystem::path& file, std::string_view content, bool durable) {
  std::filesystem::path tmp = file;
  tmp += ".tmp." + std::to_string(static_cast<long long>(::getpid()));

  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) fail("cannot create", tmp, errno);

  bool ok = content.empty() || std::fwrite(content.data(), 1, content.size(), f) == content.size();
  int err = ok ? 0 : errno;
  if (ok && std::fflush(f) != 0) {
    ok = false;
    err = errno;
  }
  if (ok && durable && ::fsync(::fileno(f)) != 0) {
    ok = false;
    err = errno;
  }
  if (std::fclose(f) != 0 && ok) {
    ok = false;
    err = errno;
  }
  if (!ok) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    fail("cannot write", tmp, err != 0 ? err : EIO);
  }
  if (std::rename(tmp.c_str(), file.c_str()) != 0) {
    err = errno;
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    fail("cannot rename '" + tmp.string() + "' to", file, err);
  }
  if (durable) {  // the rename itself on disk: fsync the folder (best effort; not every file system allows it)
    const std::filesystem::path dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
    if (fd >= 0) {
      (void)::fsync(fd);
      ::close(fd);
    }
  }
}

}  // namespace froude::io
