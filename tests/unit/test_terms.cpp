// Pair terms and their sums. References: exact properties of the discrete operators (antisymmetry ->
// momentum conservation; consistency of SPH sums on a regular lattice), the Tait EOS inverse, the
// Fourtakas et al. (2019) hydrostatic density difference, and the exactness of the Symplectic scheme
// for constant acceleration.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <type_traits>

#include "backends/common/term_selection.hpp"
#include "backends/cpu/forces.hpp"
#include "shoal/physics/eos.hpp"
#include "shoal/physics/integrators.hpp"
#include "support/particle_arrays.hpp"

namespace shoal {
namespace {

using Patch = testing::ParticleArrays;

Patch make_patch(int n, double dp, int dim, double jitter, unsigned seed, double h) {
  return testing::lattice_patch(n, dp, dim, jitter, seed, h);
}

// The symmetric pressure gradient and the given terms.
template <class K, class... Ts>
auto terms(const K& k, double h, double mass, int dim, const Ts&... ts) {
  return make_force_terms(k, h, mass, mass, dim, SymmetricPressure{}, ts...);
}

// A density diffusion term of coefficient delta 2h c0 (and the hydrostatic density of the Fourtakas terms).
template <class T>
T diffusion(real delta_2h_c0, const HydrostaticDensity& hydro = HydrostaticDensity()) {
  T t;
  t.delta_2h_c0 = delta_2h_c0;
  if constexpr (!std::is_same_v<T, MolteniColagrossi2009>) t.hydro = hydro;
  return t;
}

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

TEST(PairTerms, PressureGradientOfHydrostaticField) {
  // P = rho0 g (H - z): -grad P / rho = +g z-hat. Two checks per interior particle:
  //  - the float gather loop equals a double-precision all-pairs evaluation of the same symmetric sum to
  //    0.3 % of g (float round-off of P_b - P_a ~ 100 Pa against P ~ 1e3 Pa);
  //  - that sum is within 1.5 % of g: the symmetric form is not zeroth-order consistent (the P_a sum over
  //    volumes that vary with the hydrostatic density, and the lattice normalisation), about 0.9 % here at
  //    h/dp = 1.5. The non-conservative form of Michel et al. (2023) is the cure for this error.
  const double dp = 0.01, h = 1.5 * dp, rho0 = 1000, g = 9.81, H = 0.3;
  Patch p = make_patch(30, dp, 2, 0.0, 1, h);
  const TaitEos eos(rho0, 7, 30);
  for (std::size_t i = 0; i < p.pos.size(); ++i) {
    const double pr = rho0 * g * (H - p.pos[i].z);
    p.rho[i] = real(eos.density(pr));
    p.press[i] = eos.pressure(p.rho[i]);
  }
  const WendlandC2 kernel(h, 2);
  const double mass = rho0 * dp * dp;
  const auto t = terms(kernel, h, mass, 2, ArtificialViscosity{});
  compute_forces(t, p.cells, p.in());
  int checked = 0;
  for (std::size_t i = 0; i < p.pos.size(); ++i) {
    const Vec3d& x = p.pos[i];
    if (x.x < 3 * h || x.x > 0.3 - 3 * h || x.z < 3 * h || x.z > 0.3 - 3 * h) continue;
    double ax = 0, az = 0;
    for (std::size_t b = 0; b < p.pos.size(); ++b) {
      const Vec3d r = x - p.pos[b];
      const double d = norm(r);
      if (d == 0 || d > 2 * h) continue;
      const double c = -mass * (double(p.press[i]) + p.press[b]) / (double(p.rho[i]) * p.rho[b]) *
                       double(kernel.grad_factor(real(d)));
      ax += c * r.x;
      az += c * r.z;
    }
    EXPECT_NEAR(p.ace[i].z, az, 0.003 * g);
    EXPECT_NEAR(p.ace[i].x, ax, 0.003 * g);
    EXPECT_NEAR(az, g, 0.015 * g);
    EXPECT_NEAR(ax, 0, 0.003 * g);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(PairTerms, FourtakasKeepsHydrostaticDensityMolteniDoesNot) {
  // Fourtakas et al. 2019: the hydrostatic part of the density difference is removed, so D ~ 0 on a
  // hydrostatic profile. The Molteni-Colagrossi term is ~ laplacian(rho), zero for the linear profile in
  // the interior, but where the support is truncated (the top layers, a free surface) it pushes density
  // up and erodes the profile (their 2019 paper's motivation). Checked in the top band of width 2h, away
  // from the sides: Fourtakas must be below 2 % of Molteni there (float round-off of rho_a - rho_b is what
  // remains).
  const double dp = 0.01, h = 1.5 * dp, rho0 = 1000, g = 9.81, H = 0.3, c0 = 20;
  Patch p = make_patch(30, dp, 2, 0.0, 1, h);
  const TaitEos eos(rho0, 7, c0);
  for (std::size_t i = 0; i < p.pos.size(); ++i) {
    p.rho[i] = real(eos.density(rho0 * g * (H - p.pos[i].z)));
    p.press[i] = eos.pressure(p.rho[i]);
  }
  const real d = real(0.1 * 2 * h * c0);
  auto t1 = terms(WendlandC2(h, 2), h, rho0 * dp * dp, 2, ArtificialViscosity{},
                  diffusion<Fourtakas2019>(d, HydrostaticDensity(rho0, g, eos.b, 7)));
  compute_forces(t1, p.cells, p.in());
  std::vector<real> fourtakas = p.drho;
  auto t2 = terms(WendlandC2(h, 2), h, rho0 * dp * dp, 2, ArtificialViscosity{}, diffusion<MolteniColagrossi2009>(d));
  compute_forces(t2, p.cells, p.in());
  auto t0 = terms(WendlandC2(h, 2), h, rho0 * dp * dp, 2, ArtificialViscosity{});
  std::vector<real> molteni = p.drho;
  compute_forces(t0, p.cells, p.in());  // continuity alone (zero here: u = 0)
  double f_sum = 0, m_sum = 0;
  for (std::size_t i = 0; i < p.pos.size(); ++i) {
    const Vec3d& x = p.pos[i];
    if (x.x < 3 * h || x.x > 0.3 - 3 * h || x.z < H - 2 * h) continue;
    f_sum += std::abs(fourtakas[i] - p.drho[i]);
    m_sum += std::abs(molteni[i] - p.drho[i]);
  }
  EXPECT_GT(m_sum, 0.0);
  EXPECT_LT(f_sum, 0.02 * m_sum) << "Fourtakas should cancel the hydrostatic diffusion";
}

TEST(PairTerms, HydrostaticDensitySeriesMatchesPaperFormula) {
  const double rho0 = 1000, g = 9.81, b = 1.12e6, gamma = 7;
  const HydrostaticDensity hd(rho0, g, b, gamma);
  for (double dz : {-0.06, -0.01, 0.003, 0.02, 0.06}) {
    const double exact = rho0 * (std::pow(1 + rho0 * g * dz / b, 1 / gamma) - 1);
    EXPECT_NEAR(hd.difference(real(dz)), exact, 1e-6 * std::abs(exact) + 1e-9);
  }
}

TEST(PairTerms, ArtificialViscosityOnlyForApproachingPairs) {
  ArtificialViscosity av;
  av.alpha_c0_h = 1;
  const Vec3f r(1, 0, 0), grad(-1, 0, 0);
  EXPECT_EQ(norm(av.acceleration(r, 1.01f, Vec3f(1, 0, 0), 1000, 1000, 1, grad, false)), 0.0f);  // separating
  EXPECT_GT(norm(av.acceleration(r, 1.01f, Vec3f(-1, 0, 0), 1000, 1000, 1, grad, false)), 0.0f);
  av.bound_factor = 0;
  EXPECT_EQ(norm(av.acceleration(r, 1.01f, Vec3f(-1, 0, 0), 1000, 1000, 1, grad, true)), 0.0f);
}

TEST(Eos, TaitInverse) {
  const TaitEos eos(1000, 7, 50);
  for (double p : {-1e4, 0.0, 1e3, 1e5}) EXPECT_NEAR(eos.pressure(real(eos.density(p))), p, 1e-5 * eos.b);
  const TaitEos eos6(1000, 6, 50);  // the generic pow path
  EXPECT_NEAR(eos6.pressure(real(eos6.density(2e4))), 2e4, 1e-5 * eos6.b);
}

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

namespace shoal {
namespace {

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

// BackgroundPressure adds a constant to the Tait pressure, and the inverse ignores it.
TEST(TaitEos, BackgroundPressureIsAConstantOffset) {
  const TaitEos plain(1000, 7, 20), shifted(1000, 7, 20, 250);
  for (real rho : {real(990), real(1000), real(1013)}) EXPECT_NEAR(shifted.pressure(rho) - plain.pressure(rho), 250, 1e-2);
  EXPECT_NEAR(shifted.density(0), 1000, 1e-9);
}

}  // namespace
}  // namespace shoal

namespace shoal {
namespace {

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
