// Built instead of the CUDA backend when Shoal is configured without CUDA (SHOAL_CUDA=OFF).
#include <stdexcept>

#include "backends/backend.hpp"

namespace shoal {

std::unique_ptr<Backend> make_cuda_backend(const SimulationSetup&, const Vec3d&, const Vec3d&, const Vec3d&,
                                           const Vec3d&) {
  throw std::runtime_error("this build of Shoal was built without CUDA, so backend=cuda is not available");
}

bool cuda_backend_compiled() { return false; }

}  // namespace shoal
