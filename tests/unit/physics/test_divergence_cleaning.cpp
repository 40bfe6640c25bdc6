// Divergence cleaning (shoal/physics/divergence_cleaning.hpp, Fourtakas et al. 2025). References: exact
// properties of the discrete coupling (momentum and the flow-psi energy exchange) and the paper's psi equation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "backends/cpu/forces.hpp"
#include "shoal/physics/eos.hpp"
#include "shoal/physics/integrators.hpp"
#include "support/force_terms.hpp"

namespace shoal {
namespace {

using testing::Patch;
using testing::make_patch;
using testing::terms;

// Divergence cleaning alone on patch p (P = 0, no viscosity; psi, u, rho as set): runs the force loop and
// sums over the fluid particles the flow-psi exchange  m u . a + m psi (d psi/dt) / c0^2  and its magnitude.
struct Exchange {
  double residual = 0, scale = 0;
};

Exchange cleaning_exchange(Patch& p, double h, double mass, double c0) {
  DivergenceCleaning cleaning;
  cleaning.c0sq = real(c0 * c0); cleaning.kappa = 20; cleaning.inv_h = real(1 / h);
  compute_forces(terms(WendlandC2(h, 2), h, mass, 2, ArtificialViscosity{}, cleaning), p.cells, p.in());
  Exchange e;
  for (std::size_t i = 0; i < p.pos.size(); ++i) {
    if (p.type[i] != kFluid) continue;
    const double kin = mass * dot(Vec3d(p.vel[i]), Vec3d(p.ace[i]));
    const double pot = mass * p.psi[i] * p.dpsi[i] / (c0 * c0);
    e.residual += kin + pot;
    e.scale += std::abs(kin) + std::abs(pot);
  }
  return e;
}

// Random velocities, densities (2 %) and psi on the fluid particles of p; walls at rest with psi = 0.
void randomise_for_cleaning(Patch& p, double rho0, unsigned seed) {
  testing::randomise_flow(p, rho0, seed, [&](std::size_t i, bool fluid, const auto& draw) {
    p.psi[i] = fluid ? real(50 * draw()) : real(0);
  });
}

// Divergence cleaning (shoal/physics/divergence_cleaning.hpp) on a jittered patch with random velocities,
// densities and psi, nothing else acting (P = 0, no viscosity): the pair force is antisymmetric, so
// sum_a m_a a_a = 0; and the coupling exchanges energy exactly between the flow and psi,
// sum_a m_a u_a . a_a + sum_a m_a psi_a (d psi_a/dt) / c0^2 = 0. Both hold to float round-off of the sums
// (relative 1e-5 of the sum of magnitudes; the pair terms are float).
TEST(DivergenceCleaning, ConservesMomentumAndExchangesEnergyExactly) {
  const double dp = 0.01, h = 1.5 * dp, rho0 = 1000, mass = rho0 * dp * dp, c0 = 20;
  Patch p = make_patch(30, dp, 2, 0.25, 11, h);
  randomise_for_cleaning(p, rho0, 5);
  const Exchange e = cleaning_exchange(p, h, mass, c0);
  Vec3d momentum, scale;
  for (std::size_t i = 0; i < p.pos.size(); ++i) {
    const Vec3d f = Vec3d(p.ace[i]) * mass;
    momentum += f;
    scale += Vec3d(std::abs(f.x), 0, std::abs(f.z));
  }
  EXPECT_LT(std::abs(momentum.x), 1e-5 * scale.x);
  EXPECT_LT(std::abs(momentum.z), 1e-5 * scale.z);
  EXPECT_GT(e.scale, 0);
  EXPECT_LT(std::abs(e.residual), 1e-5 * e.scale);
}

// With walls (the lowest three rows fixed, at rest, no psi): the flow-psi exchange stays exact over the fluid
// particles, because the wall momentum term is the adjoint of the walls' part of div u (psi_b = 0 for a wall).
// DualSPHysics' mirror psi_b = psi_a would leave m_w psi_a/rho_a u_a . grad W per wall pair: measured here as
// a residual of 3e-3 of the sum of magnitudes on this patch (the adjoint form: 1e-9), far above the bound.
TEST(DivergenceCleaning, WallsKeepTheExchangeExact) {
  const double dp = 0.01, h = 1.5 * dp, rho0 = 1000, mass = rho0 * dp * dp, c0 = 20;
  Patch p = make_patch(30, dp, 2, 0.25, 13, h);
  std::vector<Vec3d> pos = p.pos;
  std::vector<std::uint8_t> types(pos.size(), kFluid);
  for (std::size_t i = 0; i < pos.size(); ++i)
    if (pos[i].z < 3 * dp) types[i] = kFixedBound;
  p.place(pos, types);
  randomise_for_cleaning(p, rho0, 9);
  const Exchange e = cleaning_exchange(p, h, mass, c0);
  EXPECT_GT(e.scale, 0);
  EXPECT_LT(std::abs(e.residual), 1e-5 * e.scale);
}

// The psi equation: with P > 0 the damping is psi c_a / h, c_a = kappa sqrt(P/rho) (Fourtakas et al. 2025);
// with P <= 0 there is none; and it is the continuity sum times c0^2 otherwise.
TEST(DivergenceCleaning, RateIsMinusCSquaredDivUMinusPsiOverTau) {
  DivergenceCleaning c;
  c.c0sq = 400; c.kappa = 20; c.inv_h = 100;
  const real speed = c.local_speed(2000, real(1.0 / 1000));
  EXPECT_NEAR(speed, 20 * std::sqrt(2.0), 1e-4);
  EXPECT_EQ(c.local_speed(-5, real(1.0 / 1000)), 0);
  EXPECT_NEAR(c.rate(real(0.5), 3, speed), 400 * 0.5 - 3 * speed * 100, 1e-2);
  EXPECT_NEAR(integrate::psi_predictor(1, 4, real(0.5)), 2, 1e-6);
  EXPECT_NEAR(integrate::psi_corrector(1, 4, real(0.5)), 3, 1e-6);
}

// DivCleanSigma: the damping speed never falls below sigma c0 (c0 = 20 here, sigma = 0.3 -> 6 m/s); where the
// local speed is larger it wins, so sigma = 0 leaves the paper's rate untouched.
TEST(DivergenceCleaning, SigmaFloorsTheDampingSpeed) {
  DivergenceCleaning c;
  c.c0sq = 400; c.kappa = 20; c.inv_h = 100; c.floor_speed = real(0.3 * 20);
  EXPECT_NEAR(c.local_speed(-5, real(1.0 / 1000)), 6, 1e-6);
  EXPECT_NEAR(c.local_speed(0, real(1.0 / 1000)), 6, 1e-6);
  EXPECT_NEAR(c.local_speed(50, real(1.0 / 1000)), 6, 1e-6);  // kappa sqrt(P/rho) = 4.47 < 6
  EXPECT_NEAR(c.local_speed(2000, real(1.0 / 1000)), 20 * std::sqrt(2.0), 1e-4);
  EXPECT_NEAR(c.rate(0, 2, c.local_speed(0, real(1.0 / 1000))), -2 * 6 * 100, 1e-3);
}

}  // namespace
}  // namespace shoal
