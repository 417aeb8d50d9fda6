// Time integrators (integrators/integrators.hpp) on a toy system of independent harmonic oscillators with
// a relaxing density, against the exact solutions
//   x(t) = x0 cos(w t) + v0/w sin(w t)   (dv/dt = -w^2 x, dx/dt = v, w = 2 pi),
//   rho(t) = rho_eq + (rho0 - rho_eq) e^{-lambda t}   (drho/dt = -lambda (rho - rho_eq), lambda = 1).
// The observed order p = log2(err(N) / err(2N)) at T = 1, dt = T/N, N = 50..400 is asserted against the
// theory of the header of integrators.hpp and shared/docs/seed-methods.md section 1.3:
//   symplectic (position Verlet) 2, predictor_corrector (midpoint) 2, beeman/textbook >= 2 in position,
//   beeman/sphysics 1 in position (the corrector moves x with V*), verlet without its first-order steps 2,
//   verlet with a first-order step every 40 steps at least 1. Tolerance +-0.3 (">= 1.7" for ">= 2").
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <vector>

#include "froude/engine/integrators/integrators.hpp"
#include "froude/engine/particles/particle_set.hpp"

using namespace froude;

namespace {

// The integrators' per-particle loops are OpenMP parallel regions. With 3 particles each region is
// pure fork/join overhead, and on a loaded 2-core machine a descheduled worker stalls every barrier
// (observed: 12 s instead of 0.1 s for 1500 steps). The loops are independent per particle, so the result
// does not depend on the thread count; each test runs them on one thread and restores the setting.
class SingleThread {
 public:
  SingleThread() : saved_(omp_get_max_threads()) { omp_set_num_threads(1); }
  ~SingleThread() { omp_set_num_threads(saved_); }
  SingleThread(const SingleThread&) = delete;
  SingleThread& operator=(const SingleThread&) = delete;

 private:
  int saved_;
};

constexpr double kOmega = 2.0 * std::numbers::pi, kLambda = 1.0, kRhoEq = 1000.0;

// The System interface TimeIntegrator needs (see the header of integrators.hpp).
class Oscillators {
 public:
  Oscillators() {
    // Each particle: two independent oscillators (x and z) and one density.
    const double x0[][4] = {{1.0, 0.0, 0.3, -2.0}, {-0.4, 1.5, 0.0, 0.7}, {0.25, -0.6, -1.2, 0.1}};
    const double rho0[] = {1010.0, 990.0, 1003.0};
    f_.resize(3);
    for (std::size_t i = 0; i < 3; ++i) {
      f_.x[i] = Vec2{{x0[i][0], x0[i][1]}};
      f_.v[i] = Vec2{{x0[i][2], x0[i][3]}};
      f_.rho[i] = rho0[i];
      f_.mass[i] = 1.0;
    }
    init_ = f_;
  }
  FluidSet<2>& fluid() { return f_; }
  WallSet<2>& walls() { return w_; }
  bool integrate_wall_density() const { return false; }
  void sweep() {
    ++sweeps_;
    for (std::size_t i = 0; i < f_.size(); ++i) {
      f_.acc[i] = (-kOmega * kOmega) * f_.x[i];
      f_.vmove[i] = f_.v[i];
      f_.drho[i] = -kLambda * (f_.rho[i] - kRhoEq);
    }
  }
  void after_density_update() {}

  // Errors against the exact solutions at time t (max over particles and components).
  double x_error(double t) const {
    double e = 0.0;
    for (std::size_t i = 0; i < f_.size(); ++i)
      for (int d = 0; d < 2; ++d) {
        const double ex = init_.x[i][d] * std::cos(kOmega * t) + init_.v[i][d] / kOmega * std::sin(kOmega * t);
        e = std::max(e, std::abs(f_.x[i][d] - ex));
      }
    return e;
  }
  double v_error(double t) const {
    double e = 0.0;
    for (std::size_t i = 0; i < f_.size(); ++i)
      for (int d = 0; d < 2; ++d) {
        const double ev = -init_.x[i][d] * kOmega * std::sin(kOmega * t) + init_.v[i][d] * std::cos(kOmega * t);
        e = std::max(e, std::abs(f_.v[i][d] - ev));
      }
    return e;
  }
  double rho_error(double t) const {
    double e = 0.0;
    for (std::size_t i = 0; i < f_.size(); ++i) {
      const double er = kRhoEq + (init_.rho[i] - kRhoEq) * std::exp(-kLambda * t);
      e = std::max(e, std::abs(f_.rho[i] - er));
    }
    return e;
  }
  // Oscillator energy per unit mass, summed: 0.5 (v^2 + w^2 x^2).
  double energy() const {
    double E = 0.0;
    for (std::size_t i = 0; i < f_.size(); ++i) E += 0.5 * (norm2(f_.v[i]) + kOmega * kOmega * norm2(f_.x[i]));
    return E;
  }
  std::int64_t sweeps() const { return sweeps_; }

 private:
  FluidSet<2> f_, init_;
  WallSet<2> w_;
  std::int64_t sweeps_ = 0;
};

struct Errors {
  double x, v, rho;
};

Errors run(IntegratorKind kind, BeemanPosition pos, BeemanStart start, int N, int euler_every) {
  const SingleThread one;
  Oscillators sys;
  TimeIntegrator ti(kind, pos, start, euler_every);
  const double T = 1.0, dt = T / N;
  std::int64_t steps = 0;
  if (ti.wants_priming_step()) {
    ti.step(sys, 0.0);
    ++steps;
  }
  for (int n = 0; n < N; ++n, ++steps) ti.step(sys, dt);
  // Header: verlet makes one force sweep per step, the others two.
  EXPECT_EQ(sys.sweeps(), (kind == IntegratorKind::verlet ? 1 : 2) * steps);
  EXPECT_EQ(ti.sweeps_per_step(), kind == IntegratorKind::verlet ? 1 : 2);
  return {sys.x_error(T), sys.v_error(T), sys.rho_error(T)};
}

struct Orders {
  std::vector<double> x, v, rho;
};

Orders measure(IntegratorKind kind, BeemanPosition pos = BeemanPosition::sphysics,
               BeemanStart start = BeemanStart::copy_rates, int euler_every = 40) {
  Orders o;
  Errors prev = run(kind, pos, start, 50, euler_every);
  for (int N = 100; N <= 400; N *= 2) {
    const Errors e = run(kind, pos, start, N, euler_every);
    o.x.push_back(std::log2(prev.x / e.x));
    o.v.push_back(std::log2(prev.v / e.v));
    o.rho.push_back(std::log2(prev.rho / e.rho));
    std::printf("    N=%3d->%3d  err_x %.3e  p_x %.3f | err_v %.3e  p_v %.3f | err_rho %.3e  p_rho %.3f\n", N / 2, N,
                e.x, o.x.back(), e.v, o.v.back(), e.rho, o.rho.back());
    prev = e;
  }
  return o;
}

void expect_order_near(const std::vector<double>& p, double theory, const char* what) {
  for (std::size_t k = 0; k < p.size(); ++k) EXPECT_NEAR(p[k], theory, 0.3) << what << " pair " << k;
}
void expect_order_at_least(const std::vector<double>& p, double theory, const char* what) {
  for (std::size_t k = 0; k < p.size(); ++k) EXPECT_GE(p[k], theory) << what << " pair " << k;
}

}  // namespace

TEST(Integrator, SymplecticSecondOrder) {
  const Orders o = measure(IntegratorKind::symplectic);
  expect_order_near(o.x, 2.0, "position");
  // rho^{n+1} = rho^n (2 - e)/(2 + e) with the midpoint rate: second order.
  expect_order_near(o.rho, 2.0, "density");
}

TEST(Integrator, PredictorCorrectorSecondOrder) {
  const Orders o = measure(IntegratorKind::predictor_corrector);
  expect_order_near(o.x, 2.0, "position");
  expect_order_near(o.rho, 2.0, "density");
}

TEST(Integrator, BeemanTextbookAtLeastSecondOrder) {
  const Orders o = measure(IntegratorKind::beeman, BeemanPosition::textbook);
  expect_order_at_least(o.x, 1.7, "position");
  expect_order_at_least(o.rho, 1.7, "density");
}

TEST(Integrator, BeemanSphysicsFirstOrderInPosition) {
  const Orders o = measure(IntegratorKind::beeman, BeemanPosition::sphysics);
  // seed-methods 1.3: the corrector's position excess F dt^2 per step adds up to O(dt).
  expect_order_near(o.x, 1.0, "position");
  // The density corrector does not involve V*: Adams-Bashforth-Moulton, second order or higher.
  expect_order_at_least(o.rho, 1.7, "density");
}

TEST(Integrator, VerletSecondOrderBetweenFirstOrderSteps) {
  // Without its periodic first-order steps (only the first step is one), Verlet's leapfrog is second
  // order in position, velocity and density (Monaghan 1989; Crespo et al. 2015 eqs. 29-31).
  const Orders o = measure(IntegratorKind::verlet, BeemanPosition::sphysics, BeemanStart::copy_rates, 100000);
  expect_order_near(o.x, 2.0, "position");
  expect_order_near(o.v, 2.0, "velocity");
  expect_order_near(o.rho, 2.0, "density");
}

TEST(Integrator, VerletWithFirstOrderStepsConverges) {
  // A first-order step every 40 steps adds N/40 local errors O(dt^2): globally at least first order. Where
  // the first-order steps fall in the oscillation changes with N, so the order is taken over the whole
  // range N = 50 -> 400 (8x), not pairwise.
  const Errors c = run(IntegratorKind::verlet, BeemanPosition::sphysics, BeemanStart::copy_rates, 50, 40);
  const Errors f = run(IntegratorKind::verlet, BeemanPosition::sphysics, BeemanStart::copy_rates, 400, 40);
  const double px = std::log2(c.x / f.x) / 3.0, pv = std::log2(c.v / f.v) / 3.0, pr = std::log2(c.rho / f.rho) / 3.0;
  std::printf("    N=50->400  p_x %.3f  p_v %.3f  p_rho %.3f\n", px, pv, pr);
  EXPECT_GE(px, 1.0);
  EXPECT_GE(pv, 1.0);
  EXPECT_GE(pr, 1.0);
}

TEST(Integrator, VerletRestartMakesAFirstOrderStep) {
  // restart_leapfrog() (after a density filter) makes the next step v^{n+1} = v^n + dt F^n: from the same
  // state, it equals the step of a fresh integrator, bit for bit.
  const SingleThread one;
  Oscillators a, b;
  TimeIntegrator ta(IntegratorKind::verlet, BeemanPosition::sphysics, BeemanStart::copy_rates, 100000);
  const double dt = 1.0 / 37.0;
  for (int n = 0; n < 5; ++n) ta.step(a, dt);
  b.fluid() = a.fluid();
  TimeIntegrator tb(IntegratorKind::verlet, BeemanPosition::sphysics, BeemanStart::copy_rates, 100000);
  ta.restart_leapfrog();
  ta.step(a, dt);
  tb.step(b, dt);
  for (std::size_t i = 0; i < a.fluid().size(); ++i) {
    EXPECT_EQ(a.fluid().v[i], b.fluid().v[i]) << i;
    EXPECT_EQ(a.fluid().rho[i], b.fluid().rho[i]) << i;
  }
}

// Verlet with a change of the fluid's density between steps every 10 steps (the volume correction's
// numerics.volume_correction_every default). With shift_leapfrog_density the leap goes on: a change of
// zero leaves the run bit for bit the run without it. A restart instead (the density filter's) makes
// every 10th step a first-order one: at N = 400 the oscillators' velocity error is 1.7 x the plain
// scheme's (measured; the global order stays 2 on this smooth system).
namespace {
Errors verlet_with_changes(int N, bool change, bool shift) {
  const SingleThread one;
  Oscillators sys;
  TimeIntegrator ti(IntegratorKind::verlet, BeemanPosition::sphysics, BeemanStart::copy_rates, 100000);
  const double dt = 1.0 / N;
  for (int n = 1; n <= N; ++n) {
    ti.step(sys, dt);
    if (!change || n % 10 != 0) continue;
    if (shift) {
      const std::vector<double> before = sys.fluid().rho;
      ti.shift_leapfrog_density(sys, before);
    } else {
      ti.restart_leapfrog();
    }
  }
  return Errors{sys.x_error(1.0), sys.v_error(1.0), sys.rho_error(1.0)};
}
}  // namespace

TEST(Integrator, VerletDensityShiftKeepsTheLeap) {
  const Errors plain = verlet_with_changes(400, false, false);
  const Errors shifted = verlet_with_changes(400, true, true);
  const Errors restarted = verlet_with_changes(400, true, false);
  std::printf("    N=400 err_v: plain %.3e, shift every 10 steps %.3e, restart every 10 steps %.3e\n", plain.v, shifted.v,
              restarted.v);
  EXPECT_EQ(shifted.x, plain.x);
  EXPECT_EQ(shifted.v, plain.v);
  EXPECT_EQ(shifted.rho, plain.rho);
  EXPECT_GT(restarted.v, 1.3 * plain.v);
}

TEST(Integrator, VerletDensityShiftCarriesTheChange) {
  // A change delta of particle 0's density after step k, added to both levels, decays as the exact
  // solution of drho/dt = -lambda (rho - rho_eq) says: delta e^{-lambda (T - t_k)} at T, within 1 %
  // (dt = 1/400), after an odd and an even number of steps (the change on the current level alone
  // would live on one of the leapfrog's two levels: after one of the two it is almost gone).
  const SingleThread one;
  for (const int k : {100, 101}) {
    Oscillators a, b;
    TimeIntegrator ta(IntegratorKind::verlet, BeemanPosition::sphysics, BeemanStart::copy_rates, 100000);
    TimeIntegrator tb(IntegratorKind::verlet, BeemanPosition::sphysics, BeemanStart::copy_rates, 100000);
    const int N = 400;
    const double dt = 1.0 / N, delta = 5.0;
    for (int n = 1; n <= N; ++n) {
      ta.step(a, dt);
      tb.step(b, dt);
      if (n == k) {
        const std::vector<double> before = b.fluid().rho;
        b.fluid().rho[0] += delta;
        tb.shift_leapfrog_density(b, before);
      }
    }
    const double expected = delta * std::exp(-kLambda * (1.0 - k * dt));
    EXPECT_NEAR(b.fluid().rho[0] - a.fluid().rho[0], expected, 0.01 * expected) << "k = " << k;
    EXPECT_EQ(b.fluid().rho[1], a.fluid().rho[1]) << "k = " << k;
  }
}

TEST(Integrator, BeemanPrimingStepEqualsCopyRates) {
  // Header of integrators.hpp: the zero-length priming step leaves the state unchanged and sets the
  // history F^{-1} = F^0, so both starts give bit-identical states.
  const SingleThread one;
  for (auto pos : {BeemanPosition::sphysics, BeemanPosition::textbook}) {
    Oscillators a, b;
    TimeIntegrator ta(IntegratorKind::beeman, pos, BeemanStart::priming_step);
    TimeIntegrator tb(IntegratorKind::beeman, pos, BeemanStart::copy_rates);
    EXPECT_TRUE(ta.wants_priming_step());
    EXPECT_FALSE(tb.wants_priming_step());
    const auto x0 = a.fluid().x;
    const auto v0 = a.fluid().v;
    const auto r0 = a.fluid().rho;
    ta.step(a, 0.0);
    EXPECT_FALSE(ta.wants_priming_step());
    // The priming step leaves the state unchanged.
    for (std::size_t i = 0; i < x0.size(); ++i) {
      EXPECT_EQ(a.fluid().x[i], x0[i]);
      EXPECT_EQ(a.fluid().v[i], v0[i]);
      EXPECT_EQ(a.fluid().rho[i], r0[i]);
    }
    const double dt = 1.0 / 37.0;
    for (int n = 0; n < 10; ++n) {
      ta.step(a, dt);
      tb.step(b, dt);
    }
    for (std::size_t i = 0; i < x0.size(); ++i) {
      EXPECT_EQ(a.fluid().x[i], b.fluid().x[i]) << i;
      EXPECT_EQ(a.fluid().v[i], b.fluid().v[i]) << i;
      EXPECT_EQ(a.fluid().rho[i], b.fluid().rho[i]) << i;
    }
    // And the states moved (the comparison is not between two untouched copies).
    EXPECT_GT(norm(a.fluid().x[0] - x0[0]), 1e-3);
  }
}

TEST(Integrator, SymplecticEnergyBoundedOver1000Periods) {
  // Symplectic schemes keep the energy error of a linear oscillator bounded for all time, with no
  // secular drift (Leimkuhler & Reich 2004, ch. 5: a modified energy is conserved exactly).
  // dt = T/50 (w dt = 0.126: relative energy oscillation ~ (w dt)^2 / 4 ~ 4e-3).
  const SingleThread one;
  Oscillators sys;
  TimeIntegrator ti(IntegratorKind::symplectic);
  const int per_period = 50, periods = 1000;
  const double dt = 1.0 / per_period;
  const double E0 = sys.energy();
  double first = 0.0, last = 0.0;
  for (int p = 0; p < periods; ++p)
    for (int k = 0; k < per_period; ++k) {
      ti.step(sys, dt);
      const double err = std::abs(sys.energy() - E0) / E0;
      if (p < 100) first = std::max(first, err);
      if (p >= periods - 100) last = std::max(last, err);
    }
  std::printf("    max |dE|/E0: first 100 periods %.3e, last 100 periods %.3e, final %.3e\n", first, last,
              std::abs(sys.energy() - E0) / E0);
  EXPECT_LT(std::abs(sys.energy() - E0) / E0, 1e-2);
  EXPECT_GT(first, 0.0);
  EXPECT_LE(last, 2.0 * first);
}
