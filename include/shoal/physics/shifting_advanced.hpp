// Advanced shifting (Shifting=4; the DualSPHysics 5.4 form of the seed's "Shifting close to the free
// surface", reference §5.2 step 4), applied in the Symplectic corrector from the free-surface state of the
// predictor (shoal/physics/free_surface.hpp). XML key: ShiftAdvCoef (A, default -0.01).
//   s = grad C                                  interior particles (type 0)
//   s = grad C - theta n (n . grad C)           near-surface (1) and surface (2) particles:
//       theta = clamp((2h - d_min)/h, 0, 1)     the normal part removed fully within h of the surface,
//                                               fading out towards 2h
//   s = 0                                       isolated particles (3), surface particles touching a wall
//                                               or on a sharp crest (a surface neighbour's normal > 30 deg
//                                               away), near-surface particles touching a wall
//   dx = A h min(h, d_min) s,  each component clipped to +-0.1 dp  (= A h^2 grad C deep inside).
// Deviation from DualSPHysics 5.4, on purpose: there, without ALE terms the near-surface and surface
// particles get no shift at all (reference Appendix A.7); the paper's tangential shift needs no ALE to be
// meaningful, so Shoal applies it with or without ALE (docs/formulation.md).
#pragma once
#include "shoal/physics/free_surface.hpp"

namespace shoal {

struct AdvancedShiftLaw {
  real coef = real(-0.01);
  real h = 0, max_step = 0;
  bool two_d = true;

  SHOAL_HD Vec3f displacement(const SurfaceState& s) const {
    if (s.type == kIsolated) return Vec3f();
    if (s.type != kInterior && s.touches_wall) return Vec3f();
    if (s.type == kSurface && s.sharp) return Vec3f();
    Vec3f dir = s.grad_c;
    if (s.type != kInterior) {
      real theta = (real(2) * h - s.d_min) / h;
      theta = theta < 0 ? real(0) : (theta > 1 ? real(1) : theta);
      dir = dir - s.normal * (theta * dot(s.normal, dir));
    }
    const real reach = s.d_min < h ? s.d_min : h;
    Vec3f d = dir * (coef * h * reach);
    if (two_d) d.y = 0;
    const auto clip = [this](real x) { return x > max_step ? max_step : (x < -max_step ? -max_step : x); };
    return Vec3f(clip(d.x), clip(d.y), clip(d.z));
  }
};

}  // namespace shoal
