// Reading JSON (RFC 8259) into io::Json: what froude's own writers produce (summary.json, the study's
// files), for the study driver and tools. Numbers become doubles; "\uXXXX" escapes (with surrogate
// pairs) become UTF-8; objects keep their order (a repeated key keeps the last value).
#pragma once
#include <filesystem>
#include <string_view>

#include "froude/io/json.hpp"

namespace froude::io {

// Parses one JSON value (surrounding whitespace allowed, nothing else after it). Throws froude::Error
// naming the line and column of the first problem; nesting deeper than 200 levels is refused.
Json parse_json(std::string_view text);

// Reads and parses a file; the error names the file.
Json read_json_file(const std::filesystem::path& file);

}  // namespace froude::io
