// Irregular seas and focused wave groups from a piston wavemaker, first order: a sum of regular components,
// each made by the piston as Biesel's theory says (wavemaker.hpp).
//   Spectra (frequency f in Hz, peak frequency fp = 1/Tp):
//     Pierson-Moskowitz (1964), in its Hs-Tp form:  S_PM(f) = (5/16) Hs^2 fp^4 f^-5 exp(-(5/4) (fp/f)^4)
//     JONSWAP (Hasselmann et al. 1973, Dtsch. Hydrogr. Z. A8(12)):  S_J(f) = S_PM(f) gamma^r,
//       r = exp(-(f - fp)^2 / (2 sigma^2 fp^2)),  sigma = 0.07 (f <= fp), 0.09 (f > fp),  gamma = peak enhancement
//     Both are scaled so that the variance inside the generated band [fmin, fmax] is Hs^2/16: the generated sea's
//     Hm0 = 4 sqrt(m0) is Hs exactly (JONSWAP's normalising constant is then not needed; the energy outside the
//     band, about 1 % for the default band of 0.5-3 fp, is not made).
//   Components: the band is cut into N bins of width df = (fmax - fmin)/N;
//     regular: f_i = (n0 + i) df with n0 the integer nearest f_min/df + 1/2 (the bins' centres, moved by under
//     df/2 so that every f_i is a multiple of df: the sea repeats after exactly 1/df);  random: f_i uniformly
//     random inside its bin (no repetition period).  Amplitude a_i = sqrt(2 S(f_i) df) ("deterministic spectral amplitudes": the
//     generated Hm0 has no sampling variability; Tucker, Challenor & Carter 1984, Appl. Ocean Res. 6(2) discuss
//     what that leaves out).  Phase psi_i uniform in [0, 2 pi), from `seed` (SplitMix64, the same on every machine).
//   Focused group (NewWave: Tromans, Anaturk & Hagemeijer 1991, Proc. ISOPE; the laboratory form of Baldock,
//     Swan & Taylor 1996, Phil. Trans. R. Soc. A 354:649):  a_i = A S(f_i) / sum_j S(f_j),
//     psi_i = k_i x_f - omega_i t_f: every component's crest is at x_f at t_f, where the linear elevation is A.
//   Elevation (x from the paddle's mean position):  eta(x, t) = sum_i a_i cos(k_i x - omega_i (t - start) - psi_i)
//   Paddle:  X(t) = r(t) sum_i (a_i / m1_i) sin(omega_i (t - start) + psi_i),  m1_i = H/S of component i (Biesel)
//     r: the quintic ramp of wavemaker.hpp over `ramp_time` s after `start`, and down again over the `ramp_time` s
//     before start + duration (duration > 0), after which the paddle rests at its mean position.
// Host code (the motion is evaluated once a step on the host), so no SHOAL_HD.
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

#include "shoal/physics/wavemaker.hpp"

namespace shoal {

struct WaveComponent {
  double frequency = 0, omega = 0, k = 0, m1 = 0, amplitude = 0, phase = 0;
};

struct SpectralWave {
  enum class Kind { Irregular, Focused };
  enum class Spectrum { Jonswap, PiersonMoskowitz };
  enum class Discretisation { Regular, Random };
  Kind kind = Kind::Irregular;
  Spectrum spectrum = Spectrum::Jonswap;
  Discretisation discretisation = Discretisation::Regular;
  double hs = 0;            // Irregular: significant wave height Hm0 (m)
  double crest = 0;         // Focused: linear crest elevation A at the focus (m)
  double tp = 1;            // peak period (s)
  double gamma = 3.3;       // JONSWAP peak enhancement
  double fmin = 0, fmax = 0;  // band (Hz); 0: 0.5 fp and 3 fp
  int components = 128;
  std::uint64_t seed = 1;
  double focus_x = 0, focus_t = 0;  // Focused: where (m from the paddle) and when (s) the crests meet
  double depth = 1, gravity = 9.81, start = 0, duration = 0, ramp_time = 0, gain = 1;
  std::vector<WaveComponent> comp;  // derived

  // The spectral shape S(f) / Hs^2 up to the band scaling (the formulas of the header).
  double shape(double f) const {
    const double fp = 1 / tp;
    if (f <= 0) return 0;
    const double q = fp / f;
    const double pm = 5.0 / 16 * fp * fp * fp * fp / (f * f * f * f * f) * std::exp(-1.25 * q * q * q * q);
    if (spectrum == Spectrum::PiersonMoskowitz) return pm;
    const double sigma = f <= fp ? 0.07 : 0.09, u = (f - fp) / (sigma * fp);
    return pm * std::pow(gamma, std::exp(-0.5 * u * u));
  }
  double band_min() const { return fmin > 0 ? fmin : 0.5 / tp; }
  double band_max() const { return fmax > 0 ? fmax : 3.0 / tp; }
  double repeat_period() const { return components / (band_max() - band_min()); }  // regular: 1/df

  // SplitMix64 (Steele, Lea & Flood 2014, OOPSLA): the next 64-bit output, and a uniform double in [0, 1).
  static std::uint64_t splitmix64(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  static double uniform(std::uint64_t& state) { return double(splitmix64(state) >> 11) * 0x1.0p-53; }

  void derive() {
    const double f0 = band_min(), df = (band_max() - f0) / components;
    std::uint64_t state = seed;
    comp.assign(std::size_t(components), WaveComponent{});
    double variance = 0, shape_sum = 0;
    const double n0 = std::round(f0 / df + 0.5);
    for (int i = 0; i < components; ++i) {
      WaveComponent& c = comp[std::size_t(i)];
      c.frequency = discretisation == Discretisation::Random ? f0 + (i + uniform(state)) * df : (n0 + i) * df;
      c.omega = 2 * kPi * c.frequency;
      c.k = PistonWave::wavenumber(c.omega, depth, gravity);
      const double kd = c.k * depth, s = std::sinh(kd), ch = std::cosh(kd);
      c.m1 = 2 * s * s / (s * ch + kd);
      const double sf = shape(c.frequency);
      c.amplitude = std::sqrt(2 * sf * df);
      variance += sf * df;
      shape_sum += sf;
      c.phase = kind == Kind::Irregular ? 2 * kPi * uniform(state) : c.k * focus_x - c.omega * (focus_t - start);
    }
    for (auto& c : comp)
      c.amplitude = kind == Kind::Irregular ? c.amplitude * std::sqrt(hs * hs / 16 / variance)
                                            : crest * shape(c.frequency) / shape_sum;
  }

  // Hm0 of the linear sea the components make: 4 sqrt(sum a_i^2 / 2).
  double hm0() const {
    double m0 = 0;
    for (const auto& c : comp) m0 += 0.5 * c.amplitude * c.amplitude;
    return 4 * std::sqrt(m0);
  }

  // Linear elevation at distance x from the paddle's mean position (no ramp).
  double eta(double x, double t) const {
    double e = 0;
    for (const auto& c : comp) e += c.amplitude * std::cos(c.k * x - c.omega * (t - start) - c.phase);
    return e;
  }

  // Ramp factor (up after start, down before start + duration) and its time derivative.
  void ramp(double t, double& r, double& dr) const {
    double up, dup;
    smooth_ramp(t - start, ramp_time, up, dup);
    r = up;
    dr = dup;
    if (duration > 0) {
      double down, ddown;
      smooth_ramp(start + duration - t, ramp_time, down, ddown);
      r = up * down;
      dr = dup * down - up * ddown;
    }
  }

  // Paddle displacement (m, along the piston's direction) and velocity (m/s).
  void motion(double t, double& x, double& v) const {
    x = 0;
    v = 0;
    if (t <= start || (duration > 0 && t >= start + duration)) return;
    double x0 = 0, v0 = 0;
    for (const auto& c : comp) {
      const double th = c.omega * (t - start) + c.phase, s = gain * c.amplitude / c.m1;
      x0 += s * std::sin(th);
      v0 += s * c.omega * std::cos(th);
    }
    double r, dr;
    ramp(t, r, dr);
    x = r * x0;
    v = dr * x0 + r * v0;
  }
};

}  // namespace shoal
