// The case format's key reference, generated from the schema (schema.hpp): every table and key with
// its type, default, unit, allowed values and meaning. `froude keys [TABLE]` prints it as text;
// `froude keys --markdown` writes docs/case-reference.md (the test case_reference checks that the
// file is up to date).
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace froude {

// Every table of a case by path, in schema order: "case", "domain", "physics", "physics.monaghan_kos",
// ..., "fluid" (the [[fluid]] array), ..., "flume.inlet", ..., "jump".
std::vector<std::string> case_tables();

// The reference as text: one table and its sub-tables, or every table when `table` is empty;
// nullopt when `table` is not a table of the case (case_tables() lists them).
std::optional<std::string> key_reference_text(std::string_view table = {});

// The whole reference as Markdown: the content of docs/case-reference.md.
std::string key_reference_markdown();

}  // namespace froude
