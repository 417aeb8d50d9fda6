// Still tank (H/dx = 20) with each density treatment (none, Shepard, MLS every 30 steps, delta-SPH): the
// pressure noise, rms deviation of the particle pressures from rho0 g (H - z) in the bulk (more than
// 3h from walls and surface), averaged over t = 0.8-1 s. Oracle: hydrostatics (validation-references
// 3.5). MLS (Colagrossi & Landrini 2003) and delta-SPH (Molteni & Colagrossi 2009) must reduce it
// against no treatment.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "verification_util.hpp"

namespace froude {
namespace {

double pressure_noise(const std::vector<std::string>& overrides) {
  std::vector<std::string> ov = {"time.end=1.0", "numerics.h_over_dx=1.3", "numerics.dx=0.025"};
  ov.insert(ov.end(), overrides.begin(), overrides.end());
  const CaseSpec spec = test::load_case("still_tank_2d.toml", ov);
  Simulation sim(spec);
  const double H = spec.fluid[0].max[1], W = spec.fluid[0].max[0], h = sim.derived().h;
  const double g = sim.derived().g, scale = spec.rho0 * g * H;
  double sq = 0.0;
  long n = 0;
  double next = 0.8;
  test::run_until(sim, spec.t_end, [&](Simulation& s) {
    if (s.time() < next) return;
    next += 0.02;
    const auto& f = s.engine().fluid();
    for (std::size_t i = 0; i < f.size(); ++i) {
      const double x = f.x[i][0], z = f.x[i][1];
      if (z < 3 * h || z > H - 3 * h || x < 3 * h || x > W - 3 * h) continue;
      const double d = f.p[i] - spec.rho0 * g * (H - z);
      sq += d * d;
      ++n;
    }
  });
  return std::sqrt(sq / static_cast<double>(n)) / scale;
}

TEST(DensityTreatment, StillTankPressureNoise) {
  const double none = pressure_noise({"physics.density_diffusion=none"});
  const double shepard = pressure_noise({"physics.density_diffusion=none", "numerics.density_filter=shepard"});
  const double mls = pressure_noise({"physics.density_diffusion=none", "numerics.density_filter=mls"});
  const double delta = pressure_noise({"physics.density_diffusion=fourtakas"});
  std::printf("pressure noise (rms / rho0 g H): none %.4f, Shepard %.4f, MLS %.4f, delta-SPH %.4f\n", none, shepard,
              mls, delta);
  EXPECT_LT(mls, none);
  EXPECT_LT(delta, none);
}

}  // namespace
}  // namespace froude
