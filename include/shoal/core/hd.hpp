// SHOAL_HD marks functions that run on both the host (CPU backend) and the device (CUDA backend).
// Physics terms are written once with it; see docs/architecture.md.
#pragma once

#if defined(__CUDACC__)
#define SHOAL_HD __host__ __device__
#else
#define SHOAL_HD
#endif

namespace shoal {
// Pair arithmetic is single precision (as on the GPU); positions are double on the host.
using real = float;
constexpr double kPi = 3.14159265358979323846;
}  // namespace shoal
