// Free-surface detection and normals, the first part of advanced shifting (Shifting=4).
//
// 1. Divergence of position (Lee et al. 2008; DualSPHysics 5.4):  (div r)_a = -sum_b V_b x_ab . grad_a W_ab,
//    about dim inside the fluid and smaller where the support is truncated. Thresholds (reference §5.2):
//    surface if div r < 1.7 (2D) / 2.75 (3D); isolated if div r < 1.1 (2D) / 1.8 (3D).
//    (DualSPHysics' GPU adds a neighbour-count test that can never pass and its CPU a count ratio test
//    that practically never passes — Appendix A.3/A.4; we keep the paper's intent: the div r threshold.)
// 2. Normal of a candidate (Bonet & Lok 1999 correction):  n_a = -L_a^-1 grad C_a / |L_a^-1 grad C_a|,
//    grad C_a = sum_b V_b grad_a W_ab,  L_a = sum_b V_b grad_a W_ab (x)(x_b - x_a), so that
//    L_a^-1 sum_b V_b (f_b - f_a) grad_a W_ab is the first-order-consistent gradient of f (L = I in a full
//    support). A singular L (|det L| < 1e-3, e.g. a particle with few neighbours) is not divided by: the
//    uncorrected direction -grad C/|grad C| is used.
// 3. Scan-region ("umbrella") test (Marrone et al. 2010, Comput. Methods Appl. Mech. Eng. 199:1193): with
//    T = x_a + h n_a, a neighbour b (fluid or wall) occupies the region of a if
//      |x_ab| >= sqrt(2) h  and  |x_b - T| < h,   or
//      |x_ab| <  sqrt(2) h  and  (2D) |n.(x_b - T)| + |tau.(x_b - T)| < h  (tau the tangent; the paper's
//                                 square around T — DualSPHysics 2D multiplies components instead, §5.2)
//                                (3D) the angle between x_b - x_a and n_a is below pi/4 (a cone).
//    A surface candidate whose region holds any neighbour is interior after all.
// 4. Smoothing and the near-surface layer: a surface particle's normal becomes the W V-weighted mean of its
//    own and its surface neighbours' normals (renormalised); an interior fluid particle with a surface
//    neighbour is "near the surface", with the normal of the same mean and d_min its distance to the
//    nearest surface neighbour.
#pragma once
#include <cstdint>

#include "shoal/core/mat3.hpp"
#include "shoal/core/vec.hpp"
#include "shoal/physics/shifting.hpp"

namespace shoal {

enum SurfaceType : std::uint8_t { kInterior = 0, kNearSurface = 1, kSurface = 2, kIsolated = 3 };

struct SurfaceThresholds {
  real surface = real(1.7), isolated = real(1.1);
  SHOAL_HD static SurfaceThresholds for_dim(int dim) {
    SurfaceThresholds t;
    if (dim == 3) { t.surface = real(2.75); t.isolated = real(1.8); }
    return t;
  }
};

// Sums of the first pass over all neighbours (fluid and wall) of a particle.
struct SurfaceSums {
  real div_r = 0;
  Vec3f grad_c;
  Mat3f l;
};

// x_ab = x_a - x_b, grad_w = grad_a W_ab.
SHOAL_HD inline void add_surface_pair(SurfaceSums& s, real volume_b, const Vec3f& x_ab, const Vec3f& grad_w) {
  s.div_r += position_divergence_pair(volume_b, dot(x_ab, grad_w));
  s.grad_c += grad_w * volume_b;
  s.l.add_outer(grad_w, -x_ab, volume_b);
}

SHOAL_HD inline std::uint8_t classify_surface(real div_r, const SurfaceThresholds& t) {
  if (div_r < t.isolated) return kIsolated;
  if (div_r < t.surface) return kSurface;
  return kInterior;
}

SHOAL_HD inline Vec3f unit_or_zero(const Vec3f& v) {
  const real n = norm(v);
  return n > real(1e-12) ? v * (real(1) / n) : Vec3f();
}

SHOAL_HD inline Vec3f surface_normal(const SurfaceSums& s, bool two_d) {
  Mat3f l = s.l;
  if (two_d) {
    l.m[0][1] = l.m[1][0] = l.m[1][2] = l.m[2][1] = 0;
    l.m[1][1] = 1;
  }
  Mat3f inv;
  Vec3f g = s.grad_c;
  if (two_d) g.y = 0;
  if (l.inverse(inv, real(1e-3))) g = inv * g;
  g = -g;
  if (two_d) g.y = 0;
  return unit_or_zero(g);
}

// Whether neighbour b (at x_b - x_a = d_ba) lies in the scan region of a (normal n, smoothing length h).
SHOAL_HD inline bool in_scan_region(const Vec3f& d_ba, const Vec3f& n, real h, bool two_d) {
  const real dist = norm(d_ba);
  const Vec3f to_t = d_ba - n * h;  // x_b - T
  if (dist >= real(1.41421356) * h) return norm(to_t) < h;
  if (two_d) {
    const Vec3f tau(-n.z, 0, n.x);
    const real a = dot(n, to_t), b = dot(tau, to_t);
    return (a < 0 ? -a : a) + (b < 0 ? -b : b) < h;
  }
  return dot(d_ba, n) > real(0.70710678) * dist;
}

// Per-particle result of the detection, kept for the shifting of the next step.
struct SurfaceState {
  Vec3f normal;
  Vec3f grad_c;    // sum_b V_b grad_a W_ab over fluid and wall neighbours
  real d_min = 0;  // distance to the nearest surface particle (2h when none is within the support)
  std::uint8_t type = kIsolated;
  bool touches_wall = false;
  bool sharp = false;  // a surface particle with a surface neighbour whose normal is > 30 degrees away
  // The struct's last byte, named so that it is written: else a copy reads an unwritten padding byte (what
  // compute-sanitizer's initcheck reports for every gather of the field).
  std::uint8_t unused = 0;
};
static_assert(sizeof(SurfaceState) == 32, "SurfaceState: no padding left unwritten");

}  // namespace shoal
