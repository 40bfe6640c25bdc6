// The Tait equation of state (shoal/physics/eos.hpp): its inverse, and the background pressure as a constant.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "shoal/physics/eos.hpp"

namespace shoal {
namespace {

TEST(Eos, TaitInverse) {
  const TaitEos eos(1000, 7, 50);
  for (double p : {-1e4, 0.0, 1e3, 1e5}) EXPECT_NEAR(eos.pressure(real(eos.density(p))), p, 1e-5 * eos.b);
  const TaitEos eos6(1000, 6, 50);  // the generic pow path
  EXPECT_NEAR(eos6.pressure(real(eos6.density(2e4))), 2e4, 1e-5 * eos6.b);
}

// BackgroundPressure adds a constant to the Tait pressure, and the inverse ignores it.
TEST(TaitEos, BackgroundPressureIsAConstantOffset) {
  const TaitEos plain(1000, 7, 20), shifted(1000, 7, 20, 250);
  for (real rho : {real(990), real(1000), real(1013)}) EXPECT_NEAR(shifted.pressure(rho) - plain.pressure(rho), 250, 1e-2);
  EXPECT_NEAR(shifted.density(0), 1000, 1e-9);
}

}  // namespace
}  // namespace shoal
