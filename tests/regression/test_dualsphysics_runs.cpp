// Issue 36: DualSPHysics case definitions run as the Shoal cases they describe.
// A. The wave tank. tests/data/PistonWaves_Def.xml is cases/PistonWaves.xml written
// in DualSPHysics' layout (<wavepaddles><piston> on the mk of a drawn paddle, <dampingzone>, <swl> and
// <velocity> gauges); tests/unit/test_dualsphysics.cpp shows that both files give the same paddle motion,
// damping, gauges and fluid and paddle particles (the fixed walls differ by 0.01 m where the lattice cannot
// follow Shoal's tank: the far wall inside the damping zone and the wall behind the paddle).
//  - slow (test_regression_dualsphysics_slow): both cases at dp 0.03 for 10 s (five waves past x = 6.5 m);
//    every elevation gauge of the DualSPHysics case within 5 % of H = 0.15 m (7.5 mm) of the Shoal case's at every
//    sample. Why 5 %: the two runs differ only by those walls, and over 10 s they differ by at most 3.0-5.8 mm
//    (2.0-3.9 % of H, growing with time as the reflections from the walls that differ come in; 2.4 mm by 6 s;
//    measured 2026-12-22); a paddle that did not move or moved wrong differs by the wave itself (75 mm).
//  - CI sibling (test_regression_dualsphysics): the DualSPHysics case alone at dp 0.06 for 3.2 s (the
//    ramp, the first trough and crest at x = 2 m): the paddle particles stand exactly where the paddle's motion puts
//    them, and the crest at x = 2 m is at least half of the 0.15-m design height (the ramp has brought the paddle to
//    full stroke; at this coarse dp the measured crest is given below), so that a paddle drawn on the lattice
//    that does not move, or moves the wrong particles, fails here as in the slow test.
// B. The dam break (DamBreakVal2D below).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <map>

#include "case/loader.hpp"
#include "case/motion.hpp"
#include "measure/surge_front.hpp"
#include "solver/simulation.hpp"
#include "support/csv.hpp"

namespace shoal {
namespace {

namespace fs = std::filesystem;
using testing::read_csv;

const std::string kDsph = std::string(SHOAL_SOURCE_DIR) + "/tests/data/PistonWaves_Def.xml";
const std::string kShoal = std::string(SHOAL_SOURCE_DIR) + "/cases/PistonWaves.xml";

fs::path run_case(const std::string& file, const std::string& tag, const std::vector<std::pair<std::string, std::string>>& set,
                  std::map<std::uint32_t, Vec3d>* paddle_start = nullptr, std::map<std::uint32_t, Vec3d>* paddle_end = nullptr,
                  double* paddle_x = nullptr) {
  const fs::path dir = fs::temp_directory_path() / ("shoal_dsph_piston_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const CaseSpec spec = load_case(file, set);
  Simulation sim(spec);
  const Particles& p0 = sim.particles();
  for (std::size_t i = 0; i < p0.size(); ++i)
    if (paddle_start && p0.type[i] == kMovingBound) (*paddle_start)[p0.id[i]] = p0.pos[i];
  RunOptions opt;
  opt.out_dir = dir.string();
  opt.quiet = true;
  opt.on_output = [&](double t, long, const Particles& p) {
    if (!paddle_end) return;
    paddle_end->clear();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.type[i] == kMovingBound) (*paddle_end)[p.id[i]] = p.pos[i];
    if (paddle_x) *paddle_x = evaluate_motion(spec.motions[0], t).displacement.x;
  };
  const RunSummary s = sim.run(opt);
  EXPECT_EQ(s.status, "finished") << s.message;
  EXPECT_EQ(s.fluid_final, s.fluid_initial) << file;
  return dir;
}

#ifdef SHOAL_SLOW_TEST
TEST(DualSphysicsPiston, GaugesFollowTheShoalCase) {
  const std::vector<std::pair<std::string, std::string>> set = {{"TimeMax", "10"}, {"TimeOut", "10"}};
  const fs::path a = run_case(kDsph, "dsph", set), b = run_case(kShoal, "shoal", set);
  for (const char* g : {"eta_x2", "eta_x5", "eta_x6", "eta_x6.5", "eta_x7", "eta_x10"}) {
    const auto u = read_csv(a / "gauges" / (std::string(g) + ".csv")), w = read_csv(b / "gauges" / (std::string(g) + ".csv"));
    ASSERT_GT(u.size(), 400u) << g;
    ASSERT_EQ(u.size(), w.size()) << g;
    double worst = 0;
    for (std::size_t i = 0; i < u.size(); ++i) {
      // the same samples: a gauge samples at the first step past its time, and the two runs' steps differ by up
      // to one (1.8e-4 s measured; the wave moves the surface by under 0.05 mm in that time)
      ASSERT_NEAR(u[i][0], w[i][0], 1e-3) << g << " row " << i;
      if (std::isfinite(u[i][1]) && std::isfinite(w[i][1])) worst = std::max(worst, std::abs(u[i][1] - w[i][1]));
    }
    std::printf("%s: the DualSPHysics-format case differs from the Shoal case by at most %.2f mm over 10 s\n", g,
                1000 * worst);
    EXPECT_LT(worst, 0.05 * 0.15) << g;
  }
  fs::remove_all(a);
  fs::remove_all(b);
}
#else
TEST(DualSphysicsPiston, PaddleMovesAndMakesTheWave) {
  std::map<std::uint32_t, Vec3d> start, end;
  double x = 0;
  const fs::path dir = run_case(kDsph, "ci", {{"dp", "0.06"}, {"TimeMax", "3.2"}, {"TimeOut", "3.2"}}, &start, &end, &x);
  ASSERT_FALSE(start.empty());
  ASSERT_EQ(end.size(), start.size());
  EXPECT_GT(std::abs(x), 0.01);  // the paddle is away from its rest position at 3.2 s
  for (const auto& [id, p] : start) {
    EXPECT_NEAR(end[id].x, p.x + x, 1e-9) << id;
    EXPECT_EQ(end[id].z, p.z) << id;
  }
  const auto eta = read_csv(dir / "gauges" / "eta_x2.csv");
  ASSERT_GT(eta.size(), 100u);
  double crest = -1e9;
  for (const auto& r : eta) if (std::isfinite(r[1])) crest = std::max(crest, r[1] - eta.front()[1]);
  std::printf("paddle at %+.4f m at t = 3.2 s; first crest at x = 2 m: %.1f mm above the start\n", x, 1000 * crest);
  EXPECT_GT(crest, 0.5 * 0.075);
  fs::remove_all(dir);
}
#endif

// B. DualSPHysics' own 2D validation dam break, CaseDambreakVal2D_Def.xml (read from ../shared; skipped without
// it), run with its own parameters against cases/DamBreak2D.xml with one wall layer, the same case in Shoal's
// format: GenCase's lattice puts the walls on nodes (x = 0, z = 0) and the water from one dp off them, Shoal's
// generator the walls dp/2 outside the faces and the water from dp/2: the DualSPHysics case is Shoal's moved by
// (dp/2, dp/2), but for the far wall, which the front meets only at x = 4 m. The fronts (the connected
// water's leading edge, measure/surge_front.hpp), less that shift, are compared over the surge, T = t sqrt(2g/a)
// up to 2.0 (the front near x = 2.8 m). The tolerance is the spread of two runs of the same physics that differ
// only in rounding: Shoal's case against itself moved by 0.3 dp inside the same domain (Shoal keeps positions from
// the domain's corner: every position rounds differently from the first step on), with the example's h,
// sqrt(2) dp. The DualSPHysics case must stay within three times that spread (one pair is one sample of it) or
// 0.05 dp, should the spread be smaller. Measured (2026-12-22): dp 0.04, 0.04 mm against a spread of 0.09 mm;
// dp 0.01 (slow), 0.15 mm against 0.14 mm (with the Shoal case's own h, 1.4142 dp: 0.32 mm against 0.15). Before the drawn walls took Shoal's rule for their
// starting density (case/generate.cpp), the floor beyond the column started hydrostatic and the front differed
// by 5.9 mm at dp 0.04 (3 times the bound): a difference of the generators that this test sees.
std::string dsph_examples() {
  if (const char* d = std::getenv("SHOAL_DSPH_CASES")) return d;
  return std::string(SHOAL_SOURCE_DIR) + "/../shared/dualsphysics-cases";
}

std::string shoal_dambreak(double shift) {
  std::ifstream in(std::string(SHOAL_SOURCE_DIR) + "/cases/DamBreak2D.xml");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string xml = ss.str();
  const auto a = xml.find("<geometry>"), b = xml.find("</geometry>");
  char geo[640];
  std::snprintf(geo, sizeof geo,
                "<geometry><domain min=\"%.17g 0 %.17g\" max=\"%.17g 0 %.17g\"/>"
                "<tank min=\"%.17g 0 %.17g\" max=\"%.17g 0 %.17g\" layers=\"1\" top=\"open\"/>"
                "<fluid min=\"%.17g 0 %.17g\" max=\"%.17g 0 %.17g\"/>",
                -0.1, -0.1, 4.1, 3.5, shift, shift, 4 + shift, 3 + shift, shift, shift,
                1 + shift, 2 + shift);
  return xml.substr(0, a) + geo + xml.substr(b);
}

std::vector<double> fronts(const CaseSpec& spec, double dp, double shift) {
  Simulation sim(spec);
  EXPECT_NEAR(sim.setup().constants.dp, dp, 1e-12);
  std::vector<double> f;
  RunOptions opt;
  opt.output_without_files = true;
  opt.quiet = true;
  opt.on_output = [&](double, long, const Particles& p) { f.push_back(surge_front_x(p, 1.5 * dp, 2) - shift); };
  const RunSummary s = sim.run(opt);
  EXPECT_EQ(s.status, "finished") << s.message;
  EXPECT_EQ(s.excluded_density + s.excluded_position, 0u) << spec.file;
  return f;
}

TEST(DamBreakVal2D, FrontFollowsTheShoalCase) {
  const std::string file = dsph_examples() + "/CaseDambreakVal2D_Def.xml";
  if (!fs::exists(file)) GTEST_SKIP() << file << " is absent (set SHOAL_DSPH_CASES to ../shared/dualsphysics-cases)";
#ifdef SHOAL_SLOW_TEST
  const double dp = 0.01;  // the example's own
#else
  const double dp = 0.04;
#endif
  const double t_end = 2.0 / std::sqrt(2 * 9.81);
  char dps[32], ts[32];
  std::snprintf(dps, sizeof dps, "%.17g", dp);
  std::snprintf(ts, sizeof ts, "%.17g", t_end);
  const std::vector<std::pair<std::string, std::string>> set = {{"dp", dps}, {"TimeMax", ts}, {"TimeOut", "0.01"}};
  const std::vector<double> d = fronts(load_case(file, set), dp, 0.5 * dp);
  auto shoal_set = set;  // h as the example's coefh 1 gives it, sqrt(2) dp (the Shoal case writes 1.4142)
  shoal_set.push_back({"hdp", "1.4142135623730951"});
  const std::vector<double> s = fronts(load_case_from_string(shoal_dambreak(0), "DamBreak2D_1layer.xml", shoal_set), dp, 0);
  const std::vector<double> r =
      fronts(load_case_from_string(shoal_dambreak(0.3 * dp), "DamBreak2D_moved.xml", shoal_set), dp, 0.3 * dp);
  ASSERT_EQ(d.size(), s.size());
  ASSERT_EQ(r.size(), s.size());
  ASSERT_GT(s.size(), 10u);
  double worst = 0, spread = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    worst = std::max(worst, std::abs(d[i] - s[i]));
    spread = std::max(spread, std::abs(r[i] - s[i]));
  }
  std::printf("dp %.3f: front of the DualSPHysics case vs the Shoal case: max %.2f mm over %zu samples; "
              "spread of two Shoal runs (moved by 0.3 dp): %.2f mm; front at the end %.3f m\n",
              dp, 1000 * worst, s.size(), 1000 * spread, s.back());
  EXPECT_GT(s.back(), 2.5);  // the surge has run
  EXPECT_LE(worst, std::max(3 * spread, 0.05 * dp));
}

}  // namespace
}  // namespace shoal
