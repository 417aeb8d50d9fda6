#include "froude/engine/refinement/coupled_engine.hpp"
#include "froude/engine/refinement/coupling_domain.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

#include "froude/core/error.hpp"
#include "froude/engine/particles/select_indices.hpp"

namespace froude {

double coupling_buffer_depth(double dx, double support) { return std::ceil(support / dx - 1e-9) * dx; }

namespace {

using V = Vec<2>;
using refinement::Domain;
using refinement::Interface;
using refinement::Row;
using refinement::extend_columns;
using refinement::make_rows;

class CoupledEngine final : public EngineBase<2> {
 public:
  CoupledEngine(std::unique_ptr<EngineBase<2>> fine, std::unique_ptr<EngineBase<2>> coarse, const CouplingLayout& L)
      : lay_(L) {
    d_[0].engine = std::move(fine);
    d_[1].engine = std::move(coarse);
    d_[0].fine = true;
    d_[0].dx = L.dx_fine;
    d_[1].dx = L.dx_coarse;
    for (auto& d : d_) {
      d.x_min = L.x_min;
      d.x_max = L.x_max;
      const double Lb = d.fine ? L.buffer_fine : L.buffer_coarse;
      if (std::isfinite(L.x_min)) d.faces.push_back({L.x_min, d.fine ? 1 : -1, Lb});
      if (std::isfinite(L.x_max)) d.faces.push_back({L.x_max, d.fine ? -1 : 1, Lb});
    }
    if (d_[0].faces.empty()) throw Error("variable resolution: the window has no interface inside the domain");
    // At the start every particle outside its domain's interior is a buffer particle.
    for (auto& d : d_) {
      auto& f = d.engine->coupling_fluid();
      for (std::size_t i = 0; i < f.size(); ++i)
        if (f.zone[i] == kZoneFluid && !d.interior(f.x[i][0])) f.zone[i] = kZoneCoupled;
      make_rows(d, L.z_top);
    }
    for (auto& d : d_) extend_columns(d, L.z_top, L.eos.rho0);
    for (int k = 0; k < 2; ++k) fill_buffers(d_[k], *d_[1 - k].engine);
    // The merged view's wall ids: dense, fine walls first (walls are never added or removed, and
    // moving bodies move vertically only, so which side of an interface a wall lies on is fixed).
    std::int64_t next = 0;
    for (int k = 0; k < 2; ++k) {
      const auto& w = d_[k].engine->walls();
      std::int64_t top = 0;
      for (auto id : w.id) top = std::max(top, id + 1);
      wall_view_id_[k].assign(static_cast<std::size_t>(top), -1);
      std::vector<std::size_t> order(w.size());
      std::iota(order.begin(), order.end(), std::size_t{0});
      std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return w.id[a] < w.id[b]; });
      for (std::size_t j : order)
        if (d_[k].interior(w.x[j][0])) wall_view_id_[k][static_cast<std::size_t>(w.id[j])] = next++;
    }
  }

  void step(double dt) override {
    for (auto& d : d_) d.engine->step(dt);
    ++steps_;
    exchange();
  }
  void initial_sweep() override {
    for (auto& d : d_) d.engine->initial_sweep();
  }
  bool wants_priming_step() const override { return d_[0].engine->wants_priming_step(); }
  double dt_estimate() const override {
    return std::min(d_[0].engine->dt_estimate(), d_[1].engine->dt_estimate());
  }
  const FluidSet<2>& fluid() const override {
    if (view_step_ != steps_) build_view();
    return view_fluid_;
  }
  std::size_t fluid_count() const override {
    if (view_step_ == steps_) return view_fluid_.size();
    std::size_t n = 0;
    for (const auto& d : d_)
      for (const auto z : d.engine->fluid().zone) n += is_coupling_buffer(z) ? 0u : 1u;
    return n;
  }
  const WallSet<2>& walls() const override {
    if (walls_step_ != steps_) build_walls_view();
    return view_walls_;
  }
  // Each step's check without the merged views (copies): each domain's particles are checked where they
  // stand, and the views are built only to name a culprit, so the diagnosis is the same.
  std::optional<std::string> find_unstable(double rho0, const std::vector<std::string>& bodies, double lo, double hi,
                                           BufferWalls* bw) const override {
    const double unfelt = bw ? bw->deviation : std::numeric_limits<double>::infinity();
    for (const auto& d : d_)
      if (!fluid_is_sound(d.engine->fluid(), rho0) ||
          !walls_are_sound(d.engine->walls(), rho0, lo, hi, unfelt, [&d](double x) { return d.interior(x); }))
        return EngineBase<2>::find_unstable(rho0, bodies, lo, hi, bw);
    return std::nullopt;
  }
  const SphParams<2>& params() const override { return d_[0].engine->params(); }
  const SweepStats& last_stats() const override {
    const SweepStats& a = d_[0].engine->last_stats();
    const SweepStats& b = d_[1].engine->last_stats();
    stats_ = {std::max(a.max_acc, b.max_acc), std::max(a.max_mu, b.max_mu), std::max(a.max_c, b.max_c)};
    return stats_;
  }
  double pressure_at(const V& x) override { return owner(x[0]).engine->pressure_at(x); }
  std::vector<V> wall_viscous_forces() override {
    return merged_walls([](EngineBase<2>& e) { return e.wall_viscous_forces(); });
  }
  std::vector<V> wall_av_forces() override {
    return merged_walls([](EngineBase<2>& e) { return e.wall_av_forces(); });
  }
  std::vector<V> wall_forces() override {
    return merged_walls([](EngineBase<2>& e) { return e.wall_forces(); });
  }
  std::vector<double> plane_stress_x(double x0, double spacing, std::size_t n) override {
    const auto a = d_[0].engine->plane_stress_x(x0, spacing, n);
    const auto b = d_[1].engine->plane_stress_x(x0, spacing, n);
    std::vector<double> out(n);
    for (std::size_t p = 0; p < n; ++p) out[p] = d_[0].interior(x0 + static_cast<double>(p) * spacing) ? a[p] : b[p];
    return out;
  }
  double mass_in() const override { return d_[0].engine->mass_in() + d_[1].engine->mass_in(); }
  double mass_out() const override { return d_[0].engine->mass_out() + d_[1].engine->mass_out(); }
  double mass_lost() const override { return d_[0].engine->mass_lost() + d_[1].engine->mass_lost(); }
  double mass_interface() const override { return mass_enter_ - mass_exit_; }
  const DomainLoss<2>& domain_loss() const override {
    const auto& a = d_[0].engine->domain_loss();
    const auto& b = d_[1].engine->domain_loss();
    loss_ = a.total_count() ? a : b;
    if (a.total_count() && b.total_count()) {
      for (std::size_t s = 0; s < loss_.mass.size(); ++s) {
        loss_.mass[s] = a.mass[s] + b.mass[s];
        loss_.count[s] = a.count[s] + b.count[s];
      }
      for (int k = 0; k < 2; ++k) {
        loss_.lo[k] = std::min(a.lo[k], b.lo[k]);
        loss_.hi[k] = std::max(a.hi[k], b.hi[k]);
      }
    }
    return loss_;
  }
  // The inlet and the outlet belong to the domain that holds them (numerics.refinement's check).
  double outlet_velocity() const override { return open_owner(false).outlet_velocity(); }
  void set_outlet_velocity(double u) override {
    for (auto& d : d_)
      if (d.engine->params().open.outlet) d.engine->set_outlet_velocity(u);
  }
  double inlet_velocity() const override { return open_owner(true).inlet_velocity(); }
  void set_inlet_velocity(double u) override {
    for (auto& d : d_)
      if (d.engine->params().open.inlet) d.engine->set_inlet_velocity(u);
  }
  void set_body_velocity(int body, const V& v) override {
    for (auto& d : d_) d.engine->set_body_velocity(body, v);
  }
  std::int64_t sweeps() const override { return d_[0].engine->sweeps(); }
  double neighbour_seconds() const override {
    return d_[0].engine->neighbour_seconds() + d_[1].engine->neighbour_seconds();
  }
  double sweep_seconds() const override { return d_[0].engine->sweep_seconds() + d_[1].engine->sweep_seconds(); }
  std::size_t removed_total() const override { return d_[0].engine->removed_total() + d_[1].engine->removed_total(); }
  std::size_t removed_last_step() const override {
    return d_[0].engine->removed_last_step() + d_[1].engine->removed_last_step();
  }
  VolumeTotals volume_totals() const override {
    VolumeTotals a = d_[0].engine->volume_totals();
    const VolumeTotals b = d_[1].engine->volume_totals();
    a.applications += b.applications;
    a.corrected += b.corrected;
    a.gap_sum += b.gap_sum;
    return a;
  }
  void sample_fluid(const std::vector<V>&, std::vector<FieldSample>&) override {
    throw Error("variable resolution: a coupled engine is not a domain of another coupling");
  }
  FluidSet<2>& coupling_fluid() override { throw Error("variable resolution: nested coupling"); }
  std::size_t coupling_append(std::size_t) override { throw Error("variable resolution: nested coupling"); }
  void coupling_remove(const std::vector<char>&) override { throw Error("variable resolution: nested coupling"); }
  void coupling_done(const std::vector<std::size_t>&) override {}
  void save_state(io::BinaryWriter& out) override {
    for (auto& d : d_) d.engine->save_state(out);
    checkpoint_state(out);
  }
  void load_state(io::BinaryReader& in) override {
    for (auto& d : d_) d.engine->load_state(in);
    checkpoint_state(in);
    view_step_ = walls_step_ = -1;
  }

 private:
  // The coupling's own state, listed once for both directions (io/binary_archive.hpp).
  template <class Ar>
  void checkpoint_state(Ar& ar) {
    ar(mass_enter_, mass_exit_, steps_);
    for (auto& d : d_)
      for (auto& rows : d.rows)
        for (auto& r : rows) ar(r.store);
  }
  // Density of a buffer particle from the other domain's pressure (the EoS's floor in tension: -B/2).
  double buffer_density(double p) const { return lay_.eos.density(std::max(p, -0.5 * lay_.eos.B)); }
  Domain& owner(double x) { return d_[0].interior(x) ? d_[0] : d_[1]; }
  const EngineBase<2>& open_owner(bool inlet) const {
    for (const auto& d : d_)
      if (inlet ? d.engine->params().open.inlet : d.engine->params().open.outlet) return *d.engine;
    return *d_[0].engine;
  }

  // After both domains stepped: fluid that crossed an interface outwards leaves the fluid and its
  // mass goes to the other domain's rows at that height; buffer particles that crossed inwards enter
  // where their row holds their mass; each row's buffer is refilled where it thins; the buffers take
  // the other domain's state.
  void exchange() {
    for (int k = 0; k < 2; ++k) sample_rows(d_[k], *d_[1 - k].engine);
    for (int k = 0; k < 2; ++k) collect(d_[k], d_[1 - k]);
    for (auto& d : d_) refill_rows(d);
    for (int k = 0; k < 2; ++k) fill_buffers(d_[k], *d_[1 - k].engine);
  }

  void sample_rows(Domain& d, EngineBase<2>& other) {
    std::vector<V> at;
    for (const auto& rows : d.rows)
      for (const auto& r : rows) at.push_back(r.at);
    std::vector<FieldSample> s;
    other.sample_fluid(at, s);
    std::size_t k = 0;
    for (auto& rows : d.rows)
      for (auto& r : rows) r.sample = s[k++];
  }
  Row* row_of(Domain& d, std::size_t q, double z) {
    auto& rows = d.rows[q];
    if (rows.empty()) return nullptr;
    const double k = std::round((z - rows.front().at[1]) / d.dx);
    const std::size_t r = static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(rows.size() - 1)));
    return &rows[r];
  }

  bool wet(const FieldSample& s, double z) const { return s.shepard >= lay_.min_shepard && s.top > z; }

  // Zone changes of d: fluid past an interface leaves the fluid and its mass, spread over the height
  // of its cell, goes to the other domain's rows of that interface (faces are listed in the same
  // order in both domains). Where its row's buffer is wet and flows outwards it stays where it is, a
  // buffer particle (as fluid that enters an outlet's buffer does: Tafuni et al. 2018), so the buffer
  // continues the fluid's own arrangement and no particle is put in front of the fluid; elsewhere it
  // is removed. A buffer particle inside enters as fluid where its row's store covers its mass and
  // no fluid particle stands within kClearance spacings of it, else it is removed (its row keeps the
  // mass for the next one); past the buffer's far end it is removed, and so is one crowded within
  // kClearance of another buffer particle (refinement::crowded_buffer). (Entering onto the fluid, 71
  // pairs closer than half a spacing gathered within 0.3 m of the seed's interface by 6 s; 10 with it.)
  static constexpr double kFlowingInflow = 1e-3;  // of c0: an inflow faster than this is flowing
  void collect(Domain& d, Domain& to) {
    auto& f = d.engine->coupling_fluid();
    const std::size_t n = f.size();
    std::vector<std::size_t> drop = refinement::crowded_buffer(d, f.x, f.zone, kClearance * d.dx);
    // The fluid within a spacing inside each interface (the room an entering particle needs) and the
    // buffer particles inside, gathered in one pass and entered after it.
    std::vector<refinement::RowNeighbours> inside;
    for (std::size_t q = 0; q < d.faces.size(); ++q) inside.push_back(d.row_bins(q));
    std::vector<std::pair<std::size_t, std::size_t>> entering;  // (particle, face)
    auto may_change = [&](std::size_t i) {  // the buffer, and the fluid a spacing inside (a parallel pass)
      const double x = f.x[i][0];
      return is_coupling_buffer(f.zone[i]) || (f.zone[i] == kZoneFluid && d.nearest(x).outside(x) >= -d.dx);
    };
    for (const std::size_t i : select_indices(n, may_change)) {
      const double x = f.x[i][0];
      const Interface& face = d.nearest(x);
      const std::size_t q = static_cast<std::size_t>(&face - d.faces.data());
      const double out = face.outside(x);
      if (f.zone[i] == kZoneFluid && out >= 0.0) {
        mass_exit_ += f.mass[i];
        to.hand_over(q, f.x[i][1], d.dx, f.mass[i]);
        const Row* r = row_of(d, q, f.x[i][1]);
        if (r && out < face.L && wet(r->sample, f.x[i][1]) && face.side * r->sample.v[0] < 0.0) {
          f.zone[i] = kZoneCoupled;  // its state the other domain's from fill_buffers on
          f.x_n[i] = f.x[i];
          f.acc_prev[i] = V{};
          f.drho_prev[i] = 0.0;
        } else {
          drop.push_back(i);
        }
      } else if (f.zone[i] == kZoneFluid && out >= -d.dx) {
        inside[q].add(f.x[i]);
      } else if (is_coupling_buffer(f.zone[i]) && out < 0.0) {
        entering.emplace_back(i, q);
      } else if (is_coupling_buffer(f.zone[i]) && out >= face.L) {
        drop.push_back(i);
      }
    }
    for (const auto& [i, q] : entering) {
      const Interface& face = d.faces[q];
      Row* r = row_of(d, q, f.x[i][1]);
      // A flowing inflow may run a debt of one particle (the other side's mass follows within a step
      // or two); water at rest may not (a particle that only jittered across would create mass).
      const bool flowing = r && face.side * r->sample.v[0] > kFlowingInflow * lay_.eos.c0;
      if (r && f.mass[i] > 0.0 && (r->store >= f.mass[i] || (flowing && r->store > -f.mass[i])) &&
          inside[q].clear_of_all(f.x[i], kClearance * d.dx)) {
        r->store -= f.mass[i];
        f.zone[i] = kZoneFluid;
        mass_enter_ += f.mass[i];
        inside[q].add(f.x[i]);  // the next to enter keeps clear of it too
      } else {
        drop.push_back(i);
      }
    }
    if (drop.empty()) return;
    std::vector<char> keep(n, 1);
    for (const std::size_t i : drop) keep[i] = 0;
    d.engine->coupling_remove(keep);
  }
  // Each wet row's buffer is kept filled: with an inflow, a particle a spacing beyond the outermost
  // one while that stays inside the buffer; with an outflow the fluid that crosses fills it (collect);
  // a row with none gets one at the buffer's middle column. None of these is put within kClearance
  // spacings of another particle (fluid or buffer): one put onto a fluid particle barely pushes it
  // (the kernel's gradient vanishes at r = 0). When the outflow's rows were refilled a spacing behind
  // their innermost particle, such pairs held still at the seed's interface, merged and blew up under
  // its surge. The one exception is an inflow row's waiting mass: more than a particle's worth gets
  // one more particle a quarter spacing outside the interface (where the innermost is more than half
  // a spacing out), near the fluid or not; held back, the row's mass waited and the interface
  // destroyed water (the refined free jump: 12 % of it in 24 s).
  static constexpr double kClearance = 0.5;
  void refill_rows(Domain& d) {
    auto& f = d.engine->coupling_fluid();
    std::vector<std::vector<double>> lo(d.faces.size()), hi(d.faces.size());  // per row: innermost, outermost
    std::vector<refinement::RowNeighbours> near;                                // per face: every particle by row
    for (std::size_t q = 0; q < d.faces.size(); ++q) {
      lo[q].assign(d.rows[q].size(), 1e300);
      hi[q].assign(d.rows[q].size(), -1e300);
      near.push_back(d.row_bins(q));
    }
    auto near_face = [&](std::size_t i) {  // within a spacing of a buffer (a parallel pass)
      const Interface& face = d.nearest(f.x[i][0]);
      const double out = face.outside(f.x[i][0]);
      return !(out < -d.dx || out > face.L + d.dx);
    };
    for (const std::size_t i : select_indices(f.size(), near_face)) {
      const Interface& face = d.nearest(f.x[i][0]);
      const std::size_t q = static_cast<std::size_t>(&face - d.faces.data());
      if (d.rows[q].empty()) continue;
      const double out = face.outside(f.x[i][0]);
      const long k = near[q].row(f.x[i][1]);
      if (k < 0) continue;
      const auto r = static_cast<std::size_t>(k);
      near[q].add(f.x[i]);
      if (!is_coupling_buffer(f.zone[i])) continue;
      lo[q][r] = std::min(lo[q][r], out);
      hi[q][r] = std::max(hi[q][r], out);
    }
    struct NewParticle {
      V x, v;
      double rho;
    };
    std::vector<NewParticle> add;
    for (std::size_t q = 0; q < d.faces.size(); ++q) {
      const Interface& face = d.faces[q];
      for (std::size_t r = 0; r < d.rows[q].size(); ++r) {
        const Row& row = d.rows[q][r];
        const FieldSample& s = row.sample;
        if (!wet(s, row.at[1])) continue;
        const double rho = buffer_density(s.p);
        auto place = [&](double out) {
          V x = row.at;
          x[0] = face.X - face.side * out;
          return NewParticle{x, s.v, rho};
        };
        auto put = [&](double out) {
          const NewParticle p = place(out);
          if (near[q].clear_of_all(p.x, kClearance * d.dx)) add.push_back(p);
        };
        if (lo[q][r] > 1e299) {
          put(std::floor(0.5 * face.L / d.dx) * d.dx + 0.5 * d.dx);
          continue;
        }
        if (!(face.side * s.v[0] > 0.0)) continue;  // an outflow: filled by the fluid that crosses
        if (row.store > rho * d.dx * d.dx && lo[q][r] > 0.5 * d.dx) add.push_back(place(0.25 * d.dx));
        for (double o = hi[q][r] + d.dx; o < face.L; o += d.dx) put(o);
      }
    }
    if (add.empty()) return;
    const std::size_t first = d.engine->coupling_append(add.size());
    auto& F = d.engine->coupling_fluid();
    for (std::size_t k = 0; k < add.size(); ++k) {
      const std::size_t i = first + k;
      F.x[i] = F.x_n[i] = add[k].x;
      F.v[i] = F.v_n[i] = F.vmove[i] = F.vmove_n[i] = add[k].v;
      F.acc[i] = F.acc_n[i] = F.acc_prev[i] = V{};
      F.drho[i] = F.drho_n[i] = F.drho_prev[i] = 0.0;
      F.rho[i] = F.rho_n[i] = add[k].rho;
      F.mass[i] = add[k].rho * d.dx * d.dx;
      F.tau[i] = {};
      F.nu_t[i] = 0.0;
      F.zone[i] = kZoneCoupled;
    }
  }

  // Every buffer particle of d takes the other domain's velocity and pressure at its position, its
  // density from the pressure and the mass rho dx^2 of its lattice cell; one above the other's free
  // surface (FieldSample::top), or with too few donors (their sum V W below min_shepard), is dry:
  // mass 0, at rest.
  void fill_buffers(Domain& d, EngineBase<2>& other) {
    auto& f = d.engine->coupling_fluid();
    const auto idx = select_indices(f.size(), [&](std::size_t i) { return is_coupling_buffer(f.zone[i]); });
    std::vector<V> at;
    for (const std::size_t i : idx) at.push_back(f.x[i]);
    std::vector<FieldSample> s;
    other.sample_fluid(at, s);
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const std::size_t i = idx[k];
      const bool is_wet = wet(s[k], f.x[i][1]);
      const double rho = is_wet ? buffer_density(s[k].p) : lay_.eos.rho0;
      f.v[i] = f.v_n[i] = is_wet ? s[k].v : V{};  // v_n: verlet's v^{n-1} (kinematic)
      // The buffer moves with the other domain's flow through the interface (standing in an outflow it
      // is an obstacle the fluid piles up against); in water at rest it stands (moving, its particles
      // drift into disorder and a current grows at the interface).
      const bool flowing = std::abs(f.v[i][0]) > kFlowingInflow * lay_.eos.c0;
      f.vmove[i] = f.vmove_n[i] = flowing ? f.v[i] : V{};
      f.rho[i] = f.rho_n[i] = rho;
      f.mass[i] = is_wet ? rho * d.dx * d.dx : 0.0;
      f.acc[i] = f.acc_n[i] = V{};
      f.drho[i] = f.drho_n[i] = 0.0;
    }
    d.engine->coupling_done(idx);
  }

  // The merged view: each domain's particles inside its own interior, appended into the view's
  // storage (kept from step to step: no allocation once it has grown); the fluid's state and rates,
  // not its integrator storage.
  void build_view() const {
    view_fluid_.resize(0);
    std::vector<char>& keep = view_keep_;
    for (const auto& d : d_) {
      const auto& f = d.engine->fluid();
      keep.resize(f.size());
      for (std::size_t i = 0; i < f.size(); ++i) keep[i] = !is_coupling_buffer(f.zone[i]);
      const std::size_t first = view_fluid_.size();
      view_fluid_.append_kept_state(f, keep);
      if (!d.fine)
        for (std::size_t i = first; i < view_fluid_.size(); ++i) view_fluid_.id[i] += kCoarseIdOffset;
    }
    view_step_ = steps_;
  }
  void build_walls_view() const {
    view_walls_.resize(0);
    std::vector<char>& keep = view_keep_;
    for (const auto& d : d_) {
      const auto& w = d.engine->walls();
      keep.resize(w.size());
      for (std::size_t k = 0; k < w.size(); ++k) keep[k] = d.interior(w.x[k][0]);
      const std::size_t first_wall = view_walls_.size();
      view_walls_.append_kept(w, keep);
      const auto& ids = wall_view_id_[d.fine ? 0 : 1];
      for (std::size_t k = first_wall; k < view_walls_.size(); ++k)
        view_walls_.id[k] = ids[static_cast<std::size_t>(view_walls_.id[k])];
    }
    walls_step_ = steps_;
  }
  template <class F>
  std::vector<V> merged_walls(F&& per_domain) {
    std::vector<V> out;
    for (auto& d : d_) {
      const auto forces = per_domain(*d.engine);
      const auto& w = d.engine->walls();
      for (std::size_t k = 0; k < w.size(); ++k) if (d.interior(w.x[k][0])) out.push_back(forces[k]);
    }
    return out;
  }

  CouplingLayout lay_;
  std::array<Domain, 2> d_;  // 0 fine, 1 coarse
  std::int64_t steps_ = 0;
  double mass_enter_ = 0.0, mass_exit_ = 0.0;
  std::array<std::vector<std::int64_t>, 2> wall_view_id_;  // per domain: wall id -> id in the view (-1: not in it)
  mutable std::int64_t view_step_ = -1, walls_step_ = -1;
  mutable FluidSet<2> view_fluid_;
  mutable WallSet<2> view_walls_;
  mutable std::vector<char> view_keep_;
  mutable SweepStats stats_;
  mutable DomainLoss<2> loss_;
};

}  // namespace

std::unique_ptr<EngineBase<2>> make_coupled_engine(std::unique_ptr<EngineBase<2>> fine,
                                                   std::unique_ptr<EngineBase<2>> coarse, const CouplingLayout& layout) {
  return std::make_unique<CoupledEngine>(std::move(fine), std::move(coarse), layout);
}

}  // namespace froude
