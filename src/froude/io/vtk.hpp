// VTK XML PolyData (.vtp) output of particle sets, and the .pvd collection that ParaView opens as
// a time series.
//
// Layout of a written .vtp: every array is format="binary", i.e. base64 inline, with
// header_type="UInt32" (a 4-byte little-endian byte count precedes each array's data, and header
// and data are encoded together as one base64 block) and byte_order="LittleEndian". Points are
// Float64, point-data arrays Float32 or Int32. Each point is also a vertex cell (Verts with Int32
// connectivity 0..n-1 and offsets 1..n), so ParaView renders the points without a glyph filter.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace froude::io {

// Base64 (RFC 4648, standard alphabet, '=' padding, no line breaks).
std::string base64_encode(const void* data, std::size_t size);
inline std::string base64_encode(std::string_view bytes) { return base64_encode(bytes.data(), bytes.size()); }
// Decodes base64 as written by base64_encode; ASCII whitespace is skipped. Throws froude::Error on
// characters outside the alphabet or misplaced padding. For tests and tools.
std::string base64_decode(std::string_view text);

// A Float32 point-data array: values.size() == n * components, components 1 (scalar) or 3
// (vector; 2D callers pass (vx, vz, 0) to match the point convention below).
struct PointArray {
  std::string name;
  int components = 1;
  std::vector<float> values;
};

// An Int32 point-data array with one value per point (ids, types, flags).
struct IntPointArray {
  std::string name;
  std::vector<std::int32_t> values;
};

// Writes a .vtp file atomically. `points_xyz` holds x, y, z per point (size 3n). 2D runs, whose
// plane is (x, z) with z up, pass (x, z, 0) so that ParaView's default XY view shows the plane
// upright. Throws froude::Error on size mismatches (points not a multiple of 3, an array of the
// wrong length, components other than 1 or 3, an empty name) and on I/O failure.
void write_vtp(const std::filesystem::path& file, const std::vector<double>& points_xyz,
               const std::vector<PointArray>& arrays, const std::vector<IntPointArray>& int_arrays);

// A .pvd collection listing one .vtp file per output time. The constructor writes an empty
// collection (replacing any existing file); each add() appends an entry and rewrites the whole
// .pvd atomically, so the file on disk is always complete. File names are stored as given:
// pass them relative to the .pvd's folder, which is how ParaView resolves them.
class PvdCollection {
 public:
  struct Entry {
    double time;
    std::string file;
  };

  explicit PvdCollection(std::filesystem::path pvd_file);
  // A collection continued from these entries (a resumed run); the file is rewritten with them.
  PvdCollection(std::filesystem::path pvd_file, std::vector<Entry> entries);

  void add(double time, const std::string& relative_vtp_file);

  const std::filesystem::path& file() const { return pvd_file_; }
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  void write() const;

  std::filesystem::path pvd_file_;
  std::vector<Entry> entries_;
};

}  // namespace froude::io
