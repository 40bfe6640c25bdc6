// What the run records of particles it removes (excluded.csv) and of a particle whose state is not a number.
#pragma once
#include <cstdint>

#include "shoal/core/vec.hpp"

namespace shoal {

enum class ExclusionReason : int { Density = 0, Position = 1 };
inline const char* name_of(ExclusionReason r) { return r == ExclusionReason::Density ? "density" : "position"; }

struct ExcludedParticle {
  std::uint32_t id;
  Vec3d pos;
  Vec3f vel;
  real rho;
  ExclusionReason reason;
  double time;
  long step;
};

// A particle whose state is not a number: the run cannot go on.
struct InvalidParticle {
  bool found = false;
  std::uint32_t id = 0;
  Vec3d pos;
  Vec3f vel;
  real rho = 0;
};

}  // namespace shoal
