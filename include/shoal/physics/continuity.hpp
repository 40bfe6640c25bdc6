// Continuity equation, SPH form (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30:543):
//   d rho_a / dt = rho_a sum_b V_b (u_a - u_b) . grad_a W_ab,   V_b = m_b / rho_b.
// Used for fluid particles (all neighbours) and for dynamic boundary particles (fluid neighbours only,
// Crespo et al. 2007, CMC 5:173).
#pragma once
#include "shoal/core/vec.hpp"

namespace shoal::continuity {

// The pair contribution without the rho_a factor (applied once per particle).
SHOAL_HD inline real pair(real volume_b, const Vec3f& vel_ab, const Vec3f& grad_w) {
  return volume_b * dot(vel_ab, grad_w);
}

}  // namespace shoal::continuity
