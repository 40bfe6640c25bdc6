// Wavemaker, motions, damping and gauges. References: the worked table of the piston theory
// (tests/data/validation/theory/piston_wavemaker_table.csv, from the Biesel/Madsen formulas), calculus
// (velocity = d displacement/dt), the damping formula of the DualSPHysics reference §9.3, and exact
// properties of the Shepard-normalised gauges.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "case/loader.hpp"
#include "shoal/core/error.hpp"
#include "measure/gauges.hpp"
#include "case/motion.hpp"
#include "solver/simulation.hpp"
#include "support/test_cases.hpp"

namespace shoal {
namespace {

TEST(Piston, MatchesTheTheoryTable) {
  std::ifstream in(std::string(SHOAL_VALIDATION_DIR) + "/theory/piston_wavemaker_table.csv");
  ASSERT_TRUE(in);
  std::string line;
  bool header = false;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) { header = true; continue; }
    std::stringstream ss(line);
    std::vector<double> v;
    std::string tok;
    while (std::getline(ss, tok, ',')) v.push_back(std::stod(tok));
    // d, T, H, k, L, kd, c, H/S0, S0, amp1, amp2, ...
    PistonWave w;
    w.depth = v[0]; w.period = v[1]; w.height = v[2]; w.order = 2;
    w.derive();
    // The table is printed to 4-6 significant digits: compare to 1e-3 relative (amp2 to 1e-6 m absolute).
    EXPECT_NEAR(w.k, v[3], 1e-3 * v[3]) << line;
    EXPECT_NEAR(w.wavelength(), v[4], 1e-3 * v[4]);
    EXPECT_NEAR(w.m1, v[7], 1e-3 * v[7]);
    EXPECT_NEAR(w.stroke, v[8], 1e-3 * v[8]);
    EXPECT_NEAR(w.a2, v[10], 1e-6 + 1e-3 * std::abs(v[10]));
    ++rows;
  }
  EXPECT_GE(rows, 10);
}

TEST(Piston, MotionIsTheFormulaAfterTheRamp) {
  PistonWave w;
  w.height = 0.15; w.period = 2; w.depth = 0.66; w.order = 2; w.ramp_periods = 1;
  w.derive();
  for (double t = 2.0; t < 12; t += 0.137) {
    double x, v;
    w.motion(t, x, v);
    const double th = w.omega * t;
    EXPECT_NEAR(x, 0.5 * w.stroke * std::sin(th) + w.a2 * std::sin(2 * th), 1e-14);
    EXPECT_NEAR(v, 0.5 * w.stroke * w.omega * std::cos(th) + 2 * w.omega * w.a2 * std::cos(2 * th), 1e-13);
  }
}

TEST(Piston, RampIsSmoothAndVelocityIsTheDerivative) {
  PistonWave w;
  w.height = 0.15; w.period = 2; w.depth = 0.66; w.order = 2; w.ramp_periods = 1; w.start = 0.5;
  w.derive();
  double x0, v0;
  w.motion(0.5, x0, v0);
  EXPECT_EQ(x0, 0.0);
  EXPECT_EQ(v0, 0.0);
  for (double t = 0.3; t < 5; t += 0.01) {
    double xm, vm, xp, vp, x, v;
    const double e = 1e-6;
    w.motion(t - e, xm, vm);
    w.motion(t + e, xp, vp);
    w.motion(t, x, v);
    EXPECT_NEAR(v, (xp - xm) / (2 * e), 1e-6) << "t = " << t;
  }
  EXPECT_TRUE(w.within_madsen_limit());
  EXPECT_NEAR(w.ursell(), 10.7, 0.1);  // the reference's H L^2 / d^3 for this case
}

// A train with a ramp down (rampdown): the paddle returns to its mean position and stops there at rest, its
// velocity stays the derivative of its displacement through both ramps, and active absorption's target elevation
// (target_elevation) ramps down with it.
TEST(Piston, TrainRampsDownToRestAtItsMeanPosition) {
  MotionSpec m;
  m.kind = MotionSpec::Kind::Piston;
  PistonWave& w = m.piston;
  w.height = 0.04; w.period = 1.5; w.depth = 0.3; w.order = 1; w.ramp_periods = 1; w.rampdown_periods = 1;
  w.start = 0.2; w.duration = 4.5;
  w.derive();
  double x, v;
  for (double t = 0; t < 6; t += 0.01) {
    double xm, vm, xp, vp;
    const double e = 1e-6;
    w.motion(t - e, xm, vm);
    w.motion(t + e, xp, vp);
    w.motion(t, x, v);
    EXPECT_NEAR(v, (xp - xm) / (2 * e), 1e-6) << "t = " << t;
    EXPECT_LE(std::abs(x), 0.5 * w.stroke + 1e-15);
  }
  w.motion(w.start + 3.0, x, v);  // between the ramps: the full stroke
  EXPECT_NEAR(x, 0.5 * w.stroke * std::sin(w.omega * 3.0), 1e-15);
  w.motion(w.start + w.duration - 1e-9, x, v);
  EXPECT_NEAR(x, 0.0, 1e-12);
  EXPECT_NEAR(v, 0.0, 1e-12);
  w.motion(w.start + w.duration + 1, x, v);
  EXPECT_EQ(x, 0.0);
  EXPECT_EQ(v, 0.0);
  EXPECT_NEAR(target_elevation(m, 0.05, w.start + w.duration - 0.01), 0.0, 1e-6);
  EXPECT_NEAR(std::abs(target_elevation(m, 0.0, w.start + 2.25)), 0.02, 1e-12);
  for (double x : {0.05, 0.3, 1.1})  // between the ramps: the first-order wave travelling away from the paddle
    for (double t = w.start + 1.5; t < w.start + 3.0; t += 0.1)
      EXPECT_NEAR(target_elevation(m, x, t), 0.02 * std::cos(w.k * x - w.omega * (t - w.start)), 1e-12) << x << " " << t;
  // The loader: rampdown needs a duration that holds both ramps.
  const std::string base = testing::tank_case_2d(0.4, 0.2, 0.02);
  for (const auto& [attrs, words] : std::vector<std::pair<std::string, std::string>>{
           {R"(ramp="1" rampdown="1")", "'rampdown' needs a 'duration'"},
           {R"(ramp="1" rampdown="1" duration="2")", "shorter than the two ramps"}}) {
    std::string bad = base;
    bad.insert(bad.find("<geometry>"), "<motions><piston name=\"p\" height=\"0.04\" period=\"1.5\" depth=\"0.2\" " +
                                           attrs + "/></motions>");
    try {
      load_case_from_string(bad, "m.xml");
      ADD_FAILURE() << attrs;
    } catch (const CaseError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("m.xml"), std::string::npos) << e.what();
    }
  }
}

// The flap's transfer function against Biesel's general one, H/S0 = 4 sinh(kd) k int_{-d}^{0} f(z) cosh(k(d + z)) dz
// / (sinh 2kd + 2kd) for a paddle whose stroke at depth z is S0 f(z) (Dean & Dalrymple 1991, sec. 6.2): f = 1 is the
// piston (checked against m1 to 1e-12 here, so the quadrature is right), f = 1 + z/d the flap hinged at the bottom.
// Integrated by Simpson's rule with 2,000 panels (error ~1e-13), not through the closed form under test; and its
// limits: kd/2 in shallow water (half the piston's kd) and 2 (1 - 1/kd) -> 2 in deep water (the piston's 2 tanh kd
// comes sooner: a flap moves less water at depth).
TEST(Flap, TransferFunctionIsBieselsForALinearStrokeProfile) {
  for (const double period : {0.6, 1.2, 2.0, 4.0, 12.0}) {
    PistonWave piston, flap;
    piston.height = flap.height = 0.05;
    piston.period = flap.period = period;
    piston.depth = flap.depth = 0.3;
    piston.order = flap.order = 1;
    flap.flap = true;
    piston.derive();
    flap.derive();
    const double k = flap.k, d = flap.depth, kd = k * d;
    const auto biesel = [&](auto profile) {
      const int n = 2000;
      const double h = d / n;
      double sum = 0;
      for (int i = 0; i <= n; ++i) {
        const double z = -d + i * h, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        sum += w * profile(z) * std::cosh(k * (d + z));
      }
      return 4 * std::sinh(kd) * k * sum * h / 3 / (std::sinh(2 * kd) + 2 * kd);
    };
    EXPECT_NEAR(piston.m1, biesel([](double) { return 1.0; }), 1e-12) << "T " << period;
    EXPECT_NEAR(flap.m1, biesel([&](double z) { return 1 + z / d; }), 1e-12) << "T " << period;
    EXPECT_NEAR(flap.stroke, 0.05 / flap.m1, 1e-15);
    EXPECT_EQ(flap.a2, 0.0);  // first order only
    if (kd < 0.2) {
      EXPECT_NEAR(flap.m1 / (kd / 2), 1, 0.01) << "shallow water, kd " << kd;
    }
    if (kd > 3) {
      EXPECT_NEAR(flap.m1 / (2 * (1 - 1 / kd)), 1, 0.02) << "deep water, kd " << kd;
    }
  }
}

// A flap turns about its hinge so that its face crosses the still-water level at the stroke's displacement, and
// every particle moves at the velocity of its point of the turning paddle (the derivative of its position).
TEST(Flap, TurnsAboutItsHingeAndMovesItsParticlesRigidly) {
  MotionSpec m;
  m.kind = MotionSpec::Kind::Piston;
  PistonWave& w = m.piston;
  w.flap = true;
  w.height = 0.05; w.period = 1.2; w.depth = 0.3; w.order = 1; w.ramp_periods = 1;
  w.derive();
  m.hinge = Vec3d(0.4, 0, 0.1);
  const Vec3d face_at_swl(0.4, 0, 0.4), back_low(0.34, 0, 0.11);
  for (double t = 0; t < 3; t += 0.05) {
    double x, v;
    w.motion(t, x, v);
    const RigidPose p = evaluate_motion(m, t).pose();
    Vec3d pos, vel;
    place_rigid(p, face_at_swl, pos, vel);
    // the face through the hinge crosses z = hinge + d at x = hinge + X
    const Vec3d along = pos - m.hinge;
    EXPECT_NEAR(m.hinge.x + along.x / along.z * w.depth, 0.4 + x, 1e-12) << t;
    EXPECT_NEAR(norm(along), w.depth, 1e-12);  // a rigid turn keeps distances to the hinge
    for (const Vec3d& o : {face_at_swl, back_low}) {
      const double e = 1e-6;
      Vec3d pm, pp, vm, vv;
      place_rigid(evaluate_motion(m, t - e).pose(), o, pm, vm);
      place_rigid(evaluate_motion(m, t + e).pose(), o, pp, vm);
      place_rigid(evaluate_motion(m, t).pose(), o, pos, vv);
      EXPECT_NEAR(norm(vv - (pp - pm) * (0.5 / e)), 0.0, 1e-7) << t;
      EXPECT_NEAR(norm(unplace_rigid(evaluate_motion(m, t).pose(), pos) - o), 0.0, 1e-14);
      EXPECT_EQ(pos.y, 0.0);  // 2D: the particles stay in the plane
    }
  }
  // A translating pose places a particle exactly as origin + displacement (the numbers of every piston run).
  const RigidPose shift{Vec3d(0.1, 0, 0.3), Vec3d(1, 0, 0), Vec3d(), Vec3d(), 0, 0};
  Vec3d pos, vel;
  place_rigid(shift, Vec3d(0.7, 0, 0.05), pos, vel);
  EXPECT_EQ(pos.x, 0.7 + 0.1);
  EXPECT_EQ(pos.z, 0.05 + 0.3);
  EXPECT_EQ(vel.x, 1.0);
}

// <flap> in the loader: its words and its refusals.
TEST(Flap, LoaderReadsItAndRefusesWhatItCannotDo) {
  const std::string base = testing::tank_case_2d(0.4, 0.2, 0.02);
  const auto with = [&](const std::string& motion) {
    std::string xml = base;
    xml.insert(xml.find("<geometry>"), "<motions>" + motion + "</motions>");
    return xml;
  };
  const CaseSpec ok = load_case_from_string(
      with(R"(<flap name="f" hinge="0 0" height="0.02" period="1" depth="0.2" ramp="1"/>)"), "f.xml");
  ASSERT_EQ(ok.motions.size(), 1u);
  EXPECT_TRUE(ok.motions[0].piston.flap);
  EXPECT_EQ(ok.motions[0].piston.order, 1);
  EXPECT_NE(describe_motion(ok.motions[0]).find("flap"), std::string::npos);
  for (const auto& [motion, words] : std::vector<std::pair<std::string, std::string>>{
           {R"(<flap name="f" height="0.02" period="1" depth="0.2"/>)", "missing attribute 'hinge'"},
           {R"(<flap name="f" hinge="0 0" height="0.02" period="1" depth="0.2" order="2"/>)", "second-order"},
           {R"(<flap name="f" hinge="0 0" height="0.02" period="1" depth="0.2" direction="0 0 1"/>)", "horizontal"},
           {R"(<flap name="f" hinge="0 0" height="0.02" period="1" depth="0.2"><awas offset="0.05" zmin="0.1" zmax="0.3"/></flap>)",
            "<piston> only"},
           {R"(<flap name="f" hinge="0 0" height="0.02" period="1" depth="0.2" wave="irregular"/>)", "wave"}}) {
    try {
      load_case_from_string(with(motion), "f.xml");
      ADD_FAILURE() << motion;
    } catch (const CaseError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("f.xml"), std::string::npos) << e.what();
    }
  }
}

TEST(Motion, SinusoidalAndTimeSeries) {
  MotionSpec s;
  s.kind = MotionSpec::Kind::Sinusoidal;
  s.amplitude = Vec3d(0.1, 0, 0.02);
  s.frequency = 0.5;
  const BodyState a = evaluate_motion(s, 0.5);
  EXPECT_NEAR(a.displacement.x, 0.1 * std::sin(kPi * 0.5), 1e-15);
  EXPECT_NEAR(a.velocity.z, 0.02 * kPi * std::cos(kPi * 0.5), 1e-15);
  MotionSpec ts;
  ts.kind = MotionSpec::Kind::TimeSeries;
  ts.times = {0, 1, 3};
  ts.displacements = {Vec3d(0, 0, 0), Vec3d(1, 0, 0), Vec3d(1, 0, 2)};
  EXPECT_NEAR(evaluate_motion(ts, 0.25).displacement.x, 0.25, 1e-15);
  EXPECT_NEAR(evaluate_motion(ts, 2).displacement.z, 1.0, 1e-15);
  EXPECT_NEAR(evaluate_motion(ts, 2).velocity.z, 1.0, 1e-15);
  EXPECT_NEAR(evaluate_motion(ts, 9).displacement.z, 2.0, 1e-15);
}

TEST(Damping, ReductionFollowsTheZoneFormula) {
  DampingZone z;
  z.origin = Vec3d(11, 0, 0); z.normal = Vec3d(1, 0, 0); z.length = 4.5; z.overlimit = 1; z.redumax = 10;
  const Vec3f u(1, 0, -2);
  const double dt = 1e-3;
  EXPECT_EQ(z.damp(Vec3d(10, 0, 0.3), u, dt).x, 1.0f);   // before the zone
  EXPECT_EQ(z.damp(Vec3d(17, 0, 0.3), u, dt).x, 1.0f);   // beyond limit + overlimit
  const double f = 2.0 / 4.5;
  EXPECT_NEAR(z.damp(Vec3d(13, 0, 0.3), u, dt).x, 1 - dt * f * f * 10, 1e-7);
  EXPECT_NEAR(z.damp(Vec3d(16, 0, 0.3), u, dt).z, -2 * (1 - dt * 10), 1e-6);  // f = 1 in the overlimit
}

TEST(Gauges, ElevationOfStillWaterAndShepardVelocity) {
  Simulation sim(load_case_from_string(testing::tank_case_2d(1.0, 0.5, 0.02), "t.xml"));
  const Constants& c = sim.setup().constants;
  Particles p = sim.initial_particles();
  GaugeSpec e;
  e.kind = GaugeSpec::Kind::Elevation;
  e.point = Vec3d(0.5, 0, 0);
  e.zmin = 0.2; e.zmax = 0.9;
  const double z = GaugeRecorder::evaluate(e, c, p)[0];
  // The 0.4 kernel-sum contour of a lattice sits between the top particle row (0.49) and half a spacing
  // above the box top (0.51).
  EXPECT_GT(z, 0.49);
  EXPECT_LT(z, 0.51);
  for (std::size_t i = 0; i < p.size(); ++i) p.vel[i] = Vec3f(real(0.3), 0, real(-0.1));
  GaugeSpec v;
  v.kind = GaugeSpec::Kind::Velocity;
  v.point = Vec3d(0.5, 0, 0.3);
  const auto u = GaugeRecorder::evaluate(v, c, p);
  EXPECT_NEAR(u[0], 0.3, 1e-6);
  EXPECT_NEAR(u[2], -0.1, 1e-6);
  GaugeSpec pr;
  pr.kind = GaugeSpec::Kind::Pressure;
  pr.point = Vec3d(0.5, 0, 0.25);
  EXPECT_NEAR(GaugeRecorder::evaluate(pr, c, p)[0], 1000 * 9.81 * 0.25, 0.01 * 1000 * 9.81 * 0.25);
  // Just above the surface the kernel holds less fluid than the default 0.5: nan, unless the gauge's own
  // threshold is lower (cases/DamBreak3D.xml's sensors at the floor-box corner use 0.2).
  pr.point = Vec3d(0.5, 0, 0.51);
  const auto edge = GaugeRecorder::evaluate(pr, c, p);
  ASSERT_GT(edge[1], 0.2);
  ASSERT_LT(edge[1], 0.5);
  EXPECT_TRUE(std::isnan(edge[0]));
  pr.threshold = 0.2;
  const auto low = GaugeRecorder::evaluate(pr, c, p);
  EXPECT_TRUE(std::isfinite(low[0]));
  EXPECT_GE(low[0], 0.0);
  EXPECT_LT(low[0], 1000 * 9.81 * 0.05);  // the particles it reads lie within 2h = 0.05 of the surface
  // of="walls": the wall particles' pressure. On the floor face under 0.5 m of water the floor's particles
  // (hydrostatic at their own depth, 0.5 to 2.5 dp below the face) read between rho g H and rho g (H + 2.5 dp);
  // the fluid gauge at the same point sees half a kernel of fluid above it.
  GaugeSpec wall;
  wall.kind = GaugeSpec::Kind::Pressure;
  wall.walls = true;
  wall.threshold = 0.2;
  wall.point = Vec3d(0.5, 0, 0);
  const auto floor = GaugeRecorder::evaluate(wall, c, p);
  EXPECT_GT(floor[0], 1000 * 9.81 * 0.5);
  EXPECT_LT(floor[0], 1000 * 9.81 * (0.5 + 2.5 * 0.02));
  EXPECT_GT(floor[1], 0.2);
  wall.point = Vec3d(0.5, 0, 0.25);  // mid-water: no wall particle within the kernel
  EXPECT_TRUE(std::isnan(GaugeRecorder::evaluate(wall, c, p)[0]));
  GaugeSpec m;
  m.kind = GaugeSpec::Kind::MaxZ;
  m.point = Vec3d(0.5, 0, 0);
  EXPECT_NEAR(GaugeRecorder::evaluate(m, c, p)[0], 0.49, 1e-9);
}

TEST(Loader, PistonWavesCaseHasItsParts) {
  const CaseSpec s = load_case(std::string(SHOAL_SOURCE_DIR) + "/cases/PistonWaves.xml");
  ASSERT_EQ(s.motions.size(), 1u);
  EXPECT_EQ(s.motions[0].kind, MotionSpec::Kind::Piston);
  EXPECT_NEAR(s.motions[0].piston.k, 1.389, 1e-3);
  ASSERT_EQ(s.damping.size(), 1u);
  EXPECT_NEAR(s.damping[0].length, 4.5, 1e-12);
  EXPECT_EQ(s.gauges.gauges.size(), 7u);
  Simulation sim(load_case(std::string(SHOAL_SOURCE_DIR) + "/cases/PistonWaves.xml"));
  EXPECT_EQ(sim.initial_particles().count(kMovingBound), 3u * 33u);  // 0.09 x 1.0 at dp 0.03
}

TEST(Loader, SphericTest2CaseHasTheExperimentsSensors) {
  const CaseSpec s = load_case(std::string(SHOAL_SOURCE_DIR) + "/cases/DamBreak3D.xml");
  ASSERT_EQ(s.gauges.gauges.size(), 20u);  // H1-H4, P1-P8 (Kleefsman et al. 2005), P1w-P8w on the walls
  int pressures = 0, walls = 0;
  for (const auto& g : s.gauges.gauges)
    if (g.kind == GaugeSpec::Kind::Pressure) {
      ++pressures;
      walls += g.walls;
      EXPECT_DOUBLE_EQ(g.threshold, 0.2) << g.name;
      EXPECT_EQ(g.walls, g.name.back() == 'w') << g.name;
    }
  EXPECT_EQ(pressures, 16);
  EXPECT_EQ(walls, 8);
}

TEST(Loader, MotionErrors) {
  const std::string base = testing::tank_case_2d(0.4, 0.2, 0.02);
  std::string bad = base;
  bad.insert(bad.find("<geometry>"), "<motions><piston name=\"p\" height=\"0.1\" period=\"2\"/></motions>");
  try {
    load_case_from_string(bad, "m.xml");
    FAIL();
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("<piston>: missing attribute 'depth'"), std::string::npos) << e.what();
  }
  std::string unknown = base;
  unknown.insert(unknown.find("</geometry>"), "<solid min=\"0.1 0\" max=\"0.2 0.1\" motion=\"padle\"/>");
  unknown.insert(unknown.find("<geometry>"), "<motions><piston name=\"paddle\" height=\"0.1\" period=\"2\" depth=\"0.2\"/></motions>");
  try {
    load_case_from_string(unknown, "m.xml");
    FAIL();
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("no motion named 'padle'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("did you mean 'paddle'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace shoal

namespace shoal {
namespace {

TEST(Loader, TimeSeriesMotionFromCsvRelativeToTheCase) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("shoal_ts_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "motion.csv") << "time_s,x_m,y_m,z_m\n0,0,0,0\n1,0.1,0,0\n2,0.1,0,0.05\n";
  std::string xml = testing::tank_case_2d(0.6, 0.2, 0.02);
  xml.insert(xml.find("<geometry>"), "<motions><timeseries name=\"ts\" file=\"motion.csv\"/></motions>");
  xml.insert(xml.find("</geometry>"), "<solid min=\"0.5 0.3\" max=\"0.56 0.36\" motion=\"ts\"/>");
  const std::string path = (dir / "case.xml").string();
  std::ofstream(path) << xml;
  const CaseSpec spec = load_case(path);
  ASSERT_EQ(spec.motions.size(), 1u);
  EXPECT_EQ(spec.motions[0].times.size(), 3u);
  EXPECT_NEAR(evaluate_motion(spec.motions[0], 1.5).displacement.z, 0.025, 1e-12);
  Simulation sim(load_case(path));
  EXPECT_EQ(sim.initial_particles().count(kMovingBound), 9u);  // 3 x 3 at dp 0.02
  // A run moves them: at the end every moving particle is displaced by the motion at the final time.
  RunOptions opt;
  opt.max_steps = 50;
  const RunSummary s = sim.run(opt);
  const Vec3d d = evaluate_motion(spec.motions[0], s.time).displacement;
  const Particles& start = sim.initial_particles();
  const Particles& end = sim.particles();
  int moved = 0;
  for (std::size_t i = 0; i < end.size(); ++i) {
    if (end.type[i] != kMovingBound) continue;
    const Vec3d x0 = start.pos[end.id[i]];  // ids are generation indices
    EXPECT_NEAR(end.pos[i].x, x0.x + d.x, 1e-12);
    EXPECT_NEAR(end.pos[i].z, x0.z + d.z, 1e-12);
    ++moved;
  }
  EXPECT_EQ(moved, 9);
}

TEST(Generate, SlopeMakesWallAndRemovesFluidBelowIt) {
  std::string xml = testing::tank_case_2d(1.0, 0.3, 0.02);
  xml.insert(xml.find("</geometry>"), "<slope from=\"0.5 0\" to=\"1.0 0.25\" layers=\"2\"/>");
  Simulation sim(load_case_from_string(xml, "s.xml"));
  const Particles& p = sim.initial_particles();
  const double len = std::sqrt(0.5 * 0.5 + 0.25 * 0.25);
  const std::size_t slope = 2 * std::size_t(std::floor(len / 0.02 + 1e-6));
  Simulation flat(load_case_from_string(testing::tank_case_2d(1.0, 0.3, 0.02), "f.xml"));
  EXPECT_EQ(p.count(kFixedBound), flat.initial_particles().count(kFixedBound) + slope);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.type[i] != kFluid || p.pos[i].x < 0.5) continue;
    const double z_line = 0.5 * (p.pos[i].x - 0.5);
    EXPECT_GE(p.pos[i].z, z_line + 0.5 * 0.02 - 1e-12) << "fluid below the slope at x = " << p.pos[i].x;
  }
  EXPECT_LT(p.count(kFluid), flat.initial_particles().count(kFluid));
}

}  // namespace
}  // namespace shoal
