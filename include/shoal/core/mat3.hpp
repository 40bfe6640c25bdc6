// A small 3x3 matrix for host and device (correction matrices). 2D cases use the x-z block with the y row
// and column set to the identity.
#pragma once
#include "shoal/core/vec.hpp"

namespace shoal {

struct Mat3f {
  real m[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};

  SHOAL_HD static Mat3f identity() {
    Mat3f a;
    a.m[0][0] = a.m[1][1] = a.m[2][2] = 1;
    return a;
  }
  // this += s * (u v^T)
  SHOAL_HD void add_outer(const Vec3f& u, const Vec3f& v, real s) {
    const real uu[3] = {u.x, u.y, u.z}, vv[3] = {v.x, v.y, v.z};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[i][j] += s * uu[i] * vv[j];
  }
  SHOAL_HD Vec3f operator*(const Vec3f& v) const {
    return Vec3f(m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
                 m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z);
  }
  SHOAL_HD real det() const {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  }
  // Inverse by the adjugate; returns false (and leaves `out` alone) when |det| <= min_det.
  SHOAL_HD bool inverse(Mat3f& out, real min_det) const {
    const real d = det();
    if (!(d > min_det || d < -min_det)) return false;
    const real s = real(1) / d;
    out.m[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) * s;
    out.m[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) * s;
    out.m[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) * s;
    out.m[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) * s;
    out.m[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) * s;
    out.m[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) * s;
    out.m[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) * s;
    out.m[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) * s;
    out.m[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * s;
    return true;
  }
};

}  // namespace shoal
