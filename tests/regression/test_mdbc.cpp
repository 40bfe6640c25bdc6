// mDBC (English et al. 2022, shoal/physics/mdbc.hpp) against the hydrostatic solution p = rho0 g (H - z)
// (tests/data/validation/theory/hydrostatic_tank.md; Adami, Hu & Adams 2012): still water in the StillWater2D
// tank, with DBC and with mDBC side by side, issue 33's criteria:
//  - after settling (the outputs of t in [0.5, 1] s at dp 0.02, [1, 1.5] s at dp 0.01, averaged), the mean |p - rho0 g (H - z)| / (rho0 g H) of
//    the wall particles under the water (all layers of the floor, and of the side walls below the surface band)
//    and of the fluid (one support below the surface excluded, where kernel truncation lowers p) is within 1 %;
//    DBC's wall particles are no hydrostatic gauge (their density is whatever keeps the fluid away);
//  - the fluid-wall gap, the mean distance of the first fluid row from the wall face (floor and side walls), is
//    at most 0.6 dp with mDBC (the lattice starts at dp / 2, so 0.6 dp allows a tenth of dp of settling), and
//    DBC's gap is reported beside it.
// Both start hydrostatic (the case's rhopgradient). From a uniform rho0 start instead, mDBC's walls reflect the
// start's acoustic transient almost undamped (fluid error 19 % of rho0 g H over t in [1, 1.5] s at dp 0.02,
// against DBC's 2.8 %, whose walls absorb it; measured 2026-12-22): mDBC cases want the hydrostatic start.
// CI runs dp 0.02 (25 particles deep); the slow sibling dp 0.01.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "case/loader.hpp"
#include "shoal/physics/eos.hpp"
#include "solver/simulation.hpp"

namespace shoal {
namespace {

struct Hydrostatics {
  double wall_error = 0, fluid_error = 0;  // mean |p - rho0 g (H - z)| / (rho0 g H), averaged over the outputs
  double floor_gap = 0, side_gap = 0;      // in dp, averaged over the outputs
  std::size_t fluid_lost = 0;
  std::string boundary;
};

#ifdef SHOAL_SLOW_TEST
const char* const kDp = "0.01";
const char* const kTimeMax = "1.5";
const double kSettled = 1.0;  // the outputs from here on are averaged
#else
const char* const kDp = "0.02";
const char* const kTimeMax = "1.0";
const double kSettled = 0.5;
#endif

Hydrostatics still_water(const std::string& boundary, const std::string& start = "hydrostatic") {
  Simulation sim(load_case(std::string(SHOAL_SOURCE_DIR) + "/cases/StillWater2D.xml",
                           {{"dp", kDp}, {"TimeMax", kTimeMax}, {"TimeOut", "0.05"}, {"Boundary", boundary}, {"rhopgradient", start}}));
  const Constants& c = sim.setup().constants;
  const TaitEos eos(c.rho0, c.gamma, c.c0);
  const double H = 0.5, g = 9.81, W = 1.0, band = c.support(), dp = c.dp, scale = c.rho0 * g * H;
  Hydrostatics r;
  r.boundary = sim.terms().boundary;
  int outputs = 0;
  RunOptions opt;
  opt.output_without_files = true;
  opt.on_output = [&](double t, long, const Particles& p) {
    if (t < kSettled - 1e-9) return;
    double wall = 0, fluid = 0;
    int n_wall = 0, n_fluid = 0;
    double floor_min = 1e9, left_min = 1e9, right_max = -1e9;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3d& x = p.pos[i];
      const double err = std::abs(eos.pressure(p.rho[i]) - c.rho0 * g * (H - x.z)) / scale;
      if (p.type[i] != kFluid) {
        const bool floor = x.z < 0 && x.x > band && x.x < W - band;
        const bool side = (x.x < 0 || x.x > W) && x.z > 0 && x.z < H - band;
        if (floor || side) { wall += err; ++n_wall; }
        continue;
      }
      if (x.z < H - band) { fluid += err; ++n_fluid; }
      if (x.x > band && x.x < W - band) floor_min = std::min(floor_min, x.z);
      if (x.z > band && x.z < H - band) { left_min = std::min(left_min, x.x); right_max = std::max(right_max, x.x); }
    }
    // The first row: the particles within dp / 2 of the lowest (leftmost, rightmost) one.
    double floor_sum = 0, side_sum = 0;
    int n_floor = 0, n_side = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.type[i] != kFluid) continue;
      const Vec3d& x = p.pos[i];
      if (x.x > band && x.x < W - band && x.z < floor_min + dp / 2) { floor_sum += x.z; ++n_floor; }
      if (x.z > band && x.z < H - band) {
        if (x.x < left_min + dp / 2) { side_sum += x.x; ++n_side; }
        if (x.x > right_max - dp / 2) { side_sum += W - x.x; ++n_side; }
      }
    }
    r.wall_error += wall / n_wall;
    r.fluid_error += fluid / n_fluid;
    r.floor_gap += floor_sum / n_floor / dp;
    r.side_gap += side_sum / n_side / dp;
    ++outputs;
  };
  const RunSummary s = sim.run(opt);
  EXPECT_EQ(s.status, "finished") << s.message;
  EXPECT_GT(outputs, 5);
  r.fluid_lost = s.fluid_initial - s.fluid_final;
  r.wall_error /= outputs;
  r.fluid_error /= outputs;
  r.floor_gap /= outputs;
  r.side_gap /= outputs;
  std::printf("still water, dp %s, %s start, %s: wall pressure error %.3f %%, fluid %.3f %% of rho0 g H; gap to the floor "
              "%.3f dp, to the side walls %.3f dp; fluid lost %zu\n",
              kDp, start.c_str(), r.boundary.c_str(), 100 * r.wall_error, 100 * r.fluid_error, r.floor_gap, r.side_gap, r.fluid_lost);
  return r;
}

TEST(Mdbc, StillWaterWallsCarryTheHydrostaticPressureAndHoldTheFluid) {
  const Hydrostatics dbc = still_water("dbc");
  const Hydrostatics mdbc = still_water("mdbc");
  EXPECT_EQ(dbc.boundary, "DBC");
  EXPECT_EQ(mdbc.boundary, "mDBC (English2022, vel0)");
  EXPECT_EQ(mdbc.fluid_lost, 0u);
  EXPECT_LT(mdbc.wall_error, 0.01);
  EXPECT_LT(mdbc.fluid_error, 0.01);
  EXPECT_LE(mdbc.floor_gap, 0.6);
  EXPECT_LE(mdbc.side_gap, 0.6);
  // What mDBC is for: DBC's wall particles are no pressure gauge (measured 1.30 % at dp 0.02, against mDBC's
  // 0.52 %). DBC's gap is reported, not compared: from the hydrostatic start its walls hold their initial density
  // and the fluid keeps its dp / 2 (0.500 dp measured, as mDBC); DBC's gap of about h opens in flows, where the
  // wall density comes from continuity alone.
  EXPECT_LT(mdbc.wall_error, dbc.wall_error);
}

// Slip modes. A channel periodic along x between two walls (z = 0 and z = H), the water at rest at t = 0 and
// driven by a body force g along x, laminar viscosity nu: the start-up of plane Poiseuille flow, whose exact
// solution (e.g. Morris, Fox & Zhu 1997, J. Comput. Phys. 136, eq. 21, the series SPH papers check against) is
//   u(z, t) = g z (H - z) / (2 nu) - sum_{n odd} 4 g H^2 / (nu pi^3 n^3) sin(n pi z / H) exp(-n^2 pi^2 nu t / H^2)
// with no-slip walls, and u = g t everywhere with free-slip walls (no shear: the force accelerates the water as
// a block). Measured at t = 0.3 s (the steady profile's 86 %): the RMS of the fluid particles' u_x against the
// solution at their z, over the peak of the no-slip solution at that time.
struct ChannelFlow {
  double error = 0;                // RMS (u - u_exact) / max u_exact(t)
  double mean = 0, spread = 0;     // mean u_x and (max - min) u_x of the fluid, m/s
  std::string boundary;
};

ChannelFlow channel(const std::string& boundary, const std::string& slip) {
  const double H = 0.1, g = 0.4, nu = 0.01, t_end = 0.3;  // the case below: 0.06 m long, dp 0.005
  const std::string dp = "0.005";
  std::string xml = "<case name=\"channel\" dim=\"2\"><parameters>"
      "<parameter key=\"dp\" value=\"" + dp + "\"/><parameter key=\"hdp\" value=\"1.5\"/>"
      "<parameter key=\"gravity\" value=\"0.4 0 0\"/><parameter key=\"speedsound\" value=\"4\"/>"
      "<parameter key=\"ViscoTreatment\" value=\"laminar\"/><parameter key=\"Visco\" value=\"0.01\"/>"
      "<parameter key=\"StepAlgorithm\" value=\"symplectic\"/><parameter key=\"DensityDT\" value=\"fourtakas\"/>"
      "<parameter key=\"TimeMax\" value=\"0.3\"/><parameter key=\"TimeOut\" value=\"0.3\"/>"
      "<parameter key=\"Boundary\" value=\"" + boundary + "\"/>";
  if (!slip.empty()) xml += "<parameter key=\"SlipMode\" value=\"" + slip + "\"/>";
  // The domain ends at the upper wall's top face, so that the ghost nodes of its outer layer mirror inwards.
  xml += "</parameters><geometry><domain min=\"0 -0.02\" max=\"0.06 0.115\" periodic=\"x\"/>"
         "<solid min=\"0 -0.015\" max=\"0.06 0\"/><solid min=\"0 0.1\" max=\"0.06 0.115\"/>"
         "<fluid min=\"0 0\" max=\"0.06 0.1\"/></geometry></case>";
  Simulation sim(load_case_from_string(xml, "channel.xml"));
  ChannelFlow r;
  r.boundary = sim.terms().boundary;
  const double pi = 3.14159265358979323846;
  const auto exact = [&](double z, double t) {
    double u = g * z * (H - z) / (2 * nu);
    for (int n = 1; n < 200; n += 2)
      u -= 4 * g * H * H / (nu * pi * pi * pi * n * n * n) * std::sin(n * pi * z / H) * std::exp(-n * n * pi * pi * nu * t / (H * H));
    return u;
  };
  RunOptions opt;
  opt.output_without_files = true;
  bool seen = false;
  opt.on_output = [&](double t, long, const Particles& p) {
    if (t < t_end - 1e-9) return;
    seen = true;
    const double peak = exact(H / 2, t);
    double sq = 0, sum = 0, lo = 1e9, hi = -1e9;
    int n = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.type[i] != kFluid) continue;
      const double u = p.vel[i].x, e = (u - exact(p.pos[i].z, t)) / peak;
      sq += e * e;
      sum += u;
      lo = std::min(lo, u);
      hi = std::max(hi, u);
      ++n;
    }
    r.error = std::sqrt(sq / n);
    r.mean = sum / n;
    r.spread = hi - lo;
  };
  const RunSummary s = sim.run(opt);
  EXPECT_EQ(s.status, "finished") << s.message;
  EXPECT_TRUE(seen);
  EXPECT_EQ(s.fluid_initial, s.fluid_final);
  std::printf("channel, dp %s, %s: RMS error against start-up Poiseuille %.2f %% of its peak %.4f m/s; mean u %.4f m/s "
              "(free-slip: g t = %.4f), spread %.4f m/s\n", dp.c_str(), r.boundary.c_str(), 100 * r.error,
              exact(H / 2, t_end), r.mean, g * t_end, r.spread);
  return r;
}

TEST(Mdbc, NoSlipWallsGivePoiseuilleFlowAndFreeSlipWallsNoDrag) {
  const ChannelFlow noslip = channel("mdbc", "noslip");
  const ChannelFlow freeslip = channel("mdbc", "freeslip");
  const ChannelFlow vel0 = channel("mdbc", "");
  const ChannelFlow dbc = channel("dbc", "");
  EXPECT_EQ(noslip.boundary, "mDBC (English2022, no-slip)");
  EXPECT_EQ(freeslip.boundary, "mDBC (English2022, free-slip)");
  // No-slip: measured 1.28 % at dp 0.005 (20 particles across); 3 % allows the profile's discretisation by a
  // kernel 3 dp wide at the walls. vel0 and DBC (walls at rest at their own particles, below the interface: the
  // fluid slips over the first half row) measured 11.5 %: the bound is what the slip mode buys.
  EXPECT_LT(noslip.error, 0.03);
  EXPECT_GT(vel0.error, 0.03);
  EXPECT_GT(dbc.error, 0.03);
  // Free-slip: the mean within 2 % of g t (measured -0.6 %) and the profile flat to 2 % of it (0.25 %); with
  // no-slip walls the mean is 27 % of g t at this time and the spread 36 %.
  const double gt = 0.4 * 0.3;
  EXPECT_NEAR(freeslip.mean, gt, 0.02 * gt);
  EXPECT_LT(freeslip.spread, 0.02 * gt);
}

}  // namespace
}  // namespace shoal
