// The symmetric pressure gradient (shoal/physics/pressure_gradient.hpp). Reference: a hydrostatic pressure field
// balances gravity, -grad P / rho = g, at interior particles of a regular lattice.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "backends/cpu/forces.hpp"
#include "shoal/physics/eos.hpp"
#include "support/force_terms.hpp"

namespace shoal {
namespace {

using testing::Patch;
using testing::make_patch;
using testing::terms;

TEST(PairTerms, PressureGradientOfHydrostaticField) {
  // P = rho0 g (H - z): -grad P / rho = +g z-hat. Two checks per interior particle:
  //  - the float gather loop equals a double-precision all-pairs evaluation of the same symmetric sum to
  //    0.3 % of g (float round-off of P_b - P_a ~ 100 Pa against P ~ 1e3 Pa);
  //  - that sum is within 1.5 % of g: the symmetric form is not zeroth-order consistent (the P_a sum over
  //    volumes that vary with the hydrostatic density, and the lattice normalisation), about 0.9 % here at
  //    h/dp = 1.5. The non-conservative form of Michel et al. (2023) is the cure for this error.
  const double dp = 0.01, h = 1.5 * dp, rho0 = 1000, g = 9.81, H = 0.3;
  Patch p = make_patch(30, dp, 2, 0.0, 1, h);
  const TaitEos eos(rho0, 7, 30);
  for (std::size_t i = 0; i < p.pos.size(); ++i) {
    const double pr = rho0 * g * (H - p.pos[i].z);
    p.rho[i] = real(eos.density(pr));
    p.press[i] = eos.pressure(p.rho[i]);
  }
  const WendlandC2 kernel(h, 2);
  const double mass = rho0 * dp * dp;
  const auto t = terms(kernel, h, mass, 2, ArtificialViscosity{});
  compute_forces(t, p.cells, p.in());
  int checked = 0;
  for (std::size_t i = 0; i < p.pos.size(); ++i) {
    const Vec3d& x = p.pos[i];
    if (x.x < 3 * h || x.x > 0.3 - 3 * h || x.z < 3 * h || x.z > 0.3 - 3 * h) continue;
    double ax = 0, az = 0;
    for (std::size_t b = 0; b < p.pos.size(); ++b) {
      const Vec3d r = x - p.pos[b];
      const double d = norm(r);
      if (d == 0 || d > 2 * h) continue;
      const double c = -mass * (double(p.press[i]) + p.press[b]) / (double(p.rho[i]) * p.rho[b]) *
                       double(kernel.grad_factor(real(d)));
      ax += c * r.x;
      az += c * r.z;
    }
    EXPECT_NEAR(p.ace[i].z, az, 0.003 * g);
    EXPECT_NEAR(p.ace[i].x, ax, 0.003 * g);
    EXPECT_NEAR(az, g, 0.015 * g);
    EXPECT_NEAR(ax, 0, 0.003 * g);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

}  // namespace
}  // namespace shoal
