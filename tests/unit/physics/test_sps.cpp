// The laminar + SPS viscosity term (shoal/physics/sps.hpp, ViscoTreatment=2).
// References: the closure's equations in Dalrymple & Rogers (2006, Coastal Eng. 53:141, eqs. 8-11: the
// Smagorinsky eddy viscosity nu_t = (C_s Delta)^2 |S| and the SPS stress tau/rho = 2 nu_t S - (2/3) nu_t S_kk I -
// (2/3) C_I Delta^2 |S|^2 I) evaluated by hand for a simple shear and a pure strain; the SPH velocity gradient
// of a linear field on a regular lattice; and momentum conservation of the symmetric stress sum.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "backends/common/particle_interaction.hpp"
#include "shoal/physics/sps.hpp"
#include "support/particle_arrays.hpp"

namespace shoal {
namespace {

constexpr double kDp = 0.01, kH = 1.5 * kDp, kRho0 = 1000, kMass = kRho0 * kDp * kDp;

// Simple shear u = (gamma z, 0, 0): S_xz = gamma/2, |S| = gamma, S_kk = 0, so
// tau_xz/rho = (C_s dp)^2 gamma^2 and tau_ii/rho = -(2/3) C_I dp^2 gamma^2. Tolerance 1e-6 relative: float
// round-off of a few operations.
TEST(SpsClosure, SimpleShearGivesTheSmagorinskyStress) {
  const double gamma = 3.0;
  const SpsClosure c = SpsClosure::for_spacing(kDp);
  SymTensor3f s;
  s.xz = real(gamma / 2);
  const SymTensor3f t = c.stress_over_rho(s);
  const double nu_t = std::pow(0.12 * kDp, 2) * gamma;
  EXPECT_NEAR(c.eddy_viscosity(s), nu_t, 1e-6 * nu_t);
  EXPECT_NEAR(t.xz, nu_t * gamma, 1e-6 * nu_t * gamma);
  const double iso = -2.0 / 3.0 * 0.0066 * kDp * kDp * gamma * gamma;
  for (real d : {t.xx, t.yy, t.zz}) EXPECT_NEAR(d, iso, 1e-6 * std::abs(iso));
  EXPECT_EQ(t.xy, 0);
  EXPECT_EQ(t.yz, 0);
}

// Pure strain with a compression, S = diag(2, 0, -1) (S_kk = 1): |S|^2 = 2 (4 + 1) = 10,
// tau_ii/rho = 2 nu_t S_ii - (2/3) nu_t - (2/3) C_I dp^2 10: the deviatoric part is trace-free.
TEST(SpsClosure, DeviatoricPartIsTraceFree) {
  const SpsClosure c = SpsClosure::for_spacing(kDp);
  SymTensor3f s;
  s.xx = 2; s.zz = -1;
  const SymTensor3f t = c.stress_over_rho(s);
  const double nu_t = std::pow(0.12 * kDp, 2) * std::sqrt(10.0), iso = -2.0 / 3.0 * 0.0066 * kDp * kDp * 10;
  EXPECT_NEAR(t.xx, 2 * nu_t * 2 - 2.0 / 3.0 * nu_t + iso, 1e-6 * nu_t);
  EXPECT_NEAR(t.zz, 2 * nu_t * -1 - 2.0 / 3.0 * nu_t + iso, 1e-6 * nu_t);
  EXPECT_NEAR(t.trace(), 3 * iso, 1e-5 * nu_t);
}

// The force loop's strain rate of a linear velocity field u = G x on a regular 30 x 30 lattice is sym(G) at the
// interior particles (full support): the SPH gradient -sum_b V_b u_ab (x) grad W is exact for a linear field
// up to the lattice's kernel-sum error sum_b V_b x_ba (x) grad W - I, measured 2.6e-3 for Wendland at h/dp 1.5
// (0.7979 for S_xz = 0.8); the bound 5e-3 |G| leaves room for float sums. A rotation (G antisymmetric) gives no strain, hence no stress.
TEST(SpsTerm, StrainRateOfALinearFieldIsTheSymmetricGradient) {
  const double g[2][2] = {{0.7, 2.0}, {-0.4, -0.3}};  // rows u, w; columns d/dx, d/dz
  for (bool rotation : {false, true}) {
    testing::ParticleArrays p = testing::lattice_patch(30, kDp, 2, 0.0, 1, kH);
    std::vector<SymTensor3f> tau(p.pos.size()), strain(p.pos.size());
    for (std::size_t i = 0; i < p.pos.size(); ++i) {
      const double x = p.pos[i].x, z = p.pos[i].z;
      p.vel[i] = rotation ? Vec3f(real(z), 0, real(-x)) : Vec3f(real(g[0][0] * x + g[0][1] * z), 0, real(g[1][0] * x + g[1][1] * z));
    }
    ParticleView v = p.in();
    v.sps_tau = tau.data();
    v.sps_strain = strain.data();
    LaminarSpsViscosity sps;
    sps.closure = SpsClosure::for_spacing(kDp);
    const auto t = make_force_terms(WendlandC2(kH, 2), kH, kMass, kMass, 2, SymmetricPressure{}, sps);
    compute_forces(t, p.cells, v);
    int checked = 0;
    const double scale = rotation ? 1.0 : 2.0;
    for (std::size_t i = 0; i < p.pos.size(); ++i) {
      const Vec3d& x = p.pos[i];
      if (x.x < 3 * kH || x.x > 0.3 - 3 * kH || x.z < 3 * kH || x.z > 0.3 - 3 * kH) continue;
      const SymTensor3f& s = strain[i];
      EXPECT_NEAR(s.xx, rotation ? 0 : g[0][0], 5e-3 * scale);
      EXPECT_NEAR(s.zz, rotation ? 0 : g[1][1], 5e-3 * scale);
      EXPECT_NEAR(s.xz, rotation ? 0 : 0.5 * (g[0][1] + g[1][0]), 5e-3 * scale);
      ++checked;
    }
    EXPECT_GT(checked, 100);
  }
}

// The stress sum m_b (tau_a/rho_a^2 + tau_b/rho_b^2) . grad W is antisymmetric in a, b: with random stresses and
// velocities on a jittered fluid patch (P = 0, nu = 0: only the SPS force acts) the total force sum_a m_a a_a
// vanishes to float round-off, 1e-5 of sum_a m_a |a_a|.
TEST(SpsTerm, StressForceConservesMomentum) {
  testing::ParticleArrays p = testing::lattice_patch(24, kDp, 2, 0.2, 3, kH);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<SymTensor3f> tau(p.pos.size()), strain(p.pos.size());
  for (std::size_t i = 0; i < p.pos.size(); ++i) {
    p.vel[i] = Vec3f(real(u(rng)), 0, real(u(rng)));
    p.rho[i] = real(kRho0 * (1 + 0.01 * u(rng)));
    tau[i].xx = real(u(rng) * 1e-3); tau[i].zz = real(u(rng) * 1e-3); tau[i].xz = real(u(rng) * 1e-3);
  }
  ParticleView v = p.in();
  v.sps_tau = tau.data();
  v.sps_strain = strain.data();
  LaminarSpsViscosity sps;
  sps.closure = SpsClosure::for_spacing(kDp);
  compute_forces(make_force_terms(WendlandC2(kH, 2), kH, kMass, kMass, 2, SymmetricPressure{}, sps), p.cells, v);
  Vec3d total;
  double scale = 0;
  for (std::size_t i = 0; i < p.pos.size(); ++i) {
    total += Vec3d(p.ace[i]) * kMass;
    scale += kMass * norm(Vec3d(p.ace[i]));
  }
  EXPECT_GT(scale, 0);
  EXPECT_LT(norm(total), 1e-5 * scale);
}

}  // namespace
}  // namespace shoal
