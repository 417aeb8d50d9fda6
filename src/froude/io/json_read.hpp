// Reading JSON (RFC 8259) into io::Json: what froude's own writers produce (summary.json, the study's
// files), for the study driver and tools. Numbers become doubles; "\uXXXX" escapes (with surrogate
// pairs) become UTF-8; objects keep their order (a repeated key keeps the last value).
#pragma once
#include <filesystem>
#include <initializer_list>
#include <string_view>

#include "froude/io/json.hpp"

namespace froude::io {

// Parses one JSON value (surrounding whitespace allowed, nothing else after it). Throws froude::Error
// naming the line and column of the first problem; nesting deeper than 200 levels is refused.
Json parse_json(std::string_view text);

// Reads and parses a file; the error names the file.
Json read_json_file(const std::filesystem::path& file);

// The number at a path of object members ({"jump", "mass_balance", "window_out_over_in"}); NaN when a
// member is missing, null or not a number, or `j` is null.
double number_at(const Json* j, std::initializer_list<const char*> path);

}  // namespace froude::io
