// The cell list finds exactly the brute-force neighbour sets (pairs with r <= 2h), including particles
// placed exactly on cell faces and outside-grid clamping.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <stdexcept>

#include "neighbours/cell_list.hpp"

namespace shoal {
namespace {

void check(int dim, int divisor) {
  const double cell = 0.1;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3d> pos;
  for (int i = 0; i < 1500; ++i) pos.emplace_back(u(rng), dim == 3 ? u(rng) : 0.0, u(rng));
  for (int i = 0; i < 200; ++i) {  // exactly on cell faces and corners
    const double x = 0.1 * (i % 10), z = 0.1 * ((i / 10) % 10);
    pos.emplace_back(x, dim == 3 ? 0.1 * (i % 7) : 0.0, z);
  }
  CellList cl;
  cl.configure(Vec3d(0, 0, 0), Vec3d(1, 1, 1), cell, dim, divisor);
  std::vector<std::uint32_t> order;
  cl.build(pos, order);
  std::vector<Vec3d> sorted(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) sorted[i] = pos[order[i]];
  // Sorted positions must be grouped by cell.
  for (std::size_t i = 1; i < sorted.size(); ++i)
    ASSERT_LE(cl.geometry().cell_of(sorted[i - 1]), cl.geometry().cell_of(sorted[i]));
  std::set<std::uint32_t> seen(order.begin(), order.end());
  ASSERT_EQ(seen.size(), pos.size());

  cl.build(sorted, order);  // now identity order
  for (std::size_t a = 0; a < sorted.size(); ++a) {
    std::vector<std::uint32_t> fast, brute;
    cl.for_each_neighbour_range(sorted[a], [&](std::uint32_t f, std::uint32_t l, const Vec3d&) {
      for (std::uint32_t b = f; b < l; ++b)
        if (norm2(sorted[a] - sorted[b]) <= cell * cell) fast.push_back(b);
    });
    for (std::size_t b = 0; b < sorted.size(); ++b)
      if (norm2(sorted[a] - sorted[b]) <= cell * cell) brute.push_back(std::uint32_t(b));
    std::sort(fast.begin(), fast.end());
    ASSERT_EQ(fast, brute) << "particle " << a;
  }
}

TEST(CellList, MatchesBruteForce2D) { check(2, 1); }
TEST(CellList, MatchesBruteForce3D) { check(3, 1); }
TEST(CellList, HalfCellsMatchBruteForce2D) { check(2, 2); }
TEST(CellList, HalfCellsMatchBruteForce3D) { check(3, 2); }

// Periodic axes: the neighbour set of every particle equals the brute-force set under the minimum-image
// convention, with each candidate seen through the shift that makes it a neighbour. The period is not a
// multiple of the search radius, so the cells of a periodic axis are wider than support/divisor.
void check_periodic(int dim, int divisor, const PeriodicBox& box) {
  const double support = 0.1;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3d> pos;
  const Vec3d lo = box.lo, len(box.len.x > 0 ? box.len.x : 1.0, box.len.y > 0 ? box.len.y : 1.0,
                               box.len.z > 0 ? box.len.z : 1.0);
  for (int i = 0; i < 1500; ++i)
    pos.emplace_back(lo.x + len.x * u(rng), dim == 3 ? lo.y + len.y * u(rng) : 0.0, lo.z + len.z * u(rng));
  CellList cl;
  cl.configure(lo, lo + len, support, dim, divisor, box);
  std::vector<std::uint32_t> order;
  cl.build(pos, order);
  std::vector<Vec3d> sorted(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) sorted[i] = pos[order[i]];
  cl.build(sorted, order);
  const double s2 = support * support;
  for (std::size_t a = 0; a < sorted.size(); ++a) {
    std::vector<std::uint32_t> fast, brute;
    cl.for_each_neighbour_range(sorted[a], [&](std::uint32_t f, std::uint32_t l, const Vec3d& shift) {
      for (std::uint32_t b = f; b < l; ++b)
        if (norm2(sorted[a] + shift - sorted[b]) <= s2) fast.push_back(b);
    });
    for (std::size_t b = 0; b < sorted.size(); ++b)
      if (norm2(box.nearest(sorted[a] - sorted[b])) <= s2) brute.push_back(std::uint32_t(b));
    std::sort(fast.begin(), fast.end());
    ASSERT_EQ(fast, brute) << "particle " << a << " at " << sorted[a].x << " " << sorted[a].y << " " << sorted[a].z;
  }
}

TEST(CellList, PeriodicXZMatchesMinimumImage2D) {
  PeriodicBox box;
  box.lo = Vec3d(-0.2, 0, 0.1);
  box.len = Vec3d(0.97, 0, 0.63);
  check_periodic(2, 1, box);
  check_periodic(2, 2, box);
}

TEST(CellList, PeriodicOneAxisMatchesMinimumImage3D) {
  PeriodicBox box;
  box.len = Vec3d(0, 0.55, 0);
  check_periodic(3, 2, box);
  box.len = Vec3d(0.55, 0.61, 0.73);
  check_periodic(3, 1, box);
  check_periodic(3, 2, box);
}

TEST(CellList, PeriodicWrapBringsPositionsBack) {
  PeriodicBox box;
  box.lo = Vec3d(1, 0, -1);
  box.len = Vec3d(2, 0, 0);
  const Vec3d w = box.wrap(Vec3d(3.25, 5, -7));
  EXPECT_DOUBLE_EQ(w.x, 1.25);
  EXPECT_DOUBLE_EQ(w.y, 5);  // not periodic: unchanged
  EXPECT_DOUBLE_EQ(w.z, -7);
  EXPECT_DOUBLE_EQ(box.wrap(Vec3d(0.5, 0, 0)).x, 2.5);
  EXPECT_NEAR(box.nearest(Vec3d(1.9, 0, 0)).x, -0.1, 1e-15);
  box.len.x = 0.25;  // 2 cells of the 0.1 search radius: a cell would be seen from both sides
  EXPECT_THROW(make_grid(Vec3d(0, 0, 0), Vec3d(0.2, 0, 1), 0.1, 2, 1, box), std::invalid_argument);
  box.len.x = 0.3;
  EXPECT_NO_THROW(make_grid(Vec3d(0, 0, 0), Vec3d(0.2, 0, 1), 0.1, 2, 1, box));
}

TEST(CellList, SortIsStable) {
  std::vector<Vec3d> pos(100, Vec3d(0.05, 0, 0.05));
  CellList cl;
  cl.configure(Vec3d(0, 0, 0), Vec3d(1, 0, 1), 0.1, 2);
  std::vector<std::uint32_t> order;
  cl.build(pos, order);
  for (std::uint32_t i = 0; i < order.size(); ++i) EXPECT_EQ(order[i], i);
}

}  // namespace
}  // namespace shoal
