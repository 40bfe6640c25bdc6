// Advanced shifting (Shifting=4) in still water, shipped case cases/StillWater2D.xml at dp = 0.02 for 10 s
// (the test). Reference: the water volume is a conserved quantity, and at rest the free surface must
// stay where it started (hydrostatic tank, ../shared/validation/theory/hydrostatic_tank.md). Shifting that
// pushed surface particles outwards (the failure advanced shifting exists to prevent) would raise the
// measured surface and so the volume.
// Volume: tank width x the mean free-surface elevation at five interior stations (the solver's elevation
// gauge, Wendland kernel-sum threshold 0.4), relative to the same measurement at t = 0; within 0.5 % (the
// issue's figure; the gauge samples every dp/4 = 0.005 m and interpolates, and the five-station mean is
// steady to well below that at rest). Measured: +0.13 % at t = 10 s.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "case/loader.hpp"
#include "measure/gauges.hpp"
#include "solver/simulation.hpp"

namespace shoal {
namespace {

double mean_surface(const Simulation& sim, const Particles& p) {
  double sum = 0;
  int n = 0;
  for (double x : {0.2, 0.35, 0.5, 0.65, 0.8}) {
    GaugeSpec g;
    g.kind = GaugeSpec::Kind::Elevation;
    g.point = Vec3d(x, 0, 0);
    g.zmin = 0.2;
    g.zmax = 0.8;
    sum += GaugeRecorder::evaluate(g, sim.setup().constants, p)[0];
    ++n;
  }
  return sum / n;
}

TEST(AdvancedShifting, StillWaterKeepsItsVolumeForTenSeconds) {
  Simulation sim(load_case(std::string(SHOAL_SOURCE_DIR) + "/cases/StillWater2D.xml",
                           {{"dp", "0.02"}, {"TimeMax", "10"}, {"TimeOut", "1"}, {"Shifting", "advanced"}}));
  const double z0 = mean_surface(sim, sim.initial_particles());
  double worst = 0, worst_t = 0;
  RunOptions opt;
  opt.output_without_files = true;
  opt.quiet = true;
  opt.on_output = [&](double t, long, const Particles& p) {
    const double rel = mean_surface(sim, p) / z0 - 1;
    if (std::abs(rel) > std::abs(worst)) { worst = rel; worst_t = t; }
  };
  const RunSummary s = sim.run(opt);
  ASSERT_EQ(s.status, "finished") << s.message;
  EXPECT_EQ(s.fluid_final, s.fluid_initial);
  std::printf("advanced shifting, still water 10 s: initial surface %.4f m, worst volume change %+.3f %% at t = %.1f s\n",
              z0, 100 * worst, worst_t);
  EXPECT_LT(std::abs(worst), 0.005);
  EXPECT_EQ(s.diagnostics.penetrations_max, 0u);
}

}  // namespace
}  // namespace shoal
