// mDBC's ghost-node interpolation (shoal/physics/mdbc.hpp). Reference: the defining property of a first-order
// corrected interpolation (Liu & Liu 2006; English et al. 2022, eq. for A [rho, grad rho]): it reproduces a
// density linear in space exactly, whatever the neighbour set, so a wall under hydrostatic water (a density
// linear in depth at these pressures) gets the density of its own depth. The tolerance (1e-5 relative) is the
// float rounding of the particle positions and densities the sums take; a wrong sign or a missing row of the
// matrix is off by the gradient times the ghost distance (~1e-3 relative here).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "shoal/physics/kernels.hpp"
#include "shoal/physics/mdbc.hpp"

namespace shoal {
namespace {

struct Cloud {
  std::vector<Vec3d> pos;
  std::vector<double> rho;
};

// Fluid on the lattice (i + 1/2) dp above z = 0 (and across y in 3D), density rho(x).
template <class Density>
Cloud half_space(int dim, double dp, Density rho) {
  Cloud c;
  const int n = 12;
  for (int k = 0; k < n; ++k)
    for (int j = dim == 2 ? 0 : -n; j < (dim == 2 ? 1 : n); ++j)
      for (int i = -n; i < n; ++i) {
        const Vec3d p((i + 0.5) * dp, dim == 2 ? 0.0 : (j + 0.5) * dp, (k + 0.5) * dp);
        c.pos.push_back(p);
        c.rho.push_back(rho(p));
      }
  return c;
}

MdbcSums sums_at(const Cloud& c, const Vec3d& ghost, const WendlandC2& w, double mass) {
  MdbcSums s;
  for (std::size_t b = 0; b < c.pos.size(); ++b) {
    const Vec3f r(ghost - c.pos[b]);
    const real d = norm(r);
    if (d >= 2 * w.h) continue;
    add_mdbc_pair(s, real(mass), real(mass / c.rho[b]), r, w.w(d), d > 0 ? w.grad_factor(d) : real(0));
  }
  return s;
}

MdbcLaw water_law(int dim) {
  MdbcLaw law;
  law.rho0 = 1000;
  law.two_d = dim == 2;
  return law;
}

// The wall particles the tests place: the first layer of a wall at z = -dp/2 and the third at z = -2.5 dp (its
// ghost at +2.5 dp, where the support is cut by the wall), off the lattice's columns.
std::vector<Vec3d> wall_particles(int dim) {
  return {Vec3d(0.003, 0, -0.005), Vec3d(-0.002, dim == 3 ? 0.004 : 0.0, -0.025)};
}

void expect_linear_field_reproduced(int dim) {
  const double dp = 0.01, h = 1.2 * std::sqrt(double(dim)) * dp, mass = 1000 * std::pow(dp, dim);
  const WendlandC2 w(h, dim);
  // hydrostatic-like: 9.81 kg/m^3 per metre of depth (what 1 bar does to Tait water is ~0.05 %/m), plus a slope
  // along x (and y) so that every row of the matrix matters
  const auto rho = [](const Vec3d& p) { return 1010.0 - 400.0 * p.z + 150.0 * p.x + 60.0 * p.y; };
  const Cloud c = half_space(dim, dp, rho);
  const MdbcLaw law = water_law(dim);
  for (const Vec3d& a : wall_particles(dim)) {
    const Vec3d ghost(a.x, a.y, -a.z);
    const MdbcSums s = sums_at(c, ghost, w, mass);
    double x[4];
    ASSERT_GT(std::fabs(solve_mdbc(s, law.two_d, x)), law.det_min);
    EXPECT_NEAR(x[0], rho(ghost), 1e-5 * rho(ghost));            // rho at the ghost node
    EXPECT_NEAR(-x[3], -400.0, 0.05);                            // its gradient (q = -grad rho)
    const real at_wall = law.density(s, Vec3f(a - ghost));
    EXPECT_NEAR(at_wall, rho(a), 1e-5 * rho(a)) << "wall particle at z = " << a.z;
    // the Shepard value alone misses the gradient: the corrected one is what the test checks
    EXPECT_GT(std::fabs(s.rhs[0] / s.shepard - rho(a)), 10 * 1e-5 * rho(a));
  }
}

TEST(Mdbc, LinearDensityIsExtrapolatedExactly2D) { expect_linear_field_reproduced(2); }
TEST(Mdbc, LinearDensityIsExtrapolatedExactly3D) { expect_linear_field_reproduced(3); }

TEST(Mdbc, FallsBackToShepardWhenTheMatrixIsSingularAndToRho0WithoutFluid) {
  const double dp = 0.01, h = 1.2 * std::sqrt(2.0) * dp, mass = 1000 * dp * dp;
  const WendlandC2 w(h, 2);
  MdbcLaw law;
  law.rho0 = 1000;
  // one neighbour: A has rank 1 (det 0), the Shepard value is its density
  Cloud one;
  one.pos.push_back(Vec3d(0.005, 0, 0.004));
  one.rho.push_back(1020);
  const MdbcSums s = sums_at(one, Vec3d(0, 0, 0.005), w, mass);
  double x[4];
  EXPECT_LT(std::fabs(solve_mdbc(s, true, x)), law.det_min);
  EXPECT_NEAR(law.density(s, Vec3f(0, 0, -0.01)), 1020, 1e-3);
  // nothing around the ghost: rho0
  EXPECT_EQ(law.density(MdbcSums{}, Vec3f(0, 0, -0.01)), real(1000));
  // a wall above the water (the extrapolation gives less than rho0): clamped to rho0, a wall never pulls
  const Cloud c = half_space(2, dp, [](const Vec3d& p) { return 1000.5 - 400.0 * p.z; });
  const MdbcSums above = sums_at(c, Vec3d(0, 0, 0.005), w, mass);
  EXPECT_EQ(law.density(above, Vec3f(0, 0, 0.2)), real(1000));
}

// No-slip and free-slip (the header's "Velocity"): the same corrected interpolation reproduces a velocity linear
// in space at the ghost node (tolerance as the density's: float rounding), from the same elimination as the
// density (which must not change: bitwise), and the slip modes mirror or copy its part along the wall.
void expect_linear_velocity_reproduced(int dim) {
  const double dp = 0.01, h = 1.2 * std::sqrt(double(dim)) * dp, mass = 1000 * std::pow(dp, dim);
  const WendlandC2 w(h, dim);
  const auto rho = [](const Vec3d& p) { return 1010.0 - 400.0 * p.z + 150.0 * p.x; };
  const auto u = [dim](const Vec3d& p) {  // a shear flow along x (and y) with some flow towards the wall
    return Vec3d(0.2 + 3.0 * p.z - 1.0 * p.x, dim == 3 ? -0.1 + 2.0 * p.z : 0.0, -0.05 + 0.5 * p.x);
  };
  const Cloud c = half_space(dim, dp, rho);
  const MdbcLaw law = water_law(dim);
  for (const Vec3d& a : wall_particles(dim)) {
    const Vec3d ghost(a.x, a.y, -a.z);
    const MdbcSums s = sums_at(c, ghost, w, mass);
    MdbcVelocitySums v;
    for (std::size_t b = 0; b < c.pos.size(); ++b) {
      const Vec3f r(ghost - c.pos[b]);
      const real d = norm(r);
      if (d >= 2 * w.h) continue;
      add_mdbc_velocity(v, real(mass / c.rho[b]), Vec3f(u(c.pos[b])), r, w.w(d), d > 0 ? w.grad_factor(d) : real(0));
    }
    Vec3d u_g;
    const Vec3f to_wall(a - ghost);
    EXPECT_EQ(law.density_and_velocity(s, v, to_wall, Vec3d(), u_g), law.density(s, to_wall));
    const Vec3d exact = u(ghost);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR((k == 0 ? u_g.x : k == 1 ? u_g.y : u_g.z), (k == 0 ? exact.x : k == 1 ? exact.y : exact.z), 1e-5)
          << "component " << k << " at the ghost of z = " << a.z;
    // the Shepard average misses the shear (the wall cuts the ghost node's support): the correction is tested
    EXPECT_GT(std::fabs(v.rhs[0][0] / s.shepard - exact.x), 5e-5);  // 5x the tolerance above
    // a wall moving along x at 0.1 m/s: no-slip mirrors the relative tangential velocity (the linear profile
    // continued through the interface: u(a) relative to the wall), free-slip copies it; neither lets the
    // fluid's normal velocity through (the normal part stays the wall's, zero)
    const Vec3d v_m(0.1, 0, 0);
    const Vec3f g(ghost - a);
    const Vec3f noslip = slip_velocity(SlipMode::NoSlip, u_g, v_m, g);
    const Vec3f freeslip = slip_velocity(SlipMode::FreeSlip, u_g, v_m, g);
    EXPECT_NEAR(noslip.x, 0.1 - (u_g.x - 0.1), 1e-6);
    EXPECT_NEAR(noslip.y, -u_g.y, 1e-6);
    EXPECT_NEAR(freeslip.x, u_g.x, 1e-6);
    EXPECT_NEAR(freeslip.y, u_g.y, 1e-6);
    EXPECT_EQ(noslip.z, 0.0f);
    EXPECT_EQ(freeslip.z, 0.0f);
    const Vec3f vel0 = slip_velocity(SlipMode::Vel0, u_g, v_m, g);
    EXPECT_EQ(vel0.x, 0.1f);
    EXPECT_EQ(vel0.y, 0.0f);
    EXPECT_EQ(vel0.z, 0.0f);
  }
  // without fluid at the ghost node the velocity is the wall's own
  Vec3d u_g;
  law.density_and_velocity(MdbcSums{}, MdbcVelocitySums{}, Vec3f(0, 0, -0.01), Vec3d(0.3, 0, 0), u_g);
  EXPECT_EQ(u_g.x, 0.3);
}

TEST(Mdbc, LinearVelocityAtTheGhostNodeAndTheSlipModes2D) { expect_linear_velocity_reproduced(2); }
TEST(Mdbc, LinearVelocityAtTheGhostNodeAndTheSlipModes3D) { expect_linear_velocity_reproduced(3); }

}  // namespace
}  // namespace shoal
