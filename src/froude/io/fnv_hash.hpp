// FNV-1a, 64 bits (Fowler, Noll, Vo): a fingerprint of a file's text, so that `froude analyse` can tell
// that resolved.toml is the one the run wrote. A consistency check, not a cryptographic hash.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace froude::io {

inline std::string fnv1a64_hex(std::string_view text) {
  std::uint64_t h = 14695981039346656037ULL;  // offset basis
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;  // FNV prime
  }
  return fmt::format("{:016x}", h);
}

}  // namespace froude::io
