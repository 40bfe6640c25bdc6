// The CUDA backend: the particle backend (backends/common/particle_backend.hpp) over device arrays and kernel
// launches (backends/cuda/cuda_exec.cuh).
#include "backends/common/particle_backend.hpp"
#include "backends/cuda/cuda_exec.cuh"
#include "backends/backend.hpp"

namespace shoal {

std::unique_ptr<Backend> make_cuda_backend(const SimulationSetup& setup, const Vec3d& grid_min, const Vec3d& grid_max,
                                           const Vec3d& domain_min, const Vec3d& domain_max) {
  return std::make_unique<ParticleBackend<CudaExec>>(setup, grid_min, grid_max, domain_min, domain_max);
}

bool cuda_backend_compiled() { return true; }

}  // namespace shoal
