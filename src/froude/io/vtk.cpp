#include "froude/io/vtk.hpp"

#include <bit>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <utility>

#include "froude/core/error.hpp"
#include "froude/io/atomic_file.hpp"

namespace froude::io {

namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// Value of a base64 character, -1 for characters outside the alphabet.
int decode_char(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

// Appends the little-endian bytes of `v` to `out`.
template <typename T>
void append_le(std::string& out, T v) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  }
  out.append(bytes, sizeof(T));
}

// The binary payload of one DataArray: UInt32 byte count, then the values, all little-endian.
template <typename T>
std::string encode_array(const T* values, std::size_t count, std::string_view name) {
  const std::size_t bytes = count * sizeof(T);
  if (bytes > std::numeric_limits<std::uint32_t>::max()) {
    throw Error("VTK array '" + std::string(name) + "' exceeds 4 GiB, the UInt32 header limit");
  }
  std::string raw;
  raw.reserve(sizeof(std::uint32_t) + bytes);
  append_le(raw, static_cast<std::uint32_t>(bytes));
  if constexpr (std::endian::native == std::endian::little) {
    if (count > 0) raw.append(reinterpret_cast<const char*>(values), bytes);
  } else {
    for (std::size_t i = 0; i < count; ++i) append_le(raw, values[i]);
  }
  return base64_encode(raw);
}

std::string xml_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

template <typename T>
void append_data_array(std::string& xml, std::string_view type, std::string_view name, int components,
                       const T* values, std::size_t count) {
  xml += "        <DataArray type=\"";
  xml += type;
  xml += "\" Name=\"";
  xml += xml_escape(name);
  xml += "\"";
  if (components != 1) {
    xml += " NumberOfComponents=\"";
    xml += std::to_string(components);
    xml += "\"";
  }
  xml += " format=\"binary\">\n          ";
  xml += encode_array(values, count, name);
  xml += "\n        </DataArray>\n";
}

// Shortest decimal that reads back as the same double.
std::string format_time(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", t);
  // Prefer a shorter representation when it round-trips.
  for (int prec = 1; prec < 17; ++prec) {
    char shorter[64];
    std::snprintf(shorter, sizeof shorter, "%.*g", prec, t);
    if (std::strtod(shorter, nullptr) == t) return shorter;
  }
  return buf;
}

}  // namespace

std::string base64_encode(const void* data, std::size_t size) {
  const auto* in = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= size; i += 3) {
    const std::uint32_t v = (std::uint32_t{in[i]} << 16) | (std::uint32_t{in[i + 1]} << 8) | in[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  const std::size_t rest = size - i;
  if (rest == 1) {
    const std::uint32_t v = std::uint32_t{in[i]} << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (rest == 2) {
    const std::uint32_t v = (std::uint32_t{in[i]} << 16) | (std::uint32_t{in[i + 1]} << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

std::string base64_decode(std::string_view text) {
  std::string clean;
  clean.reserve(text.size());
  for (char c : text) {
    if (!is_space(c)) clean += c;
  }
  if (clean.size() % 4 != 0) throw Error("base64: length is not a multiple of 4");
  std::string out;
  out.reserve(clean.size() / 4 * 3);
  for (std::size_t q = 0; q < clean.size(); q += 4) {
    const bool last = q + 4 == clean.size();
    int pad = 0;
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      const char c = clean[q + k];
      if (c == '=') {
        // Padding only in the last quantum, in positions 3 and 4, and nothing but '=' after it.
        if (!last || k < 2) throw Error("base64: misplaced padding");
        ++pad;
        v <<= 6;
        continue;
      }
      if (pad > 0) throw Error("base64: data after padding");
      const int d = decode_char(c);
      if (d < 0) throw Error(std::string("base64: invalid character '") + c + "'");
      v = (v << 6) | static_cast<std::uint32_t>(d);
    }
    out += static_cast<char>((v >> 16) & 0xFF);
    if (pad < 2) out += static_cast<char>((v >> 8) & 0xFF);
    if (pad < 1) out += static_cast<char>(v & 0xFF);
  }
  return out;
}

void write_vtp(const std::filesystem::path& file, const std::vector<double>& points_xyz,
               const std::vector<PointArray>& arrays, const std::vector<IntPointArray>& int_arrays) {
  const std::string where = "write_vtp '" + file.string() + "': ";
  if (points_xyz.size() % 3 != 0) {
    throw Error(where + "points_xyz has " + std::to_string(points_xyz.size()) +
                " values, not a multiple of 3");
  }
  const std::size_t n = points_xyz.size() / 3;
  if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    throw Error(where + "too many points for Int32 cell arrays");
  }
  for (const auto& a : arrays) {
    if (a.name.empty()) throw Error(where + "a point array has an empty name");
    if (a.components != 1 && a.components != 3) {
      throw Error(where + "array '" + a.name + "' has " + std::to_string(a.components) +
                  " components (1 or 3 allowed)");
    }
    if (a.values.size() != n * static_cast<std::size_t>(a.components)) {
      throw Error(where + "array '" + a.name + "' has " + std::to_string(a.values.size()) +
                  " values, expected " + std::to_string(n * static_cast<std::size_t>(a.components)));
    }
  }
  for (const auto& a : int_arrays) {
    if (a.name.empty()) throw Error(where + "an integer point array has an empty name");
    if (a.values.size() != n) {
      throw Error(where + "array '" + a.name + "' has " + std::to_string(a.values.size()) +
                  " values, expected " + std::to_string(n));
    }
  }

  const std::string count = std::to_string(n);
  std::string xml;
  xml.reserve(256 + n * 40);
  xml += "<?xml version=\"1.0\"?>\n";
  xml += "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt32\">\n";
  xml += "  <PolyData>\n";
  xml += "    <Piece NumberOfPoints=\"" + count + "\" NumberOfVerts=\"" + count +
         "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";

  xml += "      <PointData>\n";
  for (const auto& a : arrays) {
    append_data_array(xml, "Float32", a.name, a.components, a.values.data(), a.values.size());
  }
  for (const auto& a : int_arrays) {
    append_data_array(xml, "Int32", a.name, 1, a.values.data(), a.values.size());
  }
  xml += "      </PointData>\n";

  xml += "      <Points>\n";
  append_data_array(xml, "Float64", "Points", 3, points_xyz.data(), points_xyz.size());
  xml += "      </Points>\n";

  std::vector<std::int32_t> cells(n);
  xml += "      <Verts>\n";
  for (std::size_t i = 0; i < n; ++i) cells[i] = static_cast<std::int32_t>(i);
  append_data_array(xml, "Int32", "connectivity", 1, cells.data(), n);
  for (std::size_t i = 0; i < n; ++i) cells[i] = static_cast<std::int32_t>(i + 1);
  append_data_array(xml, "Int32", "offsets", 1, cells.data(), n);
  xml += "      </Verts>\n";

  xml += "    </Piece>\n";
  xml += "  </PolyData>\n";
  xml += "</VTKFile>\n";

  write_file_atomic(file, xml);
}

PvdCollection::PvdCollection(std::filesystem::path pvd_file) : pvd_file_(std::move(pvd_file)) { write(); }

PvdCollection::PvdCollection(std::filesystem::path pvd_file, std::vector<Entry> entries)
    : pvd_file_(std::move(pvd_file)), entries_(std::move(entries)) {
  write();
}

void PvdCollection::add(double time, const std::string& relative_vtp_file) {
  entries_.push_back({time, relative_vtp_file});
  try {
    write();
  } catch (...) {
    entries_.pop_back();
    throw;
  }
}

void PvdCollection::write() const {
  std::string xml;
  xml += "<?xml version=\"1.0\"?>\n";
  xml += "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n";
  xml += "  <Collection>\n";
  for (const auto& e : entries_) {
    xml += "    <DataSet timestep=\"" + format_time(e.time) + "\" group=\"\" part=\"0\" file=\"" +
           xml_escape(e.file) + "\"/>\n";
  }
  xml += "  </Collection>\n";
  xml += "</VTKFile>\n";
  write_file_atomic(pvd_file_, xml);
}

}  // namespace froude::io
