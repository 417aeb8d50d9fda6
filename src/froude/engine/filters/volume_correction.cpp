#include "froude/engine/filters/volume_correction.hpp"

#include <cmath>
#include <cstdint>
#include <string>

#include "froude/core/error.hpp"
#include "froude/engine/kernels/cubic_spline.hpp"
#include "froude/engine/kernels/wendland_c2.hpp"

namespace froude {

namespace {

template <int Dim>
struct Record {  // a fluid particle in cell order, before the correction
  Vec<Dim> x;
  double m, vol;
};

}  // namespace

template <int Dim, class Kernel>
VolumeCorrectionStats correct_volume(FluidSet<Dim>& fluid, const CellList<Dim>& cells, const WallSet<Dim>* walls,
                                     const CellList<Dim>* wall_cells, const Kernel& kernel,
                                     const VolumeCorrectionParams& par) {
  using V = Vec<Dim>;
  const auto& order = cells.order();
  const std::size_t n = fluid.size();
  if (order.size() != n)
    throw Error("volume correction: the cell list holds " + std::to_string(order.size()) + " particles, the fluid " +
                std::to_string(n) + " (build it from the current fluid positions)");
  std::vector<Record<Dim>> rec(n);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = order[k];
    rec[k] = Record<Dim>{fluid.x[i], fluid.mass[i], fluid.mass[i] / fluid.rho[i]};
  }
  const double support2 = kernel.support() * kernel.support();
  const double w0 = kernel.w(0.0);
  const double h = kernel.support() / Kernel::support_factor;
  const bool with_walls = walls != nullptr && wall_cells != nullptr && walls->size() > 0;

  // Pass 1: the kernel sum s_a (summation density) and the free-surface test, per particle.
  std::vector<double> sum(n);
  std::vector<char> surface(n);
  std::size_t n_surface = 0;
#pragma omp parallel for schedule(static) reduction(+ : n_surface)
  for (std::size_t k = 0; k < n; ++k) {
    const V xa = rec[k].x;
    double s = rec[k].m * w0, vs = rec[k].vol * w0;  // the self term of the summation density
    V mom{};                                         // sum_b V_b W_ab x_ba
    typename CellList<Dim>::Range ranges[CellList<Dim>::max_ranges];
    const int nr = cells.neighbour_ranges(xa, ranges);
    for (int q = 0; q < nr; ++q) {
      const V xs = xa - ranges[q].shift;
      for (std::uint32_t kk = ranges[q].begin; kk < ranges[q].end; ++kk) {
        if (kk == k) continue;
        const V xab = xs - rec[kk].x;
        const double r2 = norm2(xab);
        if (r2 >= support2) continue;
        const double w = kernel.w(std::sqrt(r2));
        s += rec[kk].m * w;
        vs += rec[kk].vol * w;
        mom -= (rec[kk].vol * w) * xab;
      }
    }
    if (with_walls) {
      const int nw = wall_cells->neighbour_ranges(xa, ranges);
      for (int q = 0; q < nw; ++q) {
        const V xs = xa - ranges[q].shift;
        for (std::uint32_t j = ranges[q].begin; j < ranges[q].end; ++j) {  // walls stored sorted by cell
          const V xab = xs - walls->x[j];
          const double r2 = norm2(xab);
          if (r2 >= support2) continue;
          const double w = kernel.w(std::sqrt(r2));
          const double vol = walls->mass[j] / walls->rho[j];
          s += walls->mass[j] * w;
          vs += vol * w;
          mom -= (vol * w) * xab;
        }
      }
    }
    sum[k] = s;
    const bool at_surface = !(std::sqrt(norm2(mom)) <= par.surface_offset * h * vs);  // NaN counts as surface
    surface[k] = at_surface ? 1 : 0;
    n_surface += at_surface ? 1 : 0;
  }

  // Pass 2: relax the density of each fully supported particle (no free-surface particle within its
  // support, itself included) of the fluid zone towards s_a / kappa.
  std::size_t corrected = 0;
  double gap_sum = 0.0;
  const double inv_kappa = 1.0 / par.kappa;
#pragma omp parallel for schedule(static) reduction(+ : corrected, gap_sum)
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = order[k];
    if (surface[k] || fluid.zone[i] != kZoneFluid) continue;
    const V xa = rec[k].x;
    bool full = true;
    typename CellList<Dim>::Range ranges[CellList<Dim>::max_ranges];
    const int nr = cells.neighbour_ranges(xa, ranges);
    for (int q = 0; q < nr && full; ++q) {
      const V xs = xa - ranges[q].shift;
      for (std::uint32_t kk = ranges[q].begin; kk < ranges[q].end; ++kk)
        if (surface[kk] && norm2(xs - rec[kk].x) < support2) {
          full = false;
          break;
        }
    }
    if (!full) continue;
    const double rho = fluid.rho[i];
    const double target = sum[k] * inv_kappa;
    gap_sum += (target - rho) / rho;
    fluid.rho[i] = rho + par.blend * (target - rho);
    ++corrected;
  }
  return VolumeCorrectionStats{corrected, n_surface, corrected ? gap_sum / static_cast<double>(corrected) : 0.0};
}

template <int Dim, class Kernel>
double lattice_kernel_sum(const Kernel& kernel, double dx, bool staggered) {
  const double support = kernel.support();
  const int nmax = static_cast<int>(std::ceil(support / dx)) + 1;
  double cell = 1.0;
  for (int d = 0; d < Dim; ++d) cell *= dx;
  const int sublattices = staggered ? 2 : 1;
  double sum = 0.0;
  std::array<int, Dim> idx;
  idx.fill(-nmax);
  while (true) {
    for (int s = 0; s < sublattices; ++s) {
      double r2 = 0.0;
      for (int d = 0; d < Dim; ++d) {
        const double c = (idx[static_cast<std::size_t>(d)] + 0.5 * s) * dx;
        r2 += c * c;
      }
      if (r2 < support * support) sum += kernel.w(std::sqrt(r2));
    }
    int d = 0;
    while (d < Dim && ++idx[static_cast<std::size_t>(d)] > nmax) idx[static_cast<std::size_t>(d++)] = -nmax;
    if (d == Dim) break;
  }
  return sum * cell / sublattices;
}

#define FROUDE_VOLUME_CORRECTION(D, K)                                                                          \
  template VolumeCorrectionStats correct_volume<D, K<D>>(FluidSet<D>&, const CellList<D>&, const WallSet<D>*, \
                                                         const CellList<D>*, const K<D>&,                     \
                                                         const VolumeCorrectionParams&);                      \
  template double lattice_kernel_sum<D, K<D>>(const K<D>&, double, bool);
FROUDE_VOLUME_CORRECTION(2, WendlandC2)
FROUDE_VOLUME_CORRECTION(2, CubicSpline)
FROUDE_VOLUME_CORRECTION(3, WendlandC2)
FROUDE_VOLUME_CORRECTION(3, CubicSpline)
#undef FROUDE_VOLUME_CORRECTION

}  // namespace froude
