// The key reference (schema.hpp, `froude keys`, docs/case-reference.md) against the parser: every key
// is documented, every default written as a TOML value is the one a parsed case gets (its echo), and
// every documented range is the one the parser and validate_case enforce (a value just outside it is
// an error naming the key). docs/case-reference.md against `froude keys --markdown`: tests/cli/test_keys.sh.
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "froude/case/key_reference.hpp"
#include "froude/case/parse.hpp"
#include "froude/case/schema.hpp"

namespace froude {
namespace {

using case_detail::KeyDef;

struct Key {
  std::string path;   // "flume.inlet.depth"
  std::string table;  // "flume.inlet" ("fluid[0]" for an array of tables)
  const KeyDef* def;
};

void collect(int section, const std::string& table, std::vector<Key>& out) {
  for (const KeyDef& k : case_detail::section_keys(section)) {
    const std::string path = case_detail::join_key(table, k.name);
    if (k.child == case_detail::kDerived) continue;
    if (k.child >= 0)
      collect(k.child, k.table_array ? path + "[0]" : path, out);
    else
      out.push_back({path, table, &k});
  }
}

std::vector<Key> all_keys() {
  std::vector<Key> out;
  collect(case_detail::kRoot, "", out);
  return out;
}

// Cases that between them hold every table; each sets only what it must.
const std::vector<std::string> kCases = {
    R"(
[domain]
min = [0, 0]
max = [2, 1]
[numerics]
dx = 0.02
[time]
end = 1.5
[[fluid]]
min = [0, 0]
max = [0.5, 0.5]
[[wall]]
min = [0, 0]
max = [2, 1]
[[probe]]
name = "p"
)",
    R"(
[numerics]
dx = 0.02
[time]
end = 1.0
[flume]
length = 20.0
[flume.inlet]
depth = 0.1
froude = 3.5
[flume.outlet]
[flume.porous]
porosity = 0.8
[flume.obstacle]
[jump]
)",
    R"(
[numerics]
dx = 0.02
[time]
end = 1.0
[flume]
length = 10.0
[flume.reservoir]
length = 2.0
depth = 1.0
[flume.sluice_gate]
opening = 0.2
[flume.weir]
x = 5.0
crest = 0.3
[flume.tailgate]
x = 8.0
height = 0.5
)",
    R"(
[numerics]
dx = 0.02
[time]
end = 1.0
[flume]
length = 6.0
[flume.inlet]
discharge = 0.35
froude = 3.5
)",
    R"(
[numerics]
dx = 0.02
[time]
end = 1.0
[flume]
length = 6.0
[flume.inlet]
depth = 0.1
velocity = 3.5
)"};

bool same_value(const toml::node& a, const toml::node& b) {
  if (a.is_number() && b.is_number()) return a.value<double>() == b.value<double>();
  if (a.is_array() && b.is_array()) {
    const toml::array& x = *a.as_array();
    const toml::array& y = *b.as_array();
    if (x.size() != y.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (!same_value(*x.get(i), *y.get(i))) return false;
    return true;
  }
  if (a.is_string() && b.is_string()) return a.value<std::string>() == b.value<std::string>();
  if (a.is_boolean() && b.is_boolean()) return a.value<bool>() == b.value<bool>();
  return false;
}

// A node's value as a case writes it, for the failure messages.
std::string text_of(const toml::node& n) {
  if (n.is_number()) return case_detail::format_number(*n.value<double>());
  std::string out;
  if (n.is_string()) return out.append("\"").append(*n.value<std::string>()).append("\"");
  if (n.is_boolean()) return *n.value<bool>() ? "true" : "false";
  if (const toml::array* a = n.as_array()) {
    out = "[";
    for (std::size_t i = 0; i < a->size(); ++i) out.append(i ? ", " : "").append(text_of(*a->get(i)));
    return out.append("]");
  }
  return out.append(case_detail::type_name(n));
}

TEST(KeyReference, EveryKeyAndTableIsDocumented) {
  for (const Key& k : all_keys()) {
    EXPECT_FALSE(k.def->type.empty()) << k.path << ": no type";
    EXPECT_FALSE(k.def->def.empty()) << k.path << ": no default";
    EXPECT_FALSE(k.def->meaning.empty()) << k.path << ": no meaning";
  }
  for (const std::string& t : case_tables()) {
    const auto text = key_reference_text(t);
    ASSERT_TRUE(text) << t;
    EXPECT_NE(text->find("[" + t + "]"), std::string::npos) << t;
  }
  EXPECT_FALSE(key_reference_text("flume.nope"));
  EXPECT_FALSE(key_reference_text("flume.in"));  // a prefix of a table is not a table
}

// A default written as a TOML value ("1.3", "\"box\"", "[0.0, -9.81]") is what the case gets when the
// key is left out: the resolved echo of each case holds it. Every such key is met at least once.
TEST(KeyReference, DocumentedDefaultsAreTheParsersDefaults) {
  std::map<std::string, int> checked;
  for (const std::string& text : kCases) {
    const toml::table source = toml::parse(text);
    const toml::table echo = toml::parse(case_to_toml(parse_case_string(text)));
    for (const Key& k : all_keys()) {
      toml::table literal;
      try {
        literal = toml::parse("v = " + std::string(k.def->def) + "\n");
      } catch (const toml::parse_error&) {
        continue;  // a default in words ("required", "2 dx", "none")
      }
      checked.try_emplace(k.path, 0);
      if (!echo.at_path(k.table) || source.at_path(k.path)) continue;  // table absent, or key set by the case
      const toml::node* got = echo.at_path(k.path).node();
      ASSERT_NE(got, nullptr) << k.path << " is not in the resolved case";
      EXPECT_TRUE(same_value(*got, *literal.get("v")))
          << k.path << ": documented default " << k.def->def << ", the parser gives " << text_of(*got);
      ++checked[k.path];
    }
  }
  for (const auto& [path, n] : checked) EXPECT_GT(n, 0) << path << ": no test case holds its table";
}

// Just outside each documented range (the bound itself where it is open, the next double or integer
// beyond it where closed) is an error naming the key: the parser and the validator check the range
// the reference prints (they read the same case_limits constant).
TEST(KeyReference, DocumentedRangesAreEnforced) {
  int tested = 0;
  for (const Key& k : all_keys()) {
    const case_detail::Range* r = k.def->range;
    if (!r) continue;
    // The first case that sets the key itself, else the first that holds its table ([physics],
    // [numerics], [time]: every case has them).
    const std::string* base = nullptr;
    for (const std::string& text : kCases)
      if (!base && toml::parse(text).at_path(k.path)) base = &text;
    for (const std::string& text : kCases)
      if (!base && toml::parse(text).at_path(k.table)) base = &text;
    if (!base) base = &kCases[0];
    const bool integer = k.def->type == "integer";
    const auto as_set = [&](double v) {
      const std::string value =
          integer ? std::to_string(static_cast<long long>(v)) : case_detail::format_number(v);
      return k.path + "=" + (integer || value.find_first_of(".en") != std::string::npos ? value : value + ".0");
    };
    std::vector<double> outside, inside;
    if (std::isfinite(r->lo)) {
      outside.push_back(r->lo_open ? r->lo : integer ? r->lo - 1 : std::nextafter(r->lo, -INFINITY));
      inside.push_back(!r->lo_open ? r->lo : integer ? r->lo + 1 : std::nextafter(r->lo, INFINITY));
    }
    if (std::isfinite(r->hi)) {
      outside.push_back(r->hi_open ? r->hi : integer ? r->hi + 1 : std::nextafter(r->hi, INFINITY));
      inside.push_back(!r->hi_open ? r->hi : integer ? r->hi - 1 : std::nextafter(r->hi, -INFINITY));
    }
    for (const double v : outside) {
      const std::string set = as_set(v);
      try {
        parse_case_string(*base, {set});
        ADD_FAILURE() << "--set " << set << " is accepted; documented allowed " << r->str();
      } catch (const CaseError& e) {
        EXPECT_EQ(e.key, k.path) << "--set " << set << ": " << e.what();
      }
      ++tested;
    }
    // Just inside is not refused for this key (a cross check may still name another key), unless the
    // reference says in words that more than the range applies (`allowed`).
    if (!k.def->allowed.empty()) continue;
    for (const double v : inside) {
      const std::string set = as_set(v);
      try {
        parse_case_string(*base, {set});
      } catch (const CaseError& e) {
        EXPECT_NE(e.key, k.path) << "--set " << set << " is refused; documented allowed " << r->str() << ": "
                                 << e.what();
      }
      ++tested;
    }
  }
  EXPECT_GT(tested, 40);
}

}  // namespace
}  // namespace froude
