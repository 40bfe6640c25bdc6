// Geometry of the cell-linked list: cells of size 2h (the kernel support) over a box, x fastest.
// A particle's neighbours lie in its own cell and the adjacent ones; in a row of cells along x the
// particles of consecutive cells are contiguous in memory (particles are sorted by cell), so each of the
// 3 (2D) or 9 (3D) rows is one index range. Shared by the CPU and the CUDA neighbour lists.
#pragma once
#include <cstdint>

#include "shoal/core/vec.hpp"

namespace shoal {

struct GridGeometry {
  Vec3d origin;
  double inv_cell = 1;
  int nx = 1, ny = 1, nz = 1;

  SHOAL_HD int clamp(int v, int n) const { return v < 0 ? 0 : (v >= n ? n - 1 : v); }
  SHOAL_HD int coord(double x, double o, int n) const { return clamp(int((x - o) * inv_cell), n); }
  SHOAL_HD int cx(const Vec3d& p) const { return coord(p.x, origin.x, nx); }
  SHOAL_HD int cy(const Vec3d& p) const { return coord(p.y, origin.y, ny); }
  SHOAL_HD int cz(const Vec3d& p) const { return coord(p.z, origin.z, nz); }
  SHOAL_HD std::uint32_t index(int x, int y, int z) const { return std::uint32_t(x + nx * (y + ny * z)); }
  SHOAL_HD std::uint32_t cell_of(const Vec3d& p) const { return index(cx(p), cy(p), cz(p)); }
  SHOAL_HD std::uint32_t cell_count() const { return std::uint32_t(nx) * std::uint32_t(ny) * std::uint32_t(nz); }
};

// The block of cells within `span` cells of position p (clamped to the grid): rows along x of cells
// x0..x1, for every (y, z) in [y0, y1] x [z0, z1].
struct NeighbourBlock {
  int x0, x1, y0, y1, z0, z1;
};

SHOAL_HD inline NeighbourBlock neighbour_block(const GridGeometry& g, int span, const Vec3d& p) {
  const int x = g.cx(p), y = g.cy(p), z = g.cz(p);
  NeighbourBlock b;
  b.x0 = x > span ? x - span : 0;
  b.x1 = x + span < g.nx ? x + span : g.nx - 1;
  b.y0 = y > span ? y - span : 0;
  b.y1 = y + span < g.ny ? y + span : g.ny - 1;
  b.z0 = z > span ? z - span : 0;
  b.z1 = z + span < g.nz ? z + span : g.nz - 1;
  return b;
}

// Calls f(first, last) for each row of neighbouring cells of p, with begin[c]..begin[c+1] the particles
// of cell c (sorted by cell, so a row of consecutive cells is one index range).
template <class F>
SHOAL_HD inline void for_each_neighbour_row(const GridGeometry& g, int span, const std::uint32_t* begin, const Vec3d& p,
                                            F&& f) {
  const NeighbourBlock b = neighbour_block(g, span, p);
  for (int zz = b.z0; zz <= b.z1; ++zz)
    for (int yy = b.y0; yy <= b.y1; ++yy) {
      const std::uint32_t first = begin[g.index(b.x0, yy, zz)];
      const std::uint32_t last = begin[g.index(b.x1, yy, zz) + 1];
      if (first < last) f(first, last);
    }
}

}  // namespace shoal
