// Density filters (seed-methods 3 and 4, after SPHysics): re-initialise the density field every N
// steps to damp the pressure noise of weakly-compressible SPH.
//  - Shepard (zeroth order; Randles & Libersky 1996, SPHysics guide eqs. 1.20-1.21):
//      rho_a = [sum_b m_b W_ab + m_a W(0)] / [sum_b V_b W_ab + V_a W(0)],   V_b = m_b / rho_b.
//  - MLS (first order; Dilts 1999, Colagrossi & Landrini 2003 eqs. 17-19):
//      rho_a = sum_b m_b W^MLS_ab,  W^MLS_ab = [beta0 + beta1 . x_ab] W_ab,  beta = A_a^{-1} e1,
//      A_a = sum_b W_ab V_b M(x_ab),  M(x) = p(x) p(x)^T,  p(x) = (1, x_1, ..., x_Dim).
//    It reproduces linear density fields exactly. A singular A_a falls back to Shepard.
// Both are gather sums over fluid neighbours (r < support) plus the self term, evaluated from a
// snapshot of the densities before filtering; each particle's sum runs in the cell list's fixed
// order, so the result does not depend on the thread count. Only fluid.rho changes: the caller
// recomputes pressure and sound speed from the EoS.
//
// Preconditions: cells.build(fluid.x) ran on the current positions AND the current storage order
// (re-sorting or removing particles after the build invalidates it). x_ab = x_a - (x_b + shift) with
// the range's periodic shift.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#include "froude/engine/neighbors/cell_list.hpp"
#include "froude/engine/particles/particle_set.hpp"

namespace froude {

struct DensityFilterStats {
  std::size_t filtered = 0;  // particles whose density was re-initialised
  std::size_t singular = 0;  // MLS particles whose moment matrix was singular (Shepard fallback)
};

// Zeroth-order (Shepard) filter, seed-methods 4.
template <int Dim, class Kernel>
DensityFilterStats shepard_filter(FluidSet<Dim>& fluid, const CellList<Dim>& cells, const Kernel& kernel);

// First-order MLS filter, seed-methods 3 (Colagrossi & Landrini 2003).
template <int Dim, class Kernel>
DensityFilterStats mls_filter(FluidSet<Dim>& fluid, const CellList<Dim>& cells, const Kernel& kernel);

namespace detail {

// Thresholds of the singular test (seed-methods 3 item 3, SPHysics LU_decomposition_2D.f).
inline constexpr double mls_min_entry = 1e-8;     // max |A_ij| below this: singular
inline constexpr double mls_min_row_sum = 1e-16;  // smallest sum_j |A_ij| below this: singular
inline constexpr double mls_max_pivot_ratio = 1e14;  // max |U_kk| / min |U_kk| above this: singular

// MLS correction vector beta = A^{-1} e1 (Colagrossi & Landrini 2003 eq. 19: the first column of
// the inverse moment matrix), by LU factorisation with partial pivoting (row exchanges on the
// largest |entry| of the column). A is N x N, row-major, N = Dim + 1. Returns false, leaving beta
// untouched, when A is singular by the seed-methods 3 item 3 test:
//   max_ij |A_ij| < 1e-8, or min_i sum_j |A_ij| < 1e-16, or max_k |U_kk| / min_k |U_kk| > 1e14
// (a zero pivot counts as an infinite ratio).
template <int N>
bool mls_correction(const std::array<double, N * N>& A, std::array<double, N>& beta) {
  double max_entry = 0.0, min_row = std::numeric_limits<double>::infinity();
  for (int i = 0; i < N; ++i) {
    double row = 0.0;
    for (int j = 0; j < N; ++j) {
      const double a = std::abs(A[static_cast<std::size_t>(i * N + j)]);
      max_entry = std::max(max_entry, a);
      row += a;
    }
    min_row = std::min(min_row, row);
  }
  // Written so that NaN entries also count as singular.
  if (!(max_entry >= mls_min_entry) || !(min_row >= mls_min_row_sum)) return false;

  double lu[N][N], b[N];
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) lu[i][j] = A[static_cast<std::size_t>(i * N + j)];
    b[i] = i == 0 ? 1.0 : 0.0;  // e1
  }
  double piv_min = std::numeric_limits<double>::infinity(), piv_max = 0.0;
  for (int k = 0; k < N; ++k) {
    int p = k;
    for (int i = k + 1; i < N; ++i)
      if (std::abs(lu[i][k]) > std::abs(lu[p][k])) p = i;
    if (p != k) {
      for (int j = 0; j < N; ++j) std::swap(lu[p][j], lu[k][j]);
      std::swap(b[p], b[k]);
    }
    const double piv = std::abs(lu[k][k]);
    if (!(piv > 0.0)) return false;  // zero (or NaN) pivot
    piv_min = std::min(piv_min, piv);
    piv_max = std::max(piv_max, piv);
    for (int i = k + 1; i < N; ++i) {
      const double f = lu[i][k] / lu[k][k];
      for (int j = k + 1; j < N; ++j) lu[i][j] -= f * lu[k][j];
      b[i] -= f * b[k];  // forward substitution, L y = P e1, alongside the factorisation
    }
  }
  if (piv_max > mls_max_pivot_ratio * piv_min) return false;
  // Back substitution, U beta = y.
  double x[N];
  for (int i = N - 1; i >= 0; --i) {
    double s = b[i];
    for (int j = i + 1; j < N; ++j) s -= lu[i][j] * x[j];
    x[i] = s / lu[i][i];
  }
  for (int i = 0; i < N; ++i) beta[static_cast<std::size_t>(i)] = x[i];
  return true;
}

}  // namespace detail
}  // namespace froude
