// Advanced shifting (Shifting=4) in still water, shipped case cases/StillWater2D.xml at dp = 0.02 for 10 s
// (the test; label `slow`, test_regression_advanced_shifting_slow) and for its first 2 s (the CI-sized
// sibling, label `regression`: the same checks and tolerances over a shorter run, which fails on the same
// defects: a surface that is shifted outwards shows in the volume within the first second, docs/ci-times.md). Reference: the water volume is a conserved quantity, and at rest the free surface must
// stay where it started (hydrostatic tank, tests/data/validation/theory/hydrostatic_tank.md). Shifting that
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

struct VolumeRun {
  double worst = 0, worst_t = 0;  // worst relative volume change and when
  RunSummary summary;
};

#ifdef SHOAL_SLOW_TEST
constexpr const char* kSeconds = "10";
constexpr const char* kOutput = "1";
#else
constexpr const char* kSeconds = "2";
constexpr const char* kOutput = "0.25";
#endif

// Still water at dp = 0.02 for kSeconds with the given formulation; the volume measured at every output.
VolumeRun still_water_volume(const std::vector<std::pair<std::string, std::string>>& formulation) {
  std::vector<std::pair<std::string, std::string>> set = {{"dp", "0.02"}, {"TimeMax", kSeconds}, {"TimeOut", kOutput}};
  set.insert(set.end(), formulation.begin(), formulation.end());
  Simulation sim(load_case(std::string(SHOAL_SOURCE_DIR) + "/cases/StillWater2D.xml", set));
  const double z0 = mean_surface(sim, sim.initial_particles());
  VolumeRun v;
  RunOptions opt;
  opt.output_without_files = true;
  opt.quiet = true;
  opt.on_output = [&](double t, long, const Particles& p) {
    const double rel = mean_surface(sim, p) / z0 - 1;
    if (std::abs(rel) > std::abs(v.worst)) { v.worst = rel; v.worst_t = t; }
  };
  v.summary = sim.run(opt);
  return v;
}

TEST(AdvancedShifting, StillWaterKeepsItsVolume) {
  const VolumeRun v = still_water_volume({{"Shifting", "advanced"}});
  ASSERT_EQ(v.summary.status, "finished") << v.summary.message;
  EXPECT_EQ(v.summary.fluid_final, v.summary.fluid_initial);
  std::printf("advanced shifting, still water %s s: worst volume change %+.3f %% at t = %.2f s\n", kSeconds,
              100 * v.worst, v.worst_t);
  EXPECT_LT(std::abs(v.worst), 0.005);
  EXPECT_EQ(v.summary.diagnostics.penetrations_max, 0u);
}

// Issue 5: with advanced shifting + ALE terms the volume drift over 10 s is smaller than with standard
// (Skillen) shifting (the seed's conclusion "advanced shifting + ALE performs better in terms of volume
// conservation with respect to Skillen"). Skillen as the `std` preset of tools/formulations.json (nofixed,
// A = -2, ShiftTFS = 1.5). Both measured the same way (above); measured figures in docs/validation.md.
TEST(AdvancedShifting, AleTermsKeepTheVolumeBetterThanSkillenShifting) {
  const VolumeRun skillen = still_water_volume(
      {{"Shifting", "nofixed"}, {"ShiftCoef", "-2"}, {"ShiftForm", "skillen"}, {"ShiftTFS", "1.5"}});
  const VolumeRun ale = still_water_volume({{"Shifting", "advanced"}, {"ShiftAdvALE", "1"}});
  ASSERT_EQ(skillen.summary.status, "finished") << skillen.summary.message;
  ASSERT_EQ(ale.summary.status, "finished") << ale.summary.message;
  std::printf("still water %s s, worst volume change: Skillen %+.3f %% (t = %.2f s), advanced + ALE %+.3f %% (t = %.2f s)\n",
              kSeconds, 100 * skillen.worst, skillen.worst_t, 100 * ale.worst, ale.worst_t);
  EXPECT_LT(std::abs(ale.worst), std::abs(skillen.worst));
  EXPECT_LT(std::abs(ale.worst), 0.005);
  EXPECT_EQ(ale.summary.fluid_final, ale.summary.fluid_initial);
  EXPECT_EQ(ale.summary.diagnostics.penetrations_max, 0u);
}

}  // namespace
}  // namespace shoal
