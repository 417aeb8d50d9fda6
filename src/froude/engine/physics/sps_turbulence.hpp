// Sub-particle-scale (SPS) turbulence (Dalrymple & Rogers 2006, Coastal Eng. 53; Gotoh et al. 2001;
// seed eqs. 11-15; seed-methods 5.2), as SPHysics 2D computes it:
//   velocity gradient (fluid neighbours only, no renormalisation):
//     du^a/dx^b |_i = sum_j V_j (u_j^a - u_i^a) dW_ij/dx_i^b,
//   strain rate S_xx = du/dx, S_zz = dw/dz, S_xz = (du/dz + dw/dx)/2, |S| = sqrt(2 S_ij S_ij),
//   Smagorinsky eddy viscosity nu_t = (C_s dl)^2 |S|, C_s = 0.12, dl = sqrt(dx^2 + dz^2)/2,
//   kinematic SPS stress tau_ij/rho = 2 nu_t S_ij - (2/3) nu_t S_kk delta_ij - (2/3) C_I dl^2 |S|^2 delta_ij,
//   C_I = 0.0066 (Blin et al. 2002),
//   momentum: dv_i/dt += sum_j m_j (tau_i/rho_i^2 + tau_j/rho_j^2) . grad_i W_ij
//            = sum_j m_j ((tau/rho)_i / rho_i + (tau/rho)_j / rho_j) . grad_i W_ij.
// The stress is built from the gradients of one sweep and used in the next (SPHysics's lag).
#pragma once
#include <array>
#include <cmath>

namespace froude {

struct SpsModel {
  static constexpr double Cs = 0.12, CI = 0.0066;
  double cs_dl2 = 0.0;  // (C_s dl)^2, m^2
  double ci_dl2 = 0.0;  // C_I dl^2, m^2
  explicit SpsModel(double dl = 0.0) : cs_dl2(Cs * Cs * dl * dl), ci_dl2(CI * dl * dl) {}

  // 2D: grad = {du/dx, du/dz, dw/dx, dw/dz}; returns tau/rho = {xx, zz, xz} and nu_t.
  std::array<double, 3> stress(const std::array<double, 4>& grad, double& nu_t) const {
    const double sxx = grad[0], szz = grad[3], sxz = 0.5 * (grad[1] + grad[2]);
    const double s2 = 2.0 * (sxx * sxx + szz * szz) + 4.0 * sxz * sxz;  // |S|^2 = 2 S_ij S_ij
    const double s = std::sqrt(s2);
    nu_t = cs_dl2 * s;
    const double iso = (2.0 / 3.0) * nu_t * (sxx + szz) + (2.0 / 3.0) * ci_dl2 * s2;
    return {2.0 * nu_t * sxx - iso, 2.0 * nu_t * szz - iso, 2.0 * nu_t * sxz};
  }
};

}  // namespace froude
