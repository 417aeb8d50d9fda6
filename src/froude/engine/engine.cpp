#include "froude/engine/engine.hpp"

#include <algorithm>
#include <cmath>

#include "froude/core/error.hpp"
#include "froude/engine/integrators/integrators.hpp"
#include "froude/engine/kernels/cubic_spline.hpp"
#include "froude/engine/kernels/wendland_c2.hpp"
#include "froude/engine/particles/select_indices.hpp"

namespace froude {

namespace {

template <int Dim, class Kernel>
class Engine final : public EngineBase<Dim> {
 public:
  Engine(const SphParams<Dim>& params, const EngineOptions& opt, FluidSet<Dim> fluid, WallSet<Dim> walls)
      : sys_(params, std::move(fluid), std::move(walls)),
        integ_(opt.integrator, opt.beeman_position, opt.beeman_start, opt.verlet_euler_every),
        sort_every_(opt.sort_every),
        filter_(opt.density_filter),
        filter_every_(opt.filter_every),
        volume_every_(opt.volume_correction_every) {
    std::int64_t next = 0;
    for (auto id : sys_.fluid().id) next = std::max(next, id + 1);
    next_id_ = next;
    classify_zones();
    sys_.update_eos();
  }

  void step(double dt) override {
    if (steps_ > 0 && steps_ % sort_every_ == 0) sys_.sort_by_cell();
    sys_.reset_dt_estimate();
    integ_.step(sys_, dt);
    ++steps_;
    sys_.move_walls(dt);  // moving gates: positions at t + dt (the step's sweeps saw them at t, with their velocity)
    sys_.wrap_periodic();
    open_boundaries(dt);
    removed_last_ = sys_.remove_outside(mass_lost_, loss_);
    removed_last_ += sys_.remove_density_out(mass_lost_, loss_);
    removed_ += removed_last_;
    // Density filter between steps, every N steps (seed-methods 1.2 item 8); it leaves the rate history alone.
    if (filter_ != DensityFilterKind::none && steps_ % filter_every_ == 0) {
      filter_singular_ += sys_.filter_density(filter_);
      integ_.restart_leapfrog();  // verlet: rho^{n-1} is not the filtered density's predecessor
    }
    // Volume correction, likewise between steps (filters/volume_correction.hpp).
    if (sys_.params().volume_correction && steps_ % volume_every_ == 0) {
      const bool shift = integ_.keeps_density_history();  // verlet: rho^{n-1} takes the change too
      if (shift) rho_before_ = sys_.fluid().rho;
      const VolumeCorrectionStats st = sys_.correct_volume();
      if (shift) integ_.shift_leapfrog_density(sys_, rho_before_);
      ++volume_.applications;
      volume_.corrected += static_cast<double>(st.corrected);
      volume_.gap_sum += st.mean_gap * static_cast<double>(st.corrected);
    }
    sys_.update_eos();
    cells_step_ = -1;  // removals leave the fluid cell list stale
  }
  void initial_sweep() override {
    sys_.reset_dt_estimate();
    sys_.sweep();
  }
  bool wants_priming_step() const override { return integ_.wants_priming_step(); }
  double dt_estimate() const override { return sys_.dt_estimate(); }
  const FluidSet<Dim>& fluid() const override { return sys_.fluid(); }
  const WallSet<Dim>& walls() const override { return sys_.walls(); }
  const SphParams<Dim>& params() const override { return sys_.params(); }
  const SweepStats& last_stats() const override { return sys_.last_stats(); }
  double pressure_at(const Vec<Dim>& x) override {
    if (cells_step_ != steps_) {
      sys_.rebuild_cells();
      cells_step_ = steps_;
    }
    return sys_.pressure_at(x);
  }
  std::vector<Vec<Dim>> wall_viscous_forces() override {
    cells_step_ = -1;  // the fluid cell list is rebuilt
    return sys_.wall_viscous_forces();
  }
  std::vector<Vec<Dim>> wall_av_forces() override {
    cells_step_ = -1;
    return sys_.wall_av_forces();
  }
  std::vector<Vec<Dim>> wall_forces() override {
    cells_step_ = -1;
    return sys_.wall_forces();
  }
  std::vector<double> plane_stress_x(double x0, double spacing, std::size_t n_planes) override {
    cells_step_ = -1;
    return sys_.plane_stress_x(x0, spacing, n_planes);
  }
  typename EngineBase<Dim>::VolumeTotals volume_totals() const override { return volume_; }
  double mass_in() const override { return mass_in_; }
  double mass_out() const override { return mass_out_; }
  double mass_lost() const override { return mass_lost_; }
  const DomainLoss<Dim>& domain_loss() const override { return loss_; }
  double outlet_velocity() const override { return sys_.params().open.out_velocity; }
  void set_outlet_velocity(double u) override {
    sys_.set_outlet_velocity(u);
    set_buffer_velocity(kZoneOutlet, u);
  }
  double inlet_velocity() const override { return sys_.params().open.in_velocity; }
  void set_inlet_velocity(double u) override {
    sys_.set_inlet_velocity(u);
    set_buffer_velocity(kZoneInlet, u);
  }
  void set_body_velocity(int body, const Vec<Dim>& v) override { sys_.set_body_velocity(body, v); }
  std::int64_t sweeps() const override { return sys_.sweeps(); }
  double neighbour_seconds() const override { return sys_.neighbour_seconds(); }
  double sweep_seconds() const override { return sys_.sweep_seconds(); }
  std::size_t removed_total() const override { return removed_; }
  std::size_t removed_last_step() const override { return removed_last_; }
  void sample_fluid(const std::vector<Vec<Dim>>& xs, std::vector<typename EngineBase<Dim>::FieldSample>& out) override {
    out.resize(xs.size());
    if (xs.empty()) return;
    const auto& f = sys_.fluid();
    const auto& K = sys_.kernel();
    const double support2 = K.support() * K.support();
    // The points lie along a coupling interface, a small part of the domain: their neighbours come
    // from a cell list of the fluid within a support of the points' bounding box, not from a rebuild
    // of the whole domain's list (a serial pass over every particle, twice a step). Periodic axes
    // keep the whole list (its images).
    bool periodic = false;
    for (int d = 0; d < Dim; ++d) periodic = periodic || sys_.params().periodic[static_cast<std::size_t>(d)];
    const CellList<Dim>* cells = &sys_.fluid_cells();
    if (periodic) {
      sys_.rebuild_cells();
      cells_step_ = steps_;
    } else {
      cells = &cells_near(xs);
    }
    const std::uint32_t* map = periodic ? nullptr : band_.data();
#pragma omp parallel for schedule(dynamic, 16)
    for (std::size_t q = 0; q < xs.size(); ++q) {
      const Vec<Dim> x = xs[q];
      // Linear moving-least-squares fit (e.g. Liu & Liu 2003, ch. 2): basis [1, (x_j - x)], weights
      // W_ij V_j; the value at x is the fit's constant term. Shepard average: the first row alone.
      constexpr int n = Dim + 1;
      double M[n][n] = {}, bv[Dim][n] = {}, bp[n] = {};
      const double dx = sys_.params().dx;
      double top = -1e300;
      cells->for_each_candidate(x, [&](std::uint32_t jj, const Vec<Dim>& shift) {
        const std::uint32_t j = map ? map[jj] : jj;
        if (is_coupling_buffer(f.zone[j])) return;
        const Vec<Dim> r = f.x[j] + shift - x;
        const double r2 = norm2(r);
        if (r2 >= support2) return;
        if (std::abs(r[0]) <= dx) top = std::max(top, f.x[j][Dim - 1] + shift[Dim - 1] + 0.5 * dx);
        const double w = K.w(std::sqrt(r2)) * f.mass[j] / f.rho[j];
        double basis[n];
        basis[0] = 1.0;
        for (int d = 0; d < Dim; ++d) basis[d + 1] = r[d];
        for (int a = 0; a < n; ++a) {
          for (int b = 0; b < n; ++b) M[a][b] += w * basis[a] * basis[b];
          bp[a] += w * basis[a] * f.p[j];
          for (int d = 0; d < Dim; ++d) bv[d][a] += w * basis[a] * f.v[j][d];
        }
      });
      auto& s = out[q];
      s = {};
      s.shepard = M[0][0];
      s.top = top;
      if (!(M[0][0] > 0.0)) continue;
      // Solve M c = b for the constant term (2D: 3x3 by Cramer's rule; scaled by h so the test of
      // the determinant is dimensionless).
      bool fitted = false;
      if constexpr (Dim == 2) {
        const double hh = sys_.params().h;
        double A[3][3];
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) A[a][b] = M[a][b] / ((a ? hh : 1.0) * (b ? hh : 1.0));
        const double det = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
                           A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
                           A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
        // A well-filled support has det ~ 0.1 (M[0][0] ~ 1, second moments ~ 0.3 h^2); a one-sided
        // or sparse one far less.
        if (std::abs(det) > 1e-3) {
          // First row of A^-1: cofactors of the first column over det.
          const double c0 = (A[1][1] * A[2][2] - A[1][2] * A[2][1]) / det;
          const double c1 = -(A[0][1] * A[2][2] - A[0][2] * A[2][1]) / det;
          const double c2 = (A[0][1] * A[1][2] - A[0][2] * A[1][1]) / det;
          auto value = [&](const double* b) { return c0 * b[0] + c1 * b[1] / hh + c2 * b[2] / hh; };
          s.p = value(bp);
          for (int d = 0; d < Dim; ++d) s.v[d] = value(bv[d]);
          fitted = true;
        }
      }
      if (!fitted) {
        s.p = bp[0] / M[0][0];
        for (int d = 0; d < Dim; ++d) s.v[d] = bv[d][0] / M[0][0];
      }
    }
  }
  // sample_fluid's neighbour search: a cell list of the fluid within a support of the points, one box
  // a cluster of points (a window's two interfaces are two boxes); band_ maps its entries to the fluid.
  const CellList<Dim>& cells_near(const std::vector<Vec<Dim>>& xs) {
    const auto& f = sys_.fluid();
    const double support = sys_.kernel().support();
    // One box a cluster of points (a window's two interfaces are two boxes), each a support wider.
    const double reach = 1.001 * support;
    std::vector<std::pair<Vec<Dim>, Vec<Dim>>> boxes;
    for (const auto& x : xs) {
      bool placed = false;
      for (auto& [blo, bhi] : boxes) {
        bool near = true;
        for (int d = 0; d < Dim; ++d) near = near && x[d] >= blo[d] - 2.0 * reach && x[d] <= bhi[d] + 2.0 * reach;
        if (!near) continue;
        for (int d = 0; d < Dim; ++d) blo[d] = std::min(blo[d], x[d] - reach), bhi[d] = std::max(bhi[d], x[d] + reach);
        placed = true;
        break;
      }
      if (!placed) {
        Vec<Dim> blo = x, bhi = x;
        for (int d = 0; d < Dim; ++d) blo[d] -= reach, bhi[d] += reach;
        boxes.emplace_back(blo, bhi);
      }
    }
    Vec<Dim> lo = boxes[0].first, hi = boxes[0].second;
    for (const auto& [blo, bhi] : boxes)
      for (int d = 0; d < Dim; ++d) lo[d] = std::min(lo[d], blo[d]), hi[d] = std::max(hi[d], bhi[d]);
    const double x_lo = lo[0], x_hi = hi[0];
    const Vec<Dim>* __restrict fx = f.x.data();
    auto in_a_box = [&](std::size_t i) {
      if (!(fx[i][0] >= x_lo && fx[i][0] <= x_hi)) return false;  // most of the domain: one test
      bool in = false;
      for (const auto& [blo, bhi] : boxes) {
        bool inside = true;
        for (int d = 0; d < Dim; ++d) inside = inside && fx[i][d] >= blo[d] && fx[i][d] <= bhi[d];
        in = in || inside;
      }
      return in;
    };
    band_.clear();
    band_x_.clear();
    for (const std::size_t i : select_indices(f.size(), in_a_box)) {  // both threads, in index order
      band_.push_back(static_cast<std::uint32_t>(i));
      band_x_.push_back(fx[i]);
    }
    band_cells_.configure(lo, hi, support);
    band_cells_.build(band_x_);
    return band_cells_;
  }
  FluidSet<Dim>& coupling_fluid() override { return sys_.fluid(); }
  std::size_t coupling_append(std::size_t n) override {
    const std::size_t first = sys_.append(n);
    auto& F = sys_.fluid();
    for (std::size_t i = first; i < F.size(); ++i) F.id[i] = next_id_++;
    cells_step_ = -1;
    return first;
  }
  void coupling_remove(const std::vector<char>& keep) override {
    sys_.remove(keep);
    cells_step_ = -1;
  }
  void coupling_done(const std::vector<std::size_t>& changed) override {
    sys_.update_eos_at(changed);
    cells_step_ = -1;
  }
  void save_state(io::BinaryWriter& out) override { checkpoint_state(out); }
  void load_state(io::BinaryReader& in) override {
    const std::size_t n_walls = sys_.walls().size();  // wall particles are never added or removed
    checkpoint_state(in);
    if (sys_.walls().size() != n_walls)
      throw Error("checkpoint: " + std::to_string(sys_.walls().size()) + " wall particles, the case has " +
                  std::to_string(n_walls));
    sys_.restored();
    cells_step_ = -1;  // the cell-list cache of pressure_at
  }

 private:
  template <class Ar>
  void checkpoint_state(Ar& ar) {
    sys_.checkpoint_state(ar);
    integ_.checkpoint_state(ar);
    ar(filter_singular_, volume_, steps_, removed_, removed_last_, next_id_, phase_, mass_in_, mass_out_, mass_lost_,
       loss_);
  }
  // The particles of a kinematic buffer (inlet or outlet zone) move at u along x from now on.
  void set_buffer_velocity(std::int8_t zone, double u) {
    auto& f = sys_.fluid();
    for (std::size_t i = 0; i < f.size(); ++i)
      if (f.zone[i] == zone) f.v[i][0] = f.v_n[i][0] = f.vmove[i][0] = u;  // v_n: verlet's v^{n-1}
  }
  // Zone of every particle from its position: the inlet buffer [in_x_lo, in_x_hi) and the outlet buffer
  // [out_x_start, ...). Used once at the start; afterwards particles only move inlet -> fluid -> outlet.
  void classify_zones() {
    auto& f = sys_.fluid();
    const OpenBoundaryParams& ob = sys_.params().open;
    for (std::size_t i = 0; i < f.size(); ++i) {
      f.zone[i] = kZoneFluid;
      if (ob.inlet && f.x[i][0] < ob.in_x_hi) {
        f.zone[i] = kZoneInlet;
        f.v[i] = V{};
        f.v[i][0] = ob.in_velocity;
        f.vmove[i] = f.v_n[i] = f.v[i];
      } else if (ob.outlet && f.x[i][0] >= ob.out_x_start) {
        enter_outlet(i);
      }
    }
  }
  void enter_outlet(std::size_t i) {
    auto& f = sys_.fluid();
    f.zone[i] = kZoneOutlet;
    f.v[i] = V{};
    f.v[i][0] = sys_.params().open.out_velocity;
    f.vmove[i] = f.v_n[i] = f.v[i];  // v_n: verlet's v^{n-1} (kinematic from now on)
  }
  // After each step: release inlet particles that crossed x_hi, capture fluid entering the outlet
  // buffer, remove what passed the outlet's end (mass out), and insert a new inlet column whenever
  // the buffer has advanced one dx (mass in). The buffer moves rigidly at V1, so new columns keep the
  // lattice spacing exactly (the phase s is the distance moved since the last insertion).
  void open_boundaries(double dt) {
    const OpenBoundaryParams& ob = sys_.params().open;
    if (!ob.inlet && !ob.outlet) return;
    auto& f = sys_.fluid();
    const std::size_t n = f.size();
    if (ob.outlet) {
      std::vector<char> keep(n, 1);
      bool any = false;
      for (std::size_t i = 0; i < n; ++i) {
        if (f.zone[i] == kZoneFluid && f.x[i][0] >= ob.out_x_start) enter_outlet(i);
        if (f.x[i][0] > ob.out_x_end) {
          keep[i] = 0;
          any = true;
        }
      }
      if (any) mass_out_ += sys_.remove(keep);
    }
    if (ob.inlet) {
      for (std::size_t i = 0; i < f.size(); ++i)
        if (f.zone[i] == kZoneInlet && f.x[i][0] >= ob.in_x_hi) f.zone[i] = kZoneFluid;
      const double dx = sys_.params().dx;
      const TaitEos& eos = sys_.params().eos;
      const double g = std::abs(sys_.params().gravity[Dim - 1]);
      const int rows = static_cast<int>(std::lround(ob.in_depth / dx));
      phase_ += ob.in_velocity * dt;
      while (phase_ >= dx) {
        phase_ -= dx;
        const std::size_t first = sys_.append(static_cast<std::size_t>(rows));
        auto& F = sys_.fluid();
        for (int k = 0; k < rows; ++k) {
          const std::size_t i = first + static_cast<std::size_t>(k);
          V x{}, v{};
          x[0] = ob.in_x_lo + 0.5 * dx + phase_;
          x[Dim - 1] = ob.in_z_bed + (k + 0.5) * dx;
          v[0] = ob.in_velocity;
          // Hydrostatic density below the inflow's free surface (seed-methods 7.3), mass rho dx^2.
          const double rho = eos.density(eos.rho0 * g * (ob.in_depth - (k + 0.5) * dx));
          F.x[i] = F.x_n[i] = x;
          F.v[i] = F.v_n[i] = F.vmove[i] = F.vmove_n[i] = v;
          F.acc[i] = F.acc_n[i] = F.acc_prev[i] = V{};
          F.rho[i] = F.rho_n[i] = rho;
          F.drho[i] = F.drho_n[i] = F.drho_prev[i] = 0.0;
          F.mass[i] = rho * std::pow(dx, Dim);
          F.tau[i] = {};
          F.nu_t[i] = 0.0;
          F.id[i] = next_id_++;
          F.zone[i] = kZoneInlet;
          mass_in_ += F.mass[i];
        }
      }
    }
  }

  using V = Vec<Dim>;
  SphSystem<Dim, Kernel> sys_;
  TimeIntegrator integ_;
  int sort_every_;
  DensityFilterKind filter_;
  int filter_every_;
  std::size_t filter_singular_ = 0;
  int volume_every_;
  typename EngineBase<Dim>::VolumeTotals volume_;
  std::int64_t steps_ = 0, cells_step_ = -1;
  std::vector<std::uint32_t> band_;  // sample_fluid's fluid near its points, their positions, their cells
  std::vector<Vec<Dim>> band_x_;
  CellList<Dim> band_cells_;
  std::size_t removed_ = 0, removed_last_ = 0;
  std::vector<double> rho_before_;  // the fluid's density before a volume correction (scratch)
  std::int64_t next_id_ = 0;
  double phase_ = 0.0, mass_in_ = 0.0, mass_out_ = 0.0, mass_lost_ = 0.0;
  DomainLoss<Dim> loss_;  // mass_lost_ by side
};

}  // namespace

std::unique_ptr<EngineBase<2>> make_engine(KernelKind kernel, const SphParams<2>& params, const EngineOptions& opt,
                                           FluidSet<2> fluid, WallSet<2> walls) {
  switch (kernel) {
    case KernelKind::wendland_c2:
      return std::make_unique<Engine<2, WendlandC2<2>>>(params, opt, std::move(fluid), std::move(walls));
    case KernelKind::cubic_spline:
      return std::make_unique<Engine<2, CubicSpline<2>>>(params, opt, std::move(fluid), std::move(walls));
  }
  return nullptr;
}

}  // namespace froude
