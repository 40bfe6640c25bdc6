#include "neighbours/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace shoal {

GridGeometry make_grid(const Vec3d& min, const Vec3d& max, double support, int dim, int divisor,
                       const PeriodicBox& periodic) {
  const double cell_size = support / divisor;
  GridGeometry g;
  g.origin = min;
  g.periodic = periodic;
  g.inv_cell = Vec3d(1, 1, 1) * (1.0 / cell_size);
  const auto n = [&](double len) { return std::max(1, int(std::ceil(len / cell_size))); };
  g.nx = n(max.x - min.x);
  g.ny = dim == 2 ? 1 : n(max.y - min.y);
  g.nz = n(max.z - min.z);
  if (dim == 2) {
    g.origin.y = 0;
    if (periodic.len.y > 0) throw std::invalid_argument("a 2D case (x-z plane) cannot be periodic along y");
  }
  // A periodic axis holds a whole number of cells in its period, each at least support/divisor wide, and
  // enough of them that no cell is seen twice from one particle (2 divisor + 1).
  const auto periodic_axis = [&](double len, double lo, double& origin, double& inv, int& count, const char* axis) {
    if (len <= 0) return;
    count = int(std::floor(len / cell_size * (1 + 1e-12)));
    if (count < 2 * divisor + 1)
      throw std::invalid_argument(std::string("the periodic length along ") + axis +
                                  " is too short for the kernel support: it needs at least " +
                                  std::to_string((2 * divisor + 1) * cell_size) + " m");
    origin = lo;
    inv = count / len;
  };
  periodic_axis(periodic.len.x, periodic.lo.x, g.origin.x, g.inv_cell.x, g.nx, "x");
  periodic_axis(periodic.len.y, periodic.lo.y, g.origin.y, g.inv_cell.y, g.ny, "y");
  periodic_axis(periodic.len.z, periodic.lo.z, g.origin.z, g.inv_cell.z, g.nz, "z");
  const double cells = double(g.nx) * g.ny * g.nz;
  if (cells > 2e9) throw std::length_error("the cell grid would have more than 2e9 cells");
  return g;
}

void CellList::configure(const Vec3d& min, const Vec3d& max, double support, int dim, int divisor,
                         const PeriodicBox& periodic) {
  dim_ = dim;
  span_ = divisor;
  geo_ = make_grid(min, max, support, dim, divisor, periodic);
  begin_.assign(geo_.cell_count() + 1, 0);
}

void CellList::build(const std::vector<Vec3d>& pos, std::vector<std::uint32_t>& order) {
  const std::size_t n = pos.size();
  const std::uint32_t nc = geo_.cell_count();
  cell_.resize(n);
  count_.assign(nc + 1, 0);
  const long ln = long(n);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < ln; ++i) cell_[i] = geo_.cell_of(pos[i]);
  for (std::size_t i = 0; i < n; ++i) ++count_[cell_[i] + 1];
  begin_.resize(nc + 1);
  begin_[0] = 0;
  for (std::uint32_t c = 0; c < nc; ++c) begin_[c + 1] = begin_[c] + count_[c + 1];
  // count_ now reused as the insertion cursor of each cell
  std::copy(begin_.begin(), begin_.end() - 1, count_.begin());
  order.resize(n);
  for (std::size_t i = 0; i < n; ++i) order[count_[cell_[i]]++] = std::uint32_t(i);
}

}  // namespace shoal
