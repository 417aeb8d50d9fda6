// The porous obstacle (flume/porous.hpp): the seed's staggered cylinder array (D = 0.16 m in a
// 4 m x 1 m region, phi = 1 - V_s / V_t, seed eq. 18). References are computed here by hand: the
// porosity from the counted centres, every clearance by brute force over all pairs and the region's
// sides, the stagger from the centres' heights, the smallest gaps of named layouts from their pitches,
// circle polygons from the inscribed-polygon area, and the lattice porosity from the geometric one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "froude/core/error.hpp"
#include "froude/engine/geometry/polyline.hpp"
#include "froude/flume/porous.hpp"

using namespace froude;
using namespace froude::geometry;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kD = 0.16, kL = 4.0, kH = 1.0, kX0 = 13.88;
const std::string kPrefix = "flume.porous";

CylinderArraySpec seed(double phi, int rows) {
  CylinderArraySpec s;
  s.x0 = kX0;
  s.length = kL;
  s.z_bed = 0.0;
  s.height = kH;
  s.diameter = kD;
  s.rows = rows;
  s.porosity = phi;
  return s;
}

// Porosity of N cylinders by eq. 18 in 2D: 1 - N (pi D^2 / 4) / (L H).
double eq18(std::size_t n) { return 1.0 - static_cast<double>(n) * kPi * kD * kD / (4.0 * kL * kH); }

// The smallest clearance by brute force: every pair of cylinders, and each cylinder to bed, top and ends.
double brute_min_gap(const CylinderArray& a, const CylinderArraySpec& s) {
  const double r = 0.5 * a.diameter;
  double g = 1e300;
  for (std::size_t i = 0; i < a.centres.size(); ++i) {
    const Vec2& c = a.centres[i];
    g = std::min({g, c[1] - r - s.z_bed, s.z_bed + s.height - c[1] - r, c[0] - r - s.x0, s.x0 + s.length - c[0] - r});
    for (std::size_t j = i + 1; j < a.centres.size(); ++j) g = std::min(g, norm(c - a.centres[j]) - a.diameter);
  }
  return g;
}

// Every property a designed array must have, checked against the spec independently of the design code.
void check_array(const CylinderArray& a, const CylinderArraySpec& s, double dx) {
  ASSERT_GT(a.rows, 0);
  // Count: ceil(R/2) rows of n plus floor(R/2) rows of n - 1.
  EXPECT_EQ(a.centres.size(), static_cast<std::size_t>((a.rows + 1) / 2 * a.per_row + a.rows / 2 * (a.per_row - 1)));
  EXPECT_NEAR(a.porosity_achieved, eq18(a.centres.size()), 1e-12) << "eq. 18 from the counted centres";
  EXPECT_LE(std::abs(a.porosity_achieved - s.porosity), s.porosity_tolerance + 1e-12);
  EXPECT_NEAR(a.pitch_longitudinal, s.length / a.rows, 1e-12);
  EXPECT_NEAR(a.pitch_transverse, s.height / a.per_row, 1e-12);
  const double g = brute_min_gap(a, s);
  EXPECT_GE(g, 3.0 * dx * (1 - 1e-9)) << "every clearance >= 3 dx";
  EXPECT_NEAR(a.min_gap, g, 1e-12) << "reported smallest gap = brute-force smallest gap";
}

std::string error_of(const CylinderArraySpec& s, double dx, std::string* key = nullptr) {
  try {
    design_cylinder_array(s, dx, kPrefix);
  } catch (const CaseError& e) {
    if (key) *key = e.key;
    return e.what();
  }
  ADD_FAILURE() << "expected a CaseError";
  return {};
}

}  // namespace

TEST(PorousCylinderArray, SeedPorosity085AutoRows) {
  // dx = 0.02 (gaps >= 0.06 m): S_T >= D + 2 * 0.06 = 0.28 allows n <= 3, S_L >= 0.28 allows rows <= 14.
  // 12 rows of 3/2 give N = 30, phi = 1 - 30 pi 0.16^2 / 16 = 0.8492, the closest reachable to 0.85.
  const auto s = seed(0.85, 0);
  const CylinderArray a = design_cylinder_array(s, 0.02, kPrefix);
  check_array(a, s, 0.02);
  EXPECT_EQ(a.rows, 12);
  EXPECT_EQ(a.per_row, 3);
  EXPECT_EQ(a.centres.size(), 30u);
  EXPECT_NEAR(a.porosity_achieved, 0.849204, 1e-6);
}

TEST(PorousCylinderArray, SeedPorositiesWithinTolerance) {
  // Where each seed porosity is reachable: 0.85 with the seed's 6 rows needs n = 5 (N = 27, phi = 0.8643;
  // bed gap S_T/2 - D/2 = 0.02 m, so dx <= 0.00667); 0.78 and 0.68 need more rows (auto).
  const struct { double phi; int rows; double dx; } cases[] = {
      {0.85, 6, 0.005}, {0.85, 0, 0.01}, {0.78, 0, 0.01}, {0.68, 0, 0.0125}, {0.68, 0, 0.005}};
  for (const auto& c : cases) {
    SCOPED_TRACE(testing::Message() << "phi " << c.phi << " rows " << c.rows << " dx " << c.dx);
    const auto s = seed(c.phi, c.rows);
    const CylinderArray a = design_cylinder_array(s, c.dx, kPrefix);
    check_array(a, s, c.dx);
    if (c.rows > 0) {
      EXPECT_EQ(a.rows, c.rows);
    }
  }
  const CylinderArray six = design_cylinder_array(seed(0.85, 6), 0.005, kPrefix);
  EXPECT_EQ(six.per_row, 5);
  EXPECT_NEAR(six.porosity_achieved, eq18(27), 1e-12);
}

TEST(PorousCylinderArray, Porosity068WithSixRowsIsRefusedWithRange) {
  // 6 rows at dx = 0.02: only n <= 3 keeps the bed gap >= 0.06 m, and a staggered array needs n >= 2,
  // so N in {9, 15} and the achievable range is [eq18(15), eq18(9)] = [0.925, 0.955]; no n reaches 0.68
  // at any dx (n = 6, the densest, gives 0.834).
  std::string key;
  const std::string msg = error_of(seed(0.68, 6), 0.02, &key);
  EXPECT_EQ(key, "flume.porous.porosity");
  EXPECT_NE(msg.find("[0.925, 0.955]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("at any dx"), std::string::npos) << msg;
  EXPECT_NE(msg.find("rows = 0"), std::string::npos) << msg;
}

TEST(PorousCylinderArray, Porosity068AutoRowsSuggestsDx) {
  // rows = auto at dx = 0.02 cannot reach 0.68 (max N = 35 -> 0.824). The layout reaching it that is
  // resolved at the largest dx is 17 rows of 4/3 (N = 60, phi = 0.698): smallest gap = end gap
  // S_L/2 - D/2 = 4/34 - 0.08 = 0.03765 m -> dx <= 0.01255, printed rounded down as 0.0125.
  std::string key;
  const std::string msg = error_of(seed(0.68, 0), 0.02, &key);
  EXPECT_EQ(key, "flume.porous.porosity");
  EXPECT_NE(msg.find("17 rows of 4/3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("dx <= 0.0125"), std::string::npos) << msg;
  // And that dx does resolve it.
  const CylinderArray a = design_cylinder_array(seed(0.68, 0), 0.0125, kPrefix);
  EXPECT_EQ(a.rows, 17);
  EXPECT_EQ(a.per_row, 4);
  EXPECT_NEAR(a.min_gap, 4.0 / 34.0 - 0.08, 1e-12);
}

TEST(PorousCylinderArray, UnderResolvedGapsNameTheDx) {
  // dx = 0.1 with D = 0.16, phi = 0.85, 6 rows: gaps must be >= 0.3 m, leaving only n = 1 (phi 0.985).
  // Within tolerance: n = 5 (bed gap 0.1 - 0.08 = 0.02 m) and n = 6 (0.0033 m); the larger gives
  // dx <= 0.02 / 3 = 0.00667, printed rounded down as 0.00666.
  std::string key;
  const std::string msg = error_of(seed(0.85, 6), 0.1, &key);
  EXPECT_EQ(key, "flume.porous.porosity");
  EXPECT_NE(msg.find("dx <= 0.00666"), std::string::npos) << msg;
  EXPECT_NE(msg.find("0.3 m"), std::string::npos) << msg;
  // dx = 0.3: gaps >= 0.9 m fit no layout in a 1 m region at all.
  const std::string none = error_of(seed(0.85, 6), 0.3);
  EXPECT_NE(none.find("no layout has all gaps"), std::string::npos) << none;
  EXPECT_NE(none.find("dx <= 0.00666"), std::string::npos) << none;
}

TEST(PorousCylinderArray, StaggeredRows) {
  // Odd rows sit S_T/2 above the even rows: each odd-row centre is midway between two even-row centres.
  const CylinderArray a = design_cylinder_array(seed(0.85, 0), 0.02, kPrefix);
  std::map<double, std::vector<double>> by_x;
  for (const Vec2& c : a.centres) by_x[c[0]].push_back(c[1]);
  ASSERT_EQ(by_x.size(), static_cast<std::size_t>(a.rows));
  const double st = a.pitch_transverse;
  int i = 0;
  for (const auto& [x, zs] : by_x) {
    EXPECT_NEAR(x, kX0 + (i + 0.5) * a.pitch_longitudinal, 1e-12);
    const int n = i % 2 == 0 ? a.per_row : a.per_row - 1;
    ASSERT_EQ(zs.size(), static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k)
      EXPECT_NEAR(zs[static_cast<std::size_t>(k)], i % 2 == 0 ? (k + 0.5) * st : (k + 1) * st, 1e-12);
    ++i;
  }
}

TEST(PorousCylinderArray, SeedSixRowsPreferredOnTies) {
  // N = 9 comes from 6 rows of 2/1, 2 rows of 5/4 and 18 rows of 1/0: same porosity, 6 rows is taken.
  auto s = seed(eq18(9), 0);
  const CylinderArray a = design_cylinder_array(s, 0.005, kPrefix);
  EXPECT_EQ(a.rows, 6);
  EXPECT_EQ(a.per_row, 2);
}

TEST(PorousCylinderArray, LimitsAndBadValues) {
  const CylinderArray open = design_cylinder_array(seed(1.0, 6), 0.02, kPrefix);
  EXPECT_TRUE(open.centres.empty());
  EXPECT_EQ(open.porosity_achieved, 1.0);
  std::string key;
  EXPECT_NE(error_of(seed(0.0, 6), 0.02, &key).find("solid block"), std::string::npos);
  EXPECT_EQ(key, "flume.porous.porosity");
  auto big = seed(0.85, 6);
  big.diameter = 1.2;
  error_of(big, 0.02, &key);
  EXPECT_EQ(key, "flume.porous.diameter");
  auto neg = seed(0.85, -1);
  error_of(neg, 0.02, &key);
  EXPECT_EQ(key, "flume.porous.rows");
}

TEST(PorousCirclePolygon, OnCircleAreaAndOrientation) {
  const Vec2 c{{1.5, 0.3}};
  const double r = 0.08;
  const Polyline p = circle_polygon(c, r, r / 10);
  EXPECT_TRUE(p.closed);
  const std::size_t m = p.pts.size();
  EXPECT_EQ(m, 63u);  // round(2 pi r / (r / 10)) = round(62.83)
  for (const Vec2& q : p.pts) EXPECT_NEAR(norm(q - c), r, 1e-14);
  const double area = signed_area(p.pts);
  EXPECT_GT(area, 0.0) << "counter-clockwise";
  EXPECT_NEAR(area, kPi * r * r, 0.01 * kPi * r * r);
  // Inscribed regular m-gon: (m / 2) r^2 sin(2 pi / m).
  const double md = static_cast<double>(m);
  EXPECT_NEAR(area, 0.5 * md * r * r * std::sin(2 * kPi / md), 1e-15);
  EXPECT_EQ(circle_polygon(c, r, 10.0).pts.size(), 8u) << "at least 8 vertices";
}

TEST(PorousLatticePorosity, ConvergesToGeometric) {
  // Counting lattice points approximates the circle areas: at dx = D/20 within 0.01 of eq. 18.
  const auto s = seed(0.85, 0);
  const CylinderArray a = design_cylinder_array(s, 0.02, kPrefix);
  const double fine = lattice_porosity(a, s.x0, s.length, s.z_bed, s.height, kD / 20);
  EXPECT_NEAR(fine, a.porosity_achieved, 0.01);
  const double finer = lattice_porosity(a, s.x0, s.length, s.z_bed, s.height, kD / 80);
  EXPECT_NEAR(finer, a.porosity_achieved, 0.002);
  EXPECT_EQ(lattice_porosity(CylinderArray{}, 0, 1, 0, 1, 0.1), 1.0) << "no cylinders";
}

// Layout "even_gaps": the seed's array (D = 0.16 m, 4 m x 1 m) at porosity 0.68 is resolved at
// dx = 0.024 m (every clearance between walls >= 3 dx), where the tube bank needs dx <= 0.0125. The
// references are computed here from the centres themselves, not from the designer's own numbers:
// the porosity by eq. 18 from the count, the clearances by brute force over every pair of cylinders and
// every cylinder to the bed, the even rows' equal spacing (bed, in-row and top clearances one gap).
TEST(PorousCylinderArray, EvenGapsResolvesTheSeedsPorosity068) {
  const double dx = 0.024;
  CylinderArraySpec s = seed(0.68, 0);
  s.layout = PorousLayout::even_gaps;
  const CylinderArray a = design_cylinder_array(s, dx, kPrefix);
  const double N = static_cast<double>(a.centres.size());
  EXPECT_NEAR(a.porosity_achieved, 1.0 - N * kPi * kD * kD / (4.0 * kL * kH), 1e-12);
  EXPECT_NEAR(a.porosity_achieved, 0.68, 0.02);
  double gap = 1e300;
  for (std::size_t i = 0; i < a.centres.size(); ++i) {
    const Vec2& c = a.centres[i];
    gap = std::min(gap, c[1] - 0.5 * kD);  // to the bed
    EXPECT_GE(c[0] - 0.5 * kD, kX0 - 1e-12);          // inside the region
    EXPECT_LE(c[0] + 0.5 * kD, kX0 + kL + 1e-12);
    EXPECT_LE(c[1] + 0.5 * kD, kH + 1e-12);
    for (std::size_t j = i + 1; j < a.centres.size(); ++j)
      gap = std::min(gap, std::hypot(c[0] - a.centres[j][0], c[1] - a.centres[j][1]) - kD);
  }
  EXPECT_GE(gap, 3.0 * dx * (1.0 - 1e-9));
  EXPECT_NEAR(gap, a.min_gap, 1e-12);
  // An even row: n cylinders with one clearance g at the bed, between them and at the top.
  std::vector<double> z;
  for (const Vec2& c : a.centres)
    if (std::abs(c[0] - a.centres.front()[0]) < 1e-12) z.push_back(c[1]);
  ASSERT_GE(z.size(), 2u);
  const double g = z[0] - 0.5 * kD;
  for (std::size_t k = 1; k < z.size(); ++k) EXPECT_NEAR(z[k] - z[k - 1] - kD, g, 1e-12);
  EXPECT_NEAR(kH - z.back() - 0.5 * kD, g, 1e-12);
  // The tube bank cannot resolve it at this dx.
  EXPECT_NE(error_of(seed(0.68, 0), dx).find("cannot be reached"), std::string::npos);
}

// A staggered array has at least two rows and two cylinders in an even row: with one per even row the
// odd rows are empty and the cylinders stand in one line (a quick-start array of 0.1 m cylinders in a
// 1.0 x 0.2 m region once became "5 rows of 1/0 cylinders"). Every designed array is staggered, and a
// region that only fits one line is refused with the key to change.
TEST(PorousCylinderArray, EveryArrayIsStaggered) {
  for (double phi : {0.68, 0.78, 0.85, 0.95}) {
    const CylinderArray a = design_cylinder_array(seed(phi, 0), 0.005, kPrefix);
    EXPECT_GE(a.rows, 2) << phi;
    EXPECT_GE(a.per_row, 2) << phi;
    std::map<double, int> by_x;
    for (const Vec2& c : a.centres) ++by_x[c[0]];
    for (const auto& [x, n] : by_x) EXPECT_GE(n, 1) << "row at x = " << x << " is empty";
    EXPECT_EQ(by_x.size(), static_cast<std::size_t>(a.rows));
  }
  // 0.1 m cylinders in a 0.2 m high region: two in a column would touch (S_T = 0.1 m = D), so only a
  // line of single cylinders fits.
  CylinderArraySpec line = seed(0.9, 0);
  line.length = 1.0;
  line.height = 0.2;
  line.diameter = 0.1;
  std::string key;
  const std::string msg = error_of(line, 0.005, &key);
  EXPECT_EQ(key, "flume.porous.porosity");
  EXPECT_NE(msg.find("staggered"), std::string::npos) << msg;
  // rows = 1 is not a staggered array.
  error_of(seed(0.85, 1), 0.005, &key);
  EXPECT_EQ(key, "flume.porous.rows");
}
