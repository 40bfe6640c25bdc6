// Pressure term of the momentum equation, symmetric (conservative) SPH form
// (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30:543):
//   (du_a/dt)_P = - sum_b m_b (P_a + P_b) / (rho_a rho_b) grad_a W_ab
// which conserves linear momentum exactly (the pair term is antisymmetric in a, b).
// The cubic-spline tensile correction (kernels.hpp) adds f_ab^4 (R_a + R_b) to the coefficient.
// The term of family Pressure unless the non-conservative form is chosen (non_conservative_pressure.hpp).
#pragma once
#include <type_traits>

#include "shoal/core/vec.hpp"
#include "shoal/physics/term.hpp"

namespace shoal {

namespace pressure_gradient {

// Scalar coefficient c such that the pair acceleration is -m_b c grad_a W_ab. Takes 1/rho (computed once
// per particle) so that the pair loop does no division here.
SHOAL_HD inline real symmetric_coef(real p_a, real p_b, real inv_rho_a, real inv_rho_b) {
  return (p_a + p_b) * inv_rho_a * inv_rho_b;
}

// The coefficient of a pair with the kernel's tensile correction, if it has one.
template <class Kernel>
SHOAL_HD inline real pair_coef(const Kernel& w, const PairSide& a, const Pair& p) {
  real coef = symmetric_coef(a.press, p.press_b, a.inv_rho, p.inv_rho_b);
  if constexpr (Kernel::has_tensile_correction)
    coef += w.tensile_f4(p.dist) * (a.tensile + Kernel::tensile_r(p.press_b, p.rho_b));
  return coef;
}

}  // namespace pressure_gradient

struct SymmetricPressure : TermBase {
  using Family = family::Pressure;
  static constexpr const char* name = "symmetric";
  template <class Setup>
  static bool chosen(const Setup& s) {
    const auto& f = s.formulation;
    return !(f.advanced_shifting() && f.shift_adv_ale && f.shift_adv_ncpress);
  }
  template <class Setup, class Kernel>
  static SymmetricPressure build(const Setup&, const Kernel&) { return {}; }

  template <class C, class Own, class Sums>
  SHOAL_PAIR void pair(const C& c, const PairSide& a, const Own&, const Pair& p, Sums&, Vec3f& ace) const {
    ace -= p.grad_w * (p.mass_b * pressure_gradient::pair_coef(c.kernel, a, p));
  }
};

}  // namespace shoal
