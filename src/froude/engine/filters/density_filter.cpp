#include "froude/engine/filters/density_filter.hpp"

#include <cstdint>
#include <string>
#include <vector>

#include "froude/core/error.hpp"
#include "froude/engine/kernels/cubic_spline.hpp"
#include "froude/engine/kernels/wendland_c2.hpp"

namespace froude {

namespace {

// One neighbour record, in cell order: position, mass and volume V = m / rho from the densities
// before filtering. The filters read only this snapshot, so a particle's new density can be stored
// as soon as it is known (all new densities are computed from the old ones).
template <int Dim>
struct Neighbour {
  Vec<Dim> x;
  double m, vol;
};

template <int Dim>
std::vector<Neighbour<Dim>> snapshot(const FluidSet<Dim>& fluid, const CellList<Dim>& cells) {
  const auto& order = cells.order();
  const std::size_t n = fluid.size();
  if (order.size() != n)
    throw Error("density filter: the cell list holds " + std::to_string(order.size()) + " particles, the fluid " +
                std::to_string(n) + " (build it from the current fluid positions)");
  std::vector<Neighbour<Dim>> nb(n);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = order[k];
    nb[k] = Neighbour<Dim>{fluid.x[i], fluid.mass[i], fluid.mass[i] / fluid.rho[i]};
  }
  return nb;
}

// Calls f(b, x_ab, W_ab) for every fluid neighbour b != a of the particle at cell-order position k
// with r_ab < support, x_ab = x_a - (x_b + shift) (shift: the periodic image of b's range). The order
// is the cell list's, fixed whatever the thread count. A particle's own periodic images lie at least
// one period (>= 3 supports) away, so skipping kk == k removes exactly the self pair.
template <int Dim, class Kernel, class F>
inline void for_each_neighbour(const CellList<Dim>& cells, const Neighbour<Dim>* nb, std::size_t k,
                               const Kernel& kernel, double support2, F&& f) {
  typename CellList<Dim>::Range ranges[CellList<Dim>::max_ranges];
  const Vec<Dim> xa = nb[k].x;
  const int nr = cells.neighbour_ranges(xa, ranges);
  for (int q = 0; q < nr; ++q) {
    const Vec<Dim> shift = ranges[q].shift;
    for (std::uint32_t kk = ranges[q].begin; kk < ranges[q].end; ++kk) {
      if (kk == k) continue;
      const Vec<Dim> xab = xa - (nb[kk].x + shift);
      const double r2 = norm2(xab);
      if (r2 >= support2) continue;
      f(nb[kk], xab, kernel.w(std::sqrt(r2)));
    }
  }
}

}  // namespace

template <int Dim, class Kernel>
DensityFilterStats shepard_filter(FluidSet<Dim>& fluid, const CellList<Dim>& cells, const Kernel& kernel) {
  const std::vector<Neighbour<Dim>> nb = snapshot(fluid, cells);
  const auto& order = cells.order();
  const std::size_t n = nb.size();
  const double support2 = kernel.support() * kernel.support();
  const double w0 = kernel.w(0.0);
  const Neighbour<Dim>* p = nb.data();
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    double num = 0.0, den = 0.0;
    for_each_neighbour(cells, p, k, kernel, support2, [&](const Neighbour<Dim>& b, const Vec<Dim>&, double w) {
      num += b.m * w;
      den += b.vol * w;
    });
    // Shepard filter (seed-methods 4; SPHysics guide eqs. 1.20-1.21; Randles & Libersky 1996):
    //   rho_a = [sum_b m_b W_ab + m_a W(0)] / [sum_b V_b W_ab + V_a W(0)].
    num += p[k].m * w0;
    den += p[k].vol * w0;
    fluid.rho[order[k]] = num / den;
  }
  return DensityFilterStats{n, 0};
}

template <int Dim, class Kernel>
DensityFilterStats mls_filter(FluidSet<Dim>& fluid, const CellList<Dim>& cells, const Kernel& kernel) {
  constexpr int N = Dim + 1;  // basis p(x) = (1, x_1, ..., x_Dim)
  const std::vector<Neighbour<Dim>> nb = snapshot(fluid, cells);
  const auto& order = cells.order();
  const std::size_t n = nb.size();
  const double support2 = kernel.support() * kernel.support();
  const double w0 = kernel.w(0.0);
  const Neighbour<Dim>* p = nb.data();
  std::size_t singular = 0;
#pragma omp parallel for schedule(static) reduction(+ : singular)
  for (std::size_t k = 0; k < n; ++k) {
    // Moment matrix (Colagrossi & Landrini 2003 eq. 18; seed-methods 3 item 1):
    //   A_a = sum_b W_ab V_b p(x_ab) p(x_ab)^T  (+ W(0) V_a in A_11, the self term, p(0) = e1).
    // Only the upper triangle is summed; A is symmetric. Alongside it, the two sums the new density
    // needs: s0 = sum_b m_b W_ab and s1 = sum_b m_b W_ab x_ab.
    std::array<double, N * N> A{};
    double s0 = 0.0;
    Vec<Dim> s1{};
    for_each_neighbour(cells, p, k, kernel, support2, [&](const Neighbour<Dim>& b, const Vec<Dim>& xab, double w) {
      const double wv = w * b.vol;
      A[0] += wv;
      for (int d = 0; d < Dim; ++d) {
        const double wvx = wv * xab[d];
        A[static_cast<std::size_t>(1 + d)] += wvx;
        for (int e = d; e < Dim; ++e) A[static_cast<std::size_t>((1 + d) * N + 1 + e)] += wvx * xab[e];
      }
      const double mw = b.m * w;
      s0 += mw;
      s1 += mw * xab;
    });
    A[0] += w0 * p[k].vol;
    for (int d = 0; d < N; ++d)
      for (int e = d + 1; e < N; ++e) A[static_cast<std::size_t>(e * N + d)] = A[static_cast<std::size_t>(d * N + e)];

    // Correction vector (Colagrossi & Landrini 2003 eq. 19): beta = (beta0, beta1) = A_a^{-1} e1.
    // Singular A_a (seed-methods 3 item 3): Shepard fallback beta0 = 1 / A_11, beta1 = 0.
    std::array<double, N> beta{};
    if (!detail::mls_correction<N>(A, beta)) {
      beta = {};
      beta[0] = 1.0 / A[0];
      ++singular;
    }
    // MLS density (Colagrossi & Landrini 2003 eq. 17; seed-methods 3 item 4):
    //   rho_a = sum_b m_b W_ab [beta0 + beta1 . x_ab] + m_a W(0) beta0
    //         = beta0 (s0 + m_a W(0)) + beta1 . s1.
    double rho = beta[0] * (s0 + p[k].m * w0);
    for (int d = 0; d < Dim; ++d) rho += beta[static_cast<std::size_t>(1 + d)] * s1[d];
    fluid.rho[order[k]] = rho;
  }
  return DensityFilterStats{n, singular};
}

#define FROUDE_DENSITY_FILTERS(D, K)                                                                     \
  template DensityFilterStats shepard_filter<D, K<D>>(FluidSet<D>&, const CellList<D>&, const K<D>&); \
  template DensityFilterStats mls_filter<D, K<D>>(FluidSet<D>&, const CellList<D>&, const K<D>&);
FROUDE_DENSITY_FILTERS(2, WendlandC2)
FROUDE_DENSITY_FILTERS(2, CubicSpline)
FROUDE_DENSITY_FILTERS(3, WendlandC2)
FROUDE_DENSITY_FILTERS(3, CubicSpline)
#undef FROUDE_DENSITY_FILTERS

}  // namespace froude
