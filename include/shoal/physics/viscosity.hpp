// Viscous terms of the momentum equation. XML keys: ViscoTreatment, Visco, ViscoBoundFactor.
//
// Artificial viscosity (Monaghan 1992, Annu. Rev. Astron. Astrophys. 30:543), ViscoTreatment=1:
//   for u_ab . x_ab < 0:  mu_ab = h u_ab.x_ab / (r^2 + eta^2),  Pi_ab = -alpha c0 mu_ab / rho_ab_mean,
//   (du_a/dt)_V = - sum_b m_b Pi_ab grad_a W_ab.   alpha = Visco (x ViscoBoundFactor for wall pairs).
// Laminar viscosity (Lo & Shao 2002, Appl. Ocean Res. 24:275; Morris et al. 1997), ViscoTreatment=3:
//   (du_a/dt)_V = sum_b m_b 4 nu (x_ab . grad_a W_ab) / ((rho_a + rho_b)(r^2 + eta^2)) u_ab,  nu = Visco.
// eta^2 = 0.01 h^2 keeps both finite for coincident particles.
#pragma once
#include "shoal/core/vec.hpp"
#include "shoal/physics/term.hpp"

namespace shoal {

struct ArtificialViscosity : TermBase {
  using Family = family::Viscosity;
  static constexpr const char* name = "Monaghan1992";
  real alpha_c0_h = 0;  // alpha * c0 * h
  real bound_factor = 1;

  template <class Setup>
  static bool chosen(const Setup& s) { return s.formulation.visco == decltype(s.formulation.visco)::Artificial; }
  template <class Setup, class Kernel>
  static ArtificialViscosity build(const Setup& s, const Kernel&) {
    ArtificialViscosity v;
    v.alpha_c0_h = real(s.formulation.visco_value * s.constants.c0 * s.constants.h);
    v.bound_factor = real(s.formulation.visco_bound_factor);
    return v;
  }
  template <class C, class Own, class Sums>
  SHOAL_PAIR void pair(const C&, const PairSide& a, const Own&, const Pair& p, Sums&, Vec3f& ace) const {
    ace += acceleration(p.r, p.inv_r2_eta2, p.vel_ab, a.rho, p.rho_b, p.mass_b, p.grad_w, p.wall_b);
  }

  // Acceleration contribution for one pair (to be added to du_a/dt).
  // inv_r2_eta2 = 1/(r^2 + eta^2), computed once per pair by the caller.
  SHOAL_PAIR Vec3f acceleration(const Vec3f& r_ab, real inv_r2_eta2, const Vec3f& vel_ab, real rho_a, real rho_b,
                                real mass_b, const Vec3f& grad_w, bool wall_pair) const {
    const real vr = dot(vel_ab, r_ab);
    if (vr >= 0) return Vec3f();
    const real coef = wall_pair ? alpha_c0_h * bound_factor : alpha_c0_h;
    const real pi_ab = real(-2) * coef * vr * inv_r2_eta2 / (rho_a + rho_b);  // = -alpha c0 mu / rho_mean
    return grad_w * (-mass_b * pi_ab);
  }
};

struct LaminarViscosity : TermBase {
  using Family = family::Viscosity;
  static constexpr const char* name = "LoShao2002";
  real nu = 0;
  real bound_factor = 1;

  template <class Setup>
  static bool chosen(const Setup& s) { return s.formulation.visco == decltype(s.formulation.visco)::Laminar; }
  template <class Setup, class Kernel>
  static LaminarViscosity build(const Setup& s, const Kernel&) {
    LaminarViscosity v;
    v.nu = real(s.formulation.visco_value);
    v.bound_factor = real(s.formulation.visco_bound_factor);
    return v;
  }
  template <class C, class Own, class Sums>
  SHOAL_PAIR void pair(const C&, const PairSide& a, const Own&, const Pair& p, Sums&, Vec3f& ace) const {
    ace += acceleration(p.r, p.inv_r2_eta2, p.vel_ab, a.rho, p.rho_b, p.mass_b, p.grad_w, p.wall_b);
  }

  SHOAL_PAIR Vec3f acceleration(const Vec3f& r_ab, real inv_r2_eta2, const Vec3f& vel_ab, real rho_a, real rho_b,
                                real mass_b, const Vec3f& grad_w, bool wall_pair) const {
    const real n = wall_pair ? nu * bound_factor : nu;
    const real coef = mass_b * real(4) * n * dot(r_ab, grad_w) * inv_r2_eta2 / (rho_a + rho_b);
    return vel_ab * coef;
  }
};

}  // namespace shoal
