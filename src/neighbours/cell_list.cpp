#include "neighbours/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shoal {

GridGeometry make_grid(const Vec3d& min, const Vec3d& max, double support, int dim, int divisor) {
  const double cell_size = support / divisor;
  GridGeometry g;
  g.origin = min;
  g.inv_cell = 1.0 / cell_size;
  const auto n = [&](double len) { return std::max(1, int(std::ceil(len / cell_size))); };
  g.nx = n(max.x - min.x);
  g.ny = dim == 2 ? 1 : n(max.y - min.y);
  g.nz = n(max.z - min.z);
  if (dim == 2) g.origin.y = 0;
  const double cells = double(g.nx) * g.ny * g.nz;
  if (cells > 2e9) throw std::length_error("the cell grid would have more than 2e9 cells");
  return g;
}

void CellList::configure(const Vec3d& min, const Vec3d& max, double support, int dim, int divisor) {
  dim_ = dim;
  span_ = divisor;
  geo_ = make_grid(min, max, support, dim, divisor);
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
