#include "backends/cuda/cuda_exec.cuh"

#include <algorithm>
#include <cub/device/device_radix_sort.cuh>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "neighbours/cell_list.hpp"

namespace shoal {

using cuda::blocks_for;
using cuda::check;

CudaExec::CudaExec(const SimulationSetup& s) : gpu_(s.run.gpu) {
  int count = 0;
  const cudaError_t e = cudaGetDeviceCount(&count);
  if (e != cudaSuccess || count == 0)
    throw std::runtime_error(std::string("no CUDA device is available (") +
                             (e != cudaSuccess ? cudaGetErrorString(e) : "none found") + ")");
  if (gpu_ < 0 || gpu_ >= count)
    throw std::runtime_error("GPU " + std::to_string(gpu_) + " does not exist: this machine has " +
                             std::to_string(count) + " (numbered from 0)");
  gpu_ = (gpu_ + s.run.local_rank) % count;  // (a decomposed run: the ranks of a machine spread over its GPUs)
  check(cudaSetDevice(gpu_), "select device");
  cudaDeviceProp prop{};
  check(cudaGetDeviceProperties(&prop, gpu_), "device properties");
  device_name_ = prop.name;
  counters_.resize(4);
}

std::string CudaExec::describe() const { return "cuda (" + device_name_ + ", GPU " + std::to_string(gpu_) + ")"; }

void CudaExec::configure_cells(const Vec3d& min, const Vec3d& max, double support, int dim, int divisor,
                               const PeriodicBox& periodic) {
  cells_.configure(make_grid(min, max, support, dim, divisor, periodic), divisor);
}

std::size_t CudaExec::cell_bytes() const {
  return cells_.bytes() + counters_.bytes() + probes_.bytes() + probe_first_.bytes() + probe_lists_.bytes() +
         probe_sorted_.bytes() + probe_sort_temp_.bytes() + probe_counts_.bytes() + probe_sums_.bytes();
}

float CudaExec::bits_to_float(unsigned u) {
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

void CudaExec::check_capacity(std::size_t bytes, std::size_t) const {
  std::size_t free_b = 0, total_b = 0;
  check(cudaMemGetInfo(&free_b, &total_b), "memory info");
  const double need = double(bytes) + double(cells_.geometry().cell_count()) * 4;
  if (need > 0.9 * double(free_b)) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "the case needs about %.2f GiB of GPU memory but %s has %.2f GiB free",
                  need / 1073741824.0, device_name_.c_str(), double(free_b) / 1073741824.0);
    throw std::runtime_error(buf);
  }
}

void CudaExec::gauge_sums(const std::vector<GaugeProbe>& probes, const ProbeContext& c, const Vec3d* pos,
                          const Vec3f* vel, const real* rho, const std::uint8_t* type, std::uint32_t n,
                          std::vector<double>& sums) {
  use_probes(probes);
  const int count = int(probes.size());
  std::vector<unsigned>& counts = probe_counts_host_;
  for (;;) {  // the lists grow until every probe's particles fit (twice at most after the first sample)
    probe_counts_.resize(probes.size());
    probe_lists_.resize(probes.size() * probe_capacity_);
    check(cudaMemset(probe_counts_.data(), 0, probes.size() * sizeof(unsigned)), "clear gauge counts");
    if (n)
      cuda::probe_select_kernel<<<blocks_for(n, 256), 256>>>(n, type, pos, probes_.data(), count, c,
                                                             probe_counts_.data(), probe_lists_.data(),
                                                             unsigned(probe_capacity_));
    check(cudaGetLastError(), "gauge selection");
    probe_counts_.download(counts);
    unsigned most = 0;
    for (auto x : counts) most = std::max(most, x);
    if (most <= probe_capacity_) break;
    probe_capacity_ = std::size_t(most) + most / 2 + 64;
  }
  sort_probe_lists(counts, n);
  probe_sums_.resize(std::size_t(probe_samples_) * kProbeSums);
  if (probe_samples_)
    cuda::probe_sum_kernel<<<blocks_for(probe_samples_, 64), 64>>>(probes_.data(), count, probe_first_.data(), c,
                                                                   probe_counts_.data(), probe_sorted_.data(),
                                                                   unsigned(probe_capacity_), pos, vel, rho,
                                                                   probe_sums_.data());
  check(cudaGetLastError(), "gauge sums");
  probe_sums_.download(sums);
}

// The selection fills each probe's list in whatever order the threads reach their atomics; sorted by particle
// index, the sums run in the CPU backend's order and come out the same, bit for bit, every time (restarts too).
void CudaExec::sort_probe_lists(const std::vector<unsigned>& counts, std::uint32_t n) {
  probe_sorted_.resize(probe_lists_.size());
  int end_bit = 1;
  while (end_bit < 32 && (std::uint64_t(1) << end_bit) <= n) ++end_bit;
  for (std::size_t p = 0; p < counts.size(); ++p) {
    const int m = int(counts[p]);
    if (m == 0) continue;
    const std::uint32_t* in = probe_lists_.data() + p * probe_capacity_;
    std::uint32_t* out = probe_sorted_.data() + p * probe_capacity_;
    std::size_t bytes = 0;
    check(cub::DeviceRadixSort::SortKeys(nullptr, bytes, in, out, m, 0, end_bit), "gauge list sort size");
    probe_sort_temp_.resize(bytes);
    check(cub::DeviceRadixSort::SortKeys(probe_sort_temp_.data(), bytes, in, out, m, 0, end_bit), "gauge list sort");
  }
}

// The gauges are the run's: their probes and first samples go to the device when they change (once).
void CudaExec::use_probes(const std::vector<GaugeProbe>& probes) {
  if (probes.size() == probe_host_.size() &&
      (probes.empty() || std::memcmp(probes.data(), probe_host_.data(), probes.size() * sizeof(GaugeProbe)) == 0))
    return;
  probe_host_ = probes;
  std::vector<std::uint32_t> first(probes.size() + 1, 0);
  for (std::size_t p = 0; p < probes.size(); ++p) first[p + 1] = first[p] + std::uint32_t(probes[p].samples);
  probe_samples_ = first.back();
  probes_.upload(probes);
  probe_first_.upload(first);
}

}  // namespace shoal
