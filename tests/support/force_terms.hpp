// Helpers of the physics unit tests that call the force loop directly: a lattice patch, the symmetric pressure
// gradient with the given terms, and a density diffusion term.
#pragma once
#include <type_traits>

#include "backends/common/particle_interaction.hpp"
#include "support/particle_arrays.hpp"

namespace shoal::testing {

using Patch = ParticleArrays;

inline Patch make_patch(int n, double dp, int dim, double jitter, unsigned seed, double h) {
  return lattice_patch(n, dp, dim, jitter, seed, h);
}

// The symmetric pressure gradient and the given terms.
template <class K, class... Ts>
auto terms(const K& k, double h, double mass, int dim, const Ts&... ts) {
  return make_force_terms(k, h, mass, mass, dim, SymmetricPressure{}, ts...);
}

// A density diffusion term of coefficient delta 2h c0 (and the hydrostatic density of the Fourtakas terms).
template <class T>
T diffusion(real delta_2h_c0, const HydrostaticDensity& hydro = HydrostaticDensity()) {
  T t;
  t.delta_2h_c0 = delta_2h_c0;
  if constexpr (!std::is_same_v<T, MolteniColagrossi2009>) t.hydro = hydro;
  return t;
}

}  // namespace shoal::testing
