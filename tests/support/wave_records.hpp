// Records of elevation gauges for the wave tests: the zeroed series, its spectral sea state over a band (a
// discrete Fourier transform of the record: m_n = sum f^n |C|^2/2, Hm0 = 4 sqrt(m0), Tp at the largest bin after
// averaging over +-0.025 Hz) and its highest crest with the crest time from a parabola through three samples.
#pragma once
#include <cmath>
#include <complex>
#include <filesystem>
#include <vector>

#include "support/csv.hpp"

namespace shoal::testing {

struct Record {
  std::vector<double> t, eta;
};

// The gauge's (time, elevation - elevation at the first sample) rows with t0 <= t < t1.
inline Record gauge_record(const std::filesystem::path& csv, double t0 = -1e300, double t1 = 1e300) {
  const auto rows = read_csv(csv);
  Record r;
  if (rows.empty()) return r;
  for (const auto& row : rows)
    if (row[0] >= t0 && row[0] < t1) {
      r.t.push_back(row[0]);
      r.eta.push_back(row[1] - rows.front()[1]);
    }
  return r;
}

struct SeaState {
  double hm0 = 0, tp = 0, tm01 = 0;
};

inline SeaState sea_state(const Record& r, double fmin, double fmax) {
  const std::size_t n = r.t.size();
  SeaState s;
  if (n < 16) return s;
  const double dt = (r.t.back() - r.t.front()) / double(n - 1), T = double(n) * dt;
  double mean = 0;
  for (double e : r.eta) mean += e / double(n);
  std::vector<double> f, e;
  for (int j = 1; j / T <= fmax; ++j) {
    if (j / T < fmin) continue;
    std::complex<double> c = 0;
    for (std::size_t i = 0; i < n; ++i) c += (r.eta[i] - mean) * std::polar(1.0, -2 * M_PI * j * double(i) / double(n));
    c *= 2.0 / double(n);
    f.push_back(j / T);
    e.push_back(0.5 * std::norm(c));
  }
  double m0 = 0, m1 = 0, best = -1;
  const int half = int(std::lround(0.025 * T));
  for (std::size_t j = 0; j < e.size(); ++j) {
    m0 += e[j];
    m1 += e[j] * f[j];
    double smooth = 0;
    for (long q = long(j) - half; q <= long(j) + half; ++q)
      if (q >= 0 && q < long(e.size())) smooth += e[std::size_t(q)];
    if (smooth > best) { best = smooth; s.tp = 1 / f[j]; }
  }
  s.hm0 = 4 * std::sqrt(m0);
  s.tm01 = m1 > 0 ? m0 / m1 : 0;
  return s;
}

struct Crest {
  double height = 0, time = 0;
};

inline Crest highest_crest(const Record& r) {
  Crest c;
  std::size_t k = 0;
  for (std::size_t i = 0; i < r.eta.size(); ++i)
    if (r.eta[i] > r.eta[k]) k = i;
  if (r.eta.empty()) return c;
  c.height = r.eta[k];
  c.time = r.t[k];
  if (k > 0 && k + 1 < r.eta.size()) {
    const double a = r.eta[k - 1], b = r.eta[k], d = r.eta[k + 1], den = a - 2 * b + d;
    if (den != 0) c.time += 0.5 * (a - d) / den * (r.t[k + 1] - r.t[k]);
  }
  return c;
}

}  // namespace shoal::testing
