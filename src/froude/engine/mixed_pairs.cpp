#include "froude/engine/mixed_pairs.hpp"

#include <algorithm>
#include <cmath>

#include "froude/engine/fluid_pair_momentum.hpp"
#include "froude/engine/kernels/cubic_spline.hpp"
#include "froude/engine/kernels/wendland_c2.hpp"
#include "froude/engine/physics/pair_terms.hpp"

namespace froude {

void MixedNeighbours2D::resize(std::size_t n) {
  for (auto* a : {&x, &z}) a->resize(n);
  for (auto* a : {&vx, &vz, &m, &p_rho2, &c, &rho, &rho_off, &t0, &t1, &t2}) a->resize(n);
}

void MixedWalls2D::resize(std::size_t n) {
  for (auto* a : {&x, &z}) a->resize(n);
  for (auto* a : {&vx, &vz, &m, &p_rho2, &c, &rho, &nx, &nz, &d_w}) a->resize(n);
}

void MixedWalls2D::fill(const WallSet<2>& walls, const std::vector<double>& p_rho2_w) {
  const std::size_t n = walls.size();
  resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = walls.x[k][0];
    z[k] = walls.x[k][1];
    vx[k] = static_cast<float>(walls.v[k][0]);
    vz[k] = static_cast<float>(walls.v[k][1]);
    m[k] = static_cast<float>(walls.mass[k]);
    p_rho2[k] = static_cast<float>(p_rho2_w[k]);
    c[k] = static_cast<float>(walls.c[k]);
    rho[k] = static_cast<float>(walls.rho[k]);
    nx[k] = static_cast<float>(walls.normal[k][0]);
    nz[k] = static_cast<float>(walls.normal[k][1]);
    d_w[k] = static_cast<float>(walls.db_minus[k]);
  }
}

void MixedSums2D::resize(std::size_t n) {
  for (auto* a : {&ax, &az, &dr, &xsx, &xsz, &mu, &g0, &g1, &g2, &g3}) a->resize(n);
}

namespace {

constexpr int kParticles = 8;           // a cell's particles taken 8 at a time (a cell holds about 7 at rest)
constexpr int kLanes = 2 * kParticles;  // each vector: the 8 particles against 2 candidates at once

// The sums of up to kParticles particles of one cell, the options fixed at compile time so that the
// loop has no branch. Lane l holds particle l % 8 against the first (l < 8) or the second candidate of
// a pair of candidates; a particle's two half-sums are added at the end. The terms are those of the
// double sweep (engine/sph_system.cpp, engine/fluid_pair_momentum.hpp), each from physics/pair_terms.hpp
// or the kernel, in float.
template <class Kernel, bool kLaminar, bool kSps, bool kDiffuse, bool kXsph>
[[gnu::always_inline]] inline void pairs(const MixedPairParams& p, const MixedNeighbours2D& nb,
                                         std::uint32_t first, std::uint32_t count,
                                         const CellList<2>::Range* ranges, int nr, const MixedWalls2D* walls,
                                         const CellList<2>::Range* wranges, int nwr, MixedSums2D& out) {
  const Kernel K(p.h);
  const float wall_av = p.wall_av ? 1.0f : 0.0f;
  const ArtificialViscosity av{p.alpha, p.h, p.eta2};
  const DensityDiffusionTerm diff{p.diff_coef, p.diff_hydro};
  const float sup2 = static_cast<float>(p.support2), eta2 = static_cast<float>(p.eta2);
  const float h = static_cast<float>(p.h), four_nu = static_cast<float>(p.four_nu);
  const float eps = static_cast<float>(p.xsph_eps);
  const float hgx = static_cast<float>(p.diff_hydro * p.gx), hgz = static_cast<float>(p.diff_hydro * p.gz);
  for (std::uint32_t b0 = 0; b0 < count; b0 += kParticles) {
    const std::uint32_t used = std::min<std::uint32_t>(kParticles, count - b0);
    // The lanes: the block's particles twice, padded with copies of its last (their sums are not kept).
    alignas(64) double xi[kLanes], zi[kLanes];
    alignas(64) float vxi[kLanes], vzi[kLanes], pri[kLanes], ci[kLanes], rhoi[kLanes], offi[kLanes];
    alignas(64) float t0i[kLanes], t1i[kLanes], t2i[kLanes];
    for (int l = 0; l < kLanes; ++l) {
      const auto pl = static_cast<std::uint32_t>(l % kParticles);
      const std::uint32_t k = first + b0 + std::min<std::uint32_t>(pl, used - 1);
      xi[l] = nb.x[k], zi[l] = nb.z[k], vxi[l] = nb.vx[k], vzi[l] = nb.vz[k], pri[l] = nb.p_rho2[k];
      ci[l] = nb.c[k], rhoi[l] = nb.rho[k], offi[l] = nb.rho_off[k];
      t0i[l] = nb.t0[k], t1i[l] = nb.t1[k], t2i[l] = nb.t2[k];
    }
    alignas(64) float ax[kLanes] = {}, az[kLanes] = {}, dr[kLanes] = {}, xsx[kLanes] = {}, xsz[kLanes] = {};
    alignas(64) float mu[kLanes] = {}, g0[kLanes] = {}, g1[kLanes] = {}, g2[kLanes] = {}, g3[kLanes] = {};
    // A particle is among its own candidates: r_ij = v_ij = 0 and rho_i = rho_j there, so every one
    // of its terms is exactly zero. The candidates are taken two at a time, a and b (b = a with
    // keep_b = 0 for a range's odd last one: its lanes' terms vanish).
    for (int q = 0; q < nr; ++q) {
      const double sx = ranges[q].shift[0], sz = ranges[q].shift[1];
      for (std::uint32_t a = ranges[q].begin; a < ranges[q].end; a += 2) {
        const bool pair = a + 1 < ranges[q].end;
        const std::uint32_t b = pair ? a + 1 : a;
        const float keep_b = pair ? 1.0f : 0.0f;
        const double xa = nb.x[a], za = nb.z[a], xb = nb.x[b], zb = nb.z[b];
        const float vxa = nb.vx[a], vza = nb.vz[a], ma = nb.m[a], pra = nb.p_rho2[a], ca = nb.c[a];
        const float rhoa = nb.rho[a], offa = nb.rho_off[a], t0a = nb.t0[a], t1a = nb.t1[a], t2a = nb.t2[a];
        const float vxb = nb.vx[b], vzb = nb.vz[b], mb = nb.m[b], prb = nb.p_rho2[b], cb = nb.c[b];
        const float rhob = nb.rho[b], offb = nb.rho_off[b], t0b = nb.t0[b], t1b = nb.t1[b], t2b = nb.t2[b];
#pragma omp simd
        for (int l = 0; l < kLanes; ++l) {
          const bool first_half = l < kParticles;
          const float keep = first_half ? 1.0f : keep_b;
          // r_ij = (x_i - shift) - x_j in double, as the double sweep takes it, then float.
          const float rx = static_cast<float>((xi[l] - sx) - (first_half ? xa : xb));
          const float rz = static_cast<float>((zi[l] - sz) - (first_half ? za : zb));
          const float vxj = first_half ? vxa : vxb, vzj = first_half ? vza : vzb, mj = first_half ? ma : mb;
          const float prj = first_half ? pra : prb, cj = first_half ? ca : cb,
                      rhoj = first_half ? rhoa : rhob;
          const float offj = first_half ? offa : offb, t0j = first_half ? t0a : t0b;
          const float t1j = first_half ? t1a : t1b, t2j = first_half ? t2a : t2b;
          const float r2 = rx * rx + rz * rz;
          const float r = std::sqrt(r2);
          const float F = keep * K.grad_factor(r);  // 0 outside the support
          const float vx = vxi[l] - vxj, vz = vzi[l] - vzj;
          const float vr = vx * rx + vz * rz;
          const float inv_r2e = 1.0f / (r2 + eta2);
          // Momentum: pressure (seed eq. 5) and artificial viscosity for approaching pairs (seed eq. 6).
          const float s_av = av.from_mu(mj, h * vr * inv_r2e, ci[l], cj, rhoi[l], rhoj);
          const float s = pressure_term(mj, pri[l], prj) + (vr < 0.0f ? s_av : 0.0f);
          float a0 = (s * F) * rx, a1 = (s * F) * rz;
          if constexpr (kLaminar) {  // Lo & Shao 2002, seed eq. 16
            const float lam = laminar_viscosity_factor(four_nu, mj, rhoi[l], rhoj, F);
            a0 += lam * vx;
            a1 += lam * vz;
          }
          // The SPS stress divergence (seed eq. 16), and the velocity gradient for the next sweep's stress.
          if constexpr (kSps) {
            const float gw0 = F * rx, gw1 = F * rz;
            add_sps_divergence(mj, t0i[l] + t0j, t1i[l] + t1j, t2i[l] + t2j, gw0, gw1, a0, a1);
            const float vol = mj / rhoj;
            g0[l] -= vol * vx * gw0;  // du = v_j - v_i = -v_ij
            g1[l] -= vol * vx * gw1;
            g2[l] -= vol * vz * gw0;
            g3[l] -= vol * vz * gw1;
          }
          ax[l] += a0;
          az[l] += a1;
          float d = continuity_term(mj, vr, F);  // seed eq. 4
          if constexpr (kDiffuse) {  // delta-SPH with the hydrostatic difference (Fourtakas et al. 2019)
            const float drho = (offi[l] - offj) - (hgx * rx + hgz * rz);
            d += diff.from_difference(drho, F, r2, inv_r2e, mj, rhoj);
          }
          dr[l] += d;
          if constexpr (kXsph) {  // seed eq. 9
            const float wgt = xsph_weight(eps, mj, rhoi[l], rhoj, keep * K.w(r));
            xsx[l] -= wgt * vx;
            xsz[l] -= wgt * vz;
          }
          mu[l] = std::max(
              mu[l], r2 < sup2 ? keep * std::abs(vr) * inv_r2e : 0.0f);  // the time step's viscous measure
        }
      }
    }
    // Dynamic wall particles (Crespo et al. 2007): the fluid's pressure, viscosity and continuity terms
    // with the wall particle's own density and pressure; the laminar term with the no-slip factor
    // (Morris et al. 1997), as in the double sweep.
    for (int q = 0; walls && q < nwr; ++q) {
      const MixedWalls2D& w = *walls;
      const double sx = wranges[q].shift[0], sz = wranges[q].shift[1];
      for (std::uint32_t a = wranges[q].begin; a < wranges[q].end; a += 2) {
        const bool pair = a + 1 < wranges[q].end;
        const std::uint32_t b = pair ? a + 1 : a;
        const float keep_b = pair ? 1.0f : 0.0f;
        const double xa = w.x[a], za = w.z[a], xb = w.x[b], zb = w.z[b];
        const float vxa = w.vx[a], vza = w.vz[a], ma = w.m[a], pra = w.p_rho2[a], ca = w.c[a],
                    rhoa = w.rho[a];
        const float nxa = w.nx[a], nza = w.nz[a], dwa = w.d_w[a];
        const float vxb = w.vx[b], vzb = w.vz[b], mb = w.m[b], prb = w.p_rho2[b], cb = w.c[b],
                    rhob = w.rho[b];
        const float nxb = w.nx[b], nzb = w.nz[b], dwb = w.d_w[b];
#pragma omp simd
        for (int l = 0; l < kLanes; ++l) {
          const bool first_half = l < kParticles;
          const float keep = first_half ? 1.0f : keep_b;
          const float rx = static_cast<float>((xi[l] - sx) - (first_half ? xa : xb));
          const float rz = static_cast<float>((zi[l] - sz) - (first_half ? za : zb));
          const float vxj = first_half ? vxa : vxb, vzj = first_half ? vza : vzb, mj = first_half ? ma : mb;
          const float prj = first_half ? pra : prb, cj = first_half ? ca : cb,
                      rhoj = first_half ? rhoa : rhob;
          const float nxj = first_half ? nxa : nxb, nzj = first_half ? nza : nzb,
                      dwj = first_half ? dwa : dwb;
          const float r2 = rx * rx + rz * rz;
          const float F = keep * K.grad_factor(std::sqrt(r2));  // 0 outside the support
          const float vx = vxi[l] - vxj, vz = vzi[l] - vzj;
          const float vr = vx * rx + vz * rz;
          const float inv_r2e = 1.0f / (r2 + eta2);
          const float s_av = av.from_mu(mj, h * vr * inv_r2e, ci[l], cj, rhoi[l], rhoj);
          const float s = pressure_term(mj, pri[l], prj) + (vr < 0.0f ? s_av : 0.0f) * wall_av;
          float a0 = (s * F) * rx, a1 = (s * F) * rz;
          if constexpr (kLaminar) {
            const bool normal = nxj * nxj + nzj * nzj > 0.0f;
            const float beta = normal ? no_slip_factor(dwj, rx * nxj + rz * nzj - dwj) : 1.0f;
            const float lam = beta * laminar_viscosity_factor(four_nu, mj, rhoi[l], rhoj, F);
            a0 += lam * vx;
            a1 += lam * vz;
          }
          ax[l] += a0;
          az[l] += a1;
          dr[l] += continuity_term(mj, vr, F);
          mu[l] = std::max(mu[l], r2 < sup2 ? keep * std::abs(vr) * inv_r2e : 0.0f);
        }
      }
    }
    for (std::uint32_t l = 0; l < used; ++l) {
      const std::uint32_t k = first + b0 + l, m = l + kParticles;
      out.ax[k] = ax[l] + ax[m], out.az[k] = az[l] + az[m], out.dr[k] = dr[l] + dr[m];
      out.xsx[k] = xsx[l] + xsx[m], out.xsz[k] = xsz[l] + xsz[m], out.mu[k] = std::max(mu[l], mu[m]);
      out.g0[k] = g0[l] + g0[m], out.g1[k] = g1[l] + g1[m], out.g2[k] = g2[l] + g2[m],
      out.g3[k] = g3[l] + g3[m];
    }
  }
}

template <class Kernel, bool... kFlags>
[[gnu::always_inline]] inline void dispatch(const MixedPairParams& p, const MixedNeighbours2D& nb,
                                            std::uint32_t first, std::uint32_t count,
                                            const CellList<2>::Range* ranges, int nr,
                                            const MixedWalls2D* walls, const CellList<2>::Range* wranges,
                                            int nwr, MixedSums2D& out) {
  if constexpr (sizeof...(kFlags) == 4) {
    pairs<Kernel, kFlags...>(p, nb, first, count, ranges, nr, walls, wranges, nwr, out);
  } else {
    constexpr std::size_t k = sizeof...(kFlags);
    const bool on = k == 0 ? p.four_nu > 0.0 : k == 1 ? p.sps : k == 2 ? p.diff_coef > 0.0 : p.xsph_eps > 0.0;
    if (on)
      dispatch<Kernel, kFlags..., true>(p, nb, first, count, ranges, nr, walls, wranges, nwr, out);
    else
      dispatch<Kernel, kFlags..., false>(p, nb, first, count, ranges, nr, walls, wranges, nwr, out);
  }
}

}  // namespace

// Compiled for three instruction sets and picked at run time (GCC's function multiversioning).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#endif
void mixed_fluid_pairs_2d(const MixedPairParams& p, const MixedNeighbours2D& nb, std::uint32_t first,
                          std::uint32_t count, const CellList<2>::Range* ranges, int nr, const MixedWalls2D* walls,
                          const CellList<2>::Range* wranges, int nwr, MixedSums2D& out) {
  if (p.kernel == MixedPairParams::KernelShape::wendland_c2)
    dispatch<WendlandC2<2>>(p, nb, first, count, ranges, nr, walls, wranges, nwr, out);
  else
    dispatch<CubicSpline<2>>(p, nb, first, count, ranges, nr, walls, wranges, nwr, out);
}

}  // namespace froude
