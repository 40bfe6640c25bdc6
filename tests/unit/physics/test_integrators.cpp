// The time integrators (shoal/physics/integrators.hpp). References: the Symplectic scheme is exact for a
// constant acceleration, and its density update is the [1/1] Pade approximant of the exponential.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "shoal/physics/eos.hpp"
#include "shoal/physics/integrators.hpp"

namespace shoal {
namespace {

TEST(Integrators, SymplecticExactForConstantAcceleration) {
  const Vec3f g(0, 0, real(-9.81));
  integrate::FluidState s{Vec3d(0, 0, 1), Vec3f(1, 0, 2), 1000};
  double t = 0;
  const real dt = real(1e-3);
  for (int i = 0; i < 1000; ++i) {
    const auto half = integrate::symplectic_predictor(s, Vec3f(), 0, g, dt);
    s = integrate::symplectic_corrector(s, Vec3f(), 0, half.rho, g, dt);
    t += dt;
  }
  EXPECT_NEAR(s.pos.x, t, 1e-5);
  EXPECT_NEAR(s.pos.z, 1 + 2 * t - 0.5 * 9.81 * t * t, 1e-4);
  EXPECT_NEAR(s.vel.z, 2 - 9.81 * t, 1e-4);
}

TEST(Integrators, SymplecticDensityIsExponentialToSecondOrder) {
  // d rho/dt = -k rho has rho(t) = rho0 exp(-k t); the (2-eps)/(2+eps) update is its [1/1] Pade approximant.
  real rho = 1000;
  const real k = 2, dt = real(1e-3);
  for (int i = 0; i < 500; ++i) {
    const real half = rho + real(0.5) * dt * (-k * rho);
    rho = integrate::symplectic_density(rho, half, -k * half, dt);
  }
  // Truncation (k dt)^3/12 per step is negligible; the bound is float round-off over 500 steps (500 x 6e-8).
  EXPECT_NEAR(rho, 1000 * std::exp(-1.0), 5e-5 * 1000 * std::exp(-1.0));
}

}  // namespace
}  // namespace shoal
