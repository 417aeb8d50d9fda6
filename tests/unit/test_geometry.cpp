// Plane geometry (engine/geometry/polyline.hpp) and the particle builder (engine/geometry/builder.hpp) against
// hand-computed references: shoelace areas, point-in-polygon on convex and concave shapes, mitred offsets
// of squares, resampling spacings, chain normals of a tank, and a built tank case (particle counts,
// hydrostatic pressure P = rho0 g (z_s - z), masses, wall layers and their placement).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "froude/case/case.hpp"
#include "froude/engine/geometry/builder.hpp"
#include "froude/engine/geometry/polyline.hpp"
#include "froude/engine/physics/tait_eos.hpp"

using namespace froude;
using namespace froude::geometry;

namespace {

Vec2 V(double x, double z) { return Vec2{{x, z}}; }

void expect_vec_near(const Vec2& a, const Vec2& b, double tol, const char* what) {
  EXPECT_NEAR(a[0], b[0], tol) << what;
  EXPECT_NEAR(a[1], b[1], tol) << what;
}

const std::vector<Vec2> kSquare = {V(0, 0), V(2, 0), V(2, 2), V(0, 2)};  // CCW, side 2
const Polyline kTank{{V(0, 3), V(0, 0), V(4, 0), V(4, 3)}, false};      // open-top tank, fluid on the left

// The tank case of the brief: a 1 x 2 fluid box (dx = 0.1) in an open-top 4 x 3 wall box.
CaseSpec tank_case(WallKind walls) {
  CaseSpec s;
  s.dx = 0.1;
  s.h_over_dx = 1.3;
  s.walls = walls;
  s.gravity = {0.0, -9.81};
  s.domain_min = {-1.0, -1.0};
  s.domain_max = {5.0, 4.0};
  FluidBlock b;
  b.shape = ShapeKind::box;
  b.min = {0.0, 0.0};
  b.max = {1.0, 2.0};
  s.fluid.push_back(b);
  WallBlock w;
  w.shape = ShapeKind::box;
  w.min = {0.0, 0.0};
  w.max = {4.0, 3.0};
  w.open_top = true;
  w.fluid_side = FluidSide::inside;
  s.walls_geom.push_back(w);
  return s;
}

}  // namespace

TEST(Geometry, SignedArea) {
  // Reference: shoelace formula by hand; CCW positive, CW negative.
  EXPECT_NEAR(signed_area(kSquare), 4.0, 1e-14);
  std::vector<Vec2> cw(kSquare.rbegin(), kSquare.rend());
  EXPECT_NEAR(signed_area(cw), -4.0, 1e-14);
  EXPECT_NEAR(signed_area({V(0, 0), V(3, 0), V(0, 1)}), 1.5, 1e-14);  // triangle, base 3 height 1
  // L shape (6 vertices): 2x2 square minus its 1x1 top-right quarter = 3.
  EXPECT_NEAR(signed_area({V(0, 0), V(2, 0), V(2, 1), V(1, 1), V(1, 2), V(0, 2)}), 3.0, 1e-14);
}

TEST(Geometry, PointInPolygon) {
  EXPECT_TRUE(point_in_polygon(kSquare, V(1, 1)));
  EXPECT_TRUE(point_in_polygon(kSquare, V(0.01, 1.99)));
  EXPECT_FALSE(point_in_polygon(kSquare, V(-0.01, 1)));
  EXPECT_FALSE(point_in_polygon(kSquare, V(1, 2.01)));
  EXPECT_FALSE(point_in_polygon(kSquare, V(3, 1)));
  std::vector<Vec2> cw(kSquare.rbegin(), kSquare.rend());
  EXPECT_TRUE(point_in_polygon(cw, V(1, 1)));  // orientation does not matter
  // Concave L: the notch is outside.
  const std::vector<Vec2> L = {V(0, 0), V(2, 0), V(2, 1), V(1, 1), V(1, 2), V(0, 2)};
  EXPECT_TRUE(point_in_polygon(L, V(0.5, 1.5)));
  EXPECT_TRUE(point_in_polygon(L, V(1.5, 0.5)));
  EXPECT_FALSE(point_in_polygon(L, V(1.5, 1.5)));
  // Reference: brute-force area by counting grid-cell centres inside (0.01 grid over [0,2]^2) ~ 3.
  int inside = 0;
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 200; ++j) inside += point_in_polygon(L, V((i + 0.5) * 0.01, (j + 0.5) * 0.01)) ? 1 : 0;
  EXPECT_EQ(inside, 30000);
}

TEST(Geometry, OffsetSquareIsMitred) {
  // Reference: a square offset outward by d with mitred corners is the square of side s + 2d with the
  // same centre; inward, side s - 2d. The CCW square has its inside on the left, so outward is d < 0.
  const Polyline sq{kSquare, true};
  const double d = 0.1;
  const Polyline out = offset(sq, -d);
  ASSERT_EQ(out.pts.size(), 4u);
  EXPECT_TRUE(out.closed);
  expect_vec_near(out.pts[0], V(-d, -d), 1e-14, "out 0");
  expect_vec_near(out.pts[1], V(2 + d, -d), 1e-14, "out 1");
  expect_vec_near(out.pts[2], V(2 + d, 2 + d), 1e-14, "out 2");
  expect_vec_near(out.pts[3], V(-d, 2 + d), 1e-14, "out 3");
  EXPECT_NEAR(signed_area(out.pts), (2 + 2 * d) * (2 + 2 * d), 1e-13);
  const Polyline in = offset(sq, d);
  expect_vec_near(in.pts[0], V(d, d), 1e-14, "in 0");
  expect_vec_near(in.pts[2], V(2 - d, 2 - d), 1e-14, "in 2");
  EXPECT_NEAR(signed_area(in.pts), (2 - 2 * d) * (2 - 2 * d), 1e-13);
  // Each mitred corner is d from both adjacent sides, so d sqrt(2) from the square (nearest point: the corner).
  for (const auto& p : out.pts) EXPECT_NEAR(distance_to(sq, p), d * std::sqrt(2.0), 1e-13);
  // An open tank, offset to the dry side: the ends move perpendicular to the end segments.
  const Polyline t = offset(kTank, -0.05);
  ASSERT_EQ(t.pts.size(), 4u);
  EXPECT_FALSE(t.closed);
  expect_vec_near(t.pts[0], V(-0.05, 3), 1e-14, "tank 0");
  expect_vec_near(t.pts[1], V(-0.05, -0.05), 1e-14, "tank 1");
  expect_vec_near(t.pts[2], V(4.05, -0.05), 1e-14, "tank 2");
  expect_vec_near(t.pts[3], V(4.05, 3), 1e-14, "tank 3");
}

TEST(Geometry, ResampleSpacing) {
  // Open: segments of length 1 and 0.37 at spacing 0.1 -> 10 parts of 0.1 and round(3.7) = 4 parts of
  // 0.0925, both end points kept: 15 points.
  const Polyline line{{V(0, 0), V(1, 0), V(1, 0.37)}, false};
  const auto pts = resample(line, 0.1);
  ASSERT_EQ(pts.size(), 15u);
  for (std::size_t k = 0; k + 1 < pts.size(); ++k)
    EXPECT_NEAR(norm(pts[k + 1] - pts[k]), k < 10 ? 0.1 : 0.0925, 1e-14) << k;
  expect_vec_near(pts.front(), V(0, 0), 0.0, "first");
  expect_vec_near(pts[10], V(1, 0), 1e-15, "vertex");
  expect_vec_near(pts.back(), V(1, 0.37), 0.0, "last");
  // Closed square of side 2 at spacing 0.25: 4 x 8 points, the first point not repeated.
  const auto sq = resample(Polyline{kSquare, true}, 0.25);
  ASSERT_EQ(sq.size(), 32u);
  for (std::size_t k = 0; k < sq.size(); ++k) EXPECT_NEAR(norm(sq[(k + 1) % sq.size()] - sq[k]), 0.25, 1e-14) << k;
  // A segment shorter than half the spacing still gives one part.
  EXPECT_EQ(resample(Polyline{{V(0, 0), V(0.01, 0)}, false}, 0.1).size(), 2u);
}

TEST(Geometry, ChainNormalsPointIntoTank) {
  const auto pts = resample(kTank, 0.5);  // 6 + 8 + 6 parts + 1 = 21 points
  ASSERT_EQ(pts.size(), 21u);
  const auto n = chain_left_normals(pts, false);
  ASSERT_EQ(n.size(), pts.size());
  const double s = 1.0 / std::sqrt(2.0);
  for (std::size_t k = 0; k < pts.size(); ++k) {
    EXPECT_NEAR(norm(n[k]), 1.0, 1e-14) << k;
    const Vec2& p = pts[k];
    Vec2 ref;
    if (k == 6) ref = V(s, s);            // bed-left corner: tangent from (0,0.5) to (0.5,0)
    else if (k == 14) ref = V(-s, s);     // bed-right corner
    else if (p[0] == 0.0) ref = V(1, 0);  // left wall: +x
    else if (p[0] == 4.0) ref = V(-1, 0); // right wall: -x
    else ref = V(0, 1);                   // bed: +z
    expect_vec_near(n[k], ref, 1e-14, "normal");
  }
  // End normals: those of the end segments, rot90(unit(p1 - p0)) and rot90(unit(p_n - p_{n-1})).
  expect_vec_near(n.front(), rot90((pts[1] - pts[0]) * (1.0 / norm(pts[1] - pts[0]))), 1e-14, "first");
  const std::size_t m = pts.size() - 1;
  expect_vec_near(n.back(), rot90((pts[m] - pts[m - 1]) * (1.0 / norm(pts[m] - pts[m - 1]))), 1e-14, "last");
  // The raw 4-vertex chain: at a corner the tangent is the chord p_{k+1} - p_{k-1}, (4,-3) and (4,3),
  // whose left normals are (3,4)/5 and (-3,4)/5.
  const auto n4 = chain_left_normals(kTank.pts, false);
  expect_vec_near(n4[0], V(1, 0), 1e-14, "raw 0");
  expect_vec_near(n4[1], V(0.6, 0.8), 1e-14, "raw 1");
  expect_vec_near(n4[2], V(-0.6, 0.8), 1e-14, "raw 2");
  expect_vec_near(n4[3], V(-1, 0), 1e-14, "raw 3");
}

TEST(Geometry, BuildTankDynamicWalls) {
  const CaseSpec spec = tank_case(WallKind::dynamic);
  const double g = 9.81, H = 2.0, dx = 0.1, h = spec.h_over_dx * dx;
  const TaitEos eos(1000.0, 7.0, 10.0 * std::sqrt(g * H));
  const BuiltParticles b = build_particles(spec, eos, h);
  // Fluid: a 10 x 20 lattice at cell centres, none dropped.
  ASSERT_EQ(b.fluid.size(), 200u);
  EXPECT_EQ(b.fluid_removed_overlap, 0u);
  for (std::size_t i = 0; i < b.fluid.size(); ++i) {
    const Vec2 x = b.fluid.x[i];
    EXPECT_GT(x[0], 0.0);
    EXPECT_LT(x[0], 1.0);
    EXPECT_GT(x[1], 0.0);
    EXPECT_LT(x[1], 2.0);
    // Reference: hydrostatic P = rho0 g (z_s - z), z_s = 2 (seed-methods 7.3); tolerance 1e-9 relative.
    const double P = eos.pressure(b.fluid.rho[i]);
    const double Pref = 1000.0 * g * (H - x[1]);
    EXPECT_NEAR(P, Pref, 1e-9 * Pref) << "z = " << x[1];
    // Mass = rho dx^2 (square lattice, one particle per cell).
    EXPECT_NEAR(b.fluid.mass[i], b.fluid.rho[i] * dx * dx, 1e-12 * b.fluid.mass[i]);
  }
  // Cell centres: 10 distinct x and 20 distinct z (rounded to 1e-9).
  std::set<long long> xs, zs;
  for (const auto& x : b.fluid.x) {
    xs.insert(std::llround(x[0] * 1e9));
    zs.insert(std::llround(x[1] * 1e9));
  }
  EXPECT_EQ(xs.size(), 10u);
  EXPECT_EQ(zs.size(), 20u);
  // Walls: ceil(2h / dx) = ceil(2.6) = 3 layers, none inside the tank.
  EXPECT_EQ(b.wall_layers, 3);
  ASSERT_GT(b.walls.size(), 0u);
  std::set<long long> left_layers;
  for (std::size_t k = 0; k < b.walls.size(); ++k) {
    const Vec2 p = b.walls.x[k];
    EXPECT_FALSE(p[0] > 0.0 && p[0] < 4.0 && p[1] > 0.0) << "wall particle inside the tank at " << p[0] << "," << p[1];
    EXPECT_NEAR(b.walls.mass[k], 1000.0 * dx * dx, 1e-12);
    if (p[0] < 0.0 && p[1] > 0.5 && p[1] < 2.5) left_layers.insert(std::llround(p[0] * 1e9));
  }
  // The left wall's layers at -(k + 1/2) dx, k = 0, 1, 2.
  ASSERT_EQ(left_layers.size(), 3u);
  EXPECT_EQ(*left_layers.rbegin(), std::llround(-0.05 * 1e9));
  EXPECT_EQ(*left_layers.begin(), std::llround(-0.25 * 1e9));
  // The layers cover the kernel support of the lowest fluid row (z = dx/2, support down to dx/2 - 2h)
  // to within half a spacing, with no more than one layer to spare.
  double zmin = 1e300;
  for (const auto& p : b.walls.x) zmin = std::min(zmin, p[1]);
  EXPECT_NEAR(zmin, -0.25, 1e-12);
  EXPECT_LE(zmin, 0.5 * dx - 2.0 * h + 0.5 * dx);
  EXPECT_GE(zmin, 0.5 * dx - 2.0 * h - dx);
}

TEST(Geometry, BuildTankMonaghanKos) {
  const CaseSpec spec = tank_case(WallKind::monaghan_kos);
  const double dx = 0.1, h = spec.h_over_dx * dx;
  const TaitEos eos(1000.0, 7.0, 10.0 * std::sqrt(9.81 * 2.0));
  const BuiltParticles b = build_particles(spec, eos, h);
  EXPECT_EQ(b.fluid.size(), 200u);
  EXPECT_EQ(b.wall_layers, 1);
  // One chain on the tank line: 30 + 40 + 30 parts + 1 = 101 particles.
  ASSERT_EQ(b.walls.size(), 101u);
  for (std::size_t k = 0; k < b.walls.size(); ++k) {
    const Vec2 p = b.walls.x[k], n = b.walls.normal[k];
    EXPECT_NEAR(distance_to(kTank, p), 0.0, 1e-12) << k;
    EXPECT_NEAR(norm(n), 1.0, 1e-12) << k;
    // Into the tank: half a spacing along the normal lands inside (0 < x < 4, z > 0).
    const Vec2 q = p + (0.5 * dx) * n;
    EXPECT_TRUE(q[0] > 0.0 && q[0] < 4.0 && q[1] > 0.0) << k << " at " << p[0] << "," << p[1];
    EXPECT_NEAR(b.walls.db_minus[k], dx, 1e-12) << k;
    EXPECT_NEAR(b.walls.db_plus[k], dx, 1e-12) << k;
    EXPECT_EQ(b.walls.two_sided[k], 0);
  }
}
