#include "backends/cuda/gpu_cell_list.cuh"

#include <cub/device/device_radix_sort.cuh>

namespace shoal::cuda {

namespace {

__global__ void cell_keys(const Vec3d* pos, std::uint32_t n, GridGeometry geo, std::uint32_t* keys, std::uint32_t* index) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  keys[i] = geo.cell_of(pos[i]);
  index[i] = i;
}

// cell_begin[c] = number of particles in cells < c (lower bound of c in the sorted keys).
__global__ void cell_begin_search(const std::uint32_t* keys, std::uint32_t n, std::uint32_t cells, std::uint32_t* begin) {
  const std::uint32_t c = blockIdx.x * blockDim.x + threadIdx.x;
  if (c > cells) return;
  std::uint32_t lo = 0, hi = n;
  while (lo < hi) {
    const std::uint32_t mid = lo + (hi - lo) / 2;
    if (keys[mid] < c) lo = mid + 1;
    else hi = mid;
  }
  begin[c] = lo;
}

unsigned blocks(std::size_t n, unsigned threads) { return unsigned((n + threads - 1) / threads); }

}  // namespace

void GpuCellList::configure(const GridGeometry& geo, int span) {
  geo_ = geo;
  span_ = span;
  end_bit_ = 1;
  while (end_bit_ < 32 && (std::uint64_t(1) << end_bit_) <= geo.cell_count()) ++end_bit_;
  begin_.resize(std::size_t(geo.cell_count()) + 1);
}

void GpuCellList::build(const Vec3d* pos, std::uint32_t n, DeviceArray<std::uint32_t>& order) {
  keys_.resize(n);
  sorted_keys_.resize(n);
  index_.resize(n);
  order.resize(n);
  if (n > 0) {
    cell_keys<<<blocks(n, 256), 256>>>(pos, n, geo_, keys_.data(), index_.data());
    check(cudaGetLastError(), "cell keys");
    std::size_t temp_bytes = 0;
    check(cub::DeviceRadixSort::SortPairs(nullptr, temp_bytes, keys_.data(), sorted_keys_.data(), index_.data(),
                                          order.data(), int(n), 0, end_bit_),
          "radix sort size");
    temp_.resize(temp_bytes);
    check(cub::DeviceRadixSort::SortPairs(temp_.data(), temp_bytes, keys_.data(), sorted_keys_.data(), index_.data(),
                                          order.data(), int(n), 0, end_bit_),
          "radix sort");
  }
  const std::uint32_t cells = geo_.cell_count();
  cell_begin_search<<<blocks(std::size_t(cells) + 1, 256), 256>>>(sorted_keys_.data(), n, cells, begin_.data());
  check(cudaGetLastError(), "cell begin");
}

}  // namespace shoal::cuda
