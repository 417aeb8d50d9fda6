// Monaghan & Kos (1999) repulsive wall force, as SPHysics 2D implements it (seed eq. 7;
// shared/docs/seed-methods.md section 2.2), for fluid particle a near wall particle k:
//   psi = (x_a - x_k).n_k (normal distance), xi = (x_a - x_k).t_k (tangential offset), q = psi / (2h)
//   applied only if psi > 0, q < 1, |xi| < db (db = spacing to the next wall particle on xi's side)
//   f_a = n_k A (eps_z + eps_u) R(q) P(xi),  an acceleration:
//     A = 0.01 c_a^2 / (beta^2 h)                      if u_perp <= 0 (approaching),
//     A = [0.01 c_a^2 / beta^2 - c_a u_perp / beta] / h  if u_perp > 0 (floored at 0 here),
//     beta = coef_sound / 10, u_perp = (v_a - v_k).n_k,
//     eps_z = 1 at the bed, else 0.02 + s (+ e_dyn) with s = |1 - (z_k - z_bed)/h_swl| (capped at 1),
//             0.02 (+ e_dyn) for a fluid particle above h_swl; e_dyn = |v_k|^2 / (2 g h_swl),
//     eps_u = 0 if u_perp > 0, else min(1, 40 |u_perp| / c0),
//     R(q) = (1 - q) / sqrt(q),  P(xi) = (1 + cos(pi |xi| / db)) / 2.
// Wall friction (item 11): dv_a/dt += (m_a/rho_a) nu_wall [r_ak . grad W_ak / (r^2 + eta^2)] (v_a - v_k).
// froude differences from SPHysics: a two-sided wall flips its normal to the fluid's side; the bed
// level of eps_z is configurable; chain-end normals are those of the end segment.
#pragma once
#include <algorithm>
#include <cmath>
#include <numbers>

#include "froude/core/vec.hpp"

namespace froude {

template <int Dim>
struct MonaghanKosWall {
  using V = Vec<Dim>;
  double h = 0.0, beta = 1.0, c0 = 1.0, h_swl = 1.0, z_bed = 0.0, g = 9.81, nu_wall = 0.0, eta2 = 0.0;

  // Repulsive acceleration on fluid particle a from wall particle k (2D: tangent = normal rotated -90 deg).
  V repulsion(const V& x_a, const V& v_a, double c_a, const V& x_k, const V& v_k, V n, double db_minus,
              double db_plus, bool two_sided) const {
    const V d = x_a - x_k;
    double psi = dot(d, n);
    if (psi < 0.0 && two_sided) {
      n = -n;
      psi = -psi;
    }
    const double q = psi / (2.0 * h);
    if (psi <= 0.0 || q >= 1.0) return V{};
    static_assert(Dim == 2, "Monaghan-Kos walls are 2D chains in this version");
    const V t{{n[1], -n[0]}};
    const double xi = dot(d, t);
    const double db = xi > 0.0 ? db_plus : db_minus;
    if (std::abs(xi) >= db) return V{};
    const double u_perp = dot(v_a - v_k, n);
    double A = 0.01 * c_a * c_a / (beta * beta);
    if (u_perp > 0.0) A -= c_a * u_perp / beta;
    A = std::max(A, 0.0) / h;
    const int z = Dim - 1;
    const double e_dyn = norm2(v_k) / (2.0 * g * h_swl);
    const double s = std::min(1.0, std::abs(1.0 - (x_k[z] - z_bed) / h_swl));
    double eps_z;
    if (s > 0.98) eps_z = 1.0;
    else if (x_a[z] - z_bed > h_swl) eps_z = 0.02 + e_dyn;
    else eps_z = 0.02 + s + e_dyn;
    const double eps_u = u_perp > 0.0 ? 0.0 : std::min(1.0, 40.0 * std::abs(u_perp) / c0);
    const double qq = std::max(q, 1e-3);
    const double R = (1.0 - qq) / std::sqrt(qq);
    const double P = 0.5 * (1.0 + std::cos(std::numbers::pi * std::abs(xi) / db));
    return n * (A * (eps_z + eps_u) * R * P);
  }

  // Friction factor: returns s with dv_a/dt += s (v_a - v_k).  F = (1/r) dW/dr at r_ak.
  double friction(double vol_a, double r2, double F) const { return vol_a * nu_wall * (F * r2) / (r2 + eta2); }
};

}  // namespace froude
