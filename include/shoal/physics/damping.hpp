// Damping zone: velocity reduction that absorbs waves at the far end of a flume (the form used by
// DualSPHysics 5.4, JDsDamping): for a fluid particle at signed distance s from the plane through
// limit_min normal to n = (limit_max - limit_min)/L, with 0 < s <= L + overlimit,
//   f = min(1, s/L),   u_i <- u_i * max(0, 1 - dt f^2 redumax factor_i)
// applied once per step after the integration.
// XML: <damping limitmin="x y z" limitmax="x y z" overlimit="1" redumax="10" factor="1 1 1"/>
#pragma once
#include "shoal/core/vec.hpp"

namespace shoal {

struct DampingZone {
  Vec3d origin;          // limit_min
  Vec3d normal;          // unit vector towards limit_max
  double length = 1;     // L = |limit_max - limit_min|
  double overlimit = 0;  // m beyond limit_max where f = 1 still applies
  double redumax = 10;
  Vec3d factor{1, 1, 1};

  SHOAL_HD Vec3f damp(const Vec3d& pos, const Vec3f& vel, double dt) const {
    const double s = dot(pos - origin, normal);
    if (s <= 0 || s > length + overlimit) return vel;
    const double f = s < length ? s / length : 1.0;
    const double base = dt * f * f * redumax;
    const auto scale = [](double x) { return real(x > 0 ? x : 0); };
    return Vec3f(vel.x * scale(1 - base * factor.x), vel.y * scale(1 - base * factor.y), vel.z * scale(1 - base * factor.z));
  }
};

}  // namespace shoal
