#include "froude/case/toml_reader.hpp"

#include <fmt/format.h>

#include <cmath>

namespace froude::case_detail {

std::string join_key(std::string_view parent, std::string_view key) {
  if (parent.empty()) return std::string(key);
  std::string out(parent);
  out += '.';
  out += key;
  return out;
}

std::string index_key(std::string_view parent, std::size_t index) {
  return fmt::format("{}[{}]", parent, index);
}

std::string_view type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "table";
    case toml::node_type::array:
      return "array";
    case toml::node_type::string:
      return "string";
    case toml::node_type::integer:
      return "integer";
    case toml::node_type::floating_point:
      return "float";
    case toml::node_type::boolean:
      return "boolean";
    case toml::node_type::date:
      return "date";
    case toml::node_type::time:
      return "time";
    case toml::node_type::date_time:
      return "date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

std::string type_phrase(const toml::node& node) {
  const std::string_view name = type_name(node);
  const bool vowel = name[0] == 'a' || name[0] == 'i';
  return fmt::format("{} {}", vowel ? "an" : "a", name);
}

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{}", v);
}

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  const bool lo_ok = lo_open ? v > lo : v >= lo;
  const bool hi_ok = hi_open ? v < hi : v <= hi;
  return lo_ok && hi_ok;
}

std::string Range::str() const {
  return fmt::format("{}{}, {}{}", lo_open ? '(' : '[', format_number(lo), format_number(hi),
                     hi_open ? ')' : ']');
}

void throw_out_of_range(const std::string& key, double value, const Range& range, std::string_view note) {
  std::string msg = fmt::format("value {} is out of range; allowed {}", format_number(value), range.str());
  if (!note.empty()) msg += fmt::format(" ({})", note);
  throw CaseError(key, msg);
}

void check_finite(const std::string& key, double value) {
  if (!std::isfinite(value))
    throw CaseError(key, fmt::format("value {} is not a finite number", format_number(value)));
}

void check_finite(const std::string& key, const Point2& p) {
  check_finite(index_key(key, 0), p[0]);
  check_finite(index_key(key, 1), p[1]);
}

void check_range(const std::string& key, double value, const Range& range) {
  check_finite(key, value);
  if (!range.contains(value)) throw_out_of_range(key, value, range);
}

std::string key_list(std::span<const KeyDef> keys) {
  std::string out;
  for (const KeyDef& k : keys) {
    if (!out.empty()) out += ", ";
    out += k.name;
  }
  return out;
}

const KeyDef* find_key(std::span<const KeyDef> keys, std::string_view name) {
  for (const KeyDef& k : keys)
    if (k.name == name) return &k;
  return nullptr;
}

void check_keys(const toml::table& table, std::string_view path, std::span<const KeyDef> keys) {
  for (const auto& [k, node] : table) {
    (void)node;
    if (!find_key(keys, k.str()))
      throw CaseError(join_key(path, k.str()), "unknown key; allowed keys: " + key_list(keys));
  }
}

void throw_type(const std::string& key, std::string_view expected, const toml::node& got) {
  throw CaseError(key, fmt::format("expected {}, got {}", expected, type_phrase(got)));
}

double node_to_double(const toml::node& node, const std::string& key) {
  if (const auto* f = node.as_floating_point()) return f->get();
  if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
  throw_type(key, "a number", node);
}

Point2 node_to_point(const toml::node& node, const std::string& key) {
  const toml::array* arr = node.as_array();
  if (!arr) throw_type(key, "an array [x, z] of 2 numbers", node);
  if (arr->size() != 2)
    throw CaseError(key, fmt::format("expected an array [x, z] of 2 numbers, got {} elements", arr->size()));
  return {node_to_double(*arr->get(0), index_key(key, 0)), node_to_double(*arr->get(1), index_key(key, 1))};
}

namespace {
const toml::table& empty_table() {
  static const toml::table empty;
  return empty;
}
}  // namespace

Reader::Reader(const toml::table* table, std::string path)
    : table_(table ? table : &empty_table()), path_(std::move(path)) {}

void Reader::require(std::string_view name, std::string_view detail) const {
  if (has(name)) return;
  std::string msg = "required key is missing";
  if (!detail.empty()) msg += fmt::format(" ({})", detail);
  throw CaseError(key(name), msg);
}

void Reader::forbid(std::string_view name, std::string_view what) const {
  if (has(name)) throw CaseError(key(name), fmt::format("not used by {}; remove it", what));
}

void Reader::read(std::string_view name, double& out) const {
  if (const toml::node* n = table_->get(name)) out = node_to_double(*n, key(name));
}

void Reader::read(std::string_view name, std::optional<double>& out) const {
  if (const toml::node* n = table_->get(name)) out = node_to_double(*n, key(name));
}

void Reader::read(std::string_view name, int& out, const Range& range) const {
  const toml::node* n = table_->get(name);
  if (!n) return;
  const auto* i = n->as_integer();
  if (!i) throw_type(key(name), "an integer", *n);
  const std::int64_t v = i->get();
  // Range check before narrowing, so a huge value is reported as itself.
  if (!range.contains(static_cast<double>(v)) || v < std::numeric_limits<int>::min() ||
      v > std::numeric_limits<int>::max())
    throw CaseError(key(name), fmt::format("value {} is out of range; allowed {}", v, range.str()));
  out = static_cast<int>(v);
}

void Reader::read(std::string_view name, bool& out) const {
  const toml::node* n = table_->get(name);
  if (!n) return;
  const auto* b = n->as_boolean();
  if (!b) throw_type(key(name), "a boolean", *n);
  out = b->get();
}

void Reader::read(std::string_view name, std::string& out) const {
  const toml::node* n = table_->get(name);
  if (!n) return;
  const auto* s = n->as_string();
  if (!s) throw_type(key(name), "a string", *n);
  out = s->get();
}

void Reader::read(std::string_view name, Point2& out) const {
  if (const toml::node* n = table_->get(name)) out = node_to_point(*n, key(name));
}

void Reader::read(std::string_view name, std::vector<Point2>& out) const {
  const toml::node* n = table_->get(name);
  if (!n) return;
  const toml::array* arr = n->as_array();
  if (!arr) throw_type(key(name), "an array of [x, z] points", *n);
  std::vector<Point2> points;
  points.reserve(arr->size());
  for (std::size_t i = 0; i < arr->size(); ++i)
    points.push_back(node_to_point(*arr->get(i), index_key(key(name), i)));
  out = std::move(points);
}

void Reader::read(std::string_view name, std::optional<Point2>& out) const {
  if (const toml::node* n = table_->get(name)) out = node_to_point(*n, key(name));
}

void Reader::read(std::string_view name, std::vector<double>& out) const {
  const toml::node* n = table_->get(name);
  if (!n) return;
  const toml::array* arr = n->as_array();
  if (!arr) throw_type(key(name), "an array of numbers", *n);
  std::vector<double> values;
  for (std::size_t i = 0; i < arr->size(); ++i) values.push_back(node_to_double(*arr->get(i), index_key(key(name), i)));
  out = std::move(values);
}

const toml::table* Reader::table(std::string_view name) const {
  const toml::node* n = table_->get(name);
  if (!n) return nullptr;
  if (const toml::table* t = n->as_table()) return t;
  throw_type(key(name), "a table", *n);
}

std::vector<const toml::table*> Reader::table_array(std::string_view name) const {
  std::vector<const toml::table*> out;
  const toml::node* n = table_->get(name);
  if (!n) return out;
  const toml::array* arr = n->as_array();
  if (!arr) throw_type(key(name), fmt::format("an array of tables ([[{}]])", name), *n);
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::node* e = arr->get(i);
    const toml::table* t = e->as_table();
    if (!t) throw_type(index_key(key(name), i), "a table", *e);
    out.push_back(t);
  }
  return out;
}

}  // namespace froude::case_detail
