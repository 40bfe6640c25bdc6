// CPU cell-linked list: a stable counting sort of particles by cell, with cell_begin[c]..cell_begin[c+1]
// the particles of cell c in sorted order.
#pragma once
#include <cstdint>
#include <vector>

#include "neighbours/grid_geometry.hpp"

namespace shoal {

// Cells of size support/divisor covering [min, max] (one cell along y in 2D); a periodic axis covers its
// period exactly instead (std::invalid_argument if it is too short for the kernel support).
GridGeometry make_grid(const Vec3d& min, const Vec3d& max, double support, int dim, int divisor,
                       const PeriodicBox& periodic = {});

class CellList {
 public:
  // Cells covering [min, max] for a search radius `support`: cells of size support/divisor, searched
  // `divisor` cells each way (1: 3 cells per axis, 2: 5 cells per axis of half size, which tests fewer
  // candidate pairs). dim 2 uses one cell along y. Periodic axes wrap (see make_grid).
  void configure(const Vec3d& min, const Vec3d& max, double support, int dim, int divisor = 1,
                 const PeriodicBox& periodic = {});
  // Sort: `order` receives the permutation (order[new] = old index); cell_begin is rebuilt for the
  // sorted positions. Stable: particles of one cell keep their relative order.
  void build(const std::vector<Vec3d>& pos, std::vector<std::uint32_t>& order);

  const GridGeometry& geometry() const { return geo_; }
  const std::vector<std::uint32_t>& cell_begin() const { return begin_; }
  int dim() const { return dim_; }

  int span() const { return span_; }

  // Calls f(first, last, shift) for each row of neighbouring cells of position p: particles [first, last) are
  // candidates of p + shift (shift is zero except across a periodic side).
  template <class F>
  void for_each_neighbour_range(const Vec3d& p, F&& f) const {
    for_each_neighbour_row(geo_, span_, begin_.data(), p, f);
  }

 private:
  GridGeometry geo_;
  int dim_ = 3;
  int span_ = 1;
  std::vector<std::uint32_t> begin_, cell_, count_;
};

}  // namespace shoal
