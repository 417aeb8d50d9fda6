// Modified dynamic boundary conditions (mDBC; English, Domínguez, Vacondio, Crespo, Stansby, Lind,
// Chiapponi & Gómez-Gesteira 2022, Comp. Part. Mech. 9:1-15): a one-sided dynamic wall particle takes
// its density from the fluid at its ghost node, its mirror image across the wall surface,
//   r_g = r_w + 2 d n   (d the particle's depth behind the surface, n the surface normal into the fluid),
// by a first-order (linearly) corrected SPH interpolation there (Liu & Liu 2006, eq. 29's form):
//   [ sum V_j W_gj        sum V_j (x_j - x_g) W_gj      ] [rho_g   ]   [ sum m_j W_gj     ]
//   [ sum V_j grad W_gj   sum V_j grad W_gj (x_j - x_g) ] [grad rho] = [ sum m_j grad W_gj ],
// extrapolated back to the particle, rho_w = rho_g + (r_w - r_g) . grad rho. Where the matrix is near
// singular the zeroth-order (Shepard) value rho_g is used. Where the ghost's kernel support is less than
// half filled with fluid (a dry wall, a splash, a film thinner than h) the wall keeps the density of its
// own continuity equation, as a plain dynamic wall: a ghost that sees one splashed particle would read
// about rho0 and give no pressure to stop it (a splash passed through the sluice gate's plate that way),
// while the wall's continuity compresses under the particle and pushes it back. The wall's density then follows
// the fluid's instead of integrating the fluid's fluctuations under its own continuity equation, which
// with the floor rho >= rho0 ratchets the bed's pressure up under a roller (docs/models.md, walls).
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "froude/engine/kernels/cubic_spline.hpp"
#include "froude/engine/kernels/wendland_c2.hpp"
#include "froude/engine/sph_system.hpp"

namespace froude {

namespace {

// Solves the (N x N) system a x = b in place by Gaussian elimination with partial pivoting; returns
// the determinant (0 when a pivot vanishes, x then undefined).
template <int N>
double solve_small(std::array<std::array<double, N>, N>& a, std::array<double, N>& b) {
  double det = 1.0;
  for (int c = 0; c < N; ++c) {
    int piv = c;
    for (int r = c + 1; r < N; ++r)
      if (std::abs(a[r][c]) > std::abs(a[piv][c])) piv = r;
    if (a[piv][c] == 0.0) return 0.0;
    if (piv != c) {
      std::swap(a[piv], a[c]);
      std::swap(b[piv], b[c]);
      det = -det;
    }
    det *= a[c][c];
    for (int r = c + 1; r < N; ++r) {
      const double f = a[r][c] / a[c][c];
      for (int q = c; q < N; ++q) a[r][q] -= f * a[c][q];
      b[r] -= f * b[c];
    }
  }
  for (int c = N - 1; c >= 0; --c) {
    double s = b[c];
    for (int q = c + 1; q < N; ++q) s -= a[c][q] * b[q];
    b[c] = s / a[c][c];
  }
  return det;
}

// Below this |det| of the corrected interpolation's matrix (every entry dimensionless and of order 1
// with a full kernel support; lengths in h) the ghost falls back to Shepard's zeroth order, as
// DualSPHysics's mDBC does at 1e-3.
constexpr double kMinDeterminant = 1e-3;
// The least Shepard sum sum_j V_j W_gj (1 in a full support; about 0.75 at a bed's first ghost, a
// spacing from the surface; one particle at the ghost gives at most 0.33 at h = 1.3 dx) at which the
// ghost's value is used; below it the wall's continuity density stands.
constexpr double kMinSupport = 0.5;

}  // namespace

template <int Dim, class Kernel>
void SphSystem<Dim, Kernel>::mdbc_wall_densities() {
  constexpr int N = Dim + 1;
  const std::size_t nw = walls_.size();
  const auto& order = cells_.order();
  const double h = p_.h, inv_h = 1.0 / h, support2 = support2_;
  const double floor = p_.eos.rho0 * p_.wall_density_floor;
  const Kernel K = kernel_;
#pragma omp parallel for schedule(dynamic, 64)
  for (std::size_t k = 0; k < nw; ++k) {
    const V n = walls_.normal[k];
    if (!(norm2(n) > 0.0)) continue;  // two-sided walls keep their continuity
    const V xk = walls_.x[k];
    if (wall_holds_density(xk)) continue;
    const V xg = xk + (2.0 * walls_.db_minus[k]) * n;
    std::array<std::array<double, N>, N> a{};
    std::array<double, N> b{};
    typename CellList<Dim>::Range ranges[CellList<Dim>::max_ranges];
    const int nr = cells_.neighbour_ranges(xg, ranges);
    for (int q = 0; q < nr; ++q) {
      const V xs_g = xg - ranges[q].shift;
      for (std::uint32_t kk = ranges[q].begin; kk < ranges[q].end; ++kk) {
        const std::uint32_t j = order[kk];
        const V d = xs_g - fluid_.x[j];  // x_g - x_j
        const double r2 = norm2(d);
        if (r2 >= support2) continue;
        const double r = std::sqrt(r2);
        const double m = fluid_.mass[j], vol = m / fluid_.rho[j];
        const double w = K.w(r);
        const V gw = (K.grad_factor(r) * h) * d;  // h grad_g W
        std::array<double, N> row{};              // [1, (x_j - x_g) / h]
        row[0] = 1.0;
        for (int c = 0; c < Dim; ++c) row[c + 1] = -d[c] * inv_h;
        for (int c = 0; c < N; ++c) a[0][c] += vol * w * row[c];
        b[0] += m * w;
        for (int e = 0; e < Dim; ++e) {
          for (int c = 0; c < N; ++c) a[e + 1][c] += vol * gw[e] * row[c];
          b[e + 1] += m * gw[e];
        }
      }
    }
    if (!(a[0][0] >= kMinSupport)) continue;  // too little fluid at the ghost: the wall's continuity stands
    double rho = b[0] / a[0][0];               // Shepard's zeroth order
    auto A = a;
    auto x = b;
    const double det = solve_small<N>(A, x);
    if (std::abs(det) >= kMinDeterminant) {
      double lin = x[0];
      for (int c = 0; c < Dim; ++c) lin += (xk[c] - xg[c]) * inv_h * x[c + 1];
      if (std::isfinite(lin)) rho = lin;
    }
    walls_.rho[k] = std::max(rho, floor);
  }
  wall_eos();
}

template void SphSystem<2, WendlandC2<2>>::mdbc_wall_densities();
template void SphSystem<2, CubicSpline<2>>::mdbc_wall_densities();

}  // namespace froude
