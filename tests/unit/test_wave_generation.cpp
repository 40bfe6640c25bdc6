// Irregular, focused and solitary waves from the piston (include/shoal/physics/wave_spectrum.hpp,
// solitary_wave.hpp) before any SPH. References:
//  - the Pierson-Moskowitz spectrum's variance is Hs^2/16 (its integral, done by hand: u = (5/4)(fp/f)^4);
//  - JONSWAP's variance over Pierson-Moskowitz's is 1/A_gamma with A_gamma = 1 - 0.287 ln(gamma)
//    (DNV-RP-C205, 2010, 3.5.5.2; an approximation "within a few percent", so compared to 2 %);
//  - the paddle signal is read back through a discrete Fourier transform and Biesel's transfer function of each
//    frequency (PistonWave, checked against the theory table in test_waves.cpp), not through the components
//    that made it: Hm0 within 2 % of the target (issue 37), the peak period within 5 %;
//  - Goring's paddle moves with the depth-averaged velocity under the wave, dX/dt = c eta / (d + eta), and
//    its stroke is sqrt(16 H d / 3) (Goring 1978).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "case/loader.hpp"
#include "case/motion.hpp"
#include "shoal/core/error.hpp"
#include "shoal/physics/solitary_wave.hpp"
#include "shoal/physics/wave_absorption.hpp"
#include "shoal/physics/wave_spectrum.hpp"

namespace shoal {
namespace {

// The integral of f over [a, b] by Simpson's rule on n (even) intervals.
template <class F>
double simpson(F f, double a, double b, int n) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += f(a + i * h) * (i % 2 ? 4 : 2);
  return s * h / 3;
}

SpectralWave sea(SpectralWave::Discretisation disc) {
  SpectralWave w;
  w.hs = 0.1; w.tp = 2; w.depth = 0.66; w.components = 64; w.seed = 7; w.discretisation = disc;
  w.ramp_time = 4; w.start = 1;
  w.derive();
  return w;
}

// One-sided complex amplitudes X_j (X(t) = Re sum_j X_j e^{i omega_j (t - t0)}) of n samples of the paddle's
// displacement from t0, spaced dt, at the bins f_j = j / (n dt) up to fmax.
struct Bins {
  std::vector<double> f;
  std::vector<std::complex<double>> x;
};
Bins paddle_spectrum(const SpectralWave& w, double t0, double dt, int n, double fmax) {
  std::vector<double> xs(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    double x, v;
    w.motion(t0 + i * dt, x, v);
    xs[std::size_t(i)] = x;
  }
  Bins b;
  const double T = n * dt;
  for (int j = 1; j / T <= fmax; ++j) {
    std::complex<double> s = 0, z = 1;
    const std::complex<double> turn = std::polar(1.0, -2 * kPi * j / n);
    for (int i = 0; i < n; ++i, z *= turn) s += xs[std::size_t(i)] * z;
    b.f.push_back(j / T);
    b.x.push_back(2.0 / n * s);
  }
  return b;
}

double biesel_m1(double f, double depth) {
  PistonWave p;
  p.height = 0.01; p.period = 1 / f; p.depth = depth; p.order = 1;
  p.derive();
  return p.m1;
}

TEST(WaveSpectrum, PiersonMoskowitzVarianceIsHs2Over16AndJonswapsIsOneOverAGamma) {
  SpectralWave w;
  w.tp = 2;
  w.spectrum = SpectralWave::Spectrum::PiersonMoskowitz;
  const double pm = simpson([&](double f) { return w.shape(f); }, 1e-3, 50, 400000);
  EXPECT_NEAR(pm, 1.0 / 16, 1e-6);
  w.spectrum = SpectralWave::Spectrum::Jonswap;
  for (double g : {1.0, 2.0, 3.3, 7.0}) {
    w.gamma = g;
    const double j = simpson([&](double f) { return w.shape(f); }, 1e-3, 50, 400000);
    EXPECT_NEAR(j * (1 - 0.287 * std::log(g)), 1.0 / 16, 0.02 / 16) << "gamma " << g;
    // the peak is at fp
    double best = 0, fbest = 0;
    for (double f = 0.2; f < 1.5; f += 1e-4)
      if (w.shape(f) > best) { best = w.shape(f); fbest = f; }
    EXPECT_NEAR(fbest, 0.5, 2e-3) << "gamma " << g;
  }
}

// The phases come from SplitMix64; its published test vector (seed 1234567: the first three outputs of the
// reference implementation, splitmix64.c, S. Vigna) pins the generator, so a seed means one sea everywhere.
TEST(WaveSpectrum, SplitMix64GivesItsTestVector) {
  std::uint64_t state = 1234567;
  EXPECT_EQ(SpectralWave::splitmix64(state), 6457827717110365317ULL);
  EXPECT_EQ(SpectralWave::splitmix64(state), 3203168211198807973ULL);
  EXPECT_EQ(SpectralWave::splitmix64(state), 9817491932198370423ULL);
}

TEST(WaveSpectrum, ComponentsCarryTheTargetHm0AndSeededPhases) {
  const SpectralWave a = sea(SpectralWave::Discretisation::Random), b = sea(SpectralWave::Discretisation::Random);
  EXPECT_NEAR(a.hm0(), 0.1, 1e-12);
  ASSERT_EQ(a.comp.size(), 64u);
  for (std::size_t i = 0; i < a.comp.size(); ++i) {
    EXPECT_EQ(a.comp[i].phase, b.comp[i].phase);  // the same seed, the same sea
    EXPECT_GE(a.comp[i].frequency, 0.25);
    EXPECT_LE(a.comp[i].frequency, 1.5);
  }
  SpectralWave c = a;
  c.seed = 8;
  c.derive();
  EXPECT_NE(c.comp[0].phase, a.comp[0].phase);
}

// The sea made by the paddle's motion, read off that motion: Hm0 and the peak period.
void expect_paddle_makes_the_sea(const SpectralWave& w, double record, int n) {
  const double t0 = w.start + w.ramp_time + 1;  // after the ramp
  const Bins b = paddle_spectrum(w, t0, record / n, n, 1.5 * w.band_max());
  double m0 = 0;
  std::vector<double> e(b.f.size());
  for (std::size_t j = 0; j < b.f.size(); ++j) {
    const double a = biesel_m1(b.f[j], w.depth) * std::abs(b.x[j]);  // elevation amplitude of bin j
    e[j] = 0.5 * a * a;
    m0 += e[j];
  }
  const double hm0 = 4 * std::sqrt(m0);
  // peak of the spectrum smoothed over bands of 0.05 Hz
  const double df = 1 / record;
  const int half = std::max(1, int(0.025 / df));
  double best = 0, fp = 0;
  for (std::size_t j = 0; j < e.size(); ++j) {
    double s = 0;
    for (int q = -half; q <= half; ++q) {
      const long k = long(j) + q;
      if (k >= 0 && k < long(e.size())) s += e[std::size_t(k)];
    }
    if (s > best) { best = s; fp = b.f[j]; }
  }
  std::printf("record %.1f s: Hm0 %.5f m (target %.5f), Tp %.3f s (target %.3f)\n", record, hm0, w.hs, 1 / fp, w.tp);
  EXPECT_NEAR(hm0, w.hs, 0.02 * w.hs);
  EXPECT_NEAR(1 / fp, w.tp, 0.05 * w.tp);
}

TEST(WaveSpectrum, PaddleSignalMakesTheTargetSea) {
  const SpectralWave reg = sea(SpectralWave::Discretisation::Regular);
  // regular bins repeat after 1/df = 64 / (2.5 fp) = 51.2 s: one repetition is read exactly
  expect_paddle_makes_the_sea(reg, reg.repeat_period(), 4096);
  // random frequencies never repeat: a record of 1600 s (31 times 1/df) keeps the cross terms of neighbouring
  // components, which fall off as 1/(df T), under 1 %
  const SpectralWave ran = sea(SpectralWave::Discretisation::Random);
  expect_paddle_makes_the_sea(ran, 1600, 32000);
  // no motion before the start, none after start + duration, and velocity = d displacement / dt
  SpectralWave w = reg;
  w.duration = 30;
  w.derive();
  double x, v;
  w.motion(0.5, x, v);
  EXPECT_EQ(x, 0.0);
  w.motion(31.5, x, v);
  EXPECT_EQ(x, 0.0);
  EXPECT_EQ(v, 0.0);
  for (double t = 0.9; t < 32; t += 0.0731) {
    const double e = 1e-6;
    double xm, xp, vm, vp;
    w.motion(t - e, xm, vm);
    w.motion(t + e, xp, vp);
    w.motion(t, x, v);
    EXPECT_NEAR(v, (xp - xm) / (2 * e), 1e-6) << "t = " << t;
  }
}

TEST(WaveSpectrum, FocusedGroupCrestsAtTheFocus) {
  SpectralWave w;
  w.kind = SpectralWave::Kind::Focused;
  w.crest = 0.05; w.tp = 1.5; w.depth = 0.66; w.components = 64; w.focus_x = 5; w.focus_t = 20;
  w.ramp_time = 2; w.start = 0;
  w.derive();
  EXPECT_NEAR(w.eta(w.focus_x, w.focus_t), w.crest, 1e-12);
  // Read the paddle's motion over one repetition after the ramp, carry each bin to x_f with Biesel's transfer
  // (eta_j(0) = i m1 X_j) and the dispersion relation (a factor e^{-i k x_f}), and rebuild eta(x_f, t).
  const double record = w.repeat_period(), t0 = w.ramp_time + 0.5;
  const int n = 4096;
  const Bins b = paddle_spectrum(w, t0, record / n, n, 1.5 * w.band_max());
  double best = -1, tbest = 0;
  for (double t = w.focus_t - 3; t < w.focus_t + 3; t += 0.002) {
    double eta = 0;
    for (std::size_t j = 0; j < b.f.size(); ++j) {
      const double om = 2 * kPi * b.f[j], k = PistonWave::wavenumber(om, w.depth, 9.81);
      const std::complex<double> e0 = std::complex<double>(0, 1) * biesel_m1(b.f[j], w.depth) * b.x[j];
      eta += std::real(e0 * std::polar(1.0, om * (t - t0) - k * w.focus_x));
    }
    if (eta > best) { best = eta; tbest = t; }
  }
  std::printf("focus: crest %.5f m at t = %.3f s (target %.5f m at %.3f s)\n", best, tbest, w.crest, w.focus_t);
  EXPECT_NEAR(best, w.crest, 0.01 * w.crest);
  EXPECT_NEAR(tbest, w.focus_t, 0.01 * w.tp);
}

TEST(SolitaryWave, GoringPaddleMovesWithTheDepthAveragedVelocity) {
  SolitaryWave w;
  w.height = 0.06; w.depth = 0.3; w.start = 0.5;
  w.derive();
  double x, v;
  w.motion(0.2, x, v);
  EXPECT_EQ(x, 0.0);
  w.motion(w.start, x, v);
  EXPECT_EQ(x, 0.0);
  const double vpeak = w.celerity * w.height / (w.depth + w.height);
  EXPECT_LT(v, 1.1e-3 * vpeak);  // starts from rest, to 1e-3 of the peak velocity
  w.motion(w.crest_time, x, v);
  EXPECT_NEAR(v, vpeak, 1e-12);
  const double offset = w.height / (w.kappa * w.depth) * std::tanh(w.theta0);  // initial position: X = -offset
  for (double t = w.start + 0.005; t < w.end_time(); t += 0.01) {
    w.motion(t, x, v);
    const double X = x - offset;  // the paddle's position from its mean position
    const double eta = w.eta(X, t);
    EXPECT_NEAR(v, w.celerity * eta / (w.depth + eta), 1e-10) << "t = " << t;
    double xm, xp, vm, vp;
    w.motion(t - 1e-6, xm, vm);
    w.motion(t + 1e-6, xp, vp);
    EXPECT_NEAR(v, (xp - xm) / 2e-6, 1e-6);
  }
  w.motion(w.end_time() + 1, x, v);
  EXPECT_NEAR(x, std::sqrt(16 * w.height * w.depth / 3) * std::tanh(w.theta0), 1e-12);
  EXPECT_EQ(v, 0.0);
}

// Active absorption's correction (wave_absorption.hpp) on signals whose answers are known: a steady excess
// elevation e makes the paddle retreat at sqrt(g/d) e (long-wave theory: the velocity under a wave travelling
// towards it), the low-pass filter reaches 1 - 1/e of a step in `filter` seconds, and the drift term draws a
// displaced paddle back as exp(-t/drift).
TEST(WaveAbsorption, CorrectionFollowsTheLongWaveVelocity) {
  WaveAbsorption a;
  a.on = true; a.depth = 0.4; a.filter = 0; a.drift = 0;
  AbsorptionState s;
  const double dt = 1e-3, e = 0.01, speed = std::sqrt(9.81 / 0.4) * e;
  for (int i = 0; i < 1000; ++i) absorb_step(a, e, 0.0, dt, s);
  EXPECT_NEAR(s.u, -speed, 1e-15);
  EXPECT_NEAR(s.x, -speed * 1.0, 1e-12);
  a.filter = 0.1;
  AbsorptionState f;
  for (int i = 0; i < 100; ++i) absorb_step(a, e, 0.0, dt, f);  // t = filter
  EXPECT_NEAR(f.u / -speed, 1 - std::exp(-1.0), 5e-3);
  a.filter = 0; a.drift = 2;
  AbsorptionState d;
  d.x = 0.05;
  for (int i = 0; i < 2000; ++i) absorb_step(a, 0.0, 0.0, dt, d);  // t = drift
  EXPECT_NEAR(d.x / 0.05, std::exp(-1.0), 1e-3);
  // no correction without a returning wave: measured = target
  AbsorptionState z;
  for (int i = 0; i < 100; ++i) absorb_step(a, 0.02, 0.02, dt, z);
  EXPECT_EQ(z.x, 0.0);
}

std::string piston_case(const std::string& piston) {
  return R"(<case name="w" dim="2"><parameters><parameter key="dp" value="0.05"/><parameter key="Visco" value="0.01"/><parameter key="TimeMax" value="10"/><parameter key="TimeOut" value="1"/></parameters>
<motions>)" + piston + R"(</motions>
<geometry><domain min="-1 -1" max="6 2"/><tank min="0 0" max="5 1" layers="3"/>
<solid min="0 0" max="0.1 1" motion="p"/><fluid min="0.1 0" max="5 0.5"/></geometry></case>)";
}

TEST(WaveLoader, PistonWavesOfEveryKind) {
  const CaseSpec a = load_case_from_string(
      piston_case(R"(<piston name="p" wave="irregular" height="0.1" period="2" depth="0.5" waves="32" randomseed="3"/>)"),
      "a.xml");
  ASSERT_EQ(a.motions[0].kind, MotionSpec::Kind::Spectral);
  EXPECT_NEAR(a.motions[0].spectral.hm0(), 0.1, 1e-12);
  EXPECT_EQ(a.motions[0].spectral.comp.size(), 32u);
  EXPECT_EQ(a.motions[0].spectral.gamma, 3.3);
  const CaseSpec f = load_case_from_string(
      piston_case(R"(<piston name="p" wave="focused" amplitude="0.04" period="1.5" depth="0.5" xfocus="3" tfocus="15" ramptime="2"/>)"),
      "f.xml");
  EXPECT_NEAR(f.motions[0].spectral.eta(3, 15), 0.04, 1e-12);
  const CaseSpec s = load_case_from_string(
      piston_case(R"(<piston name="p" wave="solitary" height="0.1" depth="0.5"/>)"), "s.xml");
  ASSERT_EQ(s.motions[0].kind, MotionSpec::Kind::Solitary);
  EXPECT_GT(evaluate_motion(s.motions[0], 5).displacement.x, 0.4);
  const auto refused = [](const std::string& piston, const std::string& says) {
    try {
      load_case_from_string(piston_case(piston), "bad.xml");
      ADD_FAILURE() << "accepted: " << piston;
    } catch (const CaseError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.xml:2"), std::string::npos) << e.what();
    }
  };
  refused(R"(<piston name="p" wave="choppy" height="0.1" period="2" depth="0.5"/>)", "'choppy' is not a wave");
  refused(R"(<piston name="p" wave="irregular" height="0.1" period="2" depth="0.5" order="2"/>)", "second-order");
  refused(R"(<piston name="p" wave="irregular" height="0.1" period="2" depth="0.5" discretization="stretched"/>)",
          "'stretched'");
  refused(R"(<piston name="p" wave="irregular" height="0.1" period="2" depth="0.5" spectrum="pierson-moskowitz" peakcoef="2"/>)",
          "JONSWAP's");
  refused(R"(<piston name="p" wave="irregular" height="0.1" period="2" depth="0.5" fmin="0.6"/>)", "outside the band");
  refused(R"(<piston name="p" wave="irregular" height="0.1" period="2" depth="0.5" ramp="2"/>)", "unknown attribute 'ramp'");
  refused(R"(<piston name="p" wave="focused" amplitude="0.04" period="1.5" depth="0.5" xfocus="3" tfocus="1" ramptime="2"/>)",
          "'tfocus'");
  refused(R"(<piston name="p" wave="focused" height="0.04" period="1.5" depth="0.5" xfocus="3" tfocus="10"/>)",
          "unknown attribute 'height'");
  refused(R"(<piston name="p" wave="solitary" height="0.4" depth="0.5"/>)", "H/d up to 0.6");
  refused(R"(<piston name="p" wave="solitary" height="0.1" depth="0.5" period="2"/>)", "unknown attribute 'period'");
  refused(R"(<piston name="p" height="0.1" period="2" depth="0.5"><awas offset="0.1" zmin="0.6" zmax="0.3"/></piston>)",
          "'zmax' must be above 'zmin'");
  refused(R"(<piston name="p" height="0.1" period="2" depth="0.5"><awas zmin="0.3" zmax="0.6"/></piston>)",
          "missing attribute 'offset'");
  refused(R"(<piston name="p" height="0.1" period="2" depth="0.5"><awas offset="0.1" zmin="0.3" zmax="0.6" lag="1"/></piston>)",
          "unknown attribute 'lag'");
  const CaseSpec w = load_case_from_string(
      piston_case(R"(<piston name="p" height="0.1" period="2" depth="0.5"><awas offset="0.1" zmin="0.3" zmax="0.8"/></piston>)"),
      "w.xml");
  EXPECT_TRUE(w.motions[0].absorption.on);
  EXPECT_EQ(w.motions[0].absorption.filter, 0.05);
  EXPECT_EQ(w.motions[0].absorption.depth, 0.5);
}

}  // namespace
}  // namespace shoal
