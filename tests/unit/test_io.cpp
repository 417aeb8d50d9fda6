// Output writers: atomic files, VTK PolyData and collections, CSV series and tables, JSON.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "froude/core/error.hpp"
#include "froude/io/atomic_file.hpp"
#include "froude/io/csv.hpp"
#include "froude/io/json.hpp"
#include "froude/io/vtk.hpp"

namespace fs = std::filesystem;
using namespace froude::io;

namespace {

// A fresh, empty folder per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("froude_io_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> list_dir(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

fs::path shared_dir() {
#ifdef FROUDE_SHARED_DIR
  return fs::path(FROUDE_SHARED_DIR);
#else
  return fs::path(FROUDE_SOURCE_DIR) / ".." / "shared";
#endif
}

// The opening tag and the base64 body of the DataArray whose Name is `name`.
struct RawArray {
  std::string tag;
  std::string body;
};

RawArray find_data_array(const std::string& xml, const std::string& name) {
  const std::string key = "Name=\"" + name + "\"";
  const std::size_t at = xml.find(key);
  if (at == std::string::npos) return {};
  const std::size_t open = xml.rfind("<DataArray", at);
  const std::size_t close = xml.find('>', at);
  const std::size_t end = xml.find("</DataArray>", close);
  if (open == std::string::npos || close == std::string::npos || end == std::string::npos) return {};
  return {xml.substr(open, close + 1 - open), xml.substr(close + 1, end - close - 1)};
}

std::uint32_t le_u32(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < 4; ++k)
    v |= std::uint32_t{static_cast<unsigned char>(bytes[at + k])} << (8 * k);
  return v;
}

// Decodes an array body: checks the UInt32 byte-count header and returns the payload as T values.
template <typename T>
std::vector<T> decode_array(const RawArray& a) {
  const std::string raw = base64_decode(a.body);
  EXPECT_GE(raw.size(), 4u);
  if (raw.size() < 4) return {};
  const std::uint32_t bytes = le_u32(raw, 0);
  EXPECT_EQ(bytes, raw.size() - 4);
  EXPECT_EQ(bytes % sizeof(T), 0u);
  std::vector<T> out(bytes / sizeof(T));
  std::memcpy(out.data(), raw.data() + 4, out.size() * sizeof(T));  // the test host is little-endian
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// base64

TEST(IoBase64, Rfc4648Vectors) {
  EXPECT_EQ(base64_encode(""), "");
  EXPECT_EQ(base64_encode("f"), "Zg==");
  EXPECT_EQ(base64_encode("fo"), "Zm8=");
  EXPECT_EQ(base64_encode("foo"), "Zm9v");
  EXPECT_EQ(base64_encode("foob"), "Zm9vYg==");
  EXPECT_EQ(base64_encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64_encode("foobar"), "Zm9vYmFy");
}

TEST(IoBase64, DecodeInvertsEncodeForAllByteValues) {
  std::string all;
  for (int i = 0; i < 256; ++i) all += static_cast<char>(i);
  for (std::size_t len = 0; len <= all.size(); len += 37) {
    const std::string part = all.substr(0, len);
    EXPECT_EQ(base64_decode(base64_encode(part)), part) << "length " << len;
  }
  EXPECT_EQ(base64_encode(all.substr(250)), "+vv8/f7/");
  EXPECT_EQ(base64_decode("Zm9v\n YmE="), "fooba");
}

TEST(IoBase64, DecodeRejectsMalformedInput) {
  EXPECT_THROW(base64_decode("Zm9"), froude::Error);
  EXPECT_THROW(base64_decode("Zm*v"), froude::Error);
  EXPECT_THROW(base64_decode("Z==="), froude::Error);
  EXPECT_THROW(base64_decode("Zg==Zm9v"), froude::Error);
  EXPECT_THROW(base64_decode("Zm=v"), froude::Error);
}

// ---------------------------------------------------------------------------------------------
// atomic files

TEST(IoAtomicFile, WritesAndReplacesWithoutLeavingTempFiles) {
  TempDir dir;
  const fs::path file = dir / "out.txt";
  write_file_atomic(file, "first version\n");
  EXPECT_EQ(read_text(file), "first version\n");
  write_file_atomic(file, "second");
  EXPECT_EQ(read_text(file), "second");
  write_file_atomic(dir / "empty.txt", "");
  EXPECT_EQ(fs::file_size(dir / "empty.txt"), 0u);
  EXPECT_EQ(list_dir(dir.path()), (std::vector<std::string>{"empty.txt", "out.txt"}));
}

TEST(IoAtomicFile, FailureThrowsWithPathAndLeavesNothing) {
  TempDir dir;
  const fs::path file = dir / "missing-folder" / "out.txt";
  try {
    write_file_atomic(file, "x");
    FAIL() << "expected froude::Error";
  } catch (const froude::Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing-folder"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(std::strerror(ENOENT)), std::string::npos) << e.what();
  }
  EXPECT_TRUE(list_dir(dir.path()).empty());
}

// ---------------------------------------------------------------------------------------------
// VTK

TEST(IoVtk, PolyDataPointsAndArraysDecodeBack) {
  TempDir dir;
  const std::vector<double> points = {0.0, 1.5, 0.0, -2.25, 1e-300, 0.0, 3.0, 0.1, 0.0, 1e10, -0.0, 0.0};
  const std::size_t n = points.size() / 3;
  const std::vector<PointArray> arrays = {
      {"pressure", 1, {1.0f, -2.5f, 3.25f, 0.0f}},
      {"velocity", 3, {1, 2, 0, 3, 4, 0, 5, 6, 0, 7, 8, 0}},
  };
  const std::vector<IntPointArray> ints = {{"id", {10, 11, -12, 13}}};
  const fs::path file = dir / "step_0001.vtp";
  write_vtp(file, points, arrays, ints);
  EXPECT_EQ(list_dir(dir.path()), (std::vector<std::string>{"step_0001.vtp"}));

  const std::string xml = read_text(file);
  EXPECT_EQ(xml.rfind("<?xml", 0), 0u);
  EXPECT_NE(xml.find("type=\"PolyData\""), std::string::npos);
  EXPECT_NE(xml.find("byte_order=\"LittleEndian\""), std::string::npos);
  EXPECT_NE(xml.find("header_type=\"UInt32\""), std::string::npos);
  EXPECT_NE(xml.find("NumberOfPoints=\"4\""), std::string::npos);
  EXPECT_NE(xml.find("NumberOfVerts=\"4\""), std::string::npos);
  EXPECT_NE(xml.find("</VTKFile>"), std::string::npos);

  const RawArray pts = find_data_array(xml, "Points");
  ASSERT_FALSE(pts.tag.empty());
  EXPECT_NE(pts.tag.find("type=\"Float64\""), std::string::npos);
  EXPECT_NE(pts.tag.find("NumberOfComponents=\"3\""), std::string::npos);
  EXPECT_NE(pts.tag.find("format=\"binary\""), std::string::npos);
  const std::string raw = base64_decode(pts.body);
  ASSERT_GE(raw.size(), 4u);
  EXPECT_EQ(le_u32(raw, 0), 3 * n * 8);
  const auto decoded = decode_array<double>(pts);
  ASSERT_EQ(decoded.size(), points.size());
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_EQ(decoded[i], points[i]) << i;

  const RawArray p = find_data_array(xml, "pressure");
  EXPECT_NE(p.tag.find("type=\"Float32\""), std::string::npos);
  EXPECT_EQ(decode_array<float>(p), arrays[0].values);
  const RawArray v = find_data_array(xml, "velocity");
  EXPECT_NE(v.tag.find("NumberOfComponents=\"3\""), std::string::npos);
  EXPECT_EQ(decode_array<float>(v), arrays[1].values);
  const RawArray id = find_data_array(xml, "id");
  EXPECT_NE(id.tag.find("type=\"Int32\""), std::string::npos);
  EXPECT_EQ(decode_array<std::int32_t>(id), ints[0].values);

  EXPECT_EQ(decode_array<std::int32_t>(find_data_array(xml, "connectivity")),
            (std::vector<std::int32_t>{0, 1, 2, 3}));
  EXPECT_EQ(decode_array<std::int32_t>(find_data_array(xml, "offsets")),
            (std::vector<std::int32_t>{1, 2, 3, 4}));
}

TEST(IoVtk, EmptyPointSetIsValid) {
  TempDir dir;
  write_vtp(dir / "empty.vtp", {}, {{"rho", 1, {}}}, {});
  const std::string xml = read_text(dir / "empty.vtp");
  EXPECT_NE(xml.find("NumberOfPoints=\"0\""), std::string::npos);
  const RawArray pts = find_data_array(xml, "Points");
  EXPECT_EQ(base64_decode(pts.body), std::string(4, '\0'));
}

TEST(IoVtk, ArrayNamesAreXmlEscaped) {
  TempDir dir;
  write_vtp(dir / "names.vtp", {0, 0, 0}, {{"a<b & \"c\"", 1, {1.0f}}}, {});
  const std::string xml = read_text(dir / "names.vtp");
  EXPECT_NE(xml.find("Name=\"a&lt;b &amp; &quot;c&quot;\""), std::string::npos);
}

TEST(IoVtk, SizeMismatchesThrow) {
  TempDir dir;
  const fs::path f = dir / "bad.vtp";
  const std::vector<double> two = {0, 0, 0, 1, 1, 0};
  EXPECT_THROW(write_vtp(f, {0, 0}, {}, {}), froude::Error);
  EXPECT_THROW(write_vtp(f, two, {{"s", 1, {1.0f}}}, {}), froude::Error);
  EXPECT_THROW(write_vtp(f, two, {{"v", 3, {1, 2, 3, 4, 5}}}, {}), froude::Error);
  EXPECT_THROW(write_vtp(f, two, {{"v", 2, {1, 2, 3, 4}}}, {}), froude::Error);
  EXPECT_THROW(write_vtp(f, two, {{"", 1, {1, 2}}}, {}), froude::Error);
  EXPECT_THROW(write_vtp(f, two, {}, {{"id", {1, 2, 3}}}), froude::Error);
  EXPECT_FALSE(fs::exists(f));
  EXPECT_TRUE(list_dir(dir.path()).empty());
}

TEST(IoVtk, PvdListsAddedFilesAndTimes) {
  TempDir dir;
  PvdCollection pvd(dir / "run.pvd");
  EXPECT_TRUE(fs::exists(dir / "run.pvd"));
  EXPECT_NE(read_text(dir / "run.pvd").find("<Collection>"), std::string::npos);

  pvd.add(0.0, "vtk/step_0000.vtp");
  pvd.add(0.125, "vtk/step_0001.vtp");
  pvd.add(0.1 + 0.2, "vtk/step_0002.vtp");
  ASSERT_EQ(pvd.entries().size(), 3u);

  const std::string xml = read_text(dir / "run.pvd");
  EXPECT_NE(xml.find("type=\"Collection\""), std::string::npos);
  std::vector<std::pair<double, std::string>> found;
  for (std::size_t at = xml.find("<DataSet"); at != std::string::npos; at = xml.find("<DataSet", at + 1)) {
    const std::size_t ts = xml.find("timestep=\"", at) + 10;
    const std::size_t fl = xml.find("file=\"", at) + 6;
    found.emplace_back(std::stod(xml.substr(ts, xml.find('"', ts) - ts)),
                       xml.substr(fl, xml.find('"', fl) - fl));
  }
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found[0], (std::pair<double, std::string>{0.0, "vtk/step_0000.vtp"}));
  EXPECT_EQ(found[1], (std::pair<double, std::string>{0.125, "vtk/step_0001.vtp"}));
  EXPECT_EQ(found[2], (std::pair<double, std::string>{0.1 + 0.2, "vtk/step_0002.vtp"}));  // exact
  EXPECT_EQ(list_dir(dir.path()), (std::vector<std::string>{"run.pvd"}));
}

// ---------------------------------------------------------------------------------------------
// CSV

TEST(IoCsv, SeriesRoundTripsThroughReader) {
  TempDir dir;
  const fs::path file = dir / "energy.csv";
  {
    CsvSeries csv(file, {"t", "kinetic", "potential"});
    EXPECT_EQ(csv.columns(), (std::vector<std::string>{"t", "kinetic", "potential"}));
    csv.row({0.0, 1.0, -9.81});
    csv.row({0.001, 1.0 / 3.0, 123456789012.0});
    // Each row is on disk before the writer is closed.
    const CsvTable partial = read_csv(file);
    EXPECT_EQ(partial.rows(), 2u);
    csv.row({0.002, 1e-300, std::nan("")});
    EXPECT_THROW(csv.row({1.0, 2.0}), froude::Error);
  }
  EXPECT_EQ(read_text(file).substr(0, 22), "t,kinetic,potential\n0,");

  const CsvTable t = read_csv(file);
  EXPECT_EQ(t.names, (std::vector<std::string>{"t", "kinetic", "potential"}));
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_EQ(t.col("t"), (std::vector<double>{0.0, 0.001, 0.002}));
  EXPECT_NEAR(t.col("kinetic")[1], 1.0 / 3.0, 1e-10);
  EXPECT_EQ(t.col("kinetic")[2], 1e-300);
  EXPECT_EQ(t.col("potential")[0], -9.81);
  EXPECT_EQ(t.col("potential")[1], 123456789000.0);  // 10 significant digits
  EXPECT_TRUE(std::isnan(t.col("potential")[2]));
  EXPECT_THROW(t.col("missing"), froude::Error);
}

TEST(IoCsv, SeriesRejectsBadColumns) {
  TempDir dir;
  EXPECT_THROW(CsvSeries(dir / "a.csv", {}), froude::Error);
  EXPECT_THROW(CsvSeries(dir / "b.csv", {"t", "a,b"}), froude::Error);
  EXPECT_THROW(CsvSeries(dir / "c.csv", {"t", ""}), froude::Error);
  EXPECT_THROW(CsvSeries(dir / "no-such-dir" / "d.csv", {"t"}), froude::Error);
}

TEST(IoCsv, ReaderHandlesCrLfBlankLinesAndBom) {
  TempDir dir;
  const fs::path file = dir / "in.csv";
  write_file_atomic(file, "\xEF\xBB\xBF\"x\" , y\r\n1,2.5\r\n\r\n -3 ,+4e2\r\n\r\n\n");
  const CsvTable t = read_csv(file);
  EXPECT_EQ(t.names, (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(t.col("x"), (std::vector<double>{1.0, -3.0}));
  EXPECT_EQ(t.col("y"), (std::vector<double>{2.5, 400.0}));
}

TEST(IoCsv, ReaderRejectsMalformedFiles) {
  TempDir dir;
  const auto check = [&](const std::string& content) {
    write_file_atomic(dir / "bad.csv", content);
    EXPECT_THROW(read_csv(dir / "bad.csv"), froude::Error) << content;
  };
  check("");
  check("\n\n");
  check("a,b\n1\n");
  check("a,b\n1,2,3\n");
  check("a,b\n1,x\n");
  check("a,b\n1,\n");
  check("a,a\n1,2\n");
  EXPECT_THROW(read_csv(dir / "does-not-exist.csv"), froude::Error);
}

TEST(IoCsv, ReadsValidationData) {
  const fs::path data = shared_dir() / "validation-data";
  const CsvTable mm = read_csv(data / "mm_data_1.csv");
  ASSERT_EQ(mm.names.size(), 2u);
  EXPECT_EQ(mm.names[0], "T=t_sqrt_2g_over_a");
  EXPECT_EQ(mm.names[1], "Z=x_over_a");
  ASSERT_EQ(mm.rows(), 10u);
  EXPECT_EQ(mm.col("T=t_sqrt_2g_over_a").front(), 0.849);
  EXPECT_EQ(mm.col("Z=x_over_a").front(), 1.245);

  for (const auto& e : fs::directory_iterator(data)) {
    if (e.path().extension() != ".csv") continue;
    const CsvTable t = read_csv(e.path());
    EXPECT_EQ(t.names.size(), 2u) << e.path();
    EXPECT_GT(t.rows(), 0u) << e.path();
  }
}

// ---------------------------------------------------------------------------------------------
// JSON

TEST(IoJson, EscapesStrings) {
  EXPECT_EQ(Json("plain").dump(), "\"plain\"");
  EXPECT_EQ(Json("say \"hi\"").dump(), R"("say \"hi\"")");
  EXPECT_EQ(Json("C:\\dir\\f").dump(), R"("C:\\dir\\f")");
  EXPECT_EQ(Json("a\nb\tc\rd\be\ff").dump(), R"("a\nb\tc\rd\be\ff")");
  EXPECT_EQ(Json(std::string("\x01\x1f\x7f", 3)).dump(), "\"\\u0001\\u001f\x7f\"");
  EXPECT_EQ(Json(std::string("nul\0x", 5)).dump(), R"("nul\u0000x")");
  EXPECT_EQ(Json("caf\xC3\xA9 / ok").dump(), "\"caf\xC3\xA9 / ok\"");
  Json o = Json::object();
  o["k\"ey"] = 1;
  EXPECT_EQ(o.dump(-1), R"({"k\"ey":1})");
}

TEST(IoJson, FormatsNumbers) {
  EXPECT_EQ(Json(0).dump(), "0");
  EXPECT_EQ(Json(-42).dump(), "-42");
  EXPECT_EQ(Json(3.0).dump(), "3");
  EXPECT_EQ(Json(-0.0).dump(), "0");
  EXPECT_EQ(Json(1e15).dump(), "1000000000000000");
  EXPECT_EQ(Json(9007199254740991.0).dump(), "9007199254740991");
  EXPECT_EQ(Json(std::size_t{123456789}).dump(), "123456789");
  EXPECT_EQ(Json(1234567890123LL).dump(), "1234567890123");
  EXPECT_EQ(Json(0.1).dump(), "0.1");
  EXPECT_EQ(Json(-2.5).dump(), "-2.5");
  EXPECT_EQ(std::stod(Json(0.1 + 0.2).dump()), 0.1 + 0.2);
  EXPECT_EQ(std::stod(Json(9007199254740992.0).dump()), 9007199254740992.0);  // 2^53: shortest form
  EXPECT_EQ(std::stod(Json(1e300).dump()), 1e300);
  EXPECT_EQ(Json(std::numeric_limits<double>::infinity()).dump(), "null");
  EXPECT_EQ(Json(-std::numeric_limits<double>::infinity()).dump(), "null");
  EXPECT_EQ(Json(std::nan("")).dump(), "null");
  EXPECT_EQ(Json(2.5f).dump(), "2.5");
  EXPECT_EQ(Json(7u).dump(), "7");
  EXPECT_EQ(Json(std::int64_t{-7}).dump(), "-7");
}

TEST(IoJson, ConstructorsPickTheIntendedKind) {
  EXPECT_EQ(Json(0).kind(), Json::Kind::Number);
  EXPECT_EQ(Json(1.5).kind(), Json::Kind::Number);
  EXPECT_EQ(Json(true).kind(), Json::Kind::Bool);
  EXPECT_EQ(Json(false).dump(), "false");
  EXPECT_EQ(Json("").kind(), Json::Kind::String);
  EXPECT_EQ(Json(std::string("s")).kind(), Json::Kind::String);
  EXPECT_EQ(Json(std::string_view("sv")).dump(), "\"sv\"");
  EXPECT_EQ(Json().dump(), "null");
  EXPECT_EQ(Json(nullptr).dump(), "null");
  EXPECT_EQ(Json(static_cast<const char*>(nullptr)).dump(), "null");
  EXPECT_EQ(Json::object().dump(), "{}");
  EXPECT_EQ(Json::array().dump(), "[]");
  EXPECT_THROW(Json(1).as_string(), froude::Error);
  EXPECT_EQ(Json(2).as_number(), 2.0);
}

TEST(IoJson, BuildsNestedDocumentsInInsertionOrder) {
  Json doc = Json::object();
  doc["name"] = "dam_break";
  doc["particles"] = std::size_t{5000};
  doc["ok"] = true;
  doc["dt"] = 2.5e-5;
  doc["missing"] = Json();
  Json probes = Json::array();
  probes.push_back(1);
  probes.push_back("two");
  probes.push_back(Json::object());
  doc["probes"] = probes;
  doc["nested"]["depth"] = 2;    // null member becomes an object
  doc["name"] = "dam_break_2d";  // existing key: replaced in place
  EXPECT_EQ(doc.size(), 7u);
  ASSERT_NE(doc.find("particles"), nullptr);
  EXPECT_EQ(doc.find("particles")->as_number(), 5000.0);
  EXPECT_EQ(doc.find("absent"), nullptr);

  EXPECT_EQ(doc.dump(),
            "{\n"
            "  \"name\": \"dam_break_2d\",\n"
            "  \"particles\": 5000,\n"
            "  \"ok\": true,\n"
            "  \"dt\": 2.5e-05,\n"
            "  \"missing\": null,\n"
            "  \"probes\": [\n"
            "    1,\n"
            "    \"two\",\n"
            "    {}\n"
            "  ],\n"
            "  \"nested\": {\n"
            "    \"depth\": 2\n"
            "  }\n"
            "}");
  EXPECT_EQ(doc.dump(-1), R"({"name":"dam_break_2d","particles":5000,"ok":true,"dt":2.5e-05,"missing":null,)"
                          R"("probes":[1,"two",{}],"nested":{"depth":2}})");

  Json s("text");
  EXPECT_THROW(s["k"], froude::Error);
  EXPECT_THROW(s.push_back(1), froude::Error);
}

TEST(IoJson, WritesFileAtomically) {
  TempDir dir;
  Json doc;
  doc["a"] = 1;
  write_json_file(dir / "summary.json", doc);
  EXPECT_EQ(read_text(dir / "summary.json"), "{\n  \"a\": 1\n}\n");
  EXPECT_EQ(list_dir(dir.path()), (std::vector<std::string>{"summary.json"}));
}
