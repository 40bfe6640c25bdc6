// ALE corrective terms (shoal/physics/ale.hpp, Antuono et al. 2021). References: exact properties of the
// discrete operators (a sum of pair terms antisymmetric in a, b totals zero) and the continuous identities the
// ALE terms discretise, (û . grad) u and û . grad rho.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "backends/cpu/forces.hpp"
#include "support/force_terms.hpp"

namespace shoal {
namespace {

using testing::Patch;
using namespace testing::ale_lattice;

// The ALE sums of every particle of p by an all-pairs loop (fluid and wall neighbours; walls unshifted).
std::vector<AleAccum> ale_sums(const Patch& p) {
  const WendlandC2 w(kH, 2);
  const AleCorrection ale;
  std::vector<AleAccum> sums(p.pos.size());
  for (std::size_t a = 0; a < p.pos.size(); ++a)
    for (std::size_t b = 0; b < p.pos.size(); ++b) {
      const Vec3f r(p.pos[a] - p.pos[b]);
      const real d = norm(r);
      if (b == a || d > 2 * kH) continue;
      const real volume_b = real(kMass) / p.rho[b];
      ale.add(sums[a], volume_b, p.rho[a], p.rho[b], p.vel[a], p.vel[b], p.adv_shift[a], p.adv_shift[b],
               r * w.grad_factor(d));
    }
  return sums;
}

AleCorrection ale_form(bool paired) {
  AleCorrection ale;
  ale.paired = paired;
  return ale;
}

void randomise(Patch& p, unsigned seed) {
  testing::randomise_flow(p, kRho0, seed, [&](std::size_t i, bool fluid, const auto& draw) {
    p.adv_shift[i] = fluid ? Vec3f(real(1e-4 * draw()), 0, real(1e-4 * draw())) : Vec3f();
  });
}

// The symmetric parts of the seed's ALE terms on an irregular cloud (lattice jittered by 0.25 dp) with random
// u, û and rho (2 %): sum_a V_a div(rho û)_a = 0 (mass) and sum_a m_a div(rho u (x) û)_a / rho_a = 0 (linear
// momentum), to float round-off of the sums (relative 1e-5 of the sum of magnitudes). Control: the
// non-symmetric part rho_a div(û)_a does not total zero (above 1e-2 of its magnitudes), so the check can fail.
TEST(AleTerms, SymmetricPartsConserveMassAndMomentum) {
  Patch p = testing::lattice_patch(30, kDp, 2, 0.25, 17, kH);
  randomise(p, 3);
  const std::vector<AleAccum> sums = ale_sums(p);
  double mass = 0, mass_scale = 0, div = 0, div_scale = 0;
  Vec3d mom, mom_scale;
  for (std::size_t a = 0; a < p.pos.size(); ++a) {
    const double volume = kMass / p.rho[a];
    const double flux = volume * AleCorrection::mass_flux(sums[a], p.rho[a]);
    mass += flux;
    mass_scale += std::abs(volume * p.rho[a] * sums[a].s_a) + std::abs(volume * p.rho[a] * sums[a].s_b);
    const double d = volume * p.rho[a] * AleCorrection::shift_divergence(sums[a]);
    div += d;
    div_scale += std::abs(d);
    const Vec3d f = Vec3d(AleCorrection::momentum_flux(sums[a], p.rho[a], p.vel[a])) * (kMass / p.rho[a]);
    mom += f;
    mom_scale += Vec3d(std::abs(f.x), 0, std::abs(f.z));
  }
  EXPECT_LT(std::abs(mass), 1e-5 * mass_scale);
  EXPECT_LT(std::abs(mom.x), 1e-5 * mom_scale.x);
  EXPECT_LT(std::abs(mom.z), 1e-5 * mom_scale.z);
  EXPECT_GT(std::abs(div), 1e-2 * div_scale);
}

// The terms discretise the transport derivatives: on the interior of a regular lattice at uniform density,
// with û = (c + lambda x, 0, d + mu z) and u = (alpha z, 0, beta x),
//   div(rho û) -> rho0 (lambda + mu),  div(û) -> lambda + mu,  d rho/dt (ALE) -> û . grad rho = 0,
//   d u/dt (ALE) -> (û . grad) u = (û_z alpha, 0, û_x beta).
// SPH sums of linear fields on a regular lattice at h/dp = 1.5 are within about 1 % (the continuity test of
// test_continuity.cpp); bound 2 % of the expected magnitude. (At uniform number density a density that varies
// would not be a fluid state: V_b = m/rho_b would no longer tile the space, and the symmetric sum is not
// consistent then; that is why the density is uniform here.)
TEST(AleTerms, BothFormsDiscretiseTheTransportDerivatives) {
  Patch p = testing::lattice_patch(30, kDp, 2, 0.0, 1, kH);
  const double alpha = 2, beta = -3, c = 0.3, d = 0.2, lambda = 1.5, mu = -0.5;
  for (std::size_t i = 0; i < p.pos.size(); ++i) {
    const Vec3d& x = p.pos[i];
    p.vel[i] = Vec3f(real(alpha * x.z), 0, real(beta * x.x));
    p.rho[i] = real(kRho0);
    p.adv_shift[i] = Vec3f(real(c + lambda * x.x), 0, real(d + mu * x.z));
  }
  const std::vector<AleAccum> sums = ale_sums(p);
  const double div = lambda + mu;
  int checked = 0;
  for (std::size_t i = 0; i < p.pos.size(); ++i) {
    const Vec3d& x = p.pos[i];
    if (x.x < 3 * kH || x.x > 0.3 - 3 * kH || x.z < 3 * kH || x.z > 0.3 - 3 * kH) continue;
    EXPECT_NEAR(AleCorrection::mass_flux(sums[i], p.rho[i]), kRho0 * div, 0.02 * kRho0 * std::abs(div));
    EXPECT_NEAR(AleCorrection::shift_divergence(sums[i]), div, 0.02 * std::abs(div));
    EXPECT_NEAR(AleCorrection::shift_divergence_symmetric(sums[i]), div, 0.02 * std::abs(div));
    for (bool paired : {false, true}) {
      const AleCorrection ale = ale_form(paired);
      EXPECT_NEAR(ale.density_rate(sums[i], p.rho[i]), 0, 0.02 * kRho0 * std::abs(div)) << "paired " << paired;
      const Vec3f ace = ale.acceleration(sums[i], real(1) / p.rho[i], p.vel[i]);
      const Vec3f shift = p.adv_shift[i];
      const double ex = shift.z * alpha, ez = shift.x * beta;
      const double scale = std::max(std::abs(ex), std::abs(ez));
      EXPECT_NEAR(ace.x, ex, 0.02 * scale) << "paired " << paired;
      EXPECT_NEAR(ace.z, ez, 0.02 * scale) << "paired " << paired;
    }
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

// Where the support is cut (the edges of a patch: a free surface), with û along grad C as shifting makes it
// (û_a = A h^2 grad C_a, grad C_a = sum_b V_b grad W) and uniform density, the continuum ALE density rate
// û . grad rho is zero. The paired form (ShiftAdvALE=2) gives zero up to float round-off of its sums (its pair
// terms carry rho_b - rho_a; bound 1e-5 of the seed's largest value); the seed's form gives 2 rho_a û_a . grad C_a
// (its symmetric operators' zeroth-order error) to 1e-4 relative — the O(c0/h) term that makes dynamic cases
// noisy with it (docs/stability.md). Control: that value is large at the edge (above rho0 |û|_max / h / 10).
TEST(AleTerms, PairedFormHasNoZerothOrderErrorAtASurface) {
  Patch p = testing::lattice_patch(20, kDp, 2, 0.1, 41, kH);
  const WendlandC2 w(kH, 2);
  std::vector<Vec3f> grad_c(p.pos.size());
  for (std::size_t a = 0; a < p.pos.size(); ++a)
    for (std::size_t b = 0; b < p.pos.size(); ++b) {
      const Vec3f r(p.pos[a] - p.pos[b]);
      const real d = norm(r);
      if (b != a && d <= 2 * kH) grad_c[a] += r * (w.grad_factor(d) * real(kDp * kDp));
    }
  double shift_max = 0;
  for (std::size_t i = 0; i < p.pos.size(); ++i) {
    p.rho[i] = real(kRho0);
    p.vel[i] = Vec3f();
    p.adv_shift[i] = grad_c[i] * real(-0.01 * kH * kH);
    shift_max = std::max(shift_max, double(norm(p.adv_shift[i])));
  }
  const std::vector<AleAccum> sums = ale_sums(p);
  double worst_seed = 0, worst_paired = 0;
  for (std::size_t i = 0; i < p.pos.size(); ++i) {
    const double expected_seed = 2 * kRho0 * dot(Vec3d(p.adv_shift[i]), Vec3d(grad_c[i]));
    EXPECT_NEAR(ale_form(false).density_rate(sums[i], p.rho[i]), expected_seed, 1e-4 * std::abs(expected_seed) + 1e-9);
    worst_seed = std::max(worst_seed, std::abs(expected_seed));
    worst_paired = std::max(worst_paired, double(std::abs(ale_form(true).density_rate(sums[i], p.rho[i]))));
  }
  EXPECT_LT(worst_paired, 1e-5 * worst_seed);
  EXPECT_GT(worst_seed, 0.1 * kRho0 * shift_max / kH) << "the control: the seed's error must be visible at the edge";
}

// The force loop adds exactly the ALE terms, with û = displacement / dt, on fluid particles, next to walls
// too (the lowest three rows fixed walls, unshifted): loop(ALE) - loop(without) = the all-pairs sums / dt, to
// float round-off (1e-4 of the largest term). P = 0 and no viscosity, so nothing else differs.
TEST(AleTerms, ForceLoopAddsThemWithTheShiftingVelocity) {
  for (bool paired : {false, true}) {
    Patch p = testing::lattice_patch(24, kDp, 2, 0.2, 5, kH);
    std::vector<std::uint8_t> type(p.pos.size(), kFluid);
    for (std::size_t i = 0; i < p.pos.size(); ++i)
      if (p.pos[i].z < 3 * kDp) type[i] = kFixedBound;
    p.place(std::vector<Vec3d>(p.pos), type);
    randomise(p, 9);
    p.inv_dt = real(1 / 2e-4);
    compute_forces(terms(), p.cells, p.in());
    const std::vector<Vec3f> ace0 = p.ace;
    const std::vector<real> drho0 = p.drho;
    auto with_ale = terms(SymmetricPressure{}, ale_form(paired));
    compute_forces(with_ale, p.cells, p.in());
    const std::vector<AleAccum> sums = ale_sums(p);
    double big = 0;
    for (std::size_t i = 0; i < p.pos.size(); ++i)
      if (p.type[i] == kFluid) big = std::max(big, double(norm(with_ale.get<family::Ale>().acceleration(sums[i], 1 / p.rho[i], p.vel[i]))));
    big *= p.inv_dt;
    for (std::size_t i = 0; i < p.pos.size(); ++i) {
      if (p.type[i] != kFluid) {
        EXPECT_EQ(p.drho[i], drho0[i]) << "walls get no ALE terms";
        continue;
      }
      const Vec3f want = with_ale.get<family::Ale>().acceleration(sums[i], 1 / p.rho[i], p.vel[i]) * p.inv_dt;
      EXPECT_NEAR(p.ace[i].x - ace0[i].x, want.x, 1e-4 * big);
      EXPECT_NEAR(p.ace[i].z - ace0[i].z, want.z, 1e-4 * big);
      const double want_rho = with_ale.get<family::Ale>().density_rate(sums[i], p.rho[i]) * p.inv_dt;
      // the loop's float total also rounds the continuity term it holds (|drho0| up to ~1e5 here)
      EXPECT_NEAR(p.drho[i] - drho0[i], want_rho, 1e-4 * std::abs(want_rho) + 2.5e-7 * std::abs(drho0[i]) + 1e-3)
          << "paired " << paired;
    }
  }
}

}  // namespace
}  // namespace shoal
