// Density filters (filters/density_filter.hpp; seed-methods 3 and 4), each against an independent
// reference:
//  - a uniform field is a fixed point of both filters (exact: the weights sum to one), also at the
//    free edges of a block and at the ends of a periodic axis;
//  - MLS is first-order consistent (Colagrossi & Landrini 2003): it reproduces rho0 (1 + a x + b z)
//    exactly wherever A is regular, edges included; Shepard does not at the edges;
//  - one MLS pass lowers random density noise and nearly keeps the mass-weighted mean density;
//  - singular moment matrices (isolated particle, straight line) fall back to Shepard and are counted;
//  - the cell-list sums equal brute-force all-pairs sums (minimum image on periodic axes);
//  - the result does not depend on the thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "froude/engine/filters/density_filter.hpp"
#include "froude/engine/kernels/cubic_spline.hpp"
#include "froude/engine/kernels/wendland_c2.hpp"

using namespace froude;

namespace {

constexpr double kDx = 0.01, kH = 1.3 * kDx, kRho0 = 1000.0;

struct Block {
  FluidSet<2> f;
  std::vector<char> edge;  // on the outer rows / columns of the lattice
  std::vector<int> row;    // lattice row index (z)
};

// nx x nz lattice at spacing kDx, cell centres (i + 1/2) dx, jittered by up to +-jitter dx per axis;
// uniform density kRho0, masses kRho0 dx^2 (1 + mass_spread u), u in [-1, 1].
Block lattice(int nx, int nz, double jitter, double mass_spread, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Block b;
  for (int j = 0; j < nz; ++j)
    for (int i = 0; i < nx; ++i) {
      b.f.x.push_back(Vec2{{(i + 0.5 + jitter * u(rng)) * kDx, (j + 0.5 + jitter * u(rng)) * kDx}});
      b.f.mass.push_back(kRho0 * kDx * kDx * (1.0 + mass_spread * u(rng)));
      b.edge.push_back(i == 0 || j == 0 || i == nx - 1 || j == nz - 1);
      b.row.push_back(j);
    }
  const std::size_t n = b.f.x.size();
  std::vector<Vec2> x = b.f.x;
  std::vector<double> m = b.f.mass;
  b.f.resize(n);
  b.f.x = x;
  b.f.mass = m;
  std::fill(b.f.rho.begin(), b.f.rho.end(), kRho0);
  return b;
}

// A cell list over the particles' bounding box plus one support; periodic in x over [0, period).
template <int Dim>
CellList<Dim> cells_for(const FluidSet<Dim>& f, double support, double period = 0.0) {
  Vec<Dim> lo, hi;
  for (int d = 0; d < Dim; ++d) {
    lo[d] = hi[d] = f.x[0][d];
    for (const auto& x : f.x) lo[d] = std::min(lo[d], x[d]), hi[d] = std::max(hi[d], x[d]);
    lo[d] -= support;
    hi[d] += support;
  }
  std::array<bool, Dim> periodic{};
  if (period > 0.0) lo[0] = 0.0, hi[0] = period, periodic[0] = true;
  CellList<Dim> c(lo, hi, support, periodic);
  c.build(f.x);
  return c;
}

double max_rel_dev(const std::vector<double>& a, const std::vector<double>& ref) {
  double e = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) e = std::max(e, std::abs(a[i] - ref[i]) / std::abs(ref[i]));
  return e;
}

// x_a - x_b, minimum image along x when period > 0.
Vec2 sep(const Vec2& a, const Vec2& b, double period) {
  Vec2 d = a - b;
  if (period > 0.0) d[0] -= period * std::round(d[0] / period);
  return d;
}

// Brute-force all-pairs Shepard filter (seed-methods 4), written independently of the library.
template <class K>
std::vector<double> brute_shepard(const FluidSet<2>& f, const K& k, double period = 0.0) {
  std::vector<double> out(f.size());
  for (std::size_t a = 0; a < f.size(); ++a) {
    double num = f.mass[a] * k.w(0.0), den = f.mass[a] / f.rho[a] * k.w(0.0);
    for (std::size_t b = 0; b < f.size(); ++b) {
      const double r = norm(sep(f.x[a], f.x[b], period));
      if (b == a || r >= k.support()) continue;
      num += f.mass[b] * k.w(r);
      den += f.mass[b] / f.rho[b] * k.w(r);
    }
    out[a] = num / den;
  }
  return out;
}

// Brute-force all-pairs MLS filter (seed-methods 3): A summed in long double, beta = first column of
// A^{-1} by cofactors (Cramer), rho summed pair by pair. Assumes A regular.
template <class K>
std::vector<double> brute_mls(const FluidSet<2>& f, const K& k, double period = 0.0) {
  std::vector<double> out(f.size());
  for (std::size_t a = 0; a < f.size(); ++a) {
    long double A[3][3] = {};
    A[0][0] = k.w(0.0) * f.mass[a] / f.rho[a];
    for (std::size_t b = 0; b < f.size(); ++b) {
      const Vec2 d = sep(f.x[a], f.x[b], period);
      const double r = norm(d);
      if (b == a || r >= k.support()) continue;
      const long double p[3] = {1.0L, d[0], d[1]}, wv = k.w(r) * f.mass[b] / f.rho[b];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) A[i][j] += wv * p[i] * p[j];
    }
    const long double c0 = A[1][1] * A[2][2] - A[1][2] * A[2][1], c1 = -(A[1][0] * A[2][2] - A[1][2] * A[2][0]),
                      c2 = A[1][0] * A[2][1] - A[1][1] * A[2][0];
    const long double det = A[0][0] * c0 + A[0][1] * c1 + A[0][2] * c2;
    const long double b0 = c0 / det, b1 = c1 / det, b2 = c2 / det;
    long double rho = f.mass[a] * k.w(0.0) * b0;
    for (std::size_t b = 0; b < f.size(); ++b) {
      const Vec2 d = sep(f.x[a], f.x[b], period);
      const double r = norm(d);
      if (b == a || r >= k.support()) continue;
      rho += f.mass[b] * k.w(r) * (b0 + b1 * d[0] + b2 * d[1]);
    }
    out[a] = static_cast<double>(rho);
  }
  return out;
}

template <class K>
void check_uniform(const char* name) {
  SCOPED_TRACE(name);
  const K k(kH);
  Block b = lattice(20, 15, 0.25, 0.1, 7);
  const std::vector<double> ref(b.f.size(), kRho0);
  const auto cells = cells_for(b.f, k.support());
  FluidSet<2> s = b.f;
  EXPECT_EQ(shepard_filter(s, cells, k).filtered, s.size());
  EXPECT_LE(max_rel_dev(s.rho, ref), 1e-12);
  FluidSet<2> m = b.f;
  const auto st = mls_filter(m, cells, k);
  EXPECT_EQ(st.filtered, m.size());
  EXPECT_EQ(st.singular, 0u);
  EXPECT_LE(max_rel_dev(m.rho, ref), 1e-12);
}

}  // namespace

// Uniform density, jittered lattice (+-0.25 dx), masses spread +-10 %: every particle, the 66 on the
// block's free edges included, keeps rho0 to 1e-12 (the Shepard and MLS weights sum to one exactly).
TEST(DensityFilter, UniformFieldUnchanged) {
  check_uniform<WendlandC2<2>>("wendland_c2");
  check_uniform<CubicSpline<2>>("cubic_spline");
}

// rho = rho0 (1 + a x + b z): MLS reproduces it to 1e-10 at every particle (none singular), the
// edges included; Shepard's edge error is first order in h and far larger.
TEST(DensityFilter, MlsReproducesLinearFieldShepardDoesNotAtEdges) {
  const WendlandC2<2> k(kH);
  Block b = lattice(24, 16, 0.25, 0.0, 11);
  const double a = 1.5, bz = -2.0;  // 1/m: +36 % and -32 % across the block
  std::vector<double> exact;
  for (std::size_t i = 0; i < b.f.size(); ++i) {
    exact.push_back(kRho0 * (1.0 + a * b.f.x[i][0] + bz * b.f.x[i][1]));
    b.f.rho[i] = exact.back();
    b.f.mass[i] = exact.back() * kDx * kDx;
  }
  const auto cells = cells_for(b.f, k.support());
  FluidSet<2> m = b.f, s = b.f;
  EXPECT_EQ(mls_filter(m, cells, k).singular, 0u);
  shepard_filter(s, cells, k);
  const double mls_err = max_rel_dev(m.rho, exact);
  double shep_edge = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (b.edge[i]) shep_edge = std::max(shep_edge, std::abs(s.rho[i] - exact[i]) / exact[i]);
  std::printf("  linear field: MLS max rel error %.2e, Shepard edge max rel error %.2e\n", mls_err, shep_edge);
  EXPECT_LE(mls_err, 1e-10);
  EXPECT_GT(shep_edge, 100.0 * std::max(mls_err, 1e-16));
}

// +-1 % uniform random noise on rho0 (masses rho0 dx^2): one MLS pass lowers the rms deviation from
// rho0 (measured factor printed; asserted < 0.8) and moves the mass-weighted mean by < 1e-3 relative.
TEST(DensityFilter, MlsReducesNoise) {
  const WendlandC2<2> k(kH);
  Block b = lattice(40, 30, 0.1, 0.0, 3);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  for (auto& r : b.f.rho) r = kRho0 * (1.0 + u(rng));
  auto stats = [&](const FluidSet<2>& f, double& rms, double& mean) {
    double s2 = 0.0, sm = 0.0, sw = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      s2 += (f.rho[i] - kRho0) * (f.rho[i] - kRho0);
      sm += f.mass[i] * f.rho[i];
      sw += f.mass[i];
    }
    rms = std::sqrt(s2 / static_cast<double>(f.size()));
    mean = sm / sw;
  };
  double rms0, mean0, rms1, mean1;
  stats(b.f, rms0, mean0);
  const auto cells = cells_for(b.f, k.support());
  mls_filter(b.f, cells, k);
  stats(b.f, rms1, mean1);
  std::printf("  noise: rms %.3e -> %.3e (factor %.3f), mass-weighted mean change %.2e\n", rms0, rms1,
              rms1 / rms0, std::abs(mean1 - mean0) / mean0);
  EXPECT_LT(rms1, 0.8 * rms0);
  EXPECT_LT(std::abs(mean1 - mean0) / mean0, 1e-3);
}

// An isolated particle (A = W(0) V_a e1 e1^T) and a straight horizontal line (the z row of A is zero)
// are singular: they get the Shepard value and are counted; the block beside them is not singular.
TEST(DensityFilter, SingularFallsBackToShepard) {
  const WendlandC2<2> k(kH);
  Block b = lattice(10, 10, 0.2, 0.0, 9);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  FluidSet<2>& f = b.f;
  const std::size_t n_block = f.size();
  f.resize(n_block + 13);
  f.x[n_block] = Vec2{{0.5, 0.5}};  // isolated
  for (int i = 0; i < 12; ++i) f.x[n_block + 1 + static_cast<std::size_t>(i)] = Vec2{{0.3 + 0.8 * kDx * i, 0.4}};
  for (std::size_t i = 0; i < f.size(); ++i) {
    f.rho[i] = kRho0 * (1.0 + u(rng));
    f.mass[i] = kRho0 * kDx * kDx;
  }
  const auto cells = cells_for(f, k.support());
  FluidSet<2> m = f, s = f;
  const auto st = mls_filter(m, cells, k);
  shepard_filter(s, cells, k);
  EXPECT_EQ(st.singular, 13u);
  EXPECT_NEAR(m.rho[n_block], f.rho[n_block], 1e-12 * kRho0);  // alone: Shepard gives its own density
  for (std::size_t i = n_block; i < f.size(); ++i) EXPECT_NEAR(m.rho[i], s.rho[i], 1e-12 * kRho0) << i;
  const auto ref = brute_shepard(f, k);
  for (std::size_t i = n_block; i < f.size(); ++i) EXPECT_NEAR(m.rho[i], ref[i], 1e-12 * kRho0) << i;
}

// The singular test's three thresholds (seed-methods 3 item 3) on hand-made matrices.
TEST(DensityFilter, SingularTestThresholds) {
  std::array<double, 3> beta{};
  EXPECT_TRUE((detail::mls_correction<3>({2, 0, 0, 0, 4, 0, 0, 0, 8}, beta)));
  EXPECT_DOUBLE_EQ(beta[0], 0.5);
  EXPECT_EQ(beta[1], 0.0);
  // A = [[2,1,0],[1,2,1],[0,1,2]]: A^{-1} e1 = (3/4, -1/2, 1/4).
  EXPECT_TRUE((detail::mls_correction<3>({2, 1, 0, 1, 2, 1, 0, 1, 2}, beta)));
  EXPECT_NEAR(beta[0], 0.75, 1e-15);
  EXPECT_NEAR(beta[1], -0.5, 1e-15);
  EXPECT_NEAR(beta[2], 0.25, 1e-15);
  EXPECT_FALSE((detail::mls_correction<3>({9e-9, 0, 0, 0, 9e-9, 0, 0, 0, 9e-9}, beta)));  // max |A_ij| < 1e-8
  EXPECT_FALSE((detail::mls_correction<3>({1, 0, 0, 0, 1, 0, 0, 0, 5e-17}, beta)));     // row sum < 1e-16
  EXPECT_FALSE((detail::mls_correction<3>({1, 0, 0, 0, 1, 0, 0, 0, 1e-15}, beta)));     // pivot ratio 1e15
  EXPECT_TRUE((detail::mls_correction<3>({1, 0, 0, 0, 1, 0, 0, 0, 1e-13}, beta)));      // pivot ratio 1e13
  EXPECT_FALSE((detail::mls_correction<3>({1, 2, 3, 2, 4, 6, 1, 1, 1}, beta)));         // rank 2: zero pivot
}

// Random cloud, random masses (+-30 %) and densities (+-5 %): the cell-list Shepard and MLS equal the
// brute-force O(N^2) sums to 1e-12 relative.
TEST(DensityFilter, MatchesBruteForce) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> ux(0.0, 0.2), uz(0.0, 0.15), um(0.7, 1.3), ur(0.95, 1.05);
  FluidSet<2> f;
  f.resize(600);
  for (std::size_t i = 0; i < f.size(); ++i) {
    f.x[i] = Vec2{{ux(rng), uz(rng)}};
    f.mass[i] = kRho0 * kDx * kDx * um(rng);
    f.rho[i] = kRho0 * ur(rng);
  }
  const WendlandC2<2> w(kH);
  const CubicSpline<2> c(kH);
  FluidSet<2> s = f, m = f, sc = f;
  const auto cw = cells_for(f, w.support()), cc = cells_for(f, c.support());
  shepard_filter(s, cw, w);
  shepard_filter(sc, cc, c);
  EXPECT_EQ(mls_filter(m, cw, w).singular, 0u);
  const double es = max_rel_dev(s.rho, brute_shepard(f, w)), esc = max_rel_dev(sc.rho, brute_shepard(f, c));
  const double em = max_rel_dev(m.rho, brute_mls(f, w));
  std::printf("  brute force: Shepard %.2e (wendland), %.2e (cubic), MLS %.2e\n", es, esc, em);
  EXPECT_LE(es, 1e-12);
  EXPECT_LE(esc, 1e-12);
  EXPECT_LE(em, 1e-12);
}

// A block filling the period in x (periodic cell list): (1) a uniform field stays uniform at the
// periodic ends; (2) on a regular lattice with rho = rho(z) (noise from row to row) every row stays constant along x, which
// the same block without periodicity breaks at its ends (so the test sees a lost shift); (3) a noisy
// jittered field matches brute-force minimum-image sums.
TEST(DensityFilter, PeriodicAxis) {
  const WendlandC2<2> k(kH);
  const int nx = 16, nz = 10;
  const double period = nx * kDx;
  {
    Block b = lattice(nx, nz, 0.25, 0.1, 17);
    const auto cells = cells_for(b.f, k.support(), period);
    const std::vector<double> ref(b.f.size(), kRho0);
    FluidSet<2> s = b.f, m = b.f;
    shepard_filter(s, cells, k);
    EXPECT_EQ(mls_filter(m, cells, k).singular, 0u);
    EXPECT_LE(max_rel_dev(s.rho, ref), 1e-12);
    EXPECT_LE(max_rel_dev(m.rho, ref), 1e-12);
  }
  {
    Block b = lattice(nx, nz, 0.0, 0.0, 0);
    std::mt19937 rng(41);
    std::uniform_real_distribution<double> u(-0.01, 0.01);
    std::vector<double> row_rho(nz);
    for (auto& r : row_rho) r = kRho0 * (1.0 + u(rng));  // +-1 % noise from row to row
    for (std::size_t i = 0; i < b.f.size(); ++i) b.f.rho[i] = row_rho[static_cast<std::size_t>(b.row[i])];
    auto row_spread = [&](const FluidSet<2>& f) {
      double e = 0.0;
      for (std::size_t i = 0; i < f.size(); ++i) {
        const std::size_t first = static_cast<std::size_t>(b.row[i] * nx);
        e = std::max(e, std::abs(f.rho[i] - f.rho[first]) / f.rho[first]);
      }
      return e;
    };
    const auto per = cells_for(b.f, k.support(), period), open = cells_for(b.f, k.support());
    FluidSet<2> s = b.f, m = b.f, so = b.f, mo = b.f;
    shepard_filter(s, per, k);
    mls_filter(m, per, k);
    shepard_filter(so, open, k);
    mls_filter(mo, open, k);
    std::printf("  periodic rows: spread along x %.2e (Shepard), %.2e (MLS); without periodicity %.2e, %.2e\n",
                row_spread(s), row_spread(m), row_spread(so), row_spread(mo));
    EXPECT_LE(row_spread(s), 1e-12);
    EXPECT_LE(row_spread(m), 1e-12);
    EXPECT_GT(row_spread(so), 1e-6);
    EXPECT_GT(row_spread(mo), 1e-6);
  }
  {
    Block b = lattice(nx, nz, 0.3, 0.2, 19);
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> u(-0.01, 0.01);
    for (auto& r : b.f.rho) r = kRho0 * (1.0 + u(rng));
    const auto cells = cells_for(b.f, k.support(), period);
    FluidSet<2> s = b.f, m = b.f;
    shepard_filter(s, cells, k);
    mls_filter(m, cells, k);
    EXPECT_LE(max_rel_dev(s.rho, brute_shepard(b.f, k, period)), 1e-12);
    EXPECT_LE(max_rel_dev(m.rho, brute_mls(b.f, k, period)), 1e-12);
  }
}

// Gather sums in the cell list's order: 1 and 3 threads give bit-identical densities.
TEST(DensityFilter, ThreadCountIndependent) {
  const WendlandC2<2> k(kH);
  Block b = lattice(30, 20, 0.3, 0.2, 29);
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  for (auto& r : b.f.rho) r = kRho0 * (1.0 + u(rng));
  const auto cells = cells_for(b.f, k.support());
  const int saved = omp_get_max_threads();
  FluidSet<2> m1 = b.f, m3 = b.f, s1 = b.f, s3 = b.f;
  omp_set_num_threads(1);
  mls_filter(m1, cells, k);
  shepard_filter(s1, cells, k);
  omp_set_num_threads(3);
  mls_filter(m3, cells, k);
  shepard_filter(s3, cells, k);
  omp_set_num_threads(saved);
  EXPECT_EQ(m1.rho, m3.rho);
  EXPECT_EQ(s1.rho, s3.rho);
}

// Dim = 3 (4 x 4 moment matrix): jittered 8^3 lattice with a linear density field, MLS exact to 1e-10.
TEST(DensityFilter, Mls3dReproducesLinearField) {
  const WendlandC2<3> k(kH);
  std::mt19937 rng(37);
  std::uniform_real_distribution<double> u(-0.25, 0.25);
  FluidSet<3> f;
  f.resize(512);
  std::vector<double> exact;
  for (std::size_t n = 0; n < f.size(); ++n) {
    for (int d = 0; d < 3; ++d) f.x[n][d] = (static_cast<double>((n >> (3 * d)) & 7u) + 0.5 + u(rng)) * kDx;
    exact.push_back(kRho0 * (1.0 + 1.5 * f.x[n][0] - 1.0 * f.x[n][1] + 2.0 * f.x[n][2]));
    f.rho[n] = exact.back();
    f.mass[n] = exact.back() * kDx * kDx * kDx;
  }
  const auto cells = cells_for(f, k.support());
  EXPECT_EQ(mls_filter(f, cells, k).singular, 0u);
  EXPECT_LE(max_rel_dev(f.rho, exact), 1e-10);
}
