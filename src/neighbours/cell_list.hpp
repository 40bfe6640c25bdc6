// CPU cell-linked list: a stable counting sort of particles by cell, with cell_begin[c]..cell_begin[c+1]
// the particles of cell c in sorted order.
#pragma once
#include <cstdint>
#include <vector>

#include "neighbours/grid_geometry.hpp"

namespace shoal {

class CellList {
 public:
  // Cells covering [min, max] for a search radius `support`: cells of size support/divisor, searched
  // `divisor` cells each way (1: 3 cells per axis, 2: 5 cells per axis of half size, which tests fewer
  // candidate pairs). dim 2 uses one cell along y.
  void configure(const Vec3d& min, const Vec3d& max, double support, int dim, int divisor = 1);
  // Sort: `order` receives the permutation (order[new] = old index); cell_begin is rebuilt for the
  // sorted positions. Stable: particles of one cell keep their relative order.
  void build(const std::vector<Vec3d>& pos, std::vector<std::uint32_t>& order);

  const GridGeometry& geometry() const { return geo_; }
  const std::vector<std::uint32_t>& cell_begin() const { return begin_; }
  int dim() const { return dim_; }

  // Calls f(first, last) for each row of neighbouring cells of position p (particles [first, last)).
  template <class F>
  void for_each_neighbour_range(const Vec3d& p, F&& f) const {
    const int x = geo_.cx(p), y = geo_.cy(p), z = geo_.cz(p);
    const int s = span_;
    const int x0 = x > s ? x - s : 0, x1 = x + s < geo_.nx ? x + s : geo_.nx - 1;
    const int y0 = y > s ? y - s : 0, y1 = y + s < geo_.ny ? y + s : geo_.ny - 1;
    const int z0 = z > s ? z - s : 0, z1 = z + s < geo_.nz ? z + s : geo_.nz - 1;
    for (int zz = z0; zz <= z1; ++zz)
      for (int yy = y0; yy <= y1; ++yy) {
        const std::uint32_t first = begin_[geo_.index(x0, yy, zz)];
        const std::uint32_t last = begin_[geo_.index(x1, yy, zz) + 1];
        if (first < last) f(first, last);
      }
  }

 private:
  GridGeometry geo_;
  int dim_ = 3;
  int span_ = 1;
  std::vector<std::uint32_t> begin_, cell_, count_;
};

}  // namespace shoal
