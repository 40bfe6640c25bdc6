// GPU cell-linked list: particles sorted by cell with a stable radix sort (CUB), and cell_begin[c] the
// first sorted particle of cell c (cell_begin[cells] = n), found by a binary search per cell. The same
// cells, order and search as the CPU list (neighbours/cell_list.hpp), so both backends see the same
// candidates in the same order.
#pragma once
#include <cstdint>

#include "backends/cuda/device_array.hpp"
#include "neighbours/grid_geometry.hpp"

namespace shoal::cuda {

class GpuCellList {
 public:
  void configure(const GridGeometry& geo, int span);
  // order receives the permutation (order[new] = old index) that sorts pos by cell; cell_begin is
  // rebuilt for the sorted positions.
  void build(const Vec3d* pos, std::uint32_t n, DeviceArray<std::uint32_t>& order);

  const GridGeometry& geometry() const { return geo_; }
  int span() const { return span_; }
  const std::uint32_t* cell_begin() const { return begin_.data(); }
  std::size_t bytes() const { return keys_.bytes() + sorted_keys_.bytes() + index_.bytes() + begin_.bytes() + temp_.bytes(); }

 private:
  GridGeometry geo_;
  int span_ = 1;
  int end_bit_ = 32;
  DeviceArray<std::uint32_t> keys_, sorted_keys_, index_, begin_;
  DeviceArray<unsigned char> temp_;
};

}  // namespace shoal::cuda
