// The card's own ceilings, measured on the card the benchmark runs on (docs/performance.md): FP32 FMA
// throughput (independent register chains, no memory traffic) and device-memory bandwidth (a streaming
// copy, bytes read + written).
#include <cuda_runtime.h>

#include <cstdio>

namespace {

__global__ void fma_chains(float* out, int iterations, float a, float b) {
  float x0 = threadIdx.x, x1 = x0 + 1, x2 = x0 + 2, x3 = x0 + 3, x4 = x0 + 4, x5 = x0 + 5, x6 = x0 + 6, x7 = x0 + 7;
  for (int i = 0; i < iterations; ++i) {
    x0 = fmaf(x0, a, b); x1 = fmaf(x1, a, b); x2 = fmaf(x2, a, b); x3 = fmaf(x3, a, b);
    x4 = fmaf(x4, a, b); x5 = fmaf(x5, a, b); x6 = fmaf(x6, a, b); x7 = fmaf(x7, a, b);
  }
  out[blockIdx.x * blockDim.x + threadIdx.x] = x0 + x1 + x2 + x3 + x4 + x5 + x6 + x7;
}

__global__ void stream_copy(const float4* __restrict__ in, float4* __restrict__ out, size_t n) {
  for (size_t i = blockIdx.x * size_t(blockDim.x) + threadIdx.x; i < n; i += size_t(gridDim.x) * blockDim.x) out[i] = in[i];
}

float time_ms(cudaEvent_t a, cudaEvent_t b) {
  float ms = 0;
  cudaEventElapsedTime(&ms, a, b);
  return ms;
}

}  // namespace

int main() {
  cudaDeviceProp prop{};
  cudaGetDeviceProperties(&prop, 0);
  int sms = prop.multiProcessorCount;
  cudaEvent_t e0, e1;
  cudaEventCreate(&e0);
  cudaEventCreate(&e1);

  const int threads = 256, blocks = sms * 16, iterations = 1 << 16;
  float* out = nullptr;
  cudaMalloc(&out, sizeof(float) * threads * blocks);
  fma_chains<<<blocks, threads>>>(out, 1024, 0.999f, 0.001f);
  cudaEventRecord(e0);
  fma_chains<<<blocks, threads>>>(out, iterations, 0.999f, 0.001f);
  cudaEventRecord(e1);
  cudaEventSynchronize(e1);
  const double flops = 2.0 * 8 * double(iterations) * threads * blocks;
  const double fp32 = flops / (1e-3 * time_ms(e0, e1));

  const size_t n = size_t(1) << 26;  // 1 GiB per array of float4
  float4 *a = nullptr, *b = nullptr;
  cudaMalloc(&a, n * sizeof(float4));
  cudaMalloc(&b, n * sizeof(float4));
  cudaMemset(a, 0, n * sizeof(float4));
  stream_copy<<<sms * 8, 512>>>(a, b, n);
  cudaEventRecord(e0);
  for (int r = 0; r < 10; ++r) stream_copy<<<sms * 8, 512>>>(a, b, n);
  cudaEventRecord(e1);
  cudaEventSynchronize(e1);
  const double bw = 10.0 * 2 * n * sizeof(float4) / (1e-3 * time_ms(e0, e1));
  const cudaError_t err = cudaGetLastError();
  std::printf("%s, %d SMs: FP32 FMA %.1f TFLOP/s, memory copy %.0f GB/s (read + write)%s%s\n", prop.name, sms,
              fp32 / 1e12, bw / 1e9, err == cudaSuccess ? "" : ", error: ", err == cudaSuccess ? "" : cudaGetErrorString(err));
  cudaFree(out); cudaFree(a); cudaFree(b);
  return err == cudaSuccess ? 0 : 1;
}
