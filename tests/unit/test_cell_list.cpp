// The cell list finds exactly the brute-force neighbour sets (pairs with r <= 2h), including particles
// placed exactly on cell faces and outside-grid clamping.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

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
    cl.for_each_neighbour_range(sorted[a], [&](std::uint32_t f, std::uint32_t l) {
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
