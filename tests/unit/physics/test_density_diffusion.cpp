// Density diffusion (shoal/physics/density_diffusion.hpp). References: Fourtakas et al. (2019): their term
// keeps a hydrostatic density profile, Molteni & Colagrossi's does not; and the paper's formula for the
// hydrostatic density difference against its Taylor series.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "backends/cpu/forces.hpp"
#include "shoal/physics/eos.hpp"
#include "support/force_terms.hpp"

namespace shoal {
namespace {

using testing::Patch;
using testing::diffusion;
using testing::make_patch;
using testing::terms;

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

}  // namespace
}  // namespace shoal
