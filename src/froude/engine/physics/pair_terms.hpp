// Pair terms of the weakly compressible SPH equations, each a small pure function of one pair's
// geometry and states. Notation: i the particle that gathers, j its neighbour, r_ij = x_i - x_j,
// v_ij = v_i - v_j, grad_i W_ij = F(r) r_ij with F = (1/r) dW/dr (kernels/*.hpp).
#pragma once
#include <algorithm>

#include "froude/core/vec.hpp"

namespace froude {

// Momentum, pressure part (seed eq. 5; Monaghan 1992): dv_i/dt += -m_j (P_i/rho_i^2 + P_j/rho_j^2) grad_i W_ij.
// Returned as the scalar s with dv_i/dt += s * F * r_ij; p_rho2 = P/rho^2 precomputed per particle.
template <class T>
inline T pressure_term(T m_j, T p_rho2_i, T p_rho2_j) { return -m_j * (p_rho2_i + p_rho2_j); }

// Monaghan artificial viscosity (seed eq. 6; Monaghan 1992):
//   Pi_ij = -alpha cbar_ij mu_ij / rhobar_ij  if v_ij.r_ij < 0, else 0,
//   mu_ij = h v_ij.r_ij / (r^2 + eta^2), eta^2 = 0.01 h^2,
// entering as dv_i/dt += -m_j Pi_ij grad_i W_ij. Returns -m_j Pi_ij (scalar factor of F r_ij).
struct ArtificialViscosity {
  double alpha = 0.0;  // dimensionless, 0.01-0.1 for free-surface flows (seed: 0.01)
  double h = 0.0, eta2 = 0.0;
  // -m_j Pi_ij for an approaching pair (v_ij.r_ij < 0), with mu_ij computed by the caller (it shares
  // 1/(r^2 + eta^2) with other terms).
  // T: double, or float in the mixed-precision sweep (engine/mixed_pairs.hpp).
  template <class T>
  T from_mu(T m_j, T mu, T c_i, T c_j, T rho_i, T rho_j) const {
    return m_j * static_cast<T>(alpha) * (c_i + c_j) * mu / (rho_i + rho_j);
  }
};

// Continuity (seed eq. 4, with the sign of Monaghan 1992; the seed's printed minus sign is a typo):
//   drho_i/dt += m_j v_ij . grad_i W_ij = m_j (v_ij . r_ij) F.
template <class T>
inline T continuity_term(T m_j, T vr, T F) { return m_j * vr * F; }

// XSPH (seed eq. 9; Monaghan 1989), symmetric density: dx_i/dt = v_i + eps sum_j m_j/rhobar_ij (v_j - v_i) W_ij.
// Returns the factor of (v_j - v_i).
template <class T>
inline T xsph_weight(T eps, T m_j, T rho_i, T rho_j, T w) {
  return eps * m_j * w / (static_cast<T>(0.5) * (rho_i + rho_j));
}

// Laminar viscosity (Lo & Shao 2002; seed eq. 16, third term):
//   dv_i/dt += sum_j m_j [4 nu / (rho_i + rho_j)] [r_ij . grad_i W_ij / |r_ij|^2] v_ij
//            = sum_j m_j [4 nu / (rho_i + rho_j)] F(r) v_ij,
// nu the kinematic viscosity (m^2/s). As in the seed's eq. 16 there is no eta^2 in the denominator
// (SPHysics adds 0.01 h^2, seed-methods 5.1): F = (1/r) dW/dr is finite at r = 0 for froude's kernels,
// and the eta^2 term makes the Laplacian 1.5 % weak. Returns the factor of v_ij (negative: it damps).
template <class T>
inline T laminar_viscosity_factor(T four_nu, T m_j, T rho_i, T rho_j, T F) {
  return m_j * four_nu / (rho_i + rho_j) * F;
}

// No-slip at a dynamic wall for the viscous term (Morris, Fox & Zhu 1997, section 3.2): the wall
// particle, d_w behind the wall surface, takes the velocity that extrapolates the fluid particle's
// velocity (d_f in front of it) linearly to the wall's own velocity at the surface, so the viscous term
// uses v_ij = beta (v_i - v_wall), beta = min(beta_max, 1 + d_w / d_f). Morris caps beta at 1.5; the
// dynamic-wall pressure keeps fluid about dx/2 from the surface, and the layers at 1.5 and 2.5 dx need
// beta = 4 and 6 there, so froude caps at 10 (a cap of 2 leaves a slip: 5-9 % Poiseuille error).
template <class T>
inline T no_slip_factor(T d_w, T d_f) {
  constexpr T beta_max = 10;
  return d_f > T(0) ? std::min(beta_max, T(1) + d_w / d_f) : beta_max;
}

// delta-SPH density diffusion in the continuity equation (Molteni & Colagrossi 2009; the
// hydrostatic-corrected form of Fourtakas et al. 2019, Comput. Fluids 190:346-361):
//   drho_i/dt += 2 delta h c0 sum_j (rho_i - rho_j - drho^H_ij) (r_ij . grad_i W_ij) / (r^2 + eta^2) m_j / rho_j,
// a Brookshaw Laplacian of the density (it diffuses: a particle denser than its neighbours loses density).
// drho^H_ij = rho^H_i - rho^H_j is the hydrostatic density difference, linearised:
//   rho0 (g . r_ij) / c0^2  (Fourtakas: rho0 [(1 + rho0 g z_ji / B)^(1/gamma) - 1]; the difference is O(rho0 g dz / B)^2).
// Molteni & Colagrossi leave it out (drho^H = 0). Returns the increment of drho_i/dt.
struct DensityDiffusionTerm {
  double coef = 0.0;       // 2 delta h c0 (m^2/s)
  double hydro_coef = 0.0; // rho0 / c0^2 for Fourtakas, 0 for Molteni & Colagrossi (kg s^2/m^5)
  template <class V>
  double operator()(double rho_i, double rho_j, double m_j, const V& g, const V& r_ij, double F, double r2,
                    double inv_r2e) const {
    const double drho = rho_i - rho_j - hydro_coef * dot(g, r_ij);
    return from_difference(drho, F, r2, inv_r2e, m_j, rho_j);
  }
  // The same from the pair's density difference drho = rho_i - rho_j - drho^H_ij (T: double, or float in
  // the mixed-precision sweep).
  template <class T>
  T from_difference(T drho, T F, T r2, T inv_r2e, T m_j, T rho_j) const {
    return static_cast<T>(coef) * drho * F * r2 * inv_r2e * m_j / rho_j;
  }
};

// Time-step viscous measure (seed-methods 1.4): |v_ij . r_ij| / (r^2 + eta^2). The seed uses the signed
// maximum; froude uses the absolute value (more conservative, deliberate).
inline double dt_mu(double vr, double r2, double eta2) { return std::abs(vr) / (r2 + eta2); }

}  // namespace froude
