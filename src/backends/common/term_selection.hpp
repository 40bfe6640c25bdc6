// From the run-time formulation (XML keys Kernel, ViscoTreatment, DensityDT, Shifting, ShiftAdvALE, ShiftAdvNCPress,
// DivCleanKp) to one compiled
// combination of term types: with_force_terms(setup, f) builds the ForceTerms of the selected
// combination and calls f(terms). f is a generic lambda; each backend instantiates its own loop for every
// combination (so a term that is off is not in the loop at all) and returns a handle of one type.
#pragma once
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "backends/backend.hpp"
#include "backends/common/particle_interaction.hpp"
#include "model/setup.hpp"

namespace shoal {

namespace term_selection_detail {

template <class F, class K, class V, class D, class S, class A, class P, class C>
auto build(const SimulationSetup& s, F&& f, const K& kernel, const V& visco, const D& diffusion, const S& shifting,
           const A& ale, const P& pressure, const C& cleaning) {
  ForceTerms<K, V, D, S, C, A, P> terms;
  const Constants& c = s.constants;
  terms.kernel = kernel;
  terms.viscosity = visco;
  terms.diffusion = diffusion;
  terms.shifting = shifting;
  terms.cleaning = cleaning;
  terms.ale = ale;
  terms.pressure = pressure;
  terms.support2 = real(c.support() * c.support());
  terms.eta2 = real(c.eta2());
  terms.mass_fluid = real(c.mass_fluid);
  terms.mass_bound = real(c.mass_bound);
  terms.two_d = c.dim == 2;
  return f(terms);
}

template <class F, class K, class V, class D, class S, class A, class P>
auto with_cleaning(const SimulationSetup& s, F&& f, const K& k, const V& v, const D& d, const S& sh, const A& ale,
                   const P& pr) {
  if (!s.formulation.divergence_cleaning()) return build(s, f, k, v, d, sh, ale, pr, NoDivergenceCleaning{});
  DivergenceCleaning clean;
  clean.c0sq = real(s.constants.c0 * s.constants.c0);
  clean.kappa = real(s.formulation.div_clean_kp);
  clean.floor_speed = real(s.formulation.div_clean_sigma * s.constants.c0);
  clean.inv_h = real(1.0 / s.constants.h);
  return build(s, f, k, v, d, sh, ale, pr, clean);
}

template <class F, class K, class V, class D>
auto with_shifting(const SimulationSetup& s, F&& f, const K& k, const V& v, const D& d) {
  const Formulation& fm = s.formulation;
  if (fm.shifting == 0) return with_cleaning(s, f, k, v, d, NoShifting{}, NoAleCorrection{}, SymmetricPressure{});
  if (fm.advanced_shifting()) {
    // Advanced shifting (4) needs no sums in the force loop: its own pre-interaction pass computes them. Its
    // ALE terms and the non-conservative pressure (which needs them) are in the loop.
    if (!fm.shift_adv_ale) return with_cleaning(s, f, k, v, d, NoShifting{}, NoAleCorrection{}, SymmetricPressure{});
    AleCorrection ale;
    ale.paired = fm.shift_adv_ale_paired;
    if (!fm.shift_adv_ncpress) return with_cleaning(s, f, k, v, d, NoShifting{}, ale, SymmetricPressure{});
    NonConservativePressure ncp;
    ncp.w0 = k.w(real(0));
    ncp.two_d = s.constants.dim == 2;
    ncp.symmetric_at_walls = fm.ncpress_symmetric_at_walls;
    return with_cleaning(s, f, k, v, d, NoShifting{}, ale, ncp);
  }
  StandardShifting shift;
  shift.mode = fm.shifting;
  return with_cleaning(s, f, k, v, d, shift, NoAleCorrection{}, SymmetricPressure{});
}

template <class F, class K, class V>
auto with_diffusion(const SimulationSetup& s, F&& f, const K& k, const V& v) {
  const Constants& c = s.constants;
  const real d2hc0 = real(s.formulation.diffusion_delta * 2.0 * c.h * c.c0);
#ifdef SHOAL_NO_DENSITY_DIFFUSION_CODE
  if (s.formulation.diffusion != DiffusionKind::None)
    throw std::invalid_argument("this benchmark build has no density diffusion code");
  return with_shifting(s, f, k, v, NoDiffusion{});
#else
  const HydrostaticDensity hydro(c.rho0, std::abs(c.gravity.z), c.b, c.gamma);
  switch (s.formulation.diffusion) {
    case DiffusionKind::None: return with_shifting(s, f, k, v, NoDiffusion{});
    case DiffusionKind::Molteni: return with_shifting(s, f, k, v, MolteniColagrossi2009{d2hc0});
    case DiffusionKind::Fourtakas: return with_shifting(s, f, k, v, Fourtakas2019{d2hc0, hydro});
    case DiffusionKind::FourtakasFull: return with_shifting(s, f, k, v, Fourtakas2019Full{d2hc0, hydro});
  }
  throw std::logic_error("unknown density diffusion");
#endif
}

template <class F, class K>
auto with_viscosity(const SimulationSetup& s, F&& f, const K& k) {
  const Formulation& fm = s.formulation;
  if (fm.visco == ViscoKind::Artificial) {
    ArtificialViscosity v;
    v.alpha_c0_h = real(fm.visco_value * s.constants.c0 * s.constants.h);
    v.bound_factor = real(fm.visco_bound_factor);
    return with_diffusion(s, f, k, v);
  }
  LaminarViscosity v;
  v.nu = real(fm.visco_value);
  v.bound_factor = real(fm.visco_bound_factor);
  return with_diffusion(s, f, k, v);
}

}  // namespace term_selection_detail

template <class F>
auto with_force_terms(const SimulationSetup& s, F&& f) {
  const Constants& c = s.constants;
  if (s.formulation.kernel == KernelKind::Wendland)
    return term_selection_detail::with_viscosity(s, f, WendlandC2(c.h, c.dim));
  return term_selection_detail::with_viscosity(s, f, CubicSpline(c.h, c.dim));
}

// The names of the compiled terms, from their types (each term type carries its `name`).
template <class Terms>
TermNames term_names(const SimulationSetup& s, const Terms& t) {
  (void)t;
  using T = std::decay_t<decltype(t)>;
  TermNames n;
  n.kernel = name_of(s.formulation.kernel);
  n.viscosity = decltype(T::viscosity)::name;
  n.diffusion = decltype(T::diffusion)::name;
  n.shifting = s.formulation.advanced_shifting() ? "AdvancedShifting (Ricci2025)" : decltype(T::shifting)::name;
  if (T::ShiftingType::active) n.shifting += s.formulation.shift_lind ? " (Lind2012)" : " (Skillen2013)";
  n.ale = T::AleType::active ? T::AleType::name : "none";
  n.pressure = T::PressureType::active ? T::PressureType::name : "symmetric";
  n.cleaning = T::CleaningType::active ? T::CleaningType::name : "none";
  return n;
}

}  // namespace shoal
