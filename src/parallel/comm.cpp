#include "parallel/comm.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace shoal {

#ifndef SHOAL_HAS_MPI
bool mpi_compiled() { return false; }
std::unique_ptr<Comm> make_comm(int*, char***) {
  const char* n = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (n && std::string(n) != "1")
    throw std::runtime_error("this shoal was built without MPI, so " + std::string(n) +
                             " ranks would each run the whole case: rebuild with Open MPI installed "
                             "(tools/setup.sh; SHOAL_MPI=ON) or run without mpirun");
  return std::make_unique<Comm>();
}
#endif

}  // namespace shoal
