// The particle arrays one interaction or pass reads and writes, in cell-sorted order: a raw pointer to every
// field of the list (backends/common/particle_fields.hpp; nullptr where the run does not allocate it), so that
// the loops carry no container overhead and a term reaches any field by its name (in.psi, in.shift, ...)
// without a backend naming it. The backend owns the memory.
#pragma once
#include <cstdint>

#include "backends/common/particle_fields.hpp"

namespace shoal {

struct ParticleView {
  std::uint32_t n = 0;
  real inv_dt = 0;  // 1 / dt of the step being taken (the ALE terms turn displacements into velocities with it)
#define SHOAL_VIEW_FIELD(T, name, role, need, halo, migrate) T* name = nullptr;
  SHOAL_PARTICLE_FIELDS(SHOAL_VIEW_FIELD)
#undef SHOAL_VIEW_FIELD
};

// The view of a backend's arrays (Array<T>::data()).
template <class Arrays>
ParticleView view_of(Arrays& f, std::uint32_t n, real inv_dt) {
  ParticleView v;
  v.n = n;
  v.inv_dt = inv_dt;
#define SHOAL_VIEW_POINTER(T, name, role, need, halo, migrate) v.name = f.name.size() ? f.name.data() : nullptr;
  SHOAL_PARTICLE_FIELDS(SHOAL_VIEW_POINTER)
#undef SHOAL_VIEW_POINTER
  return v;
}

}  // namespace shoal
