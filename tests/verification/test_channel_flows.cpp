// Laminar channel flows against their series solutions (Morris, Fox & Zhu 1997, JCP 136:214-226;
// validation-references 3.6): Poiseuille flow driven by a body force, and Couette flow driven by a
// sliding plate, both periodic in x between dynamic-boundary walls with the Lo & Shao laminar
// viscosity. The SPH profile is the mean u of the particles in horizontal bands of width dx.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "verification_util.hpp"

namespace froude {
namespace {

constexpr double kPi = std::numbers::pi;

using test::poiseuille;

// Couette: u(z,t) = v0 z / L + sum_n 2 v0 / (n pi) (-1)^n sin(n pi z / L) exp(-nu n^2 pi^2 t / L^2)
double couette(double z, double t, double v0, double nu, double L) {
  double u = v0 * z / L;
  for (int n = 1; n < 2000; ++n)
    u += 2 * v0 / (n * kPi) * (n % 2 ? -1.0 : 1.0) * std::sin(n * kPi * z / L) * std::exp(-nu * n * n * kPi * kPi * t / (L * L));
  return u;
}

// Relative L2 error of the band-averaged profile (bands of width dx) against `exact(z, t)`.
template <class Exact>
double profile_error(const Simulation& sim, double L, Exact&& exact) {
  return test::profile_error(sim, L, sim.spec().dx, exact);
}

struct FlowRun {
  std::vector<double> times, errors;
};

template <class Exact>
FlowRun run_flow(const std::string& case_name, double dx, const std::vector<double>& times, Exact&& exact,
                 const std::string& integrator = "symplectic") {
  CaseSpec spec = test::load_case(case_name, {"numerics.dx=" + std::to_string(dx), "numerics.integrator=" + integrator});
  spec.t_end = times.back();
  Simulation sim(spec);
  const double L = spec.fluid[0].max[1] - spec.fluid[0].min[1];
  FlowRun r;
  for (double t : times) {
    test::run_until(sim, t);
    r.times.push_back(sim.time());
    r.errors.push_back(profile_error(sim, L, exact));
    std::printf("[%s, L/dx = %.0f] t = %.3f s: L2 error %.4f\n", case_name.c_str(), L / dx, sim.time(), r.errors.back());
  }
  return r;
}

TEST(ChannelFlow, PoiseuilleAgainstSeriesSolution) {
  const double F = 2e-4, nu = 1e-6, L = 1e-3;
  auto exact = [&](double z, double t) { return poiseuille(z, t, F, nu, L); };
  const std::vector<double> times = {0.05, 0.1, 0.2, 1.0};
  const FlowRun coarse = run_flow("poiseuille_2d.toml", L / 10, times, exact);
  const FlowRun fine = run_flow("poiseuille_2d.toml", L / 20, times, exact);
  // Measured (h = 2 dx, L/dx = 20): 0.9, 0.7, 0.7 % in the transient, 0.9 % at steady state (3.5 % at
  // L/dx = 10). At the seed's h = 1.3 dx the steady error is 3.1 %: the lattice Laplacian is 2.6 % weak.
  for (std::size_t k = 0; k < times.size(); ++k) EXPECT_LT(fine.errors[k], 0.02) << "t = " << times[k];
  EXPECT_LT(fine.errors.back(), 0.02);                  // issue: L2 error below 2 % at steady state
  EXPECT_LT(fine.errors.back(), coarse.errors.back());  // and it falls when dx halves
}

// The one-sweep Verlet scheme (integrators.hpp) on the same flow, through the transient (to t = 0.2 s:
// here the viscous limit binds, and the verlet scheme's is 0.027 of the symplectic one's, so the steady
// state would cost 37 times the steps): within the 2 % at every time, and within 0.5 point of the
// symplectic scheme's error (measured: equal to 4 digits).
TEST(ChannelFlow, PoiseuilleVerletMatchesSymplectic) {
  const double F = 2e-4, nu = 1e-6, L = 1e-3;
  auto exact = [&](double z, double t) { return poiseuille(z, t, F, nu, L); };
  const std::vector<double> times = {0.05, 0.1, 0.2};
  const FlowRun sym = run_flow("poiseuille_2d.toml", L / 20, times, exact);
  const FlowRun ver = run_flow("poiseuille_2d.toml", L / 20, times, exact, "verlet");
  for (std::size_t k = 0; k < times.size(); ++k) {
    EXPECT_LT(ver.errors[k], 0.02) << "t = " << times[k];
    EXPECT_NEAR(ver.errors[k], sym.errors[k], 0.005) << "t = " << times[k];
  }
}

// mDBC walls (numerics.wall_density = "mdbc"): the plates' density from ghost nodes across the periodic
// channel, the no-slip velocity as before; the 2 % at every time of the transient.
TEST(ChannelFlow, PoiseuilleMdbcWalls) {
  const double F = 2e-4, nu = 1e-6, L = 1e-3;
  auto exact = [&](double z, double t) { return poiseuille(z, t, F, nu, L); };
  const std::vector<double> times = {0.05, 0.1, 0.2};
  CaseSpec spec = test::load_case("poiseuille_2d.toml", {"numerics.dx=" + std::to_string(L / 20),
                                                        "numerics.wall_density=mdbc"});
  spec.t_end = times.back();
  Simulation sim(spec);
  for (double t : times) {
    test::run_until(sim, t);
    const double err = profile_error(sim, L, exact);
    std::printf("[poiseuille, mdbc] t = %.3f s: L2 error %.4f\n", sim.time(), err);
    EXPECT_LT(err, 0.02) << "t = " << t;
  }
}

// Wall shear stress at steady state against the momentum balance of the channel: each wall carries
// half the body force, tau_w = rho F L / 2 (issue: within 5 %). Measured from the viscous force of the
// fluid on the wall particles of the lower plate, per metre of plate.
TEST(ChannelFlow, PoiseuilleWallShearStress) {
  const double F = 2e-4, L = 1e-3;
  CaseSpec spec = test::load_case("poiseuille_2d.toml", {"time.end=1.0"});
  Simulation sim(spec);
  test::run_until(sim, spec.t_end);
  const auto f = sim.engine().wall_viscous_forces();
  const auto& w = sim.engine().walls();
  double fx = 0.0;
  for (std::size_t k = 0; k < w.size(); ++k)
    if (w.x[k][1] < 0.5 * L) fx += f[k][0];
  const double Lx = spec.domain_max[0] - spec.domain_min[0];
  const double tau = fx / Lx, ref = spec.rho0 * F * L / 2;
  std::printf("lower-plate shear stress %.5g Pa vs rho F L / 2 = %.5g Pa (%+.2f %%)\n", tau, ref, 100 * (tau / ref - 1));
  EXPECT_NEAR(tau / ref, 1.0, 0.05);
}

TEST(ChannelFlow, CouetteAgainstSeriesSolution) {
  const double v0 = 2.5e-5, nu = 1e-6, L = 1e-3;
  auto exact = [&](double z, double t) { return couette(z, t, v0, nu, L); };
  const std::vector<double> times = {0.05, 0.1, 0.2, 1.0};
  const FlowRun coarse = run_flow("couette_2d.toml", L / 10, times, exact);
  const FlowRun fine = run_flow("couette_2d.toml", L / 20, times, exact);
  // Measured (h = 2 dx, L/dx = 20): 0.7, 0.4, 0.3 % in the transient, 0.13 % at steady state. The steady
  // profile is linear, which the SPH Laplacian reproduces exactly, so its error (0.10 % at L/dx = 10)
  // is at the level of the wall treatment and does not fall with dx; the discretisation error of the
  // transient does (2.6 % -> 0.7 % at t = 0.05 s).
  for (std::size_t k = 0; k < times.size(); ++k) EXPECT_LT(fine.errors[k], 0.02) << "t = " << times[k];
  EXPECT_LT(fine.errors.back(), 0.02);                    // below 2 % at steady state
  EXPECT_LT(fine.errors.front(), coarse.errors.front());  // the transient error falls when dx halves
}

}  // namespace
}  // namespace froude
