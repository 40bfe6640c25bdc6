// Standard shifting (Lind et al. 2012; Skillen et al. 2013). References: the direction property of the
// scheme (a particle pushed towards a neighbour is shifted back, down the concentration gradient), the
// free-surface criterion on div r (= dim inside a full support, less at a surface), the wall modes as
// defined in the DualSPHysics reference §5.1, and "a scene pays only for what it asks".
#include <gtest/gtest.h>

#include <cmath>

#include "backends/cpu/forces.hpp"
#include "case/loader.hpp"
#include "shoal/core/error.hpp"
#include "solver/simulation.hpp"
#include "support/particle_arrays.hpp"
#include "support/test_cases.hpp"

namespace shoal {
namespace {

using Lattice = testing::ParticleArrays;

// An n x n 2D lattice (spacing dp), with walls (type 1) in the bottom `wall_rows` rows.
Lattice lattice(int n, double dp, double h, int wall_rows, int moved, Vec3d offset) {
  Lattice l;
  std::vector<Vec3d> pos;
  std::vector<std::uint8_t> type;
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i) {
      pos.emplace_back((i + 0.5) * dp, 0, (k + 0.5) * dp);
      type.push_back(k < wall_rows ? kFixedBound : kFluid);
    }
  pos[moved] = pos[moved] + offset;
  l.cells.configure(Vec3d(-dp, 0, -dp), Vec3d((n + 1) * dp, 0, (n + 1) * dp), 2 * h, 2, 2);
  l.place(pos, type);
  return l;
}

std::vector<ShiftAccum> run_shift(Lattice& l, int mode, double h, double dp) {
  StandardShifting shifting;
  shifting.mode = mode;
  const double mass = 1000 * dp * dp;
  compute_forces(make_force_terms(WendlandC2(h, 2), h, mass, mass, 2, SymmetricPressure{}, ArtificialViscosity{}, shifting),
                 l.cells, l.in());
  return l.shift;
}

std::size_t find(const Lattice& l, const Vec3d& p) {
  for (std::size_t i = 0; i < l.pos.size(); ++i)
    if (norm(l.pos[i] - p) < 1e-9) return i;
  return l.pos.size();
}

TEST(Shifting, PushesADisplacedParticleBack) {
  const double dp = 0.01, h = 1.5 * dp;
  const int n = 20, moved = 10 * n + 10;
  const Vec3d start((10 + 0.5) * dp, 0, (10 + 0.5) * dp), offset(0.3 * dp, 0, 0);
  Lattice l = lattice(n, dp, h, 0, moved, offset);
  const auto acc = run_shift(l, 3, h, dp);
  ShiftLaw law;
  law.coef = -2; law.h = real(h); law.dim = 2; law.max_step = real(0.1 * dp);
  const std::size_t a = find(l, start + offset);
  ASSERT_LT(a, l.pos.size());
  const Vec3f d = law.displacement(acc[a], 1.0f, 1e-3f);
  EXPECT_LT(d.x, 0) << "shift must point back towards the lattice site";
  EXPECT_NEAR(d.z, 0, 1e-9);
  // An undisturbed interior particle far from it is not shifted (grad C = 0 by symmetry), div r = 2.
  const std::size_t b = find(l, Vec3d(4.5 * dp, 0, 15.5 * dp));
  EXPECT_NEAR(norm(acc[b].grad_c), 0, 1e-3 * norm(acc[a].grad_c));
  EXPECT_NEAR(acc[b].div_r, 2.0, 0.05);
  // Lind's form, clipped to 0.1 dp.
  law.lind = true;
  law.coef = -1000;
  EXPECT_NEAR(std::abs(law.displacement(acc[a], 0, 0).x), 0.1 * dp, 1e-9);
}

TEST(Shifting, FreeSurfaceThresholdStopsTheTopRow) {
  const double dp = 0.01, h = 1.5 * dp;
  const int n = 20;
  Lattice l = lattice(n, dp, h, 0, 0, Vec3d());
  const auto acc = run_shift(l, 3, h, dp);
  ShiftLaw law;
  law.coef = -2; law.h = real(h); law.dim = 2; law.tfs = 1.5f; law.max_step = real(0.1 * dp);
  const std::size_t top = find(l, Vec3d(10.5 * dp, 0, 19.5 * dp)), inner = find(l, Vec3d(10.5 * dp, 0, 10.5 * dp));
  EXPECT_LT(acc[top].div_r, 1.5);  // truncated support
  EXPECT_NEAR(norm(law.displacement(acc[top], 1.0f, 1e-3f)), 0, 1e-12);
  EXPECT_GT(norm(acc[top].grad_c), 0);  // without the threshold it would be pushed out
  EXPECT_NEAR(acc[inner].div_r, 2.0, 0.05);
}

TEST(Shifting, WallModes) {
  const double dp = 0.01, h = 1.5 * dp;
  const int n = 20;
  Lattice l = lattice(n, dp, h, 3, 0, Vec3d());
  const Vec3d near_wall(10.5 * dp, 0, 3.5 * dp);
  const auto ignore = run_shift(l, 1, h, dp);
  const auto fixed = run_shift(l, 2, h, dp);
  const auto full = run_shift(l, 3, h, dp);
  const std::size_t a = find(l, near_wall);
  EXPECT_TRUE(ignore[a].cancel);
  EXPECT_TRUE(fixed[a].cancel);  // the wall is fixed
  EXPECT_FALSE(full[a].cancel);
  EXPECT_NEAR(norm(full[a].grad_c), 0, 1e-3);  // with walls counted, the lattice is regular
}

TEST(Shifting, OffAllocatesNothing) {
  const std::string xml = testing::tank_case_2d(0.4, 0.2, 0.02);
  Simulation off(load_case_from_string(xml, "s.xml"));
  Simulation on(load_case_from_string(xml, "s.xml", {{"Shifting", "nofixed"}}));
  RunOptions opt;
  opt.max_steps = 2;
  off.run(opt);
  on.run(opt);
  EXPECT_EQ(on.backend_memory_bytes() - off.backend_memory_bytes(),
            off.particles().size() * sizeof(ShiftAccum));
  EXPECT_EQ(off.backend_name().find("StandardShifting"), std::string::npos);
  EXPECT_NE(on.backend_name().find("StandardShifting"), std::string::npos);
}

// Advanced shifting's free-surface pass belongs to the Symplectic predictor: with Verlet it is an error,
// as is asking for the free-surface output without it.
TEST(Shifting, AdvancedNeedsSymplecticAndSaveFreeSurfaceNeedsAdvanced) {
  const auto message = [](const std::vector<std::pair<std::string, std::string>>& set) {
    try {
      Simulation s(load_case_from_string(testing::tank_case_2d(0.4, 0.2, 0.02), "s.xml", set));
    } catch (const CaseError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({{"Shifting", "4"}, {"StepAlgorithm", "verlet"}}).find("advanced shifting needs the Symplectic"),
            std::string::npos);
  EXPECT_NE(message({{"SaveFreeSurface", "1"}}).find("only with advanced shifting"), std::string::npos);
  EXPECT_EQ(message({{"Shifting", "advanced"}, {"SaveFreeSurface", "1"}}), "no error");
}

}  // namespace
}  // namespace shoal
