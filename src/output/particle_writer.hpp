// Particle output: one HDF5 file per output step (particles/step_NNNN.h5, each written atomically) and
// particles.xdmf, the index ParaView opens as a time series (rewritten atomically after each step).
// Datasets: position (N x 3, float64), velocity (N x 3, float32), density, pressure (float32),
// type (uint8: 0 fluid, 1 fixed boundary, 2 moving boundary), id (uint32), connectivity (0..N-1); with
// SaveFreeSurface=1 also surface_type (uint8) and surface_normal (N x 3, float32).
#pragma once
#include <string>
#include <vector>

#include "solver/particles.hpp"
#include "solver/setup.hpp"

namespace shoal {

struct ParticleFrame {  // what one HDF5 step file holds, as read back
  double time = 0;
  long step = 0;
  Particles particles;
  std::vector<real> pressure;
};

class ParticleWriter {
 public:
  explicit ParticleWriter(std::string run_dir);
  void write(const Particles& p, const Constants& c, double time, long step);
  int frames() const { return int(frames_.size()); }

 private:
  struct Frame { std::string file; double time; std::size_t n; bool surface; };
  void write_xdmf() const;
  std::string dir_;
  std::vector<Frame> frames_;
};

ParticleFrame read_particle_frame(const std::string& h5_path);

}  // namespace shoal
