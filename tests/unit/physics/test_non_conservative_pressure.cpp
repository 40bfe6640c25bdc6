// The non-conservative pressure gradient (shoal/physics/non_conservative_pressure.hpp, Michel et al. 2023).
// Reference: the Bonet & Lok corrected difference gradient is exact for a linear field.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "backends/cpu/forces.hpp"
#include "support/force_terms.hpp"

namespace shoal {
namespace {

using testing::Patch;
using namespace testing::ale_lattice;

// A linear pressure field P = P0 + G . x on an irregular cloud (lattice jittered by 0.15 dp), uniform density:
// -grad P / rho = -G / rho0. Particles of type interior whose Shepard sum (computed here, all pairs) exceeds 0.95
// take the non-conservative form, which is exact to float round-off (bound 1e-4 of |G|/rho0: float sums of ~30
// terms and a float 2x2 inverse); there the symmetric form is not first-order consistent and misses by more
// than 1 %. Particles marked as surface, or poorly supported (the cloud's edges), keep the symmetric form: their
// acceleration equals the symmetric loop's. A band marked as touching a wall takes the difference form under the
// default rule (ShiftAdvNCPressWalls=difference) and keeps the symmetric one under the wall rule (symmetric).
TEST(NonConservativePressure, ExactForLinearPressureOnIrregularCloud) {
  for (const bool wall_rule : {false, true}) {
    Patch p = testing::lattice_patch(30, kDp, 2, 0.15, 23, kH);
    const Vec3d grad(3000, 0, -9810);
    for (std::size_t i = 0; i < p.pos.size(); ++i) {
      p.press[i] = real(2e4 + dot(grad, p.pos[i]));
      p.surface[i].type = p.pos[i].x > 0.25 ? kSurface : kInterior;  // a band that must keep the symmetric form
      p.surface[i].touches_wall = p.pos[i].z < 0.05;                  // and one as if next to a wall
    }
    compute_forces(terms(), p.cells, p.in());
    const std::vector<Vec3f> symmetric = p.ace;
    NonConservativePressure ncp;
    EXPECT_FALSE(ncp.symmetric_at_walls);  // the default rule
    ncp.symmetric_at_walls = wall_rule;
    const WendlandC2 w(kH, 2);
    ncp.w0 = w.w(0);
    ncp.mass_fluid = real(kMass);
    compute_forces(terms(ncp, AleCorrection{}), p.cells, p.in());
    const double g = norm(grad) / kRho0;
    int exact = 0, kept = 0, exact_at_wall = 0;
    double worst_symmetric = 0;
    for (std::size_t a = 0; a < p.pos.size(); ++a) {
      double shepard = kDp * kDp * ncp.w0;
      for (std::size_t b = 0; b < p.pos.size(); ++b) {
        const double d = norm(p.pos[a] - p.pos[b]);
        if (b != a && d <= 2 * kH) shepard += kDp * kDp * w.w(real(d));
      }
      const bool wall_keeps = wall_rule && p.surface[a].touches_wall;
      if (p.surface[a].type == kInterior && !wall_keeps && shepard > 0.95) {
        EXPECT_NEAR(p.ace[a].x, -grad.x / kRho0, 1e-4 * g) << "wall rule " << wall_rule;
        EXPECT_NEAR(p.ace[a].z, -grad.z / kRho0, 1e-4 * g) << "wall rule " << wall_rule;
        worst_symmetric = std::max(worst_symmetric, double(norm(symmetric[a] - Vec3f(grad * (-1 / kRho0)))));
        ++exact;
        exact_at_wall += p.surface[a].touches_wall;
      } else {
        EXPECT_NEAR(p.ace[a].x, symmetric[a].x, 1e-5 * std::abs(symmetric[a].x) + 1e-5 * g);
        EXPECT_NEAR(p.ace[a].z, symmetric[a].z, 1e-5 * std::abs(symmetric[a].z) + 1e-5 * g);
        ++kept;
      }
    }
    EXPECT_GT(exact, 300);
    EXPECT_GT(kept, 200);
    EXPECT_GT(worst_symmetric, 0.01 * g);
    if (wall_rule) EXPECT_EQ(exact_at_wall, 0);
    else EXPECT_GT(exact_at_wall, 20);
  }
}

}  // namespace
}  // namespace shoal
