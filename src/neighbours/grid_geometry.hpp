// Geometry of the cell-linked list: cells over a box, x fastest. A particle's neighbours lie in the block of
// cells within `span` cells of its own; in a row of cells along x the particles of consecutive cells are
// contiguous in memory (particles are sorted by cell), so each row of the block is one index range.
// Periodic axes wrap: the rows past one side are the cells at the other side, seen through a shift of the
// particle's position by one period. Shared by the CPU and the CUDA neighbour lists.
#pragma once
#include <cmath>
#include <cstdint>

#include "shoal/core/periodic_box.hpp"
#include "shoal/core/vec.hpp"

namespace shoal {

struct GridGeometry {
  Vec3d origin;
  Vec3d inv_cell{1, 1, 1};  // 1 / cell size per axis (a periodic axis fits a whole number of cells in its period)
  int nx = 1, ny = 1, nz = 1;
  PeriodicBox periodic;

  SHOAL_HD int clamp(int v, int n) const { return v < 0 ? 0 : (v >= n ? n - 1 : v); }
  SHOAL_HD int coord(double x, double o, double inv, int n) const { return clamp(int((x - o) * inv), n); }
  SHOAL_HD int cx(const Vec3d& p) const { return coord(p.x, origin.x, inv_cell.x, nx); }
  SHOAL_HD int cy(const Vec3d& p) const { return coord(p.y, origin.y, inv_cell.y, ny); }
  SHOAL_HD int cz(const Vec3d& p) const { return coord(p.z, origin.z, inv_cell.z, nz); }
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

// Cell index i of an axis of n cells brought into [0, n) if the axis is periodic (len > 0); shift receives
// what to add to the particle's coordinate to see the cell's particles as neighbours. False: off the grid.
SHOAL_HD inline bool wrap_cell(int& i, int n, double len, double& shift) {
  shift = 0;
  if (i >= 0 && i < n) return true;
  if (len <= 0) return false;
  shift = i < 0 ? len : -len;
  i += i < 0 ? n : -n;
  return true;
}

namespace detail {
template <class F>
SHOAL_HD inline void emit_row(const GridGeometry& g, const std::uint32_t* begin, int x0, int x1, int y, int z,
                              const Vec3d& shift, F& f) {
  const std::uint32_t first = begin[g.index(x0, y, z)];
  const std::uint32_t last = begin[g.index(x1, y, z) + 1];
  if (first < last) f(first, last, shift);
}
}  // namespace detail

// Calls f(first, last, shift) for each row of neighbouring cells of p, with begin[c]..begin[c+1] the particles
// of cell c (sorted by cell, so a row of consecutive cells is one index range): particles first..last-1 are
// neighbour candidates of the position p + shift (shift is zero except across a periodic side).
template <class F>
SHOAL_HD inline void for_each_neighbour_row(const GridGeometry& g, int span, const std::uint32_t* begin, const Vec3d& p,
                                            F&& f) {
  if (!g.periodic.any()) {
    const NeighbourBlock b = neighbour_block(g, span, p);
    const Vec3d none;
    for (int zz = b.z0; zz <= b.z1; ++zz)
      for (int yy = b.y0; yy <= b.y1; ++yy) detail::emit_row(g, begin, b.x0, b.x1, yy, zz, none, f);
    return;
  }
  const int x = g.cx(p), y = g.cy(p), z = g.cz(p);
  const Vec3d& len = g.periodic.len;
  for (int dz = -span; dz <= span; ++dz) {
    int zz = z + dz;
    double sz;
    if (!wrap_cell(zz, g.nz, len.z, sz)) continue;
    for (int dy = -span; dy <= span; ++dy) {
      int yy = y + dy;
      double sy;
      if (!wrap_cell(yy, g.ny, len.y, sy)) continue;
      int x0 = x - span, x1 = x + span;
      if (len.x > 0) {  // the row's parts past either side, then the part inside
        if (x0 < 0) detail::emit_row(g, begin, x0 + g.nx, g.nx - 1, yy, zz, Vec3d(len.x, sy, sz), f);
        if (x1 >= g.nx) detail::emit_row(g, begin, 0, x1 - g.nx, yy, zz, Vec3d(-len.x, sy, sz), f);
      }
      x0 = x0 < 0 ? 0 : x0;
      x1 = x1 >= g.nx ? g.nx - 1 : x1;
      detail::emit_row(g, begin, x0, x1, yy, zz, Vec3d(0, sy, sz), f);
    }
  }
}

}  // namespace shoal
