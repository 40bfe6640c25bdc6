// Tait equation of state (Batchelor 1967; Monaghan 1994, J. Comput. Phys. 110:399):
//   P = B [ (rho/rho0)^gamma - 1 ],  B = c0^2 rho0 / gamma,  c0 = coefsound * sqrt(g * hswl) unless
//   speedsound is given.
// XML keys: rho0, gamma, coefsound | speedsound.
#pragma once
#include <cmath>

#include "shoal/core/hd.hpp"

namespace shoal {

struct TaitEos {
  real rho0 = 1000, inv_rho0 = real(1e-3), gamma = 7, b = 0, c0 = 0;

  TaitEos() = default;
  TaitEos(double rho0_, double gamma_, double c0_)
      : rho0(real(rho0_)), inv_rho0(real(1.0 / rho0_)), gamma(real(gamma_)),
        b(real(c0_ * c0_ * rho0_ / gamma_)), c0(real(c0_)) {}

  SHOAL_HD real pressure(real rho) const {
    const real x = rho * inv_rho0;
    if (gamma == real(7)) {  // exact integer power: the common case, and much cheaper than pow
      const real x2 = x * x;
      return b * (x2 * x2 * x2 * x - real(1));
    }
    return b * (std::pow(x, gamma) - real(1));
  }
  // Inverse of pressure(): the density that gives pressure p.
  double density(double p) const { return double(rho0) * std::pow(1.0 + p / double(b), 1.0 / double(gamma)); }
};

}  // namespace shoal
