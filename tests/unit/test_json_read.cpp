// io::parse_json: reads back what io::Json writes (the reference is the writer's own RFC 8259 output
// and hand-written documents with known values), and names the line and column of malformed text.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "froude/core/error.hpp"
#include "froude/io/json.hpp"
#include "froude/io/json_read.hpp"

using froude::io::Json;
using froude::io::parse_json;

TEST(IoJsonRead, RoundTripsTheWritersOutput) {
  Json j = Json::object();
  j["status"] = "completed";
  j["steps"] = 123456;
  j["dt"] = 1.2345678901234567e-5;
  j["neg"] = -0.5;
  j["flag"] = false;
  j["missing"] = std::nan("");  // written as null
  j["text"] = "tab\tquote\" back\\slash \xc3\xa9";
  Json a = Json::array();
  a.push_back(1.5);
  a.push_back(Json::object());
  a.push_back(Json::array());
  j["list"] = a;
  for (int indent : {-1, 2}) {
    const Json r = parse_json(j.dump(indent));
    EXPECT_EQ(r.dump(), j.dump());
    EXPECT_EQ(r.find("steps")->as_number(), 123456.0);
    EXPECT_EQ(r.find("dt")->as_number(), 1.2345678901234567e-5);  // shortest round-trip form reads back exactly
    EXPECT_TRUE(r.find("missing")->is_null());
    EXPECT_EQ(r.find("text")->as_string(), "tab\tquote\" back\\slash \xc3\xa9");
    EXPECT_EQ(r.find("list")->size(), 3u);
  }
}

TEST(IoJsonRead, EscapesAndNumbers) {
  const Json r = parse_json(R"( {"u": "\u00e9\ud83d\ude00\n", "e": -1.5E+3, "z": 0, "big": 1e308} )");
  EXPECT_EQ(r.find("u")->as_string(), "\xc3\xa9\xf0\x9f\x98\x80\n");
  EXPECT_EQ(r.find("e")->as_number(), -1500.0);
  EXPECT_EQ(r.find("z")->as_number(), 0.0);
  EXPECT_EQ(r.find("big")->as_number(), 1e308);
}

TEST(IoJsonRead, MalformedTextNamesLineAndColumn) {
  auto message = [](const std::string& t) {
    try {
      parse_json(t);
    } catch (const froude::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("{\n  \"a\": 1,\n  \"b\" 2\n}").find("JSON 3:7"), std::string::npos) << message("{\n  \"a\": 1,\n  \"b\" 2\n}");
  for (const char* bad : {"", "{", "[1,]", "{\"a\":}", "01", "1.", "-", "\"x", "\"\\q\"", "\"\\ud800\"", "tru", "1 2",
                          "{a:1}", "nan", "[1e999]"})
    EXPECT_NE(message(bad), "no error") << bad;
  EXPECT_NE(message(std::string(300, '[') + std::string(300, ']')).find("deeper"), std::string::npos);
}
