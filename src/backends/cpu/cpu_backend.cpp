// The CPU backend: the particle backend (backends/common/particle_backend.hpp) over OpenMP loops and host
// arrays (backends/cpu/cpu_exec.hpp).
#include "backends/common/particle_backend.hpp"
#include "backends/cpu/cpu_exec.hpp"
#include "backends/backend.hpp"

namespace shoal {

std::unique_ptr<Backend> make_cpu_backend(const SimulationSetup& setup, const Vec3d& grid_min, const Vec3d& grid_max,
                                          const Vec3d& domain_min, const Vec3d& domain_max) {
  return std::make_unique<ParticleBackend<CpuExec>>(setup, grid_min, grid_max, domain_min, domain_max);
}

}  // namespace shoal
