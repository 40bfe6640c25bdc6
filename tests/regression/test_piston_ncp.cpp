// Issue 5's wave test (label `slow`: 2.1 hours on 2 CPU cores — 7,427 s, a -DSHOAL_NATIVE=ON build, 2026-12-19:
// H -1.9 %, T 1.986 s; 8 minutes on an H100 shared with two other runs, with SHOAL_TEST_BACKEND=cuda):
// cases/PistonWaves.xml at 10 particles per wave height (dp = 0.015) and
// h/dp = 1.5 — below the h/dp = 2.0 of the seed's shifting study, the resolution the seed says the
// non-conservative pressure makes usable — with advanced shifting + ALE terms + non-conservative pressure
// (Symplectic, as advanced shifting requires), 14 s. Reference: second-order Stokes theory
// (tests/data/validation/theory/piston_wavemaker_theory.md): the mean zero-up-crossing height at x = 6.5 m
// after the ramp and the arrival of the train (t >= 7.6 s) within 5 % of H = 0.15 m (the figure; the
// accuracy target of issue 7 at this resolution), the period within 2 %. docs/validation.md has the h/dp
// = 2.0 / 1.5 / 1.3 table with and without the NC pressure; on an H100 this configuration (the default wall rule,
// ShiftAdvNCPressWalls=difference) ran the 14 s (159,179 steps, 478 s with two other runs on the card) with H at
// 6.5 m -1.7 % from theory and no particle excluded (-0.3 % with ShiftAdvNCPressWalls=symmetric).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "case/loader.hpp"
#include "solver/simulation.hpp"
#include "support/wave_height.hpp"

namespace shoal {
namespace {

namespace fs = std::filesystem;

TEST(PistonWavesNcPressure, HeightAtSixAndAHalfMetresWithinFivePercentAtHOverDpOnePointFive) {
  const fs::path dir = fs::temp_directory_path() / ("shoal_piston_ncp_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  std::vector<std::pair<std::string, std::string>> set = {
      {"dp", "0.015"},         {"hdp", "1.5"},         {"StepAlgorithm", "symplectic"}, {"Shifting", "advanced"},
      {"ShiftAdvALE", "2"},    {"ShiftAdvNCPress", "1"}, {"TimeMax", "14"},             {"TimeOut", "7"}};
  if (const char* backend = std::getenv("SHOAL_TEST_BACKEND")) set.push_back({"backend", backend});
  Simulation sim(load_case(std::string(SHOAL_SOURCE_DIR) + "/cases/PistonWaves.xml", set));
  RunOptions opt;
  opt.out_dir = dir.string();
  opt.quiet = true;
  const RunSummary s = sim.run(opt);
  ASSERT_EQ(s.status, "finished") << s.message;
  EXPECT_EQ(s.fluid_final, s.fluid_initial);
  EXPECT_EQ(s.diagnostics.penetrations_max, 0u);
  const testing::WaveStats w = testing::zero_upcrossing_waves(dir / "gauges" / "eta_x6.5.csv", 7.6);
  ASSERT_GE(w.waves, 2);
  std::printf("advanced + ALE + NC pressure, dp 0.015, h/dp 1.5: x = 6.5 m: %d waves, H = %.4f m (%+.1f %% of 0.15), "
              "T = %.3f s\n", w.waves, w.height, 100 * (w.height / 0.15 - 1), w.period);
  EXPECT_NEAR(w.height, 0.15, 0.05 * 0.15);
  EXPECT_NEAR(w.period, 2.0, 0.02 * 2.0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace shoal
