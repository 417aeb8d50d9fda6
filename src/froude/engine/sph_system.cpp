#include "froude/engine/sph_system.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "froude/engine/filters/density_filter.hpp"
#include "froude/engine/fluid_pair_momentum.hpp"
#include "froude/engine/kernels/cubic_spline.hpp"
#include "froude/engine/kernels/wendland_c2.hpp"
#include "froude/engine/state_check.hpp"

namespace froude {

template <int Dim, class Kernel>
SphSystem<Dim, Kernel>::SphSystem(const SphParams<Dim>& params, FluidSet<Dim> fluid, WallSet<Dim> walls)
    : p_(params), kernel_(params.h), fluid_(std::move(fluid)), walls_(std::move(walls)) {
  const double s = kernel_.support();
  support2_ = s * s;
  eta2_ = 0.01 * p_.h * p_.h;
  av_ = ArtificialViscosity{p_.alpha, p_.h, eta2_};
  p_.mk.eta2 = eta2_;
  cells_.configure(p_.grid_lo, p_.grid_hi, s, p_.periodic);
  wall_cells_.configure(p_.grid_lo, p_.grid_hi, s, p_.periodic);
  // Walls are fixed: sort them by cell once, for locality, and build their cell list once.
  wall_cells_.build(walls_.x);
  walls_.permute(wall_cells_.order());
  wall_cells_.build(walls_.x);
  p_.volume.kappa = lattice_kernel_sum<Dim>(kernel_, p_.dx, p_.staggered_lattice);
  if (p_.mixed_precision) {
    if constexpr (Dim != 2) throw Error("numerics.precision = \"mixed\" is implemented in 2D only");
    MixedPairParams& mp = mixed_params_;
    mp.kernel = std::is_same_v<Kernel, WendlandC2<Dim>> ? MixedPairParams::KernelShape::wendland_c2
                                                        : MixedPairParams::KernelShape::cubic_spline;
    mp.h = p_.h;
    mp.support2 = support2_;
    mp.eta2 = eta2_;
    mp.alpha = p_.alpha;
    mp.four_nu = 4.0 * p_.nu;
    mp.sps = p_.sps;
    mp.diff_coef = p_.diffusion.coef;
    mp.diff_hydro = p_.diffusion.hydro_coef;
    mp.xsph_eps = p_.xsph_eps;
    mp.wall_av = p_.wall_av;
    mp.gx = p_.gravity[0];
    mp.gz = p_.gravity[Dim - 1];
  }
  sort_by_cell();
  update_eos();
}

template <int Dim, class Kernel>
void SphSystem<Dim, Kernel>::update_eos() {
  const TaitEos& eos = p_.eos;
  const std::size_t n = fluid_.size();
  p_rho2_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double rho = fluid_.rho[i];
    fluid_.p[i] = eos.pressure(rho);
    fluid_.c[i] = eos.sound_speed(rho);
    p_rho2_[i] = fluid_.p[i] / (rho * rho);
  }
  wall_eos();
}

template <int Dim, class Kernel>
void SphSystem<Dim, Kernel>::wall_eos() {
  const TaitEos& eos = p_.eos;
  const std::size_t nw = walls_.size();
  wall_p_rho2_.resize(nw);
  if (p_.walls == WallKind::dynamic) {
    // A wall pulls on no fluid: below rho0 (numerics.wall_density_floor < 1) its pressure is 0, not Tait's
    // tension (at the default floor rho >= rho0 it never is negative).
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < nw; ++k) {
      const double rho = walls_.rho[k];
      walls_.p[k] = std::max(eos.pressure(rho), 0.0);
      walls_.c[k] = eos.sound_speed(rho);
      wall_p_rho2_[k] = walls_.p[k] / (rho * rho);
    }
  }
}

template <int Dim, class Kernel>
bool SphSystem<Dim, Kernel>::wall_holds_density(const V& xk) const {
  // Walls under an open boundary's buffer hold their density: the buffer's particles move
  // kinematically and leave (or enter) abruptly at its end, so the continuity sum there measures
  // the particles' removal, not a compression, and integrated it drove the outlet bed's density
  // to many times rho0. The buffer's fluid feels no wall force, and the basin's fluid within 2h
  // of the buffer sees these walls at the start's (hydrostatic) density.
  const double xw = xk[0];
  if ((p_.open.outlet && xw >= p_.open.out_x_start) || (p_.open.inlet && xw < p_.open.in_x_hi)) return true;
  // Under a coupling buffer likewise, and within a support of it: the buffer's particles stand still
  // but carry the other domain's velocity, and the fluid entering by the flux leaves a gap of up to a
  // spacing behind the interface, so continuity there integrates a compression that is not happening
  // (a fixed bed particle 0.04 m past an interface reached 1.5 rho0 in 0.35 s of a free jump).
  if (p_.open.coupled) {
    const double hm = p_.open.hold_margin;
    const bool deep = p_.open.interior_inside
                          ? (xw >= p_.open.interior_lo + hm && xw < p_.open.interior_hi - hm)
                          : (xw < p_.open.interior_lo - hm || xw >= p_.open.interior_hi + hm);
    if (!deep) return true;
  }
  return false;
}

template <int Dim, class Kernel>
void SphSystem<Dim, Kernel>::after_density_update() {
  if (p_.walls != WallKind::dynamic) return;
  // The wall's continuity integrates d/dt sum_f m_f W_wf exactly (its density is the start's plus the
  // change of its fluid neighbours' kernel sum); a floor that cuts each dip below it keeps the rise after
  // it, so under fluctuating fluid the density ratchets up (Hughes & Graham 2010's floor is rho0; a
  // floor a little below it lets the fluctuations pass; numerics.wall_density_floor, docs/models.md).
  const double floor = p_.eos.rho0 * p_.wall_density_floor;
  for (auto& r : walls_.rho) r = std::max(r, floor);
}

template <int Dim, class Kernel>
void SphSystem<Dim, Kernel>::pack() {
  update_eos();
  cells_.build(fluid_.x);
  if (p_.mdbc) mdbc_wall_densities();
  const auto& order = cells_.order();
  const std::size_t n = fluid_.size();
  // Neighbour data packed in cell order: one contiguous record per particle, read sequentially by
  // the pair loop (no indirection, one cache line per neighbour).
  packed_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = order[k];
    const double ir = 1.0 / fluid_.rho[i];
    const auto& t = fluid_.tau[i];
    packed_[k] = Packed{fluid_.x[i],
                        fluid_.v[i],
                        fluid_.mass[i],
                        p_rho2_[i],
                        fluid_.c[i],
                        fluid_.rho[i],
                        {t[0] * ir, t[1] * ir, t[2] * ir}};
  }
}

template <int Dim, class Kernel>
void SphSystem<Dim, Kernel>::sweep() {
  const double t0 = omp_get_wtime();
  // numerics.precision = "mixed": float neighbour arrays and a per-cell pass (engine/sph_sweep_parts.cpp).
  const bool mixed = Dim == 2 && p_.mixed_precision;
  if (mixed)
    pack_mixed();
  else
    pack();
  const double t1 = omp_get_wtime();

  const auto& order = cells_.order();
  const std::size_t n = fluid_.size();
  const Packed* __restrict nb = packed_.data();
  const double* __restrict m = fluid_.mass.data();
  const V* __restrict wx = walls_.x.data();
  const V* __restrict wv = walls_.v.data();
  const double support2 = support2_, eta2 = eta2_, eps = p_.xsph_eps;
  const bool xsph = eps > 0.0, dyn = p_.walls == WallKind::dynamic, wall_av = p_.wall_av;
  const DensityDiffusionTerm diff = p_.diffusion;
  const bool diffuse = diff.coef > 0.0;
  const double four_nu = 4.0 * p_.nu;
  const bool sps = p_.sps;
  const bool laminar = four_nu > 0.0;
  const Kernel K = kernel_;
  const ArtificialViscosity av = av_;
  const V g = p_.gravity;
  const double h = p_.h;
  const FluidPairMomentum<Dim> mom{av, h, four_nu, laminar, sps};
  double max_acc2 = 0.0, max_mu = 0.0, max_c = 0.0;

  if (mixed) {
    if constexpr (Dim == 2) mixed_rates(max_acc2, max_mu, max_c);
  } else {
    // Dynamic chunks: a particle's work follows its neighbour count (near walls and in the bulk more than
    // at the surface), so equal index ranges are unequal work. Each particle's sum is still its own, in a
    // fixed order, so the result does not depend on the schedule or the thread count.
#pragma omp parallel for schedule(dynamic, 64) reduction(max : max_acc2, max_mu, max_c)
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t i = order[k];
      const Packed& pi_ = nb[k];
      const V xi = pi_.x, vi = pi_.v;
      const double rhoi = pi_.rho, ci = pi_.c, pi = pi_.p_rho2;
      V a{}, xs{};
      double dr = 0.0, mu = 0.0;
      std::array<double, 4> grad{};  // SPS: du/dx, du/dz, dw/dx, dw/dz
      // Fluid-fluid pairs. The loop is written out (no callback) so the compiler keeps the particle's
      // state in registers; 1/(r^2 + eta^2) is shared by the viscosity and the time-step measure.
      typename CellList<Dim>::Range ranges[CellList<Dim>::max_ranges];
      const int nr = cells_.neighbour_ranges(xi, ranges);
      for (int q = 0; q < nr; ++q) {
        const V xs_i = xi - ranges[q].shift;  // x_i - (x_j + shift) = (x_i - shift) - x_j
        for (std::uint32_t kk = ranges[q].begin; kk < ranges[q].end; ++kk) {
          const Packed& pj = nb[kk];
          const V rij = xs_i - pj.x;
          const double r2 = norm2(rij);
          if (r2 >= support2 || kk == k) continue;
          const double r = std::sqrt(r2);
          const double F = K.grad_factor(r);
          const V vij = vi - pj.v;
          const double vr = dot(vij, rij);
          const double inv_r2e = 1.0 / (r2 + eta2);
          a += mom(pi_, pj, rij, vij, F, vr, inv_r2e);
          dr += continuity_term(pj.m, vr, F);
          if (diffuse) dr += diff(rhoi, pj.rho, pj.m, g, rij, F, r2, inv_r2e);
          if (xsph) xs += xsph_weight(eps, pj.m, rhoi, pj.rho, K.w(r)) * (pj.v - vi);
          if constexpr (Dim == 2)
            if (sps) {  // velocity gradient for the next sweep's SPS stress
              const V gw = F * rij;
              const double vol = pj.m / pj.rho;
              const V du = pj.v - vi;
              grad[0] += vol * du[0] * gw[0];
              grad[1] += vol * du[0] * gw[1];
              grad[2] += vol * du[1] * gw[0];
              grad[3] += vol * du[1] * gw[1];
            }
          mu = std::max(mu, std::abs(vr) * inv_r2e);
        }
      }
      // Fluid-wall pairs.
      if (dyn) {
        // Dynamic boundary particles (Crespo et al. 2007): the same pressure, viscosity and continuity
        // terms as fluid neighbours, with the wall particle's own density and pressure.
        const double* __restrict wrho = walls_.rho.data();
        const double* __restrict wm = walls_.mass.data();
        const double* __restrict wc = walls_.c.data();
        const double* __restrict wpr2 = wall_p_rho2_.data();
        const int nwr = wall_cells_.neighbour_ranges(xi, ranges);
        for (int q = 0; q < nwr; ++q) {
          const V xs_i = xi - ranges[q].shift;
          // Walls are stored sorted by cell.
          for (std::uint32_t j = ranges[q].begin; j < ranges[q].end; ++j) {
            const V rij = xs_i - wx[j];
            const double r2 = norm2(rij);
            if (r2 >= support2) continue;
            const double r = std::sqrt(r2);
            const double F = K.grad_factor(r);
            const V vij = vi - wv[j];
            const double vr = dot(vij, rij);
            const double inv_r2e = 1.0 / (r2 + eta2);
            double s = pressure_term(wm[j], pi, wpr2[j]);
            if (vr < 0.0 && wall_av) s += av.from_mu(wm[j], h * vr * inv_r2e, ci, wc[j], rhoi, wrho[j]);
            a += (s * F) * rij;
            if (laminar) {
              const V& nw = walls_.normal[j];
              const double d_w = walls_.db_minus[j];
              const double beta = norm2(nw) > 0.0 ? no_slip_factor(d_w, dot(rij, nw) - d_w) : 1.0;
              a += (beta * laminar_viscosity_factor(four_nu, wm[j], rhoi, wrho[j], F)) * vij;
            }
            dr += continuity_term(wm[j], vr, F);
            mu = std::max(mu, std::abs(vr) * inv_r2e);
          }
        }
      } else {
        a += monaghan_kos_walls(xi, vi, ci, m[i] / rhoi, mu);
      }
      max_acc2 = std::max(max_acc2, store_rates(i, a, xs, dr, grad, vi));
      max_mu = std::max(max_mu, mu);
      max_c = std::max(max_c, ci);
    }
  }

  // Dynamic wall particles: continuity from their fluid neighbours (Crespo et al. 2007), optionally with
  // the density-diffusion term towards those neighbours (delta-SPH, Molteni & Colagrossi 2009, with
  // Fourtakas et al. 2019's hydrostatic part; physics.wall_density_diffusion). Without it the wall's
  // density integrates the fluid's fluctuations, and the floor rho >= rho0 (after_density_update)
  // rectifies them: under a turbulent roller the bed's pressure drifts to several times hydrostatic
  // (docs/validation.md, the obstacle case). The term is one-sided: the fluid's continuity is unchanged.
  if (dyn) {
    const std::size_t nw = walls_.size();
    const bool wall_diffuse = diffuse && p_.wall_diffusion;
    const double* __restrict wrho_k = walls_.rho.data();
    // The fluid neighbour kk (cell order): the packed record, or in mixed precision the particle's own
    // double fields (the walls' continuity stays double in both).
    const auto neighbour = [&](std::uint32_t kk) {
      struct {
        V x, v;
        double m, rho;
      } r;
      if (mixed) {
        const std::uint32_t j = order[kk];
        r = {fluid_.x[j], fluid_.v[j], fluid_.mass[j], fluid_.rho[j]};
      } else {
        r = {nb[kk].x, nb[kk].v, nb[kk].m, nb[kk].rho};
      }
      return r;
    };
#pragma omp parallel for schedule(dynamic, 64)
    for (std::size_t k = 0; k < nw; ++k) {
      const V xk = wx[k], vk = wv[k];
      const double rhok = wrho_k[k];
      double dr = 0.0;
      typename CellList<Dim>::Range ranges[CellList<Dim>::max_ranges];
      const int nr = cells_.neighbour_ranges(xk, ranges);
      for (int q = 0; q < nr; ++q) {
        const V xs_k = xk - ranges[q].shift;
        for (std::uint32_t kk = ranges[q].begin; kk < ranges[q].end; ++kk) {
          const auto pj = neighbour(kk);
          const V rkj = xs_k - pj.x;
          const double r2 = norm2(rkj);
          if (r2 >= support2) continue;
          const double F = K.grad_factor(std::sqrt(r2));
          dr += continuity_term(pj.m, dot(vk - pj.v, rkj), F);
          if (wall_diffuse) dr += diff(rhok, pj.rho, pj.m, g, rkj, F, r2, 1.0 / (r2 + eta2));
        }
      }
      if (wall_holds_density(xk)) dr = 0.0;
      walls_.drho[k] = dr;
    }
  }

  stats_ = SweepStats{std::sqrt(max_acc2), max_mu, max_c};
  const double dt_f = stats_.max_acc > 0.0 ? std::sqrt(h / stats_.max_acc) : 1e300;
  const double dt_cv = h / (stats_.max_c + h * stats_.max_mu);
  double dt = p_.cfl * std::min(dt_f, dt_cv);
  // Viscous diffusion limit (Morris, Fox & Zhu 1997): dt <= 0.125 h^2 / nu, tightened for the verlet
  // scheme (viscous_dt_factor, engine/simulation.cpp).
  if (p_.nu > 0.0) dt = std::min(dt, p_.viscous_dt_factor * 0.125 * h * h / p_.nu);
  if (p_.dt_max) dt = std::min(dt, *p_.dt_max);
  if (!(dt == dt)) dt = 0.0;  // NaN: reported as unstable by the caller
  dt_est_ = std::min(dt_est_, dt);
  ++sweeps_;
  const double t2 = omp_get_wtime();
  t_neigh_ += t1 - t0;
  t_sweep_ += t2 - t0;
}

template <int Dim, class Kernel>
double SphSystem<Dim, Kernel>::dt_estimate() const {
  return dt_est_;
}

template <int Dim, class Kernel>
void SphSystem<Dim, Kernel>::set_body_velocity(int body, const V& v) {
  if (body < 0) return;
  const auto b = static_cast<std::size_t>(body);
  if (body_v_.size() <= b) body_v_.resize(b + 1, V{});
  body_v_[b] = v;
  moving_ = false;
  for (const V& u : body_v_) moving_ = moving_ || norm2(u) > 0.0;
  for (std::size_t k = 0; k < walls_.size(); ++k)
    if (walls_.body[k] == body) walls_.v[k] = v;
}

template <int Dim, class Kernel>
void SphSystem<Dim, Kernel>::move_walls(double dt) {
  if (!moving_ || dt == 0.0) return;
  const double t0 = omp_get_wtime();
  for (std::size_t k = 0; k < walls_.size(); ++k) {
    const auto b = walls_.body[k];
    if (b >= 0 && static_cast<std::size_t>(b) < body_v_.size())
      walls_.x[k] += dt * body_v_[static_cast<std::size_t>(b)];
  }
  wall_cells_.build(walls_.x);
  walls_.permute(wall_cells_.order());
  wall_cells_.build(walls_.x);
  t_neigh_ += omp_get_wtime() - t0;
}

template <int Dim, class Kernel>
void SphSystem<Dim, Kernel>::sort_by_cell() {
  const double t0 = omp_get_wtime();
  cells_.build(fluid_.x);
  fluid_.permute(cells_.order());
  cells_.build(fluid_.x);
  t_neigh_ += omp_get_wtime() - t0;
}

template <int Dim, class Kernel>
std::size_t SphSystem<Dim, Kernel>::remove_outside(double& mass) {
  return remove_outside(mass, nullptr);
}

template <int Dim, class Kernel>
std::size_t SphSystem<Dim, Kernel>::remove_outside(double& mass, DomainLoss<Dim>& loss) {
  return remove_outside(mass, &loss);
}

template <int Dim, class Kernel>
std::size_t SphSystem<Dim, Kernel>::remove_outside(double& mass, DomainLoss<Dim>* loss) {
  const std::size_t n = fluid_.size();
  auto outside = [&](std::size_t i) {
    for (int d = 0; d < Dim; ++d) {
      const double xd = fluid_.x[i][d];  // NaN stays: check_state reports it
      if (!p_.periodic[static_cast<std::size_t>(d)] && (xd < p_.domain_lo[d] || xd > p_.domain_hi[d]))
        return true;
    }
    return false;
  };
  std::size_t removed = 0;  // counted first: most steps remove nothing, and then no flags are filled
#pragma omp parallel for schedule(static) reduction(+ : removed)
  for (std::size_t i = 0; i < n; ++i) removed += outside(i) ? 1 : 0;
  if (removed == 0) return 0;
  std::vector<char> keep(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) keep[i] = outside(i) ? 0 : 1;
  if (loss)
    record_domain_loss<Dim>(fluid_.x, fluid_.mass, keep, p_.domain_lo, p_.domain_hi, p_.periodic, *loss);
  mass += remove(keep);
  return removed;
}

template <int Dim, class Kernel>
std::size_t SphSystem<Dim, Kernel>::remove_density_out(double& mass, DomainLoss<Dim>& loss) {
  if (!p_.remove_density_out) return 0;
  const std::size_t n = fluid_.size();
  const double lo = (1.0 - max_density_deviation) * p_.eos.rho0, hi = (1.0 + max_density_deviation) * p_.eos.rho0;
  auto out = [&](std::size_t i) {
    const double r = fluid_.rho[i];  // NaN fails both tests and stays: check_state reports it
    return fluid_.zone[i] == kZoneFluid && (r < lo || r > hi);
  };
  std::size_t removed = 0;  // counted first, as in remove_outside
#pragma omp parallel for schedule(static) reduction(+ : removed)
  for (std::size_t i = 0; i < n; ++i) removed += out(i) ? 1 : 0;
  if (removed == 0) return 0;
  std::vector<char> keep(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) keep[i] = out(i) ? 0 : 1;
  for (std::size_t i = 0; i < n; ++i)  // serial, in index order: sums independent of the thread count
    if (!keep[i]) add_loss(loss, DomainLoss<Dim>::kDensity, fluid_.x[i], fluid_.mass[i]);
  mass += remove(keep);
  return removed;
}

template <int Dim, class Kernel>
double SphSystem<Dim, Kernel>::remove(const std::vector<char>& keep) {
  double mass = 0.0;
  for (std::size_t i = 0; i < keep.size(); ++i)
    if (!keep[i]) mass += fluid_.mass[i];
  // Each removed place takes the last kept particle (outlets and coupling interfaces remove a few
  // particles most steps; compacting every array in order moved the whole set each time, serially).
  // The fluid cell list is stale after it: its readers rebuild it (the sweep's pack, sample_fluid,
  // the engine's pressure_at cache, which the engine resets).
  fluid_.remove_unordered(keep);
  p_rho2_.resize(fluid_.size());
  return mass;
}

template <int Dim, class Kernel>
std::size_t SphSystem<Dim, Kernel>::append(std::size_t n) {
  const std::size_t first = fluid_.size();
  fluid_.resize(first + n);
  p_rho2_.resize(fluid_.size());
  return first;
}

template <int Dim, class Kernel>
std::size_t SphSystem<Dim, Kernel>::filter_density(DensityFilterKind kind) {
  if (kind == DensityFilterKind::none) return 0;
  cells_.build(fluid_.x);
  const DensityFilterStats st = kind == DensityFilterKind::shepard ? shepard_filter(fluid_, cells_, kernel_)
                                                                   : mls_filter(fluid_, cells_, kernel_);
  update_eos();
  return st.singular;
}

template <int Dim, class Kernel>
VolumeCorrectionStats SphSystem<Dim, Kernel>::correct_volume() {
  cells_.build(fluid_.x);
  const bool dyn = p_.walls == WallKind::dynamic;  // dynamic wall particles fill the support by the walls
  const VolumeCorrectionStats st = froude::correct_volume(fluid_, cells_, dyn ? &walls_ : nullptr,
                                                          dyn ? &wall_cells_ : nullptr, kernel_, p_.volume);
  update_eos();
  return st;
}

template <int Dim, class Kernel>
void SphSystem<Dim, Kernel>::wrap_periodic() {
  for (int d = 0; d < Dim; ++d) {
    if (!p_.periodic[static_cast<std::size_t>(d)]) continue;
    const double lo = p_.domain_lo[d], L = p_.domain_hi[d] - p_.domain_lo[d];
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < fluid_.size(); ++i) {
      double& xd = fluid_.x[i][d];
      if (xd < lo || xd >= lo + L) xd -= L * std::floor((xd - lo) / L);
    }
  }
}

template <int Dim, class Kernel>
double SphSystem<Dim, Kernel>::pressure_at(const V& x) const {
  double num = 0.0, den = 0.0;
  cells_.for_each_candidate(x, [&](std::uint32_t j, const V& shift) {
    const double r2 = norm2(x - (fluid_.x[j] + shift));
    if (r2 >= support2_) return;
    const double w = kernel_.w(std::sqrt(r2)) * fluid_.mass[j] / fluid_.rho[j];
    num += fluid_.p[j] * w;
    den += w;
  });
  return den > 0.0 ? num / den : 0.0;
}

template class SphSystem<2, WendlandC2<2>>;
template class SphSystem<2, CubicSpline<2>>;

}  // namespace froude
