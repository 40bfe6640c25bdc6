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

}  // namespace shoal
