// Mean zero-up-crossing wave height and period of an elevation gauge CSV (time, elevation), from t_from on;
// the gauge is zeroed on its first sample (still water). Up-crossings are interpolated between samples.
#pragma once
#include <algorithm>
#include <filesystem>
#include <vector>

#include "support/csv.hpp"

namespace shoal::testing {

struct WaveStats {
  int waves = 0;
  double height = 0, period = 0;
  std::size_t samples = 0;
};

inline WaveStats zero_upcrossing_waves(const std::filesystem::path& gauge_csv, double t_from) {
  const auto rows = read_csv(gauge_csv);
  WaveStats s;
  s.samples = rows.size();
  if (rows.size() < 2) return s;
  const double z0 = rows.front()[1];
  std::vector<double> ups;
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    const double t = rows[i][0], e0 = rows[i][1] - z0, e1 = rows[i + 1][1] - z0;
    if (t >= t_from && e0 < 0 && e1 >= 0) ups.push_back(t + (rows[i + 1][0] - t) * (-e0) / (e1 - e0));
  }
  if (ups.size() < 2) return s;
  double h_sum = 0, t_sum = 0;
  for (std::size_t w = 0; w + 1 < ups.size(); ++w) {
    double hi = -1e9, lo = 1e9;
    for (const auto& r : rows)
      if (r[0] >= ups[w] && r[0] < ups[w + 1]) { hi = std::max(hi, r[1]); lo = std::min(lo, r[1]); }
    h_sum += hi - lo;
    t_sum += ups[w + 1] - ups[w];
  }
  s.waves = int(ups.size() - 1);
  s.height = h_sum / s.waves;
  s.period = t_sum / s.waves;
  return s;
}

}  // namespace shoal::testing
