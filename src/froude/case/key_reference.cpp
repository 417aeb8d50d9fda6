// The key reference from the schema: text for `froude keys`, Markdown for docs/case-reference.md.
#include "froude/case/key_reference.hpp"

#include <fmt/format.h>

#include <cmath>

#include "froude/case/schema.hpp"

namespace froude {
namespace {

using case_detail::KeyDef;
using case_detail::Range;

struct Table {
  std::string path;  // "flume.inlet", "fluid"
  int section;
  const KeyDef* def;  // the key that opens it in its parent table
};

void collect(int section, const std::string& parent, std::vector<Table>& out) {
  for (const KeyDef& k : case_detail::section_keys(section)) {
    if (k.child < 0 || k.child == case_detail::kDerived) continue;
    const std::string path = case_detail::join_key(parent, k.name);
    out.push_back({path, k.child, &k});
    collect(k.child, path, out);
  }
}

std::vector<Table> all_tables() {
  std::vector<Table> out;
  collect(case_detail::kRoot, "", out);
  return out;
}

std::string header(const Table& t) { return t.def->table_array ? "[[" + t.path + "]]" : "[" + t.path + "]"; }

std::string range_text(const Range& r) {
  if (std::isinf(r.hi) && !std::isinf(r.lo) && r.lo == 0.0) return r.lo_open ? "> 0" : "≥ 0";
  return r.str();
}

// The allowed values in one phrase: the range or the names, then the words.
std::string allowed_text(const KeyDef& k) {
  std::string out;
  if (k.range) out = range_text(*k.range);
  if (k.choices) out = k.choices();
  if (!k.allowed.empty()) out += (out.empty() ? "" : "; ") + std::string(k.allowed);
  return out;
}

// A default that is a TOML value ("1.3", "\"box\"", "[0.0, -9.81]") rather than words ("required").
bool is_literal(std::string_view def) {
  if (def.empty()) return false;
  try {
    const std::string doc = "v = " + std::string(def) + "\n";
    (void)toml::parse(std::string_view(doc));
    return true;
  } catch (const toml::parse_error&) {
    return false;
  }
}

bool is_value(const KeyDef& k) { return k.child < 0; }

void text_table(const Table& t, std::string& out) {
  out += fmt::format("{}  {}\n", header(t), t.def->meaning);
  for (const KeyDef& k : case_detail::section_keys(t.section)) {
    if (!is_value(k)) continue;
    std::string detail(k.type);
    if (!k.unit.empty()) detail += ", " + std::string(k.unit);
    const std::string allowed = allowed_text(k);
    if (!allowed.empty()) detail += ", allowed " + allowed;
    out += fmt::format("  {} = {}  ({})\n      {}\n", case_detail::join_key(t.path, k.name), k.def, detail,
                       k.meaning);
  }
}

// Markdown table cells: '|' escaped.
std::string cell(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

constexpr std::string_view kMarkdownHeader =
    R"(# Case reference

Every key of a case file: its type, default, unit, allowed values and meaning. This file is generated
from the schema in `src/froude/case/schema.hpp` by `froude keys --markdown > docs/case-reference.md`
(the test `case_reference` fails when it is out of date); `froude keys [TABLE]` prints the same on
the terminal. How to set up a flume, a porous array and a study, how to read the results, and the
shipped cases: docs/guide.md.

Case files are TOML in SI units. Unknown keys and tables are errors, naming the key and the allowed
keys; options are named strings; a value out of range is an error naming the key, the value and the
allowed range (exit code 2). A key without a default is required. `froude check` and every run's
`resolved.toml` echo the case with every default filled in. Values with no allowed range given need
only be finite. `dx` is `numerics.dx`, `h` the smoothing length `numerics.h_over_dx` · dx.

A `[flume]` builds its walls, water and open boundaries itself (no `[[fluid]]` or `[[wall]]` needed,
`[domain]` may be left out: the flume's extent). Its solid features are closed shapes with the fluid
outside, each a named body for the force diagnostics; with dynamic walls they must be at least the
kernel support 2h thick, which `thickness = 0` gives (2h rounded up to whole dx).
)";

void markdown_table(const Table& t, std::string& out) {
  std::string intro(t.def->meaning);
  if (!intro.empty() && intro[0] >= 'a' && intro[0] <= 'z')
    intro[0] = static_cast<char>(intro[0] - 'a' + 'A');
  out += fmt::format("\n## `{}`\n\n{}.\n\n", header(t), intro);
  out += "| key | type | default | unit | allowed | meaning |\n|---|---|---|---|---|---|\n";
  for (const KeyDef& k : case_detail::section_keys(t.section)) {
    if (!is_value(k)) continue;
    const std::string def = is_literal(k.def) ? fmt::format("`{}`", k.def) : std::string(k.def);
    out += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", case_detail::join_key(t.path, k.name),
                       cell(k.type), cell(def), cell(k.unit), cell(allowed_text(k)), cell(k.meaning));
  }
}

}  // namespace

std::vector<std::string> case_tables() {
  std::vector<std::string> out;
  for (const Table& t : all_tables()) out.push_back(t.path);
  return out;
}

std::optional<std::string> key_reference_text(std::string_view table) {
  std::string out;
  bool found = table.empty();
  for (const Table& t : all_tables()) {
    const bool inside =
        table.empty() || t.path == table ||
        (t.path.size() > table.size() && t.path.starts_with(table) && t.path[table.size()] == '.');
    if (!inside) continue;
    found = true;
    if (!out.empty()) out += '\n';
    text_table(t, out);
  }
  if (!found) return std::nullopt;
  return out;
}

std::string key_reference_markdown() {
  std::string out(kMarkdownHeader);
  out += "\n## Tables\n\n| table | meaning |\n|---|---|\n";
  for (const Table& t : all_tables()) out += fmt::format("| `{}` | {} |\n", header(t), cell(t.def->meaning));
  for (const Table& t : all_tables()) markdown_table(t, out);
  return out;
}

}  // namespace froude
