// Continuity (shoal/physics/continuity.hpp). Reference: the SPH divergence of a linear velocity field on a
// regular lattice is exact up to the lattice's kernel-sum error.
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

TEST(PairTerms, ContinuityOfLinearVelocityField) {
  // u = (alpha x, 0, 0) => div u = alpha, d rho/dt = -rho alpha. Interior particles of a regular lattice
  // (one support away from the edges); SPH sum error at h/dp = 1.5 is below 1 %.
  const double dp = 0.01, h = 1.5 * dp, rho0 = 1000, alpha = 0.5;
  Patch p = make_patch(30, dp, 2, 0.0, 1, h);
  for (std::size_t i = 0; i < p.pos.size(); ++i) {
    p.vel[i] = Vec3f(real(alpha * p.pos[i].x), 0, 0);
    p.rho[i] = real(rho0);
  }
  const auto t = terms(WendlandC2(h, 2), h, rho0 * dp * dp, 2, ArtificialViscosity{});
  compute_forces(t, p.cells, p.in());
  int checked = 0;
  for (std::size_t i = 0; i < p.pos.size(); ++i) {
    const Vec3d& x = p.pos[i];
    if (x.x < 3 * h || x.x > 0.3 - 3 * h || x.z < 3 * h || x.z > 0.3 - 3 * h) continue;
    EXPECT_NEAR(p.drho[i], -rho0 * alpha, 0.01 * rho0 * alpha);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

}  // namespace
}  // namespace shoal
