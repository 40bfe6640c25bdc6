// 2D dam break against the Koshizuka & Oka (1996) surge-front data as shipped with DualSPHysics for this
// very geometry (a = 1 m column, n^2 = 2, 4 m tank):
//   tests/data/validation/dambreak2d_surge_front_DualSPHysics_EXP_KO1996.csv (Z = x/a against T = t sqrt(2g/a)).
// Tolerances (validation README): |dZ| <= 0.15 for T <= 3 is the working threshold, with the customary time
// shift of the simulation for the experiment's gate-removal delay, dT = 0.2 (the README allows "up to
// about 0.2"; Lethe uses 0.175). Unshifted, the front must lead by less than DualSPHysics 5.4 does on the
// same case (0.34 at dp = 0.01, ../shared/reference/performance-anchors.md).
// Resolution dp = 0.02 (a/dp = 50) so that the test fits CI; the case file is the shipped one.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "case/loader.hpp"
#include "measure/surge_front.hpp"
#include "solver/simulation.hpp"

namespace shoal {
namespace {

struct Curve { std::vector<double> t, z; };

Curve load_reference(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  Curve c;
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) { header = true; continue; }
    std::stringstream ss(line);
    double t_s, x_m, t, z;
    char comma;
    ss >> t_s >> comma >> x_m >> comma >> t >> comma >> z;
    c.t.push_back(t);
    c.z.push_back(z);
  }
  return c;
}

double interpolate(const Curve& c, double t) {
  for (std::size_t i = 1; i < c.t.size(); ++i)
    if (t <= c.t[i]) return c.z[i - 1] + (c.z[i] - c.z[i - 1]) * (t - c.t[i - 1]) / (c.t[i] - c.t[i - 1]);
  return c.z.back();
}

TEST(DamBreak2D, SurgeFrontFollowsKoshizukaOka) {
  const Curve ref = load_reference(std::string(SHOAL_VALIDATION_DIR) +
                                   "/dambreak2d_surge_front_DualSPHysics_EXP_KO1996.csv");
  ASSERT_GT(ref.t.size(), 5u);
  const double a = 1.0, g = 9.81, t_scale = std::sqrt(2 * g / a);
  Simulation sim(load_case(std::string(SHOAL_SOURCE_DIR) + "/cases/DamBreak2D.xml",
                           {{"dp", "0.02"}, {"TimeMax", std::to_string(3.05 / t_scale)}, {"TimeOut", "0.02"}}));
  const double dp = sim.setup().constants.dp;
  constexpr double kShift = 0.2;
  std::vector<double> err;
  double worst = 0, worst_t = 0, lead_unshifted = 0;
  RunOptions opt;
  opt.output_without_files = true;
  opt.on_output = [&](double t, long, const Particles& p) {
    const double T = t * t_scale;
    if (T < ref.t.front() || T + kShift > 3.0) return;
    const double z = surge_front_x(p, 1.5 * dp, 2) / a;
    const double dz = z - interpolate(ref, T + kShift);
    lead_unshifted = std::max(lead_unshifted, z - interpolate(ref, T));
    err.push_back(dz);
    if (std::abs(dz) > std::abs(worst)) { worst = dz; worst_t = T; }
  };
  const RunSummary s = sim.run(opt);
  ASSERT_EQ(s.status, "finished") << s.message;
  ASSERT_GT(err.size(), 10u);
  double rms = 0;
  for (double e : err) rms += e * e;
  rms = std::sqrt(rms / err.size());
  std::printf("surge front vs Koshizuka & Oka (shift dT = %.2f): worst dZ = %+.3f at T = %.2f, RMS %.3f over %zu "
              "samples; unshifted max lead %.3f\n", kShift, worst, worst_t, rms, err.size(), lead_unshifted);
  EXPECT_LE(std::abs(worst), 0.15) << "worst at T = " << worst_t;
  EXPECT_LT(lead_unshifted, 0.34);
  EXPECT_EQ(s.excluded_density + s.excluded_position, 0u);
}

}  // namespace
}  // namespace shoal

namespace shoal {
namespace {

// Determinism (DESIGN 5): the same inputs, backend and thread count give bit-identical output.
TEST(DamBreak2D, TwoRunsAreIdentical) {
  const auto run = [] {
    Simulation sim(load_case(std::string(SHOAL_SOURCE_DIR) + "/cases/DamBreak2D.xml", {{"dp", "0.04"}}));
    RunOptions opt;
    opt.max_steps = 400;
    sim.run(opt);
    return sim.particles();
  };
  const Particles a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  // Mass is carried by particles of constant mass: exactly conserved while none is excluded.
  EXPECT_EQ(a.count(kFluid), 25u * 50u);  // every generated fluid particle is still there

  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.id[i], b.id[i]);
    ASSERT_EQ(a.pos[i].x, b.pos[i].x);
    ASSERT_EQ(a.pos[i].z, b.pos[i].z);
    ASSERT_EQ(a.vel[i].x, b.vel[i].x);
    ASSERT_EQ(a.vel[i].z, b.vel[i].z);
    ASSERT_EQ(a.rho[i], b.rho[i]);
  }
}

}  // namespace
}  // namespace shoal
