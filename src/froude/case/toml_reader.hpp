// Helpers of the case parser: typed reads from a toml::table that report every problem as a
// CaseError naming the full key path ("fluid[1].min[0]"), numeric ranges with their messages, and
// the allowed-key check. Internal to the case layer (src/froude/case); the engine does not need it.
#pragma once
#include <toml++/toml.h>

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "froude/case/case.hpp"
#include "froude/case/enum_names.hpp"
#include "froude/core/error.hpp"

namespace froude::case_detail {

// "a.b" / "b" when `parent` is empty.
std::string join_key(std::string_view parent, std::string_view key);
// "a[3]"
std::string index_key(std::string_view parent, std::size_t index);

// "string", "integer", "float", "boolean", "table", "array", "date", "time", "date-time".
std::string_view type_name(const toml::node& node);
// "a string", "an integer", ... (for "got ..." in messages).
std::string type_phrase(const toml::node& node);

// Shortest text that reads back as the same double ("1.5", "1e-05", "nan").
std::string format_number(double v);

// An interval of allowed values; printed as "(0, 1]", "[1, 100000]", "(0, inf)".
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  bool contains(double v) const;
  std::string str() const;
};
constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, true}; }

// Throw "`key`: value V is out of range; allowed R" (+ " (`note`)" when given).
[[noreturn]] void throw_out_of_range(const std::string& key, double value, const Range& range,
                                     std::string_view note = {});
// Finite and inside `range`, or throw with `key`.
void check_range(const std::string& key, double value, const Range& range);
void check_finite(const std::string& key, double value);
void check_finite(const std::string& key, const Point2& p);

// One key of a schema table: a value, a sub-table (`child` >= 0), or an array of tables; with its
// documentation (`froude keys`, docs/case-reference.md). How to add a key: schema.hpp.
struct KeyDef {
  std::string_view name;
  int child = -1;            // schema section of a sub-table / array-of-tables element
  bool table_array = false;  // [[name]]
  std::string_view type = {};     // "float", "integer", "bool", "string", "[x, z]", ... (empty for a table)
  std::string_view def = {};      // default as written in a case ("1.3", "\"symplectic\""), or "required", "none", ...
  std::string_view unit = {};     // SI unit ("m", "m²/s"); empty: dimensionless
  const Range* range = nullptr;      // allowed interval: the one the parser / validate_case check
  std::string (*choices)() = nullptr;  // allowed names: enum_tables' (names_of<enum_tables::kernel>)
  std::string_view allowed = {};  // allowed values in words, where range and choices do not say it all
  std::string_view meaning = {};  // one line
};
std::string key_list(std::span<const KeyDef> keys);  // "dx, h_over_dx, ..."
const KeyDef* find_key(std::span<const KeyDef> keys, std::string_view name);
// Every key of `table` must be in `keys`: "path.k: unknown key; allowed keys: ...".
void check_keys(const toml::table& table, std::string_view path, std::span<const KeyDef> keys);

// Typed reads from one table at `path`. A read of an absent key leaves the output unchanged.
class Reader {
 public:
  Reader(const toml::table* table, std::string path);  // null table: an empty one

  const std::string& path() const { return path_; }
  std::string key(std::string_view name) const { return join_key(path_, name); }
  bool has(std::string_view name) const { return table_->contains(name); }
  // Every key of the table must be in `keys` (see check_keys).
  void allow(std::span<const KeyDef> keys) const { check_keys(*table_, path_, keys); }
  // "`path.name`: required key is missing" (+ detail) unless present.
  void require(std::string_view name, std::string_view detail = {}) const;
  // "`path.name`: not used by `what`" if present.
  void forbid(std::string_view name, std::string_view what) const;

  void read(std::string_view name, double& out) const;  // integers accepted
  void read(std::string_view name, std::optional<double>& out) const;
  void read(std::string_view name, int& out, const Range& range) const;  // integers only
  void read(std::string_view name, bool& out) const;
  void read(std::string_view name, std::string& out) const;
  void read(std::string_view name, Point2& out) const;               // [x, z]
  void read(std::string_view name, std::vector<Point2>& out) const;  // [[x, z], ...]
  void read(std::string_view name, std::optional<Point2>& out) const;
  void read(std::string_view name, std::vector<double>& out) const;  // [a, b, ...]

  template <class E>
  void read_enum(std::string_view name, E& out, std::span<const EnumName<E>> table) const {
    std::string text;
    read(name, text);
    if (!has(name)) return;
    if (auto v = enum_from_string<E>(text, table)) {
      out = *v;
      return;
    }
    throw CaseError(key(name), "unknown value \"" + text + "\"; allowed: " + enum_name_list(table));
  }
  template <class E>
  void read_enum(std::string_view name, E& out) const {
    read_enum(name, out, enum_names(E{}));
  }

  // Sub-table or null if absent; a present non-table is a type error.
  const toml::table* table(std::string_view name) const;
  // Elements of an array of tables ([[name]] or an array of inline tables); empty if absent.
  std::vector<const toml::table*> table_array(std::string_view name) const;

 private:
  const toml::table* table_;
  std::string path_;
};

// Conversions of single nodes, `key` naming the node.
double node_to_double(const toml::node& node, const std::string& key);
Point2 node_to_point(const toml::node& node, const std::string& key);
[[noreturn]] void throw_type(const std::string& key, std::string_view expected, const toml::node& got);

}  // namespace froude::case_detail
