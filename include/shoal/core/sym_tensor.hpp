// A symmetric 3x3 tensor of six floats for host and device (the SPS stress and strain rate). 2D cases use the
// x-z components; the y ones stay zero except for isotropic parts.
#pragma once
#include "shoal/core/vec.hpp"

namespace shoal {

struct SymTensor3f {
  real xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;

  SHOAL_HD real trace() const { return xx + yy + zz; }
  // T : T = sum_ij T_ij T_ij
  SHOAL_HD real contract() const { return xx * xx + yy * yy + zz * zz + real(2) * (xy * xy + xz * xz + yz * yz); }
  SHOAL_HD Vec3f operator*(const Vec3f& v) const {
    return Vec3f(xx * v.x + xy * v.y + xz * v.z, xy * v.x + yy * v.y + yz * v.z, xz * v.x + yz * v.y + zz * v.z);
  }
  SHOAL_HD SymTensor3f operator+(const SymTensor3f& o) const {
    return {xx + o.xx, xy + o.xy, xz + o.xz, yy + o.yy, yz + o.yz, zz + o.zz};
  }
  SHOAL_HD SymTensor3f operator*(real s) const { return {xx * s, xy * s, xz * s, yy * s, yz * s, zz * s}; }
};

}  // namespace shoal
