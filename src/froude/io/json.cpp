#include "froude/io/json.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include "froude/core/error.hpp"
#include "froude/io/atomic_file.hpp"

namespace froude::io {

namespace {

const char* kind_name(Json::Kind k) {
  switch (k) {
    case Json::Kind::Null:
      return "null";
    case Json::Kind::Bool:
      return "bool";
    case Json::Kind::Number:
      return "number";
    case Json::Kind::String:
      return "string";
    case Json::Kind::Array:
      return "array";
    case Json::Kind::Object:
      return "object";
  }
  return "?";
}

[[noreturn]] void wrong_kind(const char* wanted, Json::Kind actual) {
  throw Error(std::string("JSON: expected ") + wanted + ", value is " + kind_name(actual));
}

void newline_indent(std::string& out, int indent, int depth) {
  if (indent < 0) return;
  out += '\n';
  out.append(static_cast<std::size_t>(indent) * static_cast<std::size_t>(depth), ' ');
}

}  // namespace

std::string json_quote(std::string_view s) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(s.size() + 2);
  out += '"';
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20) {
          out += "\\u00";
          out += kHex[c >> 4];
          out += kHex[c & 0xF];
        } else {
          out += ch;  // printable ASCII and UTF-8 bytes pass through
        }
    }
  }
  out += '"';
  return out;
}

std::string json_number(double x) {
  if (!std::isfinite(x)) return "null";
  constexpr double kExactLimit = 9007199254740992.0;  // 2^53
  if (x == std::floor(x) && std::fabs(x) < kExactLimit) {
    return std::to_string(static_cast<long long>(x));  // -0.0 prints as 0
  }
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, x);  // shortest round-trip form
  if (ec != std::errc()) throw Error("JSON: cannot format number");
  return std::string(buf, ptr);
}

Json::Json(const char* s) {
  if (s != nullptr) {
    kind_ = Kind::String;
    string_ = s;
  }
}

Json Json::object() {
  Json j;
  j.kind_ = Kind::Object;
  return j;
}

Json Json::array() {
  Json j;
  j.kind_ = Kind::Array;
  return j;
}

Json& Json::operator[](const std::string& key) {
  if (kind_ == Kind::Null) kind_ = Kind::Object;
  if (kind_ != Kind::Object) wrong_kind("object", kind_);
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    if (keys_[i] == key) return items_[i];
  }
  keys_.push_back(key);
  items_.emplace_back();
  return items_.back();
}

const Json* Json::find(std::string_view key) const {
  if (kind_ != Kind::Object) return nullptr;
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    if (keys_[i] == key) return &items_[i];
  }
  return nullptr;
}

void Json::push_back(Json v) {
  if (kind_ == Kind::Null) kind_ = Kind::Array;
  if (kind_ != Kind::Array) wrong_kind("array", kind_);
  items_.push_back(std::move(v));
}

const Json& Json::at(std::size_t i) const {
  if (kind_ != Kind::Array) wrong_kind("array", kind_);
  if (i >= items_.size()) throw Error("JSON: index " + std::to_string(i) + " past the array's " + std::to_string(items_.size()) + " elements");
  return items_[i];
}

std::size_t Json::size() const { return kind_ == Kind::Array || kind_ == Kind::Object ? items_.size() : 0; }

bool Json::as_bool() const {
  if (kind_ != Kind::Bool) wrong_kind("bool", kind_);
  return bool_;
}

double Json::as_number() const {
  if (kind_ != Kind::Number) wrong_kind("number", kind_);
  return number_;
}

const std::string& Json::as_string() const {
  if (kind_ != Kind::String) wrong_kind("string", kind_);
  return string_;
}

std::string Json::dump(int indent) const {
  std::string out;
  dump_to(out, indent, 0);
  return out;
}

void Json::dump_to(std::string& out, int indent, int depth) const {
  switch (kind_) {
    case Kind::Null:
      out += "null";
      return;
    case Kind::Bool:
      out += bool_ ? "true" : "false";
      return;
    case Kind::Number:
      out += json_number(number_);
      return;
    case Kind::String:
      out += json_quote(string_);
      return;
    case Kind::Array:
    case Kind::Object:
      break;
  }
  const bool is_object = kind_ == Kind::Object;
  out += is_object ? '{' : '[';
  if (items_.empty()) {
    out += is_object ? '}' : ']';
    return;
  }
  for (std::size_t i = 0; i < items_.size(); ++i) {
    if (i > 0) out += ',';
    newline_indent(out, indent, depth + 1);
    if (is_object) {
      out += json_quote(keys_[i]);
      out += indent < 0 ? ":" : ": ";
    }
    items_[i].dump_to(out, indent, depth + 1);
  }
  newline_indent(out, indent, depth);
  out += is_object ? '}' : ']';
}

void write_json_file(const std::filesystem::path& file, const Json& value, int indent) {
  write_file_atomic(file, value.dump(indent) + "\n");
}

}  // namespace froude::io
