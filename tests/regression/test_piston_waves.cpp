// cases/PistonWaves.xml (H = 0.15 m, T = 2 s, d = 0.66 m, second order) at its default dp = 0.03 (H/dp = 5)
// for 14 s (label `slow`: test_regression_piston_waves_slow), checked two ways (1 and 2 below). Its CI-sized
// sibling (label `regression`: test_regression_piston_waves) runs the first 3 s and does check 2 on the rows of
// the reference gauges up to 3 s: the same run, so the same numbers, and any change in the physics shows there
// as in the whole run (the waves have reached x = 6 m by then).
//  1. Against theory (tests/data/validation/theory/piston_wavemaker_theory.md): the mean zero-up-crossing
//     height at x = 6.5 m over the waves after the ramp and the arrival of the wave train (t >= 7.6 s)
//     within 10 % of H. Why 10 %: at 5 particles per wave height WCSPH loses height to numerical
//     dissipation (we measure -6.5 %; -7 % before tank walls were laid out from their faces, 2026-12-20; DualSPHysics
//     5.4 loses 10.6 % on this set-up at this resolution, ../shared/reference/performance-anchors.md); the 5 %
//     target belongs to H/dp = 10 (docs/validation.md).
//     The period within 2 % (the piston's period is exact; the gauge's zero crossings are sampled at 0.02 s).
//  2. Against reference gauges: every gauge CSV equals tests/reference/PistonWaves/<gauge>.csv to 1e-3 (m or
//     m/s), so that any change in the physics shows up. The run is deterministic (gather loops, no atomics),
//     so on one machine the difference is zero; the tolerance only absorbs libm differences between
//     machines. A build with -DSHOAL_NATIVE=ON skips this comparison (and says so): its FMA contraction rounds
//     differently, and the particle noise of two differently rounded runs differs by ~2 mm in elevation after
//     14 s (measured 2026-12-19), which is not a change of the physics; the comparison against theory still runs.
//     To regenerate after an intended change (say why in the commit), in a build with SHOAL_NATIVE=OFF:
//         SHOAL_REGENERATE_REFERENCE=1 build/tests/test_regression_piston_waves
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "case/loader.hpp"
#include "solver/simulation.hpp"
#include "support/csv.hpp"
#include "support/wave_height.hpp"

namespace shoal {
namespace {

namespace fs = std::filesystem;

using testing::read_csv;

#ifdef SHOAL_SLOW_TEST
constexpr const char* kSeconds = "14";
#else
constexpr const char* kSeconds = "3";
#endif

class PistonWaves : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("shoal_piston_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    Simulation sim(load_case(std::string(SHOAL_SOURCE_DIR) + "/cases/PistonWaves.xml",
                             {{"TimeMax", kSeconds}, {"TimeOut", "7"}}));
    RunOptions opt;
    opt.out_dir = dir_.string();
    opt.quiet = true;
    summary_ = sim.run(opt);
  }
  static fs::path dir_;
  static RunSummary summary_;
};
fs::path PistonWaves::dir_;
RunSummary PistonWaves::summary_;

#ifdef SHOAL_SLOW_TEST  // the waves after the ramp need the whole run
TEST_F(PistonWaves, HeightAtSixAndAHalfMetresMatchesTheory) {
  ASSERT_EQ(summary_.status, "finished") << summary_.message;
  EXPECT_EQ(summary_.fluid_final, summary_.fluid_initial);
  const testing::WaveStats w = testing::zero_upcrossing_waves(dir_ / "gauges" / "eta_x6.5.csv", 7.6);
  ASSERT_GT(w.samples, 600u);
  ASSERT_GE(w.waves, 2);
  const double height = w.height, period = w.period;
  std::printf("x = 6.5 m: %d waves, H = %.4f m (%+.1f %% of 0.15), T = %.3f s\n", w.waves, height,
              100 * (height / 0.15 - 1), period);
  EXPECT_NEAR(height, 0.15, 0.10 * 0.15);
  EXPECT_NEAR(period, 2.0, 0.02 * 2.0);
}
#endif

TEST_F(PistonWaves, GaugesEqualTheReferenceFiles) {
  ASSERT_EQ(summary_.status, "finished") << summary_.message;
  const fs::path ref = fs::path(SHOAL_SOURCE_DIR) / "tests" / "reference" / "PistonWaves";
  const bool regenerate = std::getenv("SHOAL_REGENERATE_REFERENCE") != nullptr;
#ifdef SHOAL_NATIVE_BUILD
  GTEST_SKIP() << "built with -DSHOAL_NATIVE=ON: the reference gauges are of the portable build (FMA contraction "
                  "rounds differently); configure with -DSHOAL_NATIVE=OFF to compare (and to regenerate) them";
#endif
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(dir_ / "gauges")) {
    const fs::path mine = entry.path(), theirs = ref / entry.path().filename();
    if (regenerate) {
#ifndef SHOAL_SLOW_TEST
      GTEST_SKIP() << "the references are the whole run's: regenerate with test_regression_piston_waves_slow";
#endif
      fs::create_directories(ref);
      fs::copy_file(mine, theirs, fs::copy_options::overwrite_existing);
      continue;
    }
    ASSERT_TRUE(fs::exists(theirs)) << theirs << " missing: regenerate (see the header of this test)";
    std::string h1, h2;
    const auto a = read_csv(mine, &h1), b = read_csv(theirs, &h2);
    EXPECT_EQ(h1, h2) << mine;
#ifdef SHOAL_SLOW_TEST
    ASSERT_EQ(a.size(), b.size()) << mine;
#else  // the rows of the first seconds: every sample the shorter run wrote, up to the reference's own last
    ASSERT_GT(a.size(), 100u) << mine;
    ASSERT_LT(a.size(), b.size()) << mine;
#endif
    double worst = 0;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
      for (std::size_t j = 0; j < a[i].size() && j < b[i].size(); ++j)
        if (std::isfinite(b[i][j])) worst = std::max(worst, std::abs(a[i][j] - b[i][j]));
    EXPECT_LE(worst, 1e-3) << mine.filename() << ": largest difference " << worst;
    ++compared;
  }
  if (regenerate) GTEST_SKIP() << "references regenerated in " << ref;
  EXPECT_EQ(compared, 7);
}

}  // namespace
}  // namespace shoal
