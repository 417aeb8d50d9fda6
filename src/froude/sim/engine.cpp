#include "froude/sim/engine.hpp"

#include "froude/integrators/integrators.hpp"
#include "froude/kernels/cubic_spline.hpp"
#include "froude/kernels/wendland_c2.hpp"

namespace froude {

namespace {

template <int Dim, class Kernel>
class Engine final : public EngineBase<Dim> {
 public:
  Engine(const SphParams<Dim>& params, const EngineOptions& opt, FluidSet<Dim> fluid, WallSet<Dim> walls)
      : sys_(params, std::move(fluid), std::move(walls)),
        integ_(opt.integrator, opt.beeman_position, opt.beeman_start),
        sort_every_(opt.sort_every),
        filter_(opt.density_filter),
        filter_every_(opt.filter_every) {}

  void step(double dt) override {
    if (steps_ > 0 && steps_ % sort_every_ == 0) sys_.sort_by_cell();
    sys_.reset_dt_estimate();
    integ_.step(sys_, dt);
    ++steps_;
    sys_.wrap_periodic();
    removed_last_ = sys_.remove_outside();
    removed_ += removed_last_;
    // Density filter between steps, every N steps (seed-methods 1.2 item 8); it leaves the rate history alone.
    if (filter_ != DensityFilterKind::none && steps_ % filter_every_ == 0) filter_singular_ += sys_.filter_density(filter_);
    sys_.update_eos();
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
  std::int64_t sweeps() const override { return sys_.sweeps(); }
  double neighbour_seconds() const override { return sys_.neighbour_seconds(); }
  double sweep_seconds() const override { return sys_.sweep_seconds(); }
  std::size_t removed_total() const override { return removed_; }
  std::size_t removed_last_step() const override { return removed_last_; }

 private:
  SphSystem<Dim, Kernel> sys_;
  TimeIntegrator integ_;
  int sort_every_;
  DensityFilterKind filter_;
  int filter_every_;
  std::size_t filter_singular_ = 0;
  std::int64_t steps_ = 0, cells_step_ = -1;
  std::size_t removed_ = 0, removed_last_ = 0;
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
