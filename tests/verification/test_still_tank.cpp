// Still tank: hydrostatic verification (validation-references 3.5; Adami et al. 2012 section 6).
// Oracle: p(z) = rho0 g (H - z). Checked in the bulk (more than 3h from the bed, the side walls
// and the free surface), on horizontal bands, time-averaged over the last 0.5 s of a 2 s run once
// the start-up transient has decayed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "verification_util.hpp"

namespace froude {
namespace {

// Runs the still tank and checks the band-averaged bulk pressure against rho0 g (H - z) within `tol`.
void still_tank(const std::vector<std::string>& overrides, double tol, double flux_tol) {
  const CaseSpec spec = test::load_case("still_tank_2d.toml", overrides);
  Simulation sim(spec);
  const double H = spec.fluid[0].max[1], W = spec.fluid[0].max[0];
  const double rho0 = spec.rho0, g = sim.derived().g, h = sim.derived().h;
  const double m0 = sim.total_mass();
  const int nb = 8;
  const double z_lo = 3 * h, z_hi = H - 3 * h, dz = (z_hi - z_lo) / nb;
  std::vector<double> psum(nb, 0.0), refsum(nb, 0.0), sq(nb, 0.0);
  std::vector<long> count(nb, 0);
  // Momentum flux through vertical planes in the middle of the tank: the method of planes (the pair forces
  // of the fluid on one side on the other, SphSystem::plane_stress_x) and the particle-pressure estimator
  // sum V p / (2 dx) over the two particle columns either side of the plane, both per unit width,
  // time-averaged; the reference, hydrostatics of the particles' own mass: at rest the force across a
  // plane is int p dz = g int rho z dz (p(z) = g times the mass above z), g sum m_i z_i / W over the
  // tank (z from the bed's surface; compressibility and the mass the start gave the particles included).
  const int np = 5;
  const double x_plane0 = 0.3 * W, plane_step = 0.1 * W;
  // Statics of the water and walls downstream of a plane: the flux through it equals the force of the
  // fluid on the wall particles past it (end wall and bed), exactly, once the water is at rest.
  double T_sum = 0.0, S_sum = 0.0, ref_sum = 0.0, walls_sum = 0.0;
  long flux_samples = 0;
  double next_sample = 1.5;
  test::run_until(sim, spec.t_end, [&](Simulation& s) {
    if (s.time() < next_sample) return;
    next_sample += 0.05;
    for (double t : s.engine().plane_stress_x(x_plane0, plane_step, np)) T_sum += t;
    const auto fw = s.engine().wall_forces();
    const auto& wl = s.engine().walls();
    for (std::size_t k = 0; k < wl.size(); ++k)
      for (int p = 0; p < np; ++p)
        if (wl.x[k][0] > x_plane0 + p * plane_step) walls_sum += fw[k][0];
    const auto& f = s.engine().fluid();
    double moment = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      moment += f.mass[i] * f.x[i][1];
      for (int k = 0; k < np; ++k) {
        const double d = f.x[i][0] - (x_plane0 + k * plane_step);
        if (d >= -spec.dx && d < spec.dx) S_sum += f.mass[i] / f.rho[i] * f.p[i] / (2.0 * spec.dx);
      }
    }
    ref_sum += np * g * moment / W;
    flux_samples += np;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const double x = f.x[i][0], z = f.x[i][1];
      if (z < z_lo || z >= z_hi || x < 3 * h || x > W - 3 * h) continue;
      const int b = static_cast<int>((z - z_lo) / dz);
      const double ref = rho0 * g * (H - z);
      psum[b] += f.p[i];
      refsum[b] += ref;
      sq[b] += (f.p[i] - ref) * (f.p[i] - ref);
      ++count[b];
    }
  });
  for (int b = 0; b < nb; ++b) {
    ASSERT_GT(count[b], 0);
    const double ratio = psum[b] / refsum[b];
    const double rms = std::sqrt(sq[b] / static_cast<double>(count[b])) / (rho0 * g * H);
    std::printf("band z = %.3f-%.3f m: mean p / rho0 g (H - z) = %.4f, particle rms deviation = %.4f rho0 g H\n",
                z_lo + b * dz, z_lo + (b + 1) * dz, ratio, rms);
    EXPECT_NEAR(ratio, 1.0, tol) << "band " << b;
  }
  // The fluid at rest carries no momentum: the flux is the force across the plane.
  const double T_ref = ref_sum / static_cast<double>(flux_samples);
  const double T_mean = T_sum / static_cast<double>(flux_samples), S_mean = S_sum / static_cast<double>(flux_samples);
  const double walls_mean = walls_sum / static_cast<double>(flux_samples);
  std::printf("momentum flux through mid-tank planes: method of planes %.5g N/m = %.4f g sum m z / W (%.4f rho0 g H^2/2; "
              "the fluid's force on the walls past the planes %.5g N/m), particle pressure sum V p %.4f g sum m z / W\n",
              T_mean, T_mean / T_ref, T_mean / (0.5 * rho0 * g * H * H), walls_mean, S_mean / T_ref);
  // Statics: 1e-3 (the residual motion's momentum changes; measured below 1e-4).
  EXPECT_NEAR(T_mean / walls_mean, 1.0, 1e-3);
  // Continuum hydrostatics: the discrete flux is carried partly by the fluid-bed pairs, and the dynamic
  // wall's pair forces make it 1.3 % (h = 1.3 dx) to 2.1 % (h = 2 dx) more than g sum m z / W.
  EXPECT_NEAR(T_mean / T_ref, 1.0, flux_tol);
  // Kinetic energy after settling, relative to the potential energy scale M g H: spurious velocities
  // of about 1e-3 sqrt(gH) (validation-references 3.5) give ~1e-6; we require < 1e-5.
  const double ek = sim.kinetic_energy() / (m0 * g * H);
  std::printf("kinetic energy at t = %.2f s: %.3g M g H\n", sim.time(), ek);
  EXPECT_LT(ek, 1e-5);
  // Mass: no particle leaves a closed tank and masses are constant, so the total is exact (up to the
  // round-off of summing in a different order after re-sorting).
  EXPECT_NEAR(sim.total_mass(), m0, 1e-12 * m0);
  EXPECT_EQ(sim.engine().fluid().size(), sim.derived().n_fluid);
  EXPECT_EQ(sim.engine().removed_total(), 0u);
}

// The shipped case (h = 2 dx): the bound, 2 % of rho g (H - z) in the bulk.
TEST(StillTank, HydrostaticPressureKineticEnergyAndMass) { still_tank({}, 0.02, 0.03); }

// The one-sweep Verlet scheme (integrators.hpp): the same bounds as the symplectic scheme.
TEST(StillTank, HydrostaticPressureVerlet) { still_tank({"numerics.integrator=verlet"}, 0.02, 0.03); }

// The seed's h = 1.3 dx: the Wendland kernel's first moment on the lattice is ~2 % from the identity,
// and the equilibrium bulk pressure carries that bias (measured +2.0 % in the lowest band, not
// reduced by halving dx). Bound 3 %.
TEST(StillTank, HydrostaticPressureSeedSmoothingLength) { still_tank({"numerics.h_over_dx=1.3"}, 0.03, 0.03); }

// mDBC walls (numerics.wall_density = "mdbc", engine/mdbc_walls.cpp): the bed's density from the fluid
// at its mirror image; the same bounds as the plain dynamic walls.
TEST(StillTank, HydrostaticPressureMdbcWalls) {
  still_tank({"numerics.wall_density=mdbc", "numerics.integrator=verlet"}, 0.02, 0.03);
}

}  // namespace
}  // namespace froude
