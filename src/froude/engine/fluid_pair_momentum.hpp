// The momentum equation's fluid-fluid pair terms, one definition for the force sweep
// (engine/sph_system.cpp) and the method-of-planes flux (engine/sph_wall_forces.cpp).
#pragma once
#include "froude/engine/physics/pair_terms.hpp"

namespace froude {

// The momentum equation's fluid-fluid pair terms: the part of dv_i/dt due to neighbour j, for the sweep
// and for the method-of-planes flux (one definition, so the flux books exactly the forces the fluid
// feels). Pressure (seed eq. 5), artificial viscosity (seed eq. 6, approaching pairs), laminar viscosity
// (Lo & Shao 2002, seed eq. 16) and the SPS stress divergence (seed eq. 16, Gotoh et al. 2001; tau_rho
// holds tau/rho^2 per particle, the stress of the previous sweep).
// The SPS stress divergence of one pair in 2D (seed eq. 16, Gotoh et al. 2001): dv_i/dt +=
// m_j (tau_i/rho_i^2 + tau_j/rho_j^2) . grad_i W_ij, with t_sum = tau_i/rho_i^2 + tau_j/rho_j^2 as
// (xx, zz, xz) and gw = grad_i W_ij. T: double, or float in the mixed-precision sweep (engine/mixed_pairs.cpp).
template <class T>
[[gnu::always_inline]] inline void add_sps_divergence(T m_j, T txx, T tzz, T txz, T gw0, T gw1, T& a0, T& a1) {
  a0 += m_j * (txx * gw0 + txz * gw1);
  a1 += m_j * (txz * gw0 + tzz * gw1);
}

template <int Dim>
struct FluidPairMomentum {
  ArtificialViscosity av;
  double h = 0.0, four_nu = 0.0;
  bool laminar = false, sps = false;
  template <class P, class V>
  [[gnu::always_inline]] inline V operator()(const P& pi, const P& pj, const V& rij, const V& vij, double F, double vr,
                                             double inv_r2e) const {
    double s = pressure_term(pj.m, pi.p_rho2, pj.p_rho2);
    if (vr < 0.0) s += av.from_mu(pj.m, h * vr * inv_r2e, pi.c, pj.c, pi.rho, pj.rho);
    V a = (s * F) * rij;
    if (laminar) a += laminar_viscosity_factor(four_nu, pj.m, pi.rho, pj.rho, F) * vij;
    if constexpr (Dim == 2)
      if (sps) {
        const V gw = F * rij;
        const auto& ti = pi.tau_rho;
        const auto& tj = pj.tau_rho;
        add_sps_divergence(pj.m, ti[0] + tj[0], ti[1] + tj[1], ti[2] + tj[2], gw[0], gw[1], a[0], a[1]);
      }
    return a;
  }
};

}  // namespace froude
