// From the run-time formulation (the XML keys of each term) to one compiled combination of term types.
// The registry below lists every family of the force interaction, in the order the interaction folds over
// them, with all its choices: one line per choice. Off means the family may be absent (chosen when none of the
// others is). with_force_terms<R>(setup, f) picks the kernel and each family's chosen term (T::chosen), builds
// them (T::build) and calls f(terms) with the ForceTerms of that combination; each backend instantiates its
// loop for every valid combination (so a term that is off is not in the loop at all) and f returns one type R.
#pragma once
#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "backends/backend.hpp"
#include "backends/common/particle_interaction.hpp"
#include "model/setup.hpp"
#include "shoal/physics/ale.hpp"
#include "shoal/physics/density_diffusion.hpp"
#include "shoal/physics/divergence_cleaning.hpp"
#include "shoal/physics/non_conservative_pressure.hpp"
#include "shoal/physics/pressure_gradient.hpp"
#include "shoal/physics/shifting.hpp"
#include "shoal/physics/sps.hpp"
#include "shoal/physics/viscosity.hpp"

namespace shoal {

template <class... Ts>
struct Choices {};
struct Off {};  // the family is absent
template <class... Families>
struct FamilyList {};

// The registry. The order of the families is the order of the sums (it fixes the rounding of the results).
using TermRegistry = FamilyList<
    Choices<SymmetricPressure, NonConservativePressure>,
    Choices<ArtificialViscosity, LaminarViscosity, LaminarSpsViscosity>,
    Choices<Off, StandardShifting>,
    Choices<Off, DivergenceCleaning>,
    Choices<Off, AleCorrection>,
    Choices<Off, MolteniColagrossi2009, Fourtakas2019, Fourtakas2019Full>>;

namespace term_selection_detail {

template <class... Ts>
struct Built {};

template <class R, class F, class Kernel, class Family, class... Rest, class... Ts>
R select(const SimulationSetup& s, F& f, const Kernel& k, FamilyList<Family, Rest...>, const Ts&... terms);

template <class R, class F, class Kernel, class... Ts>
R select(const SimulationSetup& s, F& f, const Kernel& k, FamilyList<>, const Ts&... terms) {
  using Terms = ForceTerms<Kernel, Ts...>;
  if constexpr (Terms::valid) {
    Terms t;
    const Constants& c = s.constants;
    t.kernel = k;
    if constexpr (sizeof...(Ts) > 0) t.terms = make_term_list(terms...);
    t.support2 = real(c.support() * c.support());
    t.eta2 = real(c.eta2());
    t.mass_fluid = real(c.mass_fluid);
    t.mass_bound = real(c.mass_bound);
    t.two_d = c.dim == 2;
    return f(t);
  } else {
    throw std::logic_error("the formulation combines terms that cannot run together (the case check should have said)");
  }
}

template <class R, class F, class Kernel, class... Rest, class... Ts>
R choose(const SimulationSetup&, F&, const Kernel&, Choices<>, FamilyList<Rest...>, const Ts&...) {
  throw std::logic_error("no term of a family is chosen by the formulation");
}

template <class R, class F, class Kernel, class C, class... Cs, class... Rest, class... Ts>
R choose(const SimulationSetup& s, F& f, const Kernel& k, Choices<C, Cs...>, FamilyList<Rest...> rest,
         const Ts&... terms) {
  if constexpr (std::is_same_v<C, Off>) {
    if (!(false || ... || Cs::chosen(s))) return select<R>(s, f, k, rest, terms...);
  } else {
    if (C::chosen(s)) return select<R>(s, f, k, rest, terms..., C::build(s, k));
  }
  return choose<R>(s, f, k, Choices<Cs...>{}, rest, terms...);
}

template <class R, class F, class Kernel, class Family, class... Rest, class... Ts>
R select(const SimulationSetup& s, F& f, const Kernel& k, FamilyList<Family, Rest...>, const Ts&... terms) {
  return choose<R>(s, f, k, Family{}, FamilyList<Rest...>{}, terms...);
}

// How many combinations are compiled per kernel (the valid ones).
template <class... Ts>
constexpr std::size_t count(Built<Ts...>, FamilyList<>) {
  return ForceTerms<WendlandC2, Ts...>::valid ? 1 : 0;
}
template <class... Ts, class... Cs, class... Rest>
constexpr std::size_t count(Built<Ts...>, FamilyList<Choices<Cs...>, Rest...>) {
  const auto one = [](auto choice) {
    using C = decltype(choice);
    if constexpr (std::is_same_v<C, Off>) return count(Built<Ts...>{}, FamilyList<Rest...>{});
    else return count(Built<Ts..., C>{}, FamilyList<Rest...>{});
  };
  return (std::size_t(0) + ... + one(Cs{}));
}

}  // namespace term_selection_detail

// Force loops compiled per backend: the valid combinations of the registry's terms, for each of the 2 kernels.
constexpr std::size_t kCompiledFormulations =
    2 * term_selection_detail::count(term_selection_detail::Built<>{}, TermRegistry{});

template <class R, class F>
R with_force_terms(const SimulationSetup& s, F&& f) {
  const Constants& c = s.constants;
  if (s.formulation.kernel == KernelKind::Wendland)
    return term_selection_detail::select<R>(s, f, WendlandC2(c.h, c.dim), TermRegistry{});
  return term_selection_detail::select<R>(s, f, CubicSpline(c.h, c.dim), TermRegistry{});
}

// f(term) for every term of the list, on the host.
template <class F>
void each_term(const TermList<>&, F&) {}
template <class F, class T, class... Rest>
void each_term(const TermList<T, Rest...>& l, F& f) {
  f(l.head);
  each_term(l.rest, f);
}

// The names of the compiled terms, from their types (each term type carries its `name`).
template <class Terms>
TermNames term_names(const SimulationSetup& s, const Terms& t) {
  TermNames n;
  n.kernel = name_of(s.formulation.kernel);
  n.viscosity = n.diffusion = n.shifting = n.ale = n.cleaning = "none";
  n.pressure = "symmetric";
  auto name = [&](const auto& term) {
    using T = std::decay_t<decltype(term)>;
    using F = typename T::Family;
    if constexpr (std::is_same_v<F, family::Pressure>) n.pressure = T::name;
    if constexpr (std::is_same_v<F, family::Viscosity>) n.viscosity = T::name;
    if constexpr (std::is_same_v<F, family::Diffusion>) n.diffusion = T::name;
    if constexpr (std::is_same_v<F, family::Shifting>) n.shifting = T::name;
    if constexpr (std::is_same_v<F, family::Ale>) n.ale = T::name;
    if constexpr (std::is_same_v<F, family::Cleaning>) n.cleaning = T::name;
  };
  each_term(t.terms, name);
  if (s.formulation.advanced_shifting()) n.shifting = "AdvancedShifting (Ricci2025)";  // its own pass, not a term
  if (Terms::template has<family::Shifting>) n.shifting += s.formulation.shift_lind ? " (Lind2012)" : " (Skillen2013)";
  return n;
}

}  // namespace shoal
