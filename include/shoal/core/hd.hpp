// SHOAL_HD marks functions that run on both the host (CPU backend) and the device (CUDA backend).
// Physics terms are written once with it; see docs/architecture.md.
#pragma once

#if defined(__CUDACC__)
#define SHOAL_HD __host__ __device__
#else
#define SHOAL_HD
#endif

// SHOAL_PAIR marks a term's per-pair function, called once per neighbour in the innermost loop: always inlined
// (GCC otherwise keeps the larger ones as calls, and the loop then spills its sums around each call).
#if defined(__CUDACC__)
#define SHOAL_PAIR __host__ __device__ __forceinline__
#elif defined(__GNUC__)
#define SHOAL_PAIR inline __attribute__((always_inline))
#else
#define SHOAL_PAIR inline
#endif

namespace shoal {
// Pair arithmetic is single precision (as on the GPU); positions are double on the host.
using real = float;
constexpr double kPi = 3.14159265358979323846;
}  // namespace shoal
