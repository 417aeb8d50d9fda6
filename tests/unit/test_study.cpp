// The study file (study/study.hpp): factors expanded into cases (the grid's size and order, the ids),
// the overrides of [set] and [[override]] reaching each case through the case layer, the toe target
// applied as the seed's set-up asks, and errors naming the study key or the case key and the case.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "froude/core/error.hpp"
#include "froude/study/study.hpp"

using namespace froude;
using namespace froude::study;

namespace {

std::filesystem::path write_study(const std::string& name, const std::string& body) {
  const auto p = std::filesystem::temp_directory_path() / ("froude_unit_study_" + name + ".toml");
  std::ofstream(p) << "[study]\nname = \"" << name << "\"\nbase_case = \"" << FROUDE_SOURCE_DIR
                   << "/cases/porous_jump_quick.toml\"\n" << body;
  return p;
}

std::string error_of(const std::string& name, const std::string& body, std::string* key = nullptr) {
  try {
    parse_study_file(write_study(name, body));
  } catch (const CaseError& e) {
    if (key) *key = e.key;
    return e.what();
  }
  ADD_FAILURE() << "expected a CaseError for " << body;
  return {};
}

}  // namespace

TEST(Study, GridInFileOrderWithOverrides) {
  const StudySpec s = parse_study_file(write_study("grid", R"(
[factors]
"flume.porous.porosity" = [0.0, 0.85, 1.0]
"flume.inlet.froude" = [3.5, 4.5]
[set]
"time.end" = 2.0
"time.average_from" = 1.0
[[override]]
where = { "flume.porous.porosity" = 0.85 }
set = { "numerics.cfl" = 0.15 }
)"));
  ASSERT_EQ(s.cases.size(), 6u);
  EXPECT_EQ(s.factor_keys.front(), "flume.porous.porosity");  // file order, not the table's key order
  EXPECT_EQ(s.cases[0].id, "porosity0.0_froude3.5");
  EXPECT_EQ(s.cases[1].id, "porosity0.0_froude4.5");
  EXPECT_EQ(s.cases[2].id, "porosity0.85_froude3.5");
  for (std::size_t i = 0; i < s.cases.size(); ++i) {
    const CaseSpec c = case_spec(s, s.cases[i]);
    EXPECT_EQ(c.t_end, 2.0);
    EXPECT_EQ(c.cfl, s.cases[i].factor_numbers[0] == 0.85 ? 0.15 : 0.2) << s.cases[i].id;
    EXPECT_EQ(c.flume->porous->porosity, s.cases[i].factor_numbers[0]);
    EXPECT_NEAR(c.flume->inlet->velocity / std::sqrt(9.81 * c.flume->inlet->depth), s.cases[i].factor_numbers[1], 1e-12);
    // The seed's set-up: the tailwater starts from Belanger's depth and holds the toe at the array's face.
    ASSERT_TRUE(c.flume->outlet && c.flume->outlet->hold_toe_at);
    EXPECT_EQ(*c.flume->outlet->hold_toe_at, c.flume->porous->x);
    EXPECT_EQ(c.flume->outlet->depth, 0.0);
  }
}

TEST(Study, ListAndToeTargets) {
  const StudySpec s = parse_study_file(write_study("list", R"(
combine = "list"
hold_toe_at = 1.2
[factors]
"flume.porous.porosity" = [0.85]
"physics.turbulence" = ["sps"]
[[combination]]
"flume.porous.porosity" = 0.85
"physics.turbulence" = "sps"
[[combination]]
"flume.porous.porosity" = 1.0
"physics.turbulence" = "none"
)"));
  ASSERT_EQ(s.cases.size(), 2u);
  EXPECT_EQ(s.cases[1].id, "porosity1.0_turbulencenone");
  EXPECT_EQ(case_spec(s, s.cases[1]).turbulence, Turbulence::none);
  EXPECT_EQ(*case_spec(s, s.cases[0]).flume->outlet->hold_toe_at, 1.2);
  const StudySpec keep = parse_study_file(write_study("keep", "hold_toe_at = \"case\"\n[factors]\n\"flume.inlet.froude\" = [4.0]\n"));
  EXPECT_EQ(*case_spec(keep, keep.cases[0]).flume->outlet->hold_toe_at, 1.6);  // as the case has it
  // A base case's own tailwater start (a solid block's: lower than Belanger's) is kept; 0 stays
  // Belanger's.
  const StudySpec own = parse_study_file(write_study("own_depth", "[factors]\n\"flume.inlet.froude\" = [4.0]\n"
                                                                  "[set]\n\"flume.outlet.depth\" = 0.3\n"));
  EXPECT_EQ(case_spec(own, own.cases[0]).flume->outlet->depth, 0.3);
  EXPECT_EQ(*case_spec(own, own.cases[0]).flume->outlet->hold_toe_at, 1.6);
}

TEST(Study, ErrorsNameTheKey) {
  std::string key;
  error_of("e1", "colour = 1\n", &key);
  EXPECT_EQ(key, "study.colour");
  error_of("e2", "[factors]\n\"flume.inlet.froude\" = []\n", &key);
  EXPECT_EQ(key, "factors.\"flume.inlet.froude\"");
  error_of("e3", "combine = \"random\"\n", &key);
  EXPECT_EQ(key, "study.combine");
  error_of("e4", "[factors]\n\"flume.inlet.froude\" = [3.5]\n[[override]]\nwhere = { \"numerics.dx\" = 1 }\nset = { \"time.end\" = 1.0 }\n", &key);
  EXPECT_EQ(key, "override[0].where.\"numerics.dx\"");
  EXPECT_NE(error_of("e5", "[factors]\n\"flume.inlet.froude\" = [3.5, 3.5]\n").find("same values"), std::string::npos);
  // A value the case layer refuses: the case key, the value's range and the study case.
  const std::string m = error_of("e6", "[factors]\n\"flume.porous.porosity\" = [0.85, 1.5]\n", &key);
  EXPECT_EQ(key, "flume.porous.porosity");
  EXPECT_NE(m.find("study case 'porosity1.5'"), std::string::npos) << m;
  EXPECT_EQ(m.find("flume.porous.porosity: flume.porous.porosity"), std::string::npos) << m;
  error_of("e7", "hold_toe_at = \"upstream\"\n", &key);
  EXPECT_EQ(key, "study.hold_toe_at");
}
