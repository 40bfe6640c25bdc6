// Viscosity (shoal/physics/viscosity.hpp). Reference: Monaghan's (1992) artificial viscosity acts on
// approaching pairs only and is scaled by ViscoBoundFactor against walls.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "shoal/physics/eos.hpp"
#include "shoal/physics/viscosity.hpp"

namespace shoal {
namespace {

TEST(PairTerms, ArtificialViscosityOnlyForApproachingPairs) {
  ArtificialViscosity av;
  av.alpha_c0_h = 1;
  const Vec3f r(1, 0, 0), grad(-1, 0, 0);
  EXPECT_EQ(norm(av.acceleration(r, 1.01f, Vec3f(1, 0, 0), 1000, 1000, 1, grad, false)), 0.0f);  // separating
  EXPECT_GT(norm(av.acceleration(r, 1.01f, Vec3f(-1, 0, 0), 1000, 1000, 1, grad, false)), 0.0f);
  av.bound_factor = 0;
  EXPECT_EQ(norm(av.acceleration(r, 1.01f, Vec3f(-1, 0, 0), 1000, 1000, 1, grad, true)), 0.0f);
}

}  // namespace
}  // namespace shoal
