// Periodic axes of a domain (host and device).
#pragma once
#include <cmath>

#include "shoal/core/vec.hpp"

namespace shoal {

// The periodic axes of a domain: on an axis with len > 0 a particle leaving [lo, lo + len) re-enters at the
// other side, and particles near one side interact with those near the other.
struct PeriodicBox {
  Vec3d lo, len;

  SHOAL_HD bool any() const { return len.x > 0 || len.y > 0 || len.z > 0; }
  SHOAL_HD static double wrap_axis(double v, double lo, double len) {
    return len > 0 ? v - len * std::floor((v - lo) / len) : v;
  }
  // The position brought back into the periodic box (NaN stays NaN).
  SHOAL_HD Vec3d wrap(const Vec3d& p) const {
    return Vec3d(wrap_axis(p.x, lo.x, len.x), wrap_axis(p.y, lo.y, len.y), wrap_axis(p.z, lo.z, len.z));
  }
  SHOAL_HD static double nearest_axis(double d, double len) { return len > 0 ? d - len * std::round(d / len) : d; }
  // The shortest of the differences between two positions' images (the minimum-image convention).
  SHOAL_HD Vec3d nearest(const Vec3d& d) const {
    return Vec3d(nearest_axis(d.x, len.x), nearest_axis(d.y, len.y), nearest_axis(d.z, len.z));
  }
};

}  // namespace shoal
