// Particle generation: counts equal the analytical lattice counts; hydrostatic initial density gives
// P = rho0 g (H - z) exactly (Tait inverse); c0, B and masses follow the documented formulas.
#include <gtest/gtest.h>

#include <cmath>

#include "case/generate.hpp"
#include "case/loader.hpp"
#include "shoal/physics/eos.hpp"
#include "solver/simulation.hpp"
#include "support/test_cases.hpp"

namespace shoal {
namespace {

TEST(Generate, DamBreak2DCounts) {
  Simulation sim(load_case(std::string(SHOAL_SOURCE_DIR) + "/cases/DamBreak2D.xml", {{"dp", "0.02"}}));
  const Particles& p = sim.initial_particles();
  EXPECT_EQ(p.count(kFluid), 50u * 100u);
  // 3 layers around a 4 x 3 interior, open top: (200 + 6) x (150 + 3) - 200 x 150
  EXPECT_EQ(p.count(kFixedBound), 206u * 153u - 200u * 150u);
}

TEST(Generate, DamBreak3DCountsWithObstacle) {
  Simulation sim(load_case(std::string(SHOAL_SOURCE_DIR) + "/cases/DamBreak3D.xml", {{"dp", "0.05"}}));
  const Particles& p = sim.initial_particles();
  // fluid 1.228 x 1.0 x 0.55 at dp 0.05: floor(24.56) x 20 x 11
  EXPECT_EQ(p.count(kFluid), 24u * 20u * 11u);
  // walls: 3.22 x 1 x 1 interior -> 64 x 20 x 20 lattice (floor(64.4)), shell 70 x 26 x 23 minus interior
  // (an open top adds no lid); obstacle 0.161 x 0.403 x 0.161 -> 3 x 8 x 3
  const std::size_t walls = std::size_t(lattice_count(3.22 + 0.3, 0.05)) * 26 * 23 -
                            std::size_t(lattice_count(3.22, 0.05)) * 20 * 20;
  EXPECT_EQ(p.count(kFixedBound), walls + 3u * 8u * 3u);
}

TEST(Generate, LatticeCountIsRobustToRounding) {
  EXPECT_EQ(lattice_count(0.66, 0.0075), 88);
  EXPECT_EQ(lattice_count(0.66, 0.015), 44);
  EXPECT_EQ(lattice_count(1.0, 0.1), 10);
  EXPECT_EQ(lattice_count(0.3, 0.1), 3);
}

TEST(Generate, HydrostaticDensity) {
  Simulation sim(load_case_from_string(testing::tank_case_2d(0.4, 0.3, 0.01), "t.xml"));
  const Constants& c = sim.setup().constants;
  const TaitEos eos(c.rho0, c.gamma, c.c0);
  const Particles& p = sim.initial_particles();
  EXPECT_NEAR(c.c0, 20 * std::sqrt(9.81 * 0.3), 1e-9);
  EXPECT_NEAR(c.b, c.c0 * c.c0 * 1000 / 7, 1e-6);
  EXPECT_NEAR(c.mass_fluid, 1000 * 0.01 * 0.01, 1e-12);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.type[i] != kFluid) continue;
    const double expected = 1000 * 9.81 * (0.3 - p.pos[i].z);
    EXPECT_NEAR(eos.pressure(p.rho[i]), expected, 2e-6 * c.b);  // float density
  }
}

TEST(Generate, FluidNeverInsideSolids) {
  Simulation sim(load_case(std::string(SHOAL_SOURCE_DIR) + "/cases/DamBreak3D.xml", {{"dp", "0.05"}}));
  const Particles& p = sim.initial_particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.type[i] == kFluid) {
      EXPECT_GT(p.pos[i].z, 0);
      EXPECT_LT(p.pos[i].x, 3.22);
    }
  // ids are 0..n-1 in generation order
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(p.id[i], i);
}

}  // namespace
}  // namespace shoal
