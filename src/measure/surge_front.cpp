#include "measure/surge_front.hpp"

#include <cmath>
#include <limits>
#include <unordered_map>
#include <vector>

namespace shoal {

double surge_front_x(const Particles& p, double radius, int min_neighbours) {
  const double inv = 1.0 / radius;
  const auto key = [&](long i, long j, long k) { return (i * 73856093L) ^ (j * 19349663L) ^ (k * 83492791L); };
  std::unordered_multimap<long, std::size_t> bins;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.type[i] == kFluid)
      bins.emplace(key(long(std::floor(p.pos[i].x * inv)), long(std::floor(p.pos[i].y * inv)),
                       long(std::floor(p.pos[i].z * inv))), i);
  double front = -std::numeric_limits<double>::infinity();
  const double r2 = radius * radius;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.type[i] != kFluid || p.pos[i].x <= front) continue;
    const long ci = long(std::floor(p.pos[i].x * inv)), cj = long(std::floor(p.pos[i].y * inv)),
               ck = long(std::floor(p.pos[i].z * inv));
    int n = 0;
    for (long di = -1; di <= 1 && n < min_neighbours; ++di)
      for (long dj = -1; dj <= 1 && n < min_neighbours; ++dj)
        for (long dk = -1; dk <= 1 && n < min_neighbours; ++dk) {
          auto range = bins.equal_range(key(ci + di, cj + dj, ck + dk));
          for (auto it = range.first; it != range.second; ++it) {
            if (it->second == i) continue;
            if (norm2(p.pos[it->second] - p.pos[i]) <= r2) ++n;
          }
        }
    if (n >= min_neighbours) front = p.pos[i].x;
  }
  return front;
}

}  // namespace shoal
