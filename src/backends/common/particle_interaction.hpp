// The force interaction of one particle, written once for both backends: the CPU loop (OpenMP over particles)
// and the CUDA kernel (one thread per particle) call interact_particle() for every particle a. It sums the
// continuity equation and the time step's viscous limit itself, and folds over the compiled list of terms
// (shoal/physics/term.hpp) for everything else: each term loads what it needs of a, sees every pair (a, b)
// within the support, and finishes a. A term that is off is not in the list, so it costs nothing.
#pragma once
#include <cstdint>
#include <string>
#include <type_traits>

#include "backends/common/particle_view.hpp"
#include "model/particles.hpp"
#include "neighbours/grid_geometry.hpp"
#include "shoal/physics/continuity.hpp"
#include "shoal/physics/kernels.hpp"
#include "shoal/physics/term.hpp"

namespace shoal {

// The terms, in the order the fold visits them (the order of their sums: it fixes the rounding).
template <class... Ts>
struct TermList {};
template <class T, class... Rest>
struct TermList<T, Rest...> {
  T head;
  TermList<Rest...> rest;
};

// What every term keeps of one particle a: its Own and its Sums.
template <class... Ts>
struct TermSlots {};
template <class T, class... Rest>
struct TermSlots<T, Rest...> {
  typename T::Own own;
  typename T::Sums sums;
  TermSlots<Rest...> rest;
};

// f(term, own, sums) for every term, in the list's order.
template <class F>
SHOAL_PAIR void fold(const TermList<>&, TermSlots<>&, F&) {}
template <class F, class T, class... Rest>
SHOAL_PAIR void fold(const TermList<T, Rest...>& t, TermSlots<T, Rest...>& s, F& f) {
  f(t.head, s.own, s.sums);
  fold(t.rest, s.rest, f);
}

template <class T, class... Rest>
TermList<T, Rest...> make_term_list(const T& t, const Rest&... rest) {
  TermList<T, Rest...> l;
  l.head = t;
  if constexpr (sizeof...(Rest) > 0) l.rest = make_term_list(rest...);
  return l;
}

// The term of a family in the list.
template <class Family, class T, class... Rest>
SHOAL_HD auto& term_of(TermList<T, Rest...>& l) {
  if constexpr (std::is_same_v<typename T::Family, Family>) return l.head;
  else return term_of<Family>(l.rest);
}

// One compiled formulation: a kernel, the terms (at most one per family) and the constants every pair needs.
template <class Kernel, class... Ts>
struct ForceTerms {
  using KernelType = Kernel;
  using Slots = TermSlots<Ts...>;
  template <class Family>
  static constexpr bool has = (std::is_same_v<typename Ts::Family, Family> || ...);
  // Whether every term fits with the others (term.hpp: e.g. the ALE terms need no standard shifting).
  static constexpr bool valid = (Ts::template fits<ForceTerms>() && ...);
  static constexpr bool has_after = (Ts::has_after || ...);
  // The names of the fields the terms need (FieldNeed::Term), space-separated.
  static std::string fields() { return ((std::string(Ts::fields) + " ") + ... + std::string()); }
  Kernel kernel;
  TermList<Ts...> terms;
  real support2 = 0, eta2 = 0, mass_fluid = 0, mass_bound = 0;
  bool two_d = true;
  template <class Family>
  auto& get() { return term_of<Family>(terms); }
};

// The formulation of kernel w with the given terms (in the fold's order), support 2h and eta^2 = 0.01 h^2.
template <class Kernel, class... Ts>
ForceTerms<Kernel, Ts...> make_force_terms(const Kernel& w, double h, double mass_fluid, double mass_bound, int dim,
                                           const Ts&... terms) {
  ForceTerms<Kernel, Ts...> t;
  t.kernel = w;
  if constexpr (sizeof...(Ts) > 0) t.terms = make_term_list(terms...);
  t.support2 = real(2 * h * 2 * h);
  t.eta2 = real(0.01 * h * h);
  t.mass_fluid = real(mass_fluid);
  t.mass_bound = real(mass_bound);
  t.two_d = dim == 2;
  return t;
}

// What a term's hooks see besides the pair: the kernel and the particle arrays.
template <class Kernel>
struct PairContext {
  const Kernel& kernel;
  const ParticleView& in;
};

SHOAL_HD inline real hd_max(real a, real b) { return a > b ? a : b; }

template <class Terms>
SHOAL_HD inline PairSide make_side(const Terms&, const ParticleView& in, std::uint32_t a) {
  using Kernel = typename Terms::KernelType;
  PairSide s;
  s.pos = in.pos[a]; s.vel = in.vel[a]; s.rho = in.rho[a]; s.press = in.press[a]; s.inv_rho = in.inv_rho[a];
  s.fluid = in.type[a] == kFluid;
  s.index = a;
  if constexpr (Kernel::has_tensile_correction) s.tensile = Kernel::tensile_r(s.press, s.rho);
  return s;
}

// One candidate neighbour b (the caller need not filter by distance: this does).
template <class Terms, class Context>
SHOAL_PAIR void add_neighbour(const Terms& t, const Context& c, const PairSide& a, typename Terms::Slots& slots,
                              CoreSums& core, const ParticleView& in, std::uint32_t b) {
  Pair p;
  p.r = Vec3f(a.pos - in.pos[b]);  // difference in double, then rounded: exact to float anywhere in the domain
  p.r2 = norm2(p.r);
  if (p.r2 > t.support2 || p.r2 < real(1e-18)) return;
  p.type_b = in.type[b];
  p.wall_b = p.type_b != kFluid;
  if (!a.fluid && p.wall_b) return;  // walls see only fluid
  p.fixed_b = p.type_b == kFixedBound;
  p.b = b;
  p.vel_b = in.vel[b];
  p.rho_b = in.rho[b]; p.press_b = in.press[b]; p.inv_rho_b = in.inv_rho[b];
  p.dist = std::sqrt(p.r2);
  p.grad_w = p.r * t.kernel.grad_factor(p.dist);
  p.vel_ab = a.vel - p.vel_b;
  p.mass_b = p.wall_b ? t.mass_bound : t.mass_fluid;
  p.volume_b = p.mass_b * p.inv_rho_b;
  p.inv_r2_eta2 = real(1) / (p.r2 + t.eta2);
  core.div_sum += continuity::pair(p.volume_b, p.vel_ab, p.grad_w);
  core.visc_dt = hd_max(core.visc_dt, dot(p.vel_ab, p.r) * p.inv_r2_eta2);
  if (!a.fluid) return;
  auto pair = [&](const auto& term, const auto& own, auto& sums) { term.pair(c, a, own, p, sums, core.ace); };
  fold(t.terms, slots, pair);
}

// f(term) for every term, in the list's order.
template <class F>
SHOAL_PAIR void fold_terms(const TermList<>&, F&) {}
template <class F, class T, class... Rest>
SHOAL_PAIR void fold_terms(const TermList<T, Rest...>& t, F& f) {
  f(t.head);
  fold_terms(t.rest, f);
}

// The terms' pass after the interaction, for particle i (Terms::has_after).
template <class Terms>
SHOAL_HD inline void after_interaction(const Terms& t, const ParticleView& in, std::uint32_t i) {
  const PairContext<typename Terms::KernelType> c{t.kernel, in};
  auto after = [&](const auto& term) {
    if constexpr (std::decay_t<decltype(term)>::has_after) term.after(c, i);
  };
  fold_terms(t.terms, after);
}

// The whole interaction of particle a, the loop body of both backends: its neighbour rows from the cell
// list (begin[c]..begin[c+1] the particles of cell c), each seen from a's image across a periodic side, summed
// and finished; the acceleration and d rho/dt are stored in in.ace[a], in.drho[a], the terms' own outputs by
// the terms.
template <class Terms>
SHOAL_HD inline PairResult interact_particle(const Terms& t, const GridGeometry& geo, int span,
                                             const std::uint32_t* begin, const ParticleView& in, std::uint32_t a) {
  const PairContext<typename Terms::KernelType> c{t.kernel, in};
  const PairSide side = make_side(t, in, a);
  typename Terms::Slots slots;
  auto load = [&](const auto& term, auto& own, auto&) { term.load(c, side, own); };
  fold(t.terms, slots, load);
  CoreSums core;
  for_each_neighbour_row(geo, span, begin, side.pos, [&](std::uint32_t first, std::uint32_t last, const Vec3d& shift) {
    PairSide here = side;  // a's image across a periodic side (shift is zero elsewhere)
    here.pos += shift;
    for (std::uint32_t b = first; b < last; ++b) add_neighbour(t, c, here, slots, core, in, b);
  });
  PairResult out;
  out.ace = core.ace;
  out.drho = side.rho * core.div_sum;
  auto finish = [&](const auto& term, const auto& own, const auto& sums) {
    term.finish(c, side, own, sums, core, out);
  };
  fold(t.terms, slots, finish);
  if (t.two_d) out.ace.y = 0;
  if (!side.fluid) out.ace = Vec3f();
  out.visc_dt = core.visc_dt;
  if (side.fluid) {
    out.ace_norm = norm(out.ace);
    out.vel_norm = norm(side.vel);
  }
  in.ace[a] = out.ace;
  in.drho[a] = out.drho;
  return out;
}

}  // namespace shoal
