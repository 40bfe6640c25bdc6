// Tait equation of state (Batchelor 1967; Monaghan 1994, J. Comput. Phys. 110:399):
//   P = B [ (rho/rho0)^gamma - 1 ] + P_b,  B = c0^2 rho0 / gamma,  c0 = coefsound * sqrt(g * hswl) unless
//   speedsound is given. P_b (BackgroundPressure, default 0) is a constant that keeps P positive in flows
//   whose pressure falls below the reference: a uniform P_b exerts no net force on a regular particle
//   arrangement, but the symmetric pressure gradient turns it into a repulsion between clustering particles
//   (the tensile instability of negative pressures; Adami et al. 2013 use the same device).
// XML keys: rho0, gamma, coefsound | speedsound, BackgroundPressure.
#pragma once
#include <cmath>

#include "shoal/core/hd.hpp"

namespace shoal {

struct TaitEos {
  real rho0 = 1000, inv_rho0 = real(1e-3), gamma = 7, b = 0, c0 = 0, background = 0;

  TaitEos() = default;
  TaitEos(double rho0_, double gamma_, double c0_, double background_ = 0)
      : rho0(real(rho0_)), inv_rho0(real(1.0 / rho0_)), gamma(real(gamma_)),
        b(real(c0_ * c0_ * rho0_ / gamma_)), c0(real(c0_)), background(real(background_)) {}

  SHOAL_HD real pressure(real rho) const {
    const real x = rho * inv_rho0;
    if (gamma == real(7)) {  // exact integer power: the common case, and much cheaper than pow
      const real x2 = x * x;
      return b * (x2 * x2 * x2 * x - real(1)) + background;
    }
    return b * (std::pow(x, gamma) - real(1)) + background;
  }
  // Inverse of pressure() without the background: the density whose Tait pressure is p.
  double density(double p) const { return double(rho0) * std::pow(1.0 + p / double(b), 1.0 / double(gamma)); }
};

}  // namespace shoal
