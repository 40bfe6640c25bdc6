// Smoothing kernels, support radius 2h.
//
// Wendland C2 (Wendland 1995, Adv. Comput. Math. 4:389):
//   W(q) = a_D (1 + 2q)(1 - q/2)^4,  q = r/h in [0, 2];  a_D = 7/(4 pi h^2) (2D), 21/(16 pi h^3) (3D).
//   F(r) = (1/r) dW/dr = -(5 a_D / h^2)(1 - q/2)^3.
// Cubic spline (Monaghan & Lattanzio 1985, Astron. Astrophys. 149:135):
//   W = a_D [1 - 1.5 q^2 + 0.75 q^3] (q <= 1),  a_D/4 (2 - q)^3 (1 < q <= 2);
//   a_D = 10/(7 pi h^2) (2D), 1/(pi h^3) (3D). With the tensile-instability correction of
//   Monaghan (2000, J. Comput. Phys. 159:290): f_ab = W_ab / W(dp), R = 0.01 P/rho^2 (P > 0) or
//   -0.2 P/rho^2 (P < 0), added to the pressure coefficient as f^4 (R_a + R_b); dp = h/1.5 as in
//   DualSPHysics.
// XML key: Kernel = wendland (2, default) | cubic (1).
//
// Contract: callers evaluate a kernel only for 0 < r <= 2h (the pair filter); the kernels do not test q.
#pragma once
#include "shoal/core/hd.hpp"
#include "shoal/core/vec.hpp"

namespace shoal {

struct WendlandC2 {
  static constexpr bool has_tensile_correction = false;
  real h = 0, inv_h = 0, alpha = 0, grad_coef = 0;

  WendlandC2() = default;
  WendlandC2(double h_, int dim) : h(real(h_)), inv_h(real(1.0 / h_)) {
    const double a = dim == 2 ? 7.0 / (4.0 * kPi * h_ * h_) : 21.0 / (16.0 * kPi * h_ * h_ * h_);
    alpha = real(a);
    grad_coef = real(-5.0 * a / (h_ * h_));
  }
  SHOAL_PAIR real w(real r) const {
    const real q = r * inv_h;
    const real t = real(1) - real(0.5) * q;
    const real t2 = t * t;
    return alpha * (real(1) + real(2) * q) * t2 * t2;
  }
  // F = (1/r) dW/dr, so that grad_a W_ab = F * (x_a - x_b).
  SHOAL_PAIR real grad_factor(real r) const {
    const real t = real(1) - real(0.5) * r * inv_h;
    return grad_coef * t * t * t;
  }
};

struct CubicSpline {
  static constexpr bool has_tensile_correction = true;
  real h = 0, inv_h = 0, alpha = 0, inv_w_dp = 0;

  CubicSpline() = default;
  CubicSpline(double h_, int dim) : h(real(h_)), inv_h(real(1.0 / h_)) {
    alpha = real(dim == 2 ? 10.0 / (7.0 * kPi * h_ * h_) : 1.0 / (kPi * h_ * h_ * h_));
    inv_w_dp = real(1) / w(real(h_ / 1.5));
  }
  SHOAL_PAIR real w(real r) const {
    const real q = r * inv_h;
    if (q <= real(1)) return alpha * (real(1) - real(1.5) * q * q + real(0.75) * q * q * q);
    const real t = real(2) - q;
    return real(0.25) * alpha * t * t * t;
  }
  SHOAL_PAIR real grad_factor(real r) const {
    const real q = r * inv_h;
    if (q <= real(1)) return alpha * inv_h * inv_h * (real(-3) + real(2.25) * q);
    const real t = real(2) - q;
    return real(-0.75) * alpha * inv_h * t * t / r;
  }
  // Monaghan (2000) tensile correction term f_ab^4, to be multiplied by (R_a + R_b).
  SHOAL_HD real tensile_f4(real r) const {
    const real f = w(r) * inv_w_dp;
    const real f2 = f * f;
    return f2 * f2;
  }
  SHOAL_HD static real tensile_r(real pressure, real rho) {
    const real p_rho2 = pressure / (rho * rho);
    return pressure > 0 ? real(0.01) * p_rho2 : real(-0.2) * p_rho2;
  }
};

}  // namespace shoal
