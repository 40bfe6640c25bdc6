// The force loop as a whole (shoal/physics/term.hpp, backends/common/particle_interaction.hpp): every pair
// term is antisymmetric in a, b, so the loop conserves linear momentum exactly (float round-off of the sums
// only); and the term registry (backends/common/term_selection.hpp) compiles the valid combinations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "backends/common/term_selection.hpp"
#include "backends/cpu/forces.hpp"
#include "shoal/physics/eos.hpp"
#include "support/force_terms.hpp"

namespace shoal {
namespace {

using testing::Patch;
using testing::diffusion;
using testing::make_patch;
using testing::terms;

template <class K>
void check_momentum(int dim) {
  const double dp = 0.01, h = 1.5 * dp, rho0 = 1000, mass = rho0 * std::pow(dp, dim);
  Patch p = make_patch(dim == 2 ? 30 : 10, dp, dim, 0.2, 7, h);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const TaitEos eos(rho0, 7, 20);
  for (std::size_t i = 0; i < p.pos.size(); ++i) {
    p.vel[i] = Vec3f(real(u(rng)), dim == 3 ? real(u(rng)) : 0, real(u(rng)));
    p.rho[i] = real(rho0 * (1 + 0.01 * u(rng)));
    p.press[i] = eos.pressure(p.rho[i]);
  }
  ArtificialViscosity av;
  av.alpha_c0_h = real(0.1 * 20 * h);
  const auto t = terms(K(h, dim), h, mass, dim, av,
                       diffusion<Fourtakas2019Full>(real(0.1 * 2 * h * 20), HydrostaticDensity(rho0, 9.81, eos.b, 7)));
  compute_forces(t, p.cells, p.in());
  double sx = 0, sz = 0, scale = 0;
  for (std::size_t i = 0; i < p.pos.size(); ++i) {
    sx += mass * p.ace[i].x;
    sz += mass * p.ace[i].z;
    scale += mass * norm(p.ace[i]);
  }
  // Exact antisymmetry in float: only the summation round-off (~1e-7 per term) remains.
  EXPECT_LT(std::abs(sx), 1e-5 * scale);
  EXPECT_LT(std::abs(sz), 1e-5 * scale);
}

TEST(PairTerms, MomentumConservedWendland2D) { check_momentum<WendlandC2>(2); }
TEST(PairTerms, MomentumConservedWendland3D) { check_momentum<WendlandC2>(3); }
TEST(PairTerms, MomentumConservedCubic2D) { check_momentum<CubicSpline>(2); }

// The registry compiles every valid combination of its terms for each kernel: 3 viscosities x 4 diffusions x
// 2 cleaning x 4 of {pressure, shifting, ALE} (symmetric alone, + standard shifting, + ALE, NC pressure + ALE;
// the NC pressure needs the ALE terms and the ALE terms exclude standard shifting) = 96, twice.
TEST(TermRegistry, CompilesTheValidCombinations) {
  static_assert(kCompiledFormulations == 2 * 3 * 4 * 2 * 4, "the registry's valid combinations changed");
  std::printf("force loops compiled per backend: %zu\n", kCompiledFormulations);
  using Bad = ForceTerms<WendlandC2, NonConservativePressure, ArtificialViscosity>;  // NC pressure without ALE
  EXPECT_FALSE(Bad::valid);
  using Good = ForceTerms<WendlandC2, NonConservativePressure, ArtificialViscosity, AleCorrection>;
  EXPECT_TRUE(Good::valid);
}

}  // namespace
}  // namespace shoal
