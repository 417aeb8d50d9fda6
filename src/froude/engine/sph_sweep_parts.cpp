// Parts of the force sweep (engine/sph_system.cpp) kept apart: what every fluid particle's sums
// become (its rates), the Monaghan-Kos walls' terms, and the mixed-precision pass
// (numerics.precision = "mixed", engine/mixed_pairs.hpp): its neighbour arrays, built straight from
// the particles in cell order, and its pair sums a cell at a time.
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "froude/engine/kernels/cubic_spline.hpp"
#include "froude/engine/kernels/wendland_c2.hpp"
#include "froude/engine/sph_system.hpp"

namespace froude {

template <int Dim, class Kernel>
double SphSystem<Dim, Kernel>::store_rates(std::uint32_t i, V a, V xs, double dr,
                                           const std::array<double, 4>& grad, const V& vi) {
  a += p_.gravity;
  if (fluid_.zone[i] != kZoneFluid) {  // open-boundary buffer: kinematic, rates overridden
    a = V{};
    xs = V{};
    if (fluid_.zone[i] == kZoneInlet || is_coupling_buffer(fluid_.zone[i]))
      dr = 0.0;  // held: hydrostatic / interpolated
  }
  if constexpr (Dim == 2)
    if (p_.sps)
      fluid_.tau[i] = p_.sps_model.stress(grad, fluid_.nu_t[i]);  // read by the next sweep (packed copy)
  fluid_.acc[i] = a;
  fluid_.drho[i] = dr;
  if (!is_coupling_buffer(fluid_.zone[i]))
    fluid_.vmove[i] = vi + xs;  // a coupling buffer's motion: engine/refinement/
  return norm2(a);
}

template <int Dim, class Kernel>
Vec<Dim> SphSystem<Dim, Kernel>::monaghan_kos_walls(const V& xi, const V& vi, double ci, double vol_i,
                                                    double& mu) const {
  const V* __restrict wx = walls_.x.data();
  const V* __restrict wv = walls_.v.data();
  const V* __restrict wn = walls_.normal.data();
  const MonaghanKosWall<Dim>& mk = p_.mk;
  V a{};
  wall_cells_.for_each_candidate(xi, [&](std::uint32_t j, const V& shift) {
    const V rij = xi - (wx[j] + shift);
    const double r2 = norm2(rij);
    if (r2 >= support2_) return;
    a += mk.repulsion(xi, vi, ci, wx[j] + shift, wv[j], wn[j], walls_.db_minus[j], walls_.db_plus[j],
                      walls_.two_sided[j] != 0);
    const double r = std::sqrt(r2);
    const V vij = vi - wv[j];
    a += mk.friction(vol_i, r2, kernel_.grad_factor(r)) * vij;
    mu = std::max(mu, dt_mu(dot(vij, rij), r2, eta2_));
  });
  return a;
}

template <int Dim, class Kernel>
void SphSystem<Dim, Kernel>::pack_mixed() {
  if constexpr (Dim == 2) {
    cells_.build(fluid_.x);
    const auto& order = cells_.order();
    const std::size_t n = fluid_.size();
    MixedNeighbours2D& q = mixed_;
    q.resize(n);
    p_rho2_.resize(n);
    const double rho0 = p_.eos.rho0;
    const TaitEos& eos = p_.eos;
    // The fluid's EoS (update_eos's) in the same pass as the packing: one read of the particles.
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t i = order[k];
      const double rho = fluid_.rho[i], ir = 1.0 / rho;
      const double p = eos.pressure(rho), c = eos.sound_speed(rho), p_rho2 = p / (rho * rho);
      fluid_.p[i] = p;
      fluid_.c[i] = c;
      p_rho2_[i] = p_rho2;
      const auto& t = fluid_.tau[i];  // tau / rho; the sweep takes (tau / rho) / rho
      q.x[k] = fluid_.x[i][0];
      q.z[k] = fluid_.x[i][1];
      q.vx[k] = static_cast<float>(fluid_.v[i][0]);
      q.vz[k] = static_cast<float>(fluid_.v[i][1]);
      q.m[k] = static_cast<float>(fluid_.mass[i]);
      q.p_rho2[k] = static_cast<float>(p_rho2);
      q.c[k] = static_cast<float>(c);
      q.rho[k] = static_cast<float>(rho);
      q.rho_off[k] = static_cast<float>(rho - rho0);
      q.t0[k] = static_cast<float>(t[0] * ir);
      q.t1[k] = static_cast<float>(t[1] * ir);
      q.t2[k] = static_cast<float>(t[2] * ir);
    }
    if (p_.mdbc)
      mdbc_wall_densities();  // the walls' EoS with it
    else
      wall_eos();
    if (p_.walls == WallKind::dynamic) mixed_walls_.fill(walls_, wall_p_rho2_);  // for the fluid-wall pairs
  }
}

template <int Dim, class Kernel>
void SphSystem<Dim, Kernel>::mixed_rates(double& max_acc2, double& max_mu, double& max_c) {
  if constexpr (Dim == 2) {
    const std::size_t n = fluid_.size();
    const bool dyn = p_.walls == WallKind::dynamic;
    const MixedNeighbours2D& q = mixed_;
    MixedSums2D& S = mixed_sums_;
    S.resize(n);
    // The fluid's pair sums (fluid and dynamic walls) in float, a cell at a time (engine/mixed_pairs.hpp).
    // The cell order is cut into blocks of equal particle counts, kBlocksPerThread a thread, and each
    // thread first takes its own run of blocks: the cells whose particles it packed (pack_mixed's
    // static split), so the neighbour arrays it reads most and the sums it writes stay in its own
    // core's cache. A thread that has finished its own takes what is left of the others' (each block
    // claimed once, by an atomic counter), so a thread slowed or descheduled (more threads than cores)
    // does not hold the step. Handed out as dynamic chunks instead, the cells' data crossed between the
    // cores every step: the dam break's pack took 172 us at 2 threads against 81 us at 1, the step
    // 2.0 ms against 1.6 ms (docs/performance.md). Each particle's sum is its own, so the result does
    // not depend on which thread takes a block.
    const std::int64_t ncells = cells_.num_cells();
    const auto nt = static_cast<std::size_t>(omp_get_max_threads());
    const std::size_t nblocks = nt * kBlocksPerThread;
    block_cells_.resize(nblocks + 1);
    for (std::size_t b = 0; b <= nblocks; ++b)
      block_cells_[b] = b == 0 ? 0 : b == nblocks ? ncells : cells_.first_cell_from(n * b / nblocks);
    if (block_next_.size() < nt) block_next_ = std::vector<PaddedCounter>(nt);
    for (std::size_t u = 0; u < nt; ++u) block_next_[u].next.store(u * kBlocksPerThread, std::memory_order_relaxed);
#pragma omp parallel num_threads(static_cast<int>(nt))
    {
      const auto t = static_cast<std::size_t>(omp_get_thread_num());
      for (std::size_t s = 0; s < nt; ++s) {
        const std::size_t u = (t + s) % nt, end = (u + 1) * kBlocksPerThread;
        for (std::size_t b; (b = block_next_[u].next.fetch_add(1, std::memory_order_relaxed)) < end;)
          for (std::int64_t c = block_cells_[b]; c < block_cells_[b + 1]; ++c) {
            const std::uint32_t cb = cells_.cell_begin(c), ce = cells_.cell_begin(c + 1);
            if (cb == ce) continue;
            const V x{{q.x[cb], q.z[cb]}};
            typename CellList<Dim>::Range ranges[CellList<Dim>::max_ranges];
            const int nr = cells_.neighbour_ranges(x, ranges);  // the same for every particle of the cell
            typename CellList<Dim>::Range wranges[CellList<Dim>::max_ranges];
            const int nwr = dyn ? wall_cells_.neighbour_ranges(x, wranges) : 0;
            mixed_fluid_pairs_2d(mixed_params_, q, cb, ce - cb, ranges, nr, dyn ? &mixed_walls_ : nullptr,
                                 wranges, nwr, S);
          }
      }
    }
    // Each particle's rates from its sums; Monaghan-Kos walls in double, as in the double sweep.
    const auto& order = cells_.order();
    const double* __restrict m = fluid_.mass.data();
    double acc2 = 0.0, mu_max = 0.0, c_max = 0.0;
#pragma omp parallel for schedule(static) reduction(max : acc2, mu_max, c_max)
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t i = order[k];
      const V vi = fluid_.v[i];
      const double ci = fluid_.c[i];
      V a{{S.ax[k], S.az[k]}};
      double mu = S.mu[k];
      if (!dyn) a += monaghan_kos_walls(fluid_.x[i], vi, ci, m[i] / fluid_.rho[i], mu);
      acc2 = std::max(acc2, store_rates(i, a, V{{S.xsx[k], S.xsz[k]}}, S.dr[k],
                                        {S.g0[k], S.g1[k], S.g2[k], S.g3[k]}, vi));
      mu_max = std::max(mu_max, mu);
      c_max = std::max(c_max, ci);
    }
    max_acc2 = acc2, max_mu = mu_max, max_c = c_max;
  }
}

template double SphSystem<2, WendlandC2<2>>::store_rates(std::uint32_t, V, V, double,
                                                         const std::array<double, 4>&, const V&);
template double SphSystem<2, CubicSpline<2>>::store_rates(std::uint32_t, V, V, double,
                                                          const std::array<double, 4>&, const V&);
template Vec<2> SphSystem<2, WendlandC2<2>>::monaghan_kos_walls(const V&, const V&, double, double,
                                                                double&) const;
template Vec<2> SphSystem<2, CubicSpline<2>>::monaghan_kos_walls(const V&, const V&, double, double,
                                                                 double&) const;
template void SphSystem<2, WendlandC2<2>>::pack_mixed();
template void SphSystem<2, CubicSpline<2>>::pack_mixed();
template void SphSystem<2, WendlandC2<2>>::mixed_rates(double&, double&, double&);
template void SphSystem<2, CubicSpline<2>>::mixed_rates(double&, double&, double&);

}  // namespace froude
