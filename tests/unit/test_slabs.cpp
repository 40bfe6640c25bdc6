// The space partition of a decomposed run (src/parallel/slabs.hpp): who owns a coordinate, which ranks need a
// particle as a halo copy, balanced cuts from a histogram, and the refusals. Exact arithmetic on hand-made
// inputs: no tolerance beyond the bin width, which each test states.
#include <gtest/gtest.h>

#include "parallel/slabs.hpp"

namespace shoal {
namespace {

TEST(Slabs, ACoordinateOnACutBelongsToTheSlabAbove) {
  Slabs s;
  s.cuts = {1.0, 2.0};
  EXPECT_EQ(s.owner(-100.0), 0);
  EXPECT_EQ(s.owner(0.999999), 0);
  EXPECT_EQ(s.owner(1.0), 1);
  EXPECT_EQ(s.owner(1.5), 1);
  EXPECT_EQ(s.owner(2.0), 2);
  EXPECT_EQ(s.owner(1e9), 2);
}

TEST(Slabs, HaloRanksAreEveryRankWhoseWidenedSlabHoldsTheParticle) {
  Slabs s;
  s.cuts = {1.0, 1.125, 1.25, 3.0};  // thin slabs: a halo of 0.25 reaches past the next rank (dyadic: exact)
  int first = -1, last = -1;
  s.near(0.5, 0.25, first, last);  // deep inside slab 0
  EXPECT_EQ(first, 0);
  EXPECT_EQ(last, 0);
  s.near(0.9375, 0.25, first, last);  // within 0.25 of slabs 1 (from 1.0) and 2 (from 1.125), not 3 (from 1.25)
  EXPECT_EQ(first, 0);
  EXPECT_EQ(last, 2);
  s.near(1.0, 0.25, first, last);  // 1.25 - 1.0 = 0.25: the widened slab 3 begins exactly here
  EXPECT_EQ(first, 0);
  EXPECT_EQ(last, 3);
  s.near(2.875, 0.25, first, last);
  EXPECT_EQ(first, 3);
  EXPECT_EQ(last, 4);
}

TEST(Slabs, CutsBalanceTheParticleCount) {
  // 1000 particles, 900 of them in [0, 1) and 100 in [1, 10): three ranks get 333 or 334 each, to a bin.
  std::vector<Vec3d> pos;
  for (int i = 0; i < 900; ++i) pos.push_back(Vec3d((i + 0.5) / 900.0, 0, 0));
  for (int i = 0; i < 100; ++i) pos.push_back(Vec3d(1 + 9 * (i + 0.5) / 100.0, 0, 0));
  std::vector<std::uint64_t> hist(10000, 0);
  add_to_histogram(pos, 0, 0.0, 10.0, hist);
  Slabs s;
  std::string why;
  ASSERT_TRUE(balanced_slabs(hist, 0.0, 10.0, 3, 0, s, why)) << why;
  ASSERT_EQ(s.cuts.size(), 2u);
  std::vector<int> count(3, 0);
  for (const auto& p : pos) ++count[std::size_t(s.owner(p.x))];
  for (int c : count) EXPECT_NEAR(c, 1000 / 3.0, 1.0);  // a bin (0.001) holds at most one particle here
}

TEST(Slabs, CoordinatesOutsideTheGridGoToTheEndBins) {
  std::vector<Vec3d> pos = {Vec3d(0, 0, -5), Vec3d(0, 0, 0.5), Vec3d(0, 0, 7)};
  std::vector<std::uint64_t> hist(4, 0);
  add_to_histogram(pos, 2, 0.0, 1.0, hist);
  EXPECT_EQ(hist[0], 1u);
  EXPECT_EQ(hist[2], 1u);
  EXPECT_EQ(hist[3], 1u);
}

TEST(Slabs, MoreRanksThanTheParticlesCanFillAreRefused) {
  // Every particle in one column (one bin): no cut can give a second rank any.
  std::vector<Vec3d> pos(50, Vec3d(0.5, 0, 0.2));
  std::vector<std::uint64_t> hist(100, 0);
  add_to_histogram(pos, 0, 0.0, 1.0, hist);
  Slabs s;
  std::string why;
  EXPECT_FALSE(balanced_slabs(hist, 0.0, 1.0, 2, 0, s, why));
  EXPECT_NE(why.find("cannot be cut into 2 slabs"), std::string::npos) << why;
  EXPECT_TRUE(balanced_slabs(hist, 0.0, 1.0, 1, 0, s, why));
  EXPECT_TRUE(s.cuts.empty());
}

TEST(Slabs, TheCutAxisIsTheLongestThatDoesNotWrap) {
  PeriodicBox none;
  EXPECT_EQ(slab_axis(Vec3d(4, 0, 1), none, 2), 0);
  EXPECT_EQ(slab_axis(Vec3d(1, 0, 4), none, 2), 2);
  EXPECT_EQ(slab_axis(Vec3d(1, 5, 4), none, 3), 1);
  EXPECT_EQ(slab_axis(Vec3d(1, 5, 4), none, 2), 2);  // 2D: never y
  PeriodicBox x;
  x.len = Vec3d(4, 0, 0);
  EXPECT_EQ(slab_axis(Vec3d(4, 0, 1), x, 2), 2);
  PeriodicBox xz;
  xz.len = Vec3d(1, 0, 1);
  EXPECT_EQ(slab_axis(Vec3d(1, 0, 1), xz, 2), -1);
}

TEST(Slabs, TheHaloCoversTheSupportTimesThePassesThatReadNeighbours) {
  EXPECT_DOUBLE_EQ(halo_width(0.1, false), 0.125);
  EXPECT_DOUBLE_EQ(halo_width(0.1, true), 0.425);
}

}  // namespace
}  // namespace shoal
