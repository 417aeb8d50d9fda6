// Monaghan & Kos (1999) repulsive wall force (physics/monaghan_kos.hpp) against the formula as
// SPHysics 2D implements it (shared/docs/seed-methods.md section 2.2), evaluated by hand:
//   f = n A (eps_z + eps_u) R(q) P(xi),  A = 0.01 c^2 / (beta^2 h),  R(q) = (1 - q)/sqrt(q),
//   P(xi) = (1 + cos(pi |xi| / db)) / 2,  q = psi / (2h).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "froude/engine/physics/monaghan_kos.hpp"

using namespace froude;

namespace {

constexpr double kH = 0.013, kDx = 0.01, kC0 = 30.0, kCoef = 20.0, kHswl = 1.0;

MonaghanKosWall<2> wall() {
  MonaghanKosWall<2> mk;
  mk.h = kH;
  mk.beta = kCoef / 10.0;
  mk.c0 = kC0;
  mk.h_swl = kHswl;
  mk.z_bed = 0.0;
  mk.g = 9.81;
  mk.eta2 = 0.01 * kH * kH;
  return mk;
}

const double kA = 0.01 * kC0 * kC0 / ((kCoef / 10.0) * (kCoef / 10.0) * kH);
double R(double q) { return (1.0 - q) / std::sqrt(q); }

TEST(MonaghanKos, BedParticleStraightAbove) {
  const auto mk = wall();
  const Vec2 n{{0.0, 1.0}}, xk{{0.0, 0.0}}, zero{};
  const Vec2 f = mk.repulsion(Vec2{{0.0, kH}}, zero, kC0, xk, zero, n, kDx, kDx, false);
  EXPECT_NEAR(f[0], 0.0, 1e-12);
  EXPECT_NEAR(f[1], kA * 1.0 * R(0.5), 1e-9 * kA);  // eps_z = 1 at the bed, eps_u = 0 at rest
}

TEST(MonaghanKos, ApproachingVelocityFactor) {
  const auto mk = wall();
  const Vec2 n{{0.0, 1.0}}, zero{};
  const Vec2 v{{0.0, -0.01 * kC0}};  // eps_u = min(1, 40 |u_perp| / c0) = 0.4
  const Vec2 f = mk.repulsion(Vec2{{0.0, kH}}, v, kC0, zero, zero, n, kDx, kDx, false);
  EXPECT_NEAR(f[1], kA * 1.4 * R(0.5), 1e-9 * kA);
}

TEST(MonaghanKos, AlongWallWeightsOfNeighboursAddToOne) {
  const auto mk = wall();
  const Vec2 n{{0.0, 1.0}}, zero{};
  for (double xi : {0.1 * kDx, 0.37 * kDx, 0.5 * kDx, 0.9 * kDx}) {
    const Vec2 xa{{xi, kH}};
    const Vec2 f0 = mk.repulsion(xa, zero, kC0, Vec2{{0.0, 0.0}}, zero, n, kDx, kDx, false);
    const Vec2 f1 = mk.repulsion(xa, zero, kC0, Vec2{{kDx, 0.0}}, zero, n, kDx, kDx, false);
    EXPECT_NEAR(f0[1], kA * R(0.5) * 0.5 * (1 + std::cos(std::numbers::pi * xi / kDx)), 1e-9 * kA);
    EXPECT_NEAR(f0[1] + f1[1], kA * R(0.5), 1e-9 * kA) << xi;  // seed-methods finding 4
  }
}

TEST(MonaghanKos, SidesSupportAndDepthFactor) {
  const auto mk = wall();
  const Vec2 n{{0.0, 1.0}}, zero{};
  // Wrong side of a one-sided wall: nothing. Two-sided: the mirror image.
  const Vec2 below{{0.0, -kH}};
  EXPECT_EQ(norm(mk.repulsion(below, zero, kC0, zero, zero, n, kDx, kDx, false)), 0.0);
  const Vec2 f2 = mk.repulsion(below, zero, kC0, zero, zero, n, kDx, kDx, true);
  EXPECT_NEAR(f2[1], -kA * R(0.5), 1e-9 * kA);
  // Beyond 2h: nothing.
  EXPECT_EQ(norm(mk.repulsion(Vec2{{0.0, 2.0 * kH}}, zero, kC0, zero, zero, n, kDx, kDx, false)), 0.0);
  // A side-wall particle half-way up the still-water depth: eps_z = 0.02 + |1 - z_k/h_swl| = 0.52.
  const Vec2 nx{{1.0, 0.0}}, xk{{0.0, 0.5 * kHswl}};
  const Vec2 fs = mk.repulsion(Vec2{{kH, 0.5 * kHswl}}, zero, kC0, xk, zero, nx, kDx, kDx, false);
  EXPECT_NEAR(fs[0], kA * 0.52 * R(0.5), 1e-9 * kA);
  // A fluid particle outside the wall particle's stretch (|xi| >= db) gets nothing from it; inside it,
  // at 0.9 h_swl, the depth factor is 0.02 + 0.1.
  const Vec2 xk2{{0.0, 0.9 * kHswl}};
  const Vec2 fa = mk.repulsion(Vec2{{kH, 1.1 * kHswl}}, zero, kC0, xk2, zero, nx, kDx, kDx, false);
  EXPECT_EQ(norm(fa), 0.0);  // |xi| = 0.2 h_swl > db: outside the particle's stretch of wall
  const Vec2 fb = mk.repulsion(Vec2{{kH, 0.9 * kHswl + 0.1 * kDx}}, zero, kC0, xk2, zero, nx, kDx, kDx, false);
  EXPECT_NEAR(fb[0], kA * (0.02 + 0.1) * R(0.5) * 0.5 * (1 + std::cos(0.1 * std::numbers::pi)), 1e-9 * kA);
}

}  // namespace
