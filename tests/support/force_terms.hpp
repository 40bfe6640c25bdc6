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

// The lattice of the ALE and non-conservative pressure tests (dp 0.01, h/dp 1.5, rho0 1000), and its terms:
// the given pressure term and the others, with viscosity alpha = 0 so that only the terms under test act.
namespace ale_lattice {
constexpr double kDp = 0.01, kH = 1.5 * kDp, kRho0 = 1000, kMass = kRho0 * kDp * kDp;
template <class Pressure = SymmetricPressure, class... More>
auto terms(const Pressure& pressure = Pressure{}, const More&... more) {
  return make_force_terms(WendlandC2(kH, 2), kH, kMass, kMass, 2, pressure, ArtificialViscosity{}, more...);
}
}  // namespace ale_lattice

}  // namespace shoal::testing
