// The forces the diagnostics ask of the system: the fluid's force on each wall particle (the reaction
// of every fluid-wall pair term the sweep books) and the method-of-planes momentum flux across
// vertical planes (the fluid-fluid pair forces across each plane, through FluidPairMomentum, and the
// fluid-wall forces of the walls downstream of it).
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "froude/engine/fluid_pair_momentum.hpp"
#include "froude/engine/kernels/cubic_spline.hpp"
#include "froude/engine/kernels/wendland_c2.hpp"
#include "froude/engine/sph_system.hpp"

namespace froude {

template <int Dim, class Kernel>
Vec<Dim> SphSystem<Dim, Kernel>::wall_pair_acc(std::uint32_t i, const V& xi, std::size_t k) const {
  const V xk = walls_.x[k], vk = walls_.v[k], nk = walls_.normal[k];
  const V rik = xi - xk;  // r_ij of the fluid particle i and wall particle k
  const double r2 = norm2(rik);
  if (r2 >= support2_) return V{};
  const double r = std::sqrt(r2);
  const double F = kernel_.grad_factor(r);
  const V vik = fluid_.v[i] - vk;
  const double rhoi = fluid_.rho[i];
  V a{};  // acceleration of fluid particle i due to wall particle k, exactly as in sweep()
  if (p_.walls == WallKind::dynamic) {
    const double vr = dot(vik, rik), inv_r2e = 1.0 / (r2 + eta2_);
    double s = pressure_term(walls_.mass[k], p_rho2_[i], wall_p_rho2_[k]);
    if (vr < 0.0 && p_.wall_av) s += av_.from_mu(walls_.mass[k], p_.h * vr * inv_r2e, fluid_.c[i], walls_.c[k], rhoi, walls_.rho[k]);
    a += (s * F) * rik;
    if (p_.nu > 0.0) {
      const double d_w = walls_.db_minus[k];
      const double beta = norm2(nk) > 0.0 ? no_slip_factor(d_w, dot(rik, nk) - d_w) : 1.0;
      a += (beta * laminar_viscosity_factor(4.0 * p_.nu, walls_.mass[k], rhoi, walls_.rho[k], F)) * vik;
    }
  } else {
    a += p_.mk.repulsion(xi, fluid_.v[i], fluid_.c[i], xk, vk, nk, walls_.db_minus[k], walls_.db_plus[k],
                         walls_.two_sided[k] != 0);
    a += p_.mk.friction(fluid_.mass[i] / rhoi, r2, F) * vik;
  }
  return a;
}

template <int Dim, class Kernel>
std::vector<Vec<Dim>> SphSystem<Dim, Kernel>::wall_forces() {
  update_eos();
  cells_.build(fluid_.x);
  const std::size_t nw = walls_.size();
  std::vector<V> force(nw);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < nw; ++k) {
    V f{};
    cells_.for_each_candidate(walls_.x[k], [&](std::uint32_t i, const V& shift) {
      f -= fluid_.mass[i] * wall_pair_acc(i, fluid_.x[i] + shift, k);  // Newton's third law: the wall feels -m_i a_ik
    });
    force[k] = f;
  }
  return force;
}

template <int Dim, class Kernel>
std::vector<double> SphSystem<Dim, Kernel>::plane_stress_x(double x0, double spacing, std::size_t n_planes) {
  pack();
  const std::size_t n = fluid_.size();
  const Packed* __restrict nb = packed_.data();
  const double support2 = support2_, eta2 = eta2_, support = std::sqrt(support2_);
  const Kernel K = kernel_;
  const FluidPairMomentum<Dim> mom{av_, p_.h, 4.0 * p_.nu, p_.nu > 0.0, p_.sps};
  const auto last = static_cast<double>(n_planes) - 1.0;
  std::vector<double> total(n_planes, 0.0);
  if (n_planes == 0 || !(spacing > 0.0)) return total;
#pragma omp parallel
  {
    std::vector<double> local(n_planes, 0.0);
    typename CellList<Dim>::Range ranges[CellList<Dim>::max_ranges];
#pragma omp for schedule(static)
    for (std::size_t k = 0; k < n; ++k) {
      const Packed& pi_ = nb[k];
      const V xi = pi_.x;
      if (!std::isfinite(xi[0])) continue;  // a diverged particle (check_state reports it) crosses no plane
      // Planes X_p = x0 + p spacing with x_j < X_p <= x_i for some neighbour j (x_j > x_i - support).
      const double hi_f = std::floor((xi[0] - x0) / spacing);
      if (hi_f < 0.0 || std::floor((xi[0] - support - x0) / spacing) + 1.0 > last) continue;
      const double top = std::min(hi_f, last);
      const int nr = cells_.neighbour_ranges(xi, ranges);
      for (int q = 0; q < nr; ++q) {
        const V xs_i = xi - ranges[q].shift;
        for (std::uint32_t kk = ranges[q].begin; kk < ranges[q].end; ++kk) {
          const Packed& pj = nb[kk];
          const V rij = xs_i - pj.x;
          const double r2 = norm2(rij);
          if (!(r2 < support2) || kk == k || !(rij[0] > 0.0)) continue;  // j upstream of i: each pair once (NaN: none)
          const double lo_f = std::max(0.0, std::floor((xi[0] - rij[0] - x0) / spacing) + 1.0);
          if (lo_f > top) continue;
          const double r = std::sqrt(r2);
          const V vij = pi_.v - pj.v;
          // The force of j (upstream) on i (downstream): m_i (dv_i/dt)_j.
          const double f = pi_.m * mom(pi_, pj, rij, vij, K.grad_factor(r), dot(vij, rij), 1.0 / (r2 + eta2))[0];
          for (auto p = static_cast<std::size_t>(lo_f); p <= static_cast<std::size_t>(top); ++p) local[p] += f;
        }
      }
    }
    // Fluid-wall pairs across the planes: the section runs on through the wall particles, so that two
    // planes' fluxes differ by exactly the force on the wall particles between them (wall_forces()). Near
    // the bed the pressure is carried partly by these pairs (the fluid's own support is cut by the bed).
    const std::size_t nw = walls_.size();
#pragma omp for schedule(static)
    for (std::size_t k = 0; k < nw; ++k) {
      const double xk = walls_.x[k][0];
      if (std::floor((xk + support - x0) / spacing) < 0.0 || std::floor((xk - support - x0) / spacing) + 1.0 > last) continue;
      cells_.for_each_candidate(walls_.x[k], [&](std::uint32_t i, const V& shift) {
        const V xi = fluid_.x[i] + shift;
        if (!std::isfinite(xi[0])) return;
        const double lo = std::min(xi[0], xk), hi = std::max(xi[0], xk);  // planes lo < X_p <= hi
        const double lo_f = std::max(0.0, std::floor((lo - x0) / spacing) + 1.0);
        const double top = std::min(std::floor((hi - x0) / spacing), last);
        if (lo_f > top || norm2(xi - walls_.x[k]) >= support2) return;
        // The force of the upstream particle on the downstream one: m_i a_ik on the fluid particle if it is
        // downstream, its reaction -m_i a_ik on the wall particle if that is.
        const double fx = fluid_.mass[i] * wall_pair_acc(i, xi, k)[0];
        const double f = xi[0] > xk ? fx : -fx;
        for (auto p = static_cast<std::size_t>(lo_f); p <= static_cast<std::size_t>(top); ++p) local[p] += f;
      });
    }
#pragma omp critical
    for (std::size_t p = 0; p < n_planes; ++p) total[p] += local[p];
  }
  return total;
}

template Vec<2> SphSystem<2, WendlandC2<2>>::wall_pair_acc(std::uint32_t, const Vec<2>&, std::size_t) const;
template Vec<2> SphSystem<2, CubicSpline<2>>::wall_pair_acc(std::uint32_t, const Vec<2>&, std::size_t) const;
template std::vector<Vec<2>> SphSystem<2, WendlandC2<2>>::wall_forces();
template std::vector<Vec<2>> SphSystem<2, CubicSpline<2>>::wall_forces();
template std::vector<double> SphSystem<2, WendlandC2<2>>::plane_stress_x(double, double, std::size_t);
template std::vector<double> SphSystem<2, CubicSpline<2>>::plane_stress_x(double, double, std::size_t);

}  // namespace froude
