// A small JSON value builder and writer (summaries, diagnostics, run metadata). Values are null,
// bool, number (double), string, array or object; objects keep insertion order. Output follows
// RFC 8259: strings are escaped, numbers that are exactly integral with |x| < 2^53 print without
// decimals, other numbers print in the shortest form that reads back exactly, and non-finite
// numbers (which JSON cannot express) print as null.
#pragma once
#include <concepts>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace froude::io {

class Json {
 public:
  enum class Kind { Null, Bool, Number, String, Array, Object };

  // Constructors for each kind. Exact-match overloads for int, long long, size_t, double, bool
  // and strings keep common calls unambiguous (Json(0) is a number, Json("x") a string); the
  // templates take every other arithmetic type (unsigned, long, float, ...) as a number.
  Json() = default;
  Json(std::nullptr_t) {}
  Json(bool b) : kind_(Kind::Bool), bool_(b) {}
  Json(int x) : kind_(Kind::Number), number_(static_cast<double>(x)) {}
  Json(long long x) : kind_(Kind::Number), number_(static_cast<double>(x)) {}
  Json(std::size_t x) : kind_(Kind::Number), number_(static_cast<double>(x)) {}
  Json(double x) : kind_(Kind::Number), number_(x) {}
  template <typename T>
  requires(std::is_arithmetic_v<T> && !std::same_as<T, bool> && !std::same_as<T, char>) Json(T x)
      : kind_(Kind::Number), number_(static_cast<double>(x)) {}
  Json(char) = delete;  // a char is ambiguous between a number and a one-letter string
  Json(const char* s);  // nullptr gives null
  Json(std::string s) : kind_(Kind::String), string_(std::move(s)) {}
  Json(std::string_view s) : kind_(Kind::String), string_(s) {}
  Json(const void*) = delete;  // stops other pointers from silently becoming bool

  static Json object();
  static Json array();

  Kind kind() const { return kind_; }
  bool is_null() const { return kind_ == Kind::Null; }

  // Object member access: inserts a null member if `key` is absent. A null value becomes an empty
  // object first; any other non-object throws froude::Error. The reference stays valid until the
  // next insertion into this object.
  Json& operator[](const std::string& key);
  Json& operator[](std::size_t) = delete;  // no index access; stops j[0] from meaning j[(char*)0]
  // The member `key`, or nullptr if absent or this is not an object.
  const Json* find(std::string_view key) const;

  // Appends to an array; a null value becomes an empty array first, any other non-array throws.
  void push_back(Json v);

  // Element i of an array; throws froude::Error for other kinds or an index out of range.
  const Json& at(std::size_t i) const;

  // Members of an object or elements of an array; 0 for other kinds.
  std::size_t size() const;
  // An object's keys in insertion order (empty for other kinds).
  const std::vector<std::string>& keys() const { return keys_; }

  // Accessors; each throws froude::Error if the kind differs.
  bool as_bool() const;
  double as_number() const;
  const std::string& as_string() const;

  // Serialises the value. indent >= 0: pretty-printed, `indent` spaces per level (empty arrays and
  // objects as [] and {}); indent < 0: compact, on one line. No trailing newline.
  std::string dump(int indent = 2) const;

 private:
  void dump_to(std::string& out, int indent, int depth) const;

  Kind kind_ = Kind::Null;
  bool bool_ = false;
  double number_ = 0.0;
  std::string string_;
  std::vector<Json> items_;        // array elements, or object values (parallel to keys_)
  std::vector<std::string> keys_;  // object keys, in insertion order
};

// Escapes `s` as a JSON string literal, quotes included.
std::string json_quote(std::string_view s);
// Formats a number as Json::dump does ("null" when not finite).
std::string json_number(double x);

// Writes value.dump(indent) plus a newline to `file` atomically (froude::io::write_file_atomic).
void write_json_file(const std::filesystem::path& file, const Json& value, int indent = 2);

}  // namespace froude::io
