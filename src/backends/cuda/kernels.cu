#include "backends/cuda/kernels.cuh"

namespace shoal::cuda {

__global__ void surface_scan_kernel(SurfaceParams p, NeighbourCells cells, ParticleView in,
                                    const SurfaceState* classified, std::uint8_t* type) {
  const std::uint32_t a = blockIdx.x * blockDim.x + threadIdx.x;
  if (a < in.n) type[a] = surface_scan(p, cells, in, classified, a);
}

__global__ void probe_select_kernel(std::uint32_t n, const std::uint8_t* type, const Vec3d* pos, const GaugeProbe* probes,
                                    int probe_count, ProbeContext c, unsigned* counts, std::uint32_t* lists,
                                    unsigned capacity) {
  const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  for (int p = 0; p < probe_count; ++p)
    if (probe_reads(probes[p], type[i]) && probe_selects(probes[p], c, pos[i])) {
      const unsigned slot = atomicAdd(counts + p, 1u);
      if (slot < capacity) lists[std::size_t(p) * capacity + slot] = i;
    }
}

__global__ void probe_sum_kernel(const GaugeProbe* probes, int probe_count, const std::uint32_t* first, ProbeContext c,
                                 const unsigned* counts, const std::uint32_t* lists, unsigned capacity, const Vec3d* pos,
                                 const Vec3f* vel, const real* rho, double* sums) {
  const std::uint32_t j = blockIdx.x * blockDim.x + threadIdx.x;
  if (j >= first[probe_count]) return;
  int p = 0;
  while (j >= first[p + 1]) ++p;
  const GaugeProbe g = probes[p];
  const int k = int(j - first[p]);
  double s[kProbeSums];
  probe_start(g, s);
  const std::uint32_t* list = lists + std::size_t(p) * capacity;
  for (unsigned q = 0; q < counts[p]; ++q) {
    const std::uint32_t i = list[q];
    probe_add(g, k, c, pos[i], vel[i], rho[i], s);
  }
  for (int m = 0; m < kProbeSums; ++m) sums[std::size_t(j) * kProbeSums + m] = s[m];
}

}  // namespace shoal::cuda
