// The study file -> StudySpec: factors expanded into cases (grid or list), overrides gathered per case,
// each case checked by the case layer before anything runs.
#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "froude/case/parse.hpp"
#include "froude/core/error.hpp"
#include "froude/study/study.hpp"

namespace froude::study {
namespace {

const char* const kStudyKeys[] = {"name", "description", "base_case", "combine", "hold_toe_at", "departures"};
const char* const kTopKeys[] = {"study", "factors", "set", "override", "combination"};

std::string quoted_key(std::string_view table, std::string_view key) { return fmt::format("{}.\"{}\"", table, key); }

// A TOML value as the text an override takes ("0.85", "\"beeman\"", "[1.0, 2.0]", "true").
std::string value_text(const toml::node& n) {
  if (const auto* f = n.as_floating_point()) {
    const double v = f->get();
    if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15) return fmt::format("{:.1f}", v);
    return fmt::format("{}", v);  // shortest round-trip form
  }
  if (const auto* i = n.as_integer()) return fmt::format("{}", i->get());
  if (const auto* a = n.as_array()) {
    std::string s = "[";
    for (std::size_t k = 0; k < a->size(); ++k) {
      if (k) s += ", ";
      s += value_text(*a->get(k));
    }
    return s + "]";
  }
  std::ostringstream os;
  if (const auto* s = n.as_string()) os << *s;
  else if (const auto* b = n.as_boolean()) os << *b;
  else if (const auto* t = n.as_table()) os << *t;
  else throw CaseError("", "a study value must be a number, string, boolean, array or inline table");
  return os.str();
}

double value_number(const toml::node& n) {
  if (const auto* f = n.as_floating_point()) return f->get();
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  return std::nan("");
}

// Two factor values are the same when their numbers are equal, or else their texts.
bool same_value(const toml::node& a, const std::string& b_text, double b_number) {
  const double x = value_number(a);
  if (std::isfinite(x) || std::isfinite(b_number)) return x == b_number;
  return value_text(a) == b_text;
}

// A piece of a folder name: the value's text with anything but [A-Za-z0-9.+-] as '_'.
std::string safe(std::string_view s) {
  std::string out;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '+' ||
                    c == '-';
    out += ok ? c : '_';
  }
  return out;
}

// The short name of each factor: its last path component, or the whole path when two share it.
std::vector<std::string> short_names(const std::vector<std::string>& keys) {
  std::vector<std::string> last;
  for (const auto& k : keys) {
    const auto dot = k.rfind('.');
    last.push_back(dot == std::string::npos ? k : k.substr(dot + 1));
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    int same = 0;
    for (const auto& l : last) same += (l == last[i]);
    out.push_back(safe(same > 1 ? keys[i] : last[i]));
  }
  return out;
}

void check_keys(const toml::table& t, std::string_view where, std::span<const char* const> allowed) {
  for (const auto& [k, v] : t) {
    bool ok = false;
    for (const char* a : allowed) ok = ok || k.str() == a;
    if (!ok) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      throw CaseError(where.empty() ? std::string(k.str()) : fmt::format("{}.{}", where, k.str()),
                      fmt::format("unknown key; allowed: {}", list));
    }
  }
}

std::string read_string(const toml::table& t, const char* key, std::string def) {
  const toml::node* n = t.get(key);
  if (!n) return def;
  if (!n->is_string()) throw CaseError(fmt::format("study.{}", key), "must be a string");
  return std::string(n->as_string()->get());
}

}  // namespace

StudySpec parse_study_file(const std::filesystem::path& file) {
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw CaseError("", fmt::format("{}:{}:{}: {}", file.string(), b.line, b.column, e.description()));
  }
  check_keys(root, "", kTopKeys);
  const toml::table* st = root["study"].as_table();
  if (!st) throw CaseError("study", "a study file needs a [study] table with at least base_case");
  check_keys(*st, "study", kStudyKeys);

  StudySpec s;
  s.file = file;
  s.name = read_string(*st, "name", file.stem().string());
  if (s.name.empty() || safe(s.name) != s.name)
    throw CaseError("study.name", fmt::format("\"{}\" must be non-empty, of letters, digits, '.', '+' and '-'", s.name));
  s.description = read_string(*st, "description", "");
  s.departures = read_string(*st, "departures", "");
  const std::string base = read_string(*st, "base_case", "");
  if (base.empty()) throw CaseError("study.base_case", "required: the case file the study varies (relative to the study file)");
  s.base_case = file.parent_path() / base;
  if (!std::filesystem::is_regular_file(s.base_case))
    throw CaseError("study.base_case", fmt::format("no such file: {}", s.base_case.string()));

  if (const toml::node* h = st->get("hold_toe_at")) {
    if (h->is_string()) {
      const std::string v(h->as_string()->get());
      if (v == "array_face") s.toe = ToeTarget::array_face;
      else if (v == "case") s.toe = ToeTarget::case_value;
      else throw CaseError("study.hold_toe_at", fmt::format("\"{}\": allowed \"array_face\", \"case\" or a position in m", v));
    } else if (std::isfinite(value_number(*h))) {
      s.toe = ToeTarget::position;
      s.toe_x = value_number(*h);
    } else {
      throw CaseError("study.hold_toe_at", "must be \"array_face\", \"case\" or a position in m");
    }
  }

  // Overrides for every case.
  std::vector<std::string> common;
  if (const toml::node* n = root.get("set")) {
    const toml::table* t = n->as_table();
    if (!t) throw CaseError("set", "must be a table of case key paths and values");
    for (const auto& [k, v] : *t) common.push_back(fmt::format("{}={}", k.str(), value_text(v)));
  }

  // Factors and the combinations.
  std::vector<std::vector<const toml::node*>> levels;
  if (const toml::node* n = root.get("factors")) {
    const toml::table* t = n->as_table();
    if (!t) throw CaseError("factors", "must be a table: case key path = [values]");
    // In the file's order (a TOML table iterates by key): the first factor varies slowest.
    std::vector<std::pair<std::string_view, const toml::node*>> ordered;
    for (const auto& [k, v] : *t) ordered.emplace_back(k.str(), &v);
    std::stable_sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) {
      return a.second->source().begin.line < b.second->source().begin.line;
    });
    for (const auto& [k, vp] : ordered) {
      const toml::node& v = *vp;
      const toml::array* a = v.as_array();
      const std::string key = quoted_key("factors", k);
      if (!a || a->empty()) throw CaseError(key, "must be a non-empty list of values");
      s.factor_keys.emplace_back(k);
      levels.emplace_back();
      for (const auto& e : *a) levels.back().push_back(&e);
    }
  }
  const std::string combine = read_string(*st, "combine", root.contains("combination") ? "list" : "grid");
  std::vector<std::vector<const toml::node*>> combos;
  if (combine == "grid") {
    if (root.contains("combination")) throw CaseError("combination", "needs study.combine = \"list\"");
    combos.emplace_back();
    for (const auto& lv : levels) {
      std::vector<std::vector<const toml::node*>> next;
      for (const auto& c : combos)
        for (const toml::node* v : lv) {
          next.push_back(c);
          next.back().push_back(v);
        }
      combos = std::move(next);
    }
  } else if (combine == "list") {
    const toml::array* list = root["combination"].as_array();
    if (!list || list->empty()) throw CaseError("combination", "study.combine = \"list\" needs [[combination]] tables");
    for (std::size_t i = 0; i < list->size(); ++i) {
      const toml::table* t = list->get(i)->as_table();
      const std::string where = fmt::format("combination[{}]", i);
      if (!t) throw CaseError(where, "must be a table of factor values");
      std::vector<const toml::node*> c;
      for (std::size_t f = 0; f < s.factor_keys.size(); ++f) {
        const toml::node* v = t->get(s.factor_keys[f]);
        if (!v) throw CaseError(quoted_key(where, s.factor_keys[f]), "missing: every combination gives every factor");
        c.push_back(v);
      }
      if (t->size() != s.factor_keys.size())
        throw CaseError(where, "names a key that is not in [factors]");
      combos.push_back(c);
    }
  } else {
    throw CaseError("study.combine", fmt::format("\"{}\": allowed \"grid\", \"list\"", combine));
  }
  if (combos.size() > 10000) throw CaseError("factors", fmt::format("{} cases: at most 10000", combos.size()));

  // Per-combination overrides.
  const toml::array* ovr = root["override"].as_array();
  if (root.contains("override") && !ovr) throw CaseError("override", "must be [[override]] tables");
  if (ovr)
    for (std::size_t i = 0; i < ovr->size(); ++i) {
      const std::string where = fmt::format("override[{}]", i);
      const toml::table* t = ovr->get(i)->as_table();
      if (!t || !t->get("where") || !t->get("where")->is_table() || !t->get("set") || !t->get("set")->is_table())
        throw CaseError(where, "needs where = { factor = value, ... } and set = { key = value, ... }");
      static const char* const kOverrideKeys[] = {"where", "set"};
      check_keys(*t, where, kOverrideKeys);
      for (const auto& [k, v] : *t->get("where")->as_table()) {
        bool known = false;
        for (const auto& f : s.factor_keys) known = known || f == k.str();
        if (!known) throw CaseError(quoted_key(where + ".where", k.str()), "is not a factor of the study");
      }
    }

  const auto shorts = short_names(s.factor_keys);
  for (const auto& combo : combos) {
    StudyCase c;
    c.overrides = common;
    for (std::size_t f = 0; f < combo.size(); ++f) {
      const std::string text = value_text(*combo[f]);
      c.factors.emplace_back(s.factor_keys[f], text);
      c.factor_numbers.push_back(value_number(*combo[f]));
      c.overrides.push_back(fmt::format("{}={}", s.factor_keys[f], text));
      const std::string shown = combo[f]->is_string() ? std::string(combo[f]->as_string()->get()) : text;
      if (!c.id.empty()) c.id += '_';
      c.id += shorts[f] + safe(shown);
    }
    if (c.id.empty()) c.id = "base";
    if (ovr)
      for (std::size_t i = 0; i < ovr->size(); ++i) {
        const toml::table& t = *ovr->get(i)->as_table();
        bool match = true;
        for (const auto& [k, v] : *t.get("where")->as_table())
          for (std::size_t f = 0; f < s.factor_keys.size(); ++f)
            if (s.factor_keys[f] == k.str()) match = match && same_value(v, c.factors[f].second, c.factor_numbers[f]);
        if (match)
          for (const auto& [k, v] : *t.get("set")->as_table()) c.overrides.push_back(fmt::format("{}={}", k.str(), value_text(v)));
      }
    for (const auto& other : s.cases)
      if (other.id == c.id) throw CaseError("factors", fmt::format("two cases have the same values ({})", c.id));
    s.cases.push_back(std::move(c));
  }
  for (const auto& c : s.cases) case_spec(s, c);  // every case must pass the case layer before any runs
  return s;
}

CaseSpec case_spec(const StudySpec& study, const StudyCase& c) {
  std::vector<std::string> ov = c.overrides;
  auto parse = [&](const std::vector<std::string>& o) {
    try {
      return parse_case_file(study.base_case.string(), o);
    } catch (const CaseError& e) {
      std::string list;
      for (const auto& f : c.factors) list += (list.empty() ? "" : ", ") + f.first + " = " + f.second;
      std::string what = e.what();
      if (!e.key.empty() && what.rfind(e.key + ": ", 0) == 0) what.erase(0, e.key.size() + 2);  // the key once
      throw CaseError(e.key, fmt::format("{} (study case '{}': {})", what, c.id, list));
    }
  };
  CaseSpec spec = parse(ov);
  if (study.toe != ToeTarget::case_value && spec.flume) {
    // The seed's set-up: the tailgate is adjusted so that the jump forms on the array. The tailwater
    // starts from the base case's flume.outlet.depth, or where that is 0 from Belanger's conjugate
    // depth of the inflow times flume.outlet.belanger_fraction (settable per case), and the toe control
    // holds the toe at the target: the array's upstream face (or the solid block's), or the study's x.
    // (An obstacle takes part of the momentum Belanger's depth would hold back: from that depth its
    // roller is pushed up to the inflow.)
    double x = study.toe_x;
    if (study.toe == ToeTarget::array_face) {
      if (spec.flume->porous) x = spec.flume->porous->x;
      else if (spec.flume->obstacle) x = spec.flume->obstacle->x;
      else throw CaseError("study.hold_toe_at", "\"array_face\" needs [flume.porous] or [flume.obstacle] in the base case");
    }
    if (spec.flume->inlet && spec.flume->inlet->hold_toe_at) {
      ov.push_back(fmt::format("flume.inlet.hold_toe_at={}", x));  // the case holds the toe with the inflow
    } else if (spec.flume->outlet) {
      ov.push_back(fmt::format("flume.outlet.hold_toe_at={}", x));
    } else if (spec.flume->tailgate) {
      ov.push_back(fmt::format("flume.tailgate.hold_toe_at={}", x));
    } else {
      throw CaseError("study.hold_toe_at", "needs a flume with [flume.outlet] or [flume.tailgate] to hold the toe");
    }
    spec = parse(ov);
  }
  return spec;
}

}  // namespace froude::study
