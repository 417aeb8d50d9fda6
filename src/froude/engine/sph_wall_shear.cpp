// The fluid's shear on each wall particle, for the bed-shear diagnostics (flume/jump_monitor.cpp, the
// channel tests): the laminar viscous force (Lo & Shao, seed eq. 16, with the no-slip factor of Morris
// et al. 1997) or Monaghan-Kos friction, and what the artificial viscosity (seed eq. 6) transmits.
#include <cmath>

#include "froude/engine/kernels/cubic_spline.hpp"
#include "froude/engine/kernels/wendland_c2.hpp"
#include "froude/engine/sph_system.hpp"

namespace froude {

template <int Dim, class Kernel>
std::vector<Vec<Dim>> SphSystem<Dim, Kernel>::wall_viscous_forces() {
  cells_.build(fluid_.x);
  const std::size_t nw = walls_.size();
  std::vector<V> force(nw);
  const bool dyn = p_.walls == WallKind::dynamic;
  const double four_nu = 4.0 * p_.nu, support2 = support2_;
  if (dyn && four_nu == 0.0) return force;
  const Kernel K = kernel_;
  const MonaghanKosWall<Dim> mk = p_.mk;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < nw; ++k) {
    const V xk = walls_.x[k], vk = walls_.v[k], nk = walls_.normal[k];
    const double d_w = walls_.db_minus[k];
    V f{};
    cells_.for_each_candidate(xk, [&](std::uint32_t i, const V& shift) {
      const V rik = (fluid_.x[i] + shift) - xk;  // r_ij of the fluid particle i and wall particle k
      const double r2 = norm2(rik);
      if (r2 >= support2) return;
      const double F = K.grad_factor(std::sqrt(r2));
      const V vik = fluid_.v[i] - vk;
      double factor;
      if (dyn) {
        const double beta = norm2(nk) > 0.0 ? no_slip_factor(d_w, dot(rik, nk) - d_w) : 1.0;
        factor = beta * laminar_viscosity_factor(four_nu, walls_.mass[k], fluid_.rho[i], walls_.rho[k], F);
      } else {
        factor = mk.friction(fluid_.mass[i] / fluid_.rho[i], r2, F);
      }
      f -= (fluid_.mass[i] * factor) * vik;  // reaction of the force on the fluid particle
    });
    force[k] = f;
  }
  return force;
}

template <int Dim, class Kernel>
std::vector<Vec<Dim>> SphSystem<Dim, Kernel>::wall_av_forces() {
  cells_.build(fluid_.x);
  const std::size_t nw = walls_.size();
  std::vector<V> force(nw);
  if (p_.walls != WallKind::dynamic || !p_.wall_av || p_.alpha <= 0.0) return force;
  const Kernel K = kernel_;
  const ArtificialViscosity av = av_;
  const double h = p_.h, eta2 = eta2_, support2 = support2_;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < nw; ++k) {
    const V xk = walls_.x[k], vk = walls_.v[k];
    V f{};
    cells_.for_each_candidate(xk, [&](std::uint32_t i, const V& shift) {
      const V rik = (fluid_.x[i] + shift) - xk;  // r_ij of the fluid particle i and wall particle k
      const double r2 = norm2(rik);
      if (r2 >= support2) return;
      const double vr = dot(fluid_.v[i] - vk, rik);
      if (vr >= 0.0) return;  // seed eq. 6 acts on approaching pairs only
      const double s = av.from_mu(walls_.mass[k], h * vr / (r2 + eta2), fluid_.c[i], walls_.c[k], fluid_.rho[i], walls_.rho[k]);
      f -= (fluid_.mass[i] * s * K.grad_factor(std::sqrt(r2))) * rik;  // reaction of the force on the fluid particle
    });
    force[k] = f;
  }
  return force;
}

template std::vector<Vec<2>> SphSystem<2, WendlandC2<2>>::wall_viscous_forces();
template std::vector<Vec<2>> SphSystem<2, CubicSpline<2>>::wall_viscous_forces();
template std::vector<Vec<2>> SphSystem<2, WendlandC2<2>>::wall_av_forces();
template std::vector<Vec<2>> SphSystem<2, CubicSpline<2>>::wall_av_forces();

}  // namespace froude
