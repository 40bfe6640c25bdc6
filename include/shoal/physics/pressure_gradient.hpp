// Pressure term of the momentum equation, symmetric (conservative) SPH form
// (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30:543):
//   (du_a/dt)_P = - sum_b m_b (P_a + P_b) / (rho_a rho_b) grad_a W_ab
// which conserves linear momentum exactly (the pair term is antisymmetric in a, b).
// The cubic-spline tensile correction (kernels.hpp) adds f_ab^4 (R_a + R_b) to the coefficient.
#pragma once
#include "shoal/core/vec.hpp"

namespace shoal::pressure_gradient {

// Scalar coefficient c such that the pair acceleration is -m_b c grad_a W_ab. Takes 1/rho (computed once
// per particle) so that the pair loop does no division here.
SHOAL_HD inline real symmetric_coef(real p_a, real p_b, real inv_rho_a, real inv_rho_b) {
  return (p_a + p_b) * inv_rho_a * inv_rho_b;
}

}  // namespace shoal::pressure_gradient
