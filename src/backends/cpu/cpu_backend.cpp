// CPU (OpenMP) backend: particle arrays in cell order, the dispatcher from the formulation to one
// compiled force loop, and the integration stages.
#include <omp.h>

#ifndef SHOAL_CELL_DIVISOR
#define SHOAL_CELL_DIVISOR 2
#endif

#include <cmath>
#include <stdexcept>

#include "backends/cpu/forces.hpp"
#include "shoal/physics/eos.hpp"
#include "shoal/physics/integrators.hpp"
#include "solver/backend.hpp"

namespace shoal {

namespace {

using ForcesFn = StepMaxima (*)(const void* terms, const CellList&, const InteractionInput&, const InteractionOutput&);

template <class K, class V, class D, class S>
StepMaxima forces_entry(const void* terms, const CellList& cells, const InteractionInput& in,
                        const InteractionOutput& out) {
  return compute_forces(*static_cast<const ForceTerms<K, V, D, S>*>(terms), cells, in, out);
}

// Owns the ForceTerms object of the selected combination and the matching loop.
struct ForceKernel {
  std::shared_ptr<void> terms;
  ForcesFn fn = nullptr;
  std::string description;
  bool shifting = false;
};

template <class K, class V, class D, class S>
ForceKernel make_terms(const SimulationSetup& s, const K& kernel, const V& visco, const D& diffusion, const S& shifting) {
  auto terms = std::make_shared<ForceTerms<K, V, D, S>>();
  const Constants& c = s.constants;
  terms->kernel = kernel;
  terms->viscosity = visco;
  terms->diffusion = diffusion;
  terms->shifting = shifting;
  terms->support2 = real(c.support() * c.support());
  terms->eta2 = real(c.eta2());
  terms->mass_fluid = real(c.mass_fluid);
  terms->mass_bound = real(c.mass_bound);
  terms->two_d = c.dim == 2;
  return {terms, &forces_entry<K, V, D, S>,
          std::string(name_of(s.formulation.kernel)) + " + " + V::name + " + " + D::name + " + " + S::name,
          S::active};
}

// The last level of the dispatch: shifting on or off.
template <class K, class V, class D>
ForceKernel make_kernel(const SimulationSetup& s, const K& kernel, const V& visco, const D& diffusion) {
  if (s.formulation.shifting == 0) return make_terms(s, kernel, visco, diffusion, NoShifting{});
  StandardShifting shift;
  shift.mode = s.formulation.shifting;
  return make_terms(s, kernel, visco, diffusion, shift);
}

template <class K, class V>
ForceKernel select_diffusion(const SimulationSetup& s, const K& k, const V& v) {
  const Constants& c = s.constants;
  const real d2hc0 = real(s.formulation.diffusion_delta * 2.0 * c.h * c.c0);
#ifdef SHOAL_NO_DENSITY_DIFFUSION_CODE
  if (s.formulation.diffusion != DiffusionKind::None)
    throw std::invalid_argument("this benchmark build has no density diffusion code");
  return make_kernel(s, k, v, NoDiffusion{});
#endif
  switch (s.formulation.diffusion) {
    case DiffusionKind::None: return make_kernel(s, k, v, NoDiffusion{});
    case DiffusionKind::Molteni: return make_kernel(s, k, v, MolteniColagrossi2009{d2hc0});
    case DiffusionKind::Fourtakas:
      return make_kernel(s, k, v, Fourtakas2019{d2hc0, HydrostaticDensity(c.rho0, std::abs(c.gravity.z), c.b, c.gamma)});
    case DiffusionKind::FourtakasFull:
      return make_kernel(s, k, v,
                         Fourtakas2019Full{d2hc0, HydrostaticDensity(c.rho0, std::abs(c.gravity.z), c.b, c.gamma)});
  }
  throw std::logic_error("unknown density diffusion");
}

template <class K>
ForceKernel select_viscosity(const SimulationSetup& s, const K& k) {
  const Formulation& f = s.formulation;
  if (f.visco == ViscoKind::Artificial) {
    ArtificialViscosity v;
    v.alpha_c0_h = real(f.visco_value * s.constants.c0 * s.constants.h);
    v.bound_factor = real(f.visco_bound_factor);
    return select_diffusion(s, k, v);
  }
  LaminarViscosity v;
  v.nu = real(f.visco_value);
  v.bound_factor = real(f.visco_bound_factor);
  return select_diffusion(s, k, v);
}

ForceKernel select_forces(const SimulationSetup& s) {
  const Constants& c = s.constants;
  if (s.formulation.kernel == KernelKind::Wendland) return select_viscosity(s, WendlandC2(c.h, c.dim));
  return select_viscosity(s, CubicSpline(c.h, c.dim));
}

template <class T>
void permute(std::vector<T>& v, const std::vector<std::uint32_t>& order, std::vector<T>& scratch) {
  scratch.resize(v.size());
  const long n = long(order.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) scratch[i] = v[order[i]];
  v.swap(scratch);
}

class CpuBackend final : public Backend {
 public:
  static constexpr int kCellDivisor = SHOAL_CELL_DIVISOR;
  CpuBackend(const SimulationSetup& s, const Vec3d& grid_min, const Vec3d& grid_max, const Vec3d& domain_min,
             const Vec3d& domain_max)
      : setup_(s), eos_(s.constants.rho0, s.constants.gamma, s.constants.c0), domain_min_(domain_min),
        domain_max_(domain_max), forces_(select_forces(s)) {
    if (s.run.threads > 0) omp_set_num_threads(s.run.threads);
    cells_.configure(grid_min, grid_max, s.constants.support(), s.constants.dim, kCellDivisor);
    gravity_ = Vec3f(s.constants.gravity);
    shift_law_.coef = real(s.formulation.shift_coef);
    shift_law_.lind = s.formulation.shift_lind;
    shift_law_.h = real(s.constants.h);
    shift_law_.tfs = real(s.formulation.shift_tfs);
    shift_law_.dim = real(s.constants.dim);
    shift_law_.max_step = real(0.1 * s.constants.dp);
  }

  std::string name() const override {
    return "cpu (OpenMP, " + std::to_string(omp_get_max_threads()) + " threads): " + forces_.description;
  }

  void upload(const Particles& p) override {
    pos_ = p.pos; vel_ = p.vel; rho_ = p.rho; type_ = p.type; id_ = p.id;
    has_bodies_ = false;
    for (auto b : p.body) has_bodies_ = has_bodies_ || b != 0;
    if (has_bodies_) { body_ = p.body; origin_ = p.pos; }
    else { body_.clear(); origin_.clear(); }
    pos_prev_ = pos_; vel_prev_ = vel_; rho_prev_ = rho_;
    ace_.assign(size(), Vec3f());
    drho_.assign(size(), 0);
    press_.assign(size(), 0);
    inv_rho_.assign(size(), 0);
    if (forces_.shifting) shift_.assign(size(), ShiftAccum{});  // allocated only when shifting is on
  }
  void download(Particles& p) const override {
    p.pos = pos_; p.vel = vel_; p.rho = rho_; p.type = type_; p.id = id_;
    if (has_bodies_) p.body = body_;
    else p.body.assign(size(), 0);
  }
  std::size_t size() const override { return pos_.size(); }
  std::size_t memory_bytes() const override {
    const std::size_t per = sizeof(Vec3d) * 2 + sizeof(Vec3f) * 5 + sizeof(real) * 6 + 1 + 4 * 3;
    return per * size() + cells_.cell_begin().size() * 4 + shift_.capacity() * sizeof(ShiftAccum);
  }

  StepMaxima interact() override {
    sort_by_cell();
    const long n = long(size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      press_[i] = eos_.pressure(rho_[i]);
      inv_rho_[i] = real(1) / rho_[i];
    }
    InteractionInput in{std::uint32_t(n), pos_.data(), vel_.data(), rho_.data(), press_.data(), inv_rho_.data(), type_.data()};
    InteractionOutput out{ace_.data(), drho_.data(), forces_.shifting ? shift_.data() : nullptr};
    return forces_.fn(forces_.terms.get(), cells_, in, out);
  }

  void symplectic_predictor(double dt) override {
    pos0_ = pos_; vel0_ = vel_; rho0_ = rho_;
    const real rdt = real(dt), rho0 = real(setup_.constants.rho0);
    const long n = long(size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      if (type_[i] == kFluid) {
        const auto s = integrate::symplectic_predictor({pos_[i], vel_[i], rho_[i]}, ace_[i], drho_[i], gravity_, rdt);
        pos_[i] = s.pos; vel_[i] = s.vel; rho_[i] = s.rho;
      } else {
        rho_[i] = integrate::clamp_wall_density(rho_[i] + real(0.5) * rdt * drho_[i], rho0);
      }
    }
    predicted_ = true;
  }

  void symplectic_corrector(double dt) override {
    if (!predicted_) throw std::logic_error("corrector without predictor");
    const real rdt = real(dt), rho0 = real(setup_.constants.rho0);
    const bool shifting = forces_.shifting;
    const long n = long(size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      if (type_[i] == kFluid) {
        // Standard shifting in the corrector, with the predicted velocity and the full step (as DualSPHysics).
        const Vec3f shift = shifting ? shift_law_.displacement(shift_[i], norm(vel_[i]), rdt) : Vec3f();
        const auto s = integrate::symplectic_corrector({pos0_[i], vel0_[i], rho0_[i]}, ace_[i], drho_[i], rho_[i],
                                                       gravity_, rdt);
        pos_[i] = s.pos + Vec3d(shift); vel_[i] = s.vel; rho_[i] = s.rho;
      } else {
        rho_[i] = integrate::clamp_wall_density(integrate::symplectic_density(rho0_[i], rho_[i], drho_[i], rdt), rho0);
      }
    }
    predicted_ = false;
  }

  void verlet_step(double dt, bool euler) override {
    const real rdt = real(dt), rho0 = real(setup_.constants.rho0);
    const bool shifting = forces_.shifting;
    const long n = long(size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      const integrate::FluidState prev{pos_[i], vel_prev_[i], rho_prev_[i]};
      const integrate::FluidState cur{pos_[i], vel_[i], rho_[i]};
      pos_prev_[i] = pos_[i];
      vel_prev_[i] = vel_[i];
      rho_prev_[i] = rho_[i];
      const auto s = integrate::verlet(prev, cur, ace_[i], drho_[i], gravity_, rdt, euler);
      if (type_[i] == kFluid) {
        const Vec3f shift = shifting ? shift_law_.displacement(shift_[i], norm(cur.vel), rdt) : Vec3f();
        pos_[i] = s.pos + Vec3d(shift); vel_[i] = s.vel; rho_[i] = s.rho;
      } else {
        rho_[i] = integrate::clamp_wall_density(s.rho, rho0);
      }
    }
  }

  InvalidParticle exclude_invalid(double time, long step, std::vector<ExcludedParticle>& excluded) override {
    const double lo = setup_.formulation.rho_out_min, hi = setup_.formulation.rho_out_max;
    const bool two_d = setup_.constants.dim == 2;
    const std::size_t n = size();
    const long ln = long(n);
    long first_bad = ln, flagged = 0;
    // Parallel scan (the common case: nothing to do), then a serial pass only when something was found.
#pragma omp parallel for schedule(static) reduction(min : first_bad) reduction(+ : flagged)
    for (long i = 0; i < ln; ++i) {
      const Vec3d& p = pos_[i];
      const Vec3f& v = vel_[i];
      const bool finite = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(v.x) &&
                          std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(rho_[i]);
      if (!finite) first_bad = std::min(first_bad, i);
      else if (type_[i] == kFluid && outside(i, lo, hi, two_d)) ++flagged;
    }
    if (first_bad < ln) return {true, id_[first_bad], pos_[first_bad], vel_[first_bad], rho_[first_bad]};
    if (flagged == 0) return {};
    std::size_t removed = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (type_[i] != kFluid || !outside(long(i), lo, hi, two_d)) continue;
      const bool out_rho = rho_[i] < lo || rho_[i] > hi;
      excluded.push_back({id_[i], pos_[i], vel_[i], rho_[i], out_rho ? ExclusionReason::Density : ExclusionReason::Position,
                          time, step});
      type_[i] = kExcludedMark;
      ++removed;
    }
    if (removed) compact();
    return {};
  }

  void move_bodies(const std::vector<Vec3d>& displacement, const std::vector<Vec3d>& velocity) override {
    if (!has_bodies_) return;
    const long n = long(size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      const int b = body_[i];
      if (b == 0) continue;
      pos_[i] = origin_[i] + displacement[b - 1];
      vel_[i] = Vec3f(velocity[b - 1]);
    }
  }

  void apply_damping(double dt) override {
    if (setup_.damping.empty()) return;
    const long n = long(size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      if (type_[i] != kFluid) continue;
      for (const auto& zone : setup_.damping) vel_[i] = zone.damp(pos_[i], vel_[i], dt);
    }
  }

  void rewind_last_step() override {
    if (setup_.formulation.step == StepAlgorithm::Verlet) {
      pos_ = pos_prev_; vel_ = vel_prev_; rho_ = rho_prev_;
    } else if (!pos0_.empty()) {
      pos_ = pos0_; vel_ = vel0_; rho_ = rho0_;
    }
  }

 private:
  static constexpr std::uint8_t kExcludedMark = 255;

  bool outside(long i, double lo, double hi, bool two_d) const {
    const Vec3d& p = pos_[i];
    return rho_[i] < lo || rho_[i] > hi || p.x < domain_min_.x || p.x > domain_max_.x || p.z < domain_min_.z ||
           p.z > domain_max_.z || (!two_d && (p.y < domain_min_.y || p.y > domain_max_.y));
  }

  void sort_by_cell() {
    cells_.build(pos_, order_);
    permute(pos_, order_, scratch_d3_);
    permute(vel_, order_, scratch_f3_);
    permute(rho_, order_, scratch_f_);
    permute(type_, order_, scratch_u8_);
    permute(id_, order_, scratch_u32_);
    if (has_bodies_) {
      permute(body_, order_, scratch_u8_);
      permute(origin_, order_, scratch_d3_);
    }
    if (setup_.formulation.step == StepAlgorithm::Verlet) {
      permute(pos_prev_, order_, scratch_d3_);
      permute(vel_prev_, order_, scratch_f3_);
      permute(rho_prev_, order_, scratch_f_);
    } else if (predicted_) {
      permute(pos0_, order_, scratch_d3_);
      permute(vel0_, order_, scratch_f3_);
      permute(rho0_, order_, scratch_f_);
    }
  }

  void compact() {
    std::size_t j = 0;
    for (std::size_t i = 0; i < size(); ++i) {
      if (type_[i] == kExcludedMark) continue;
      pos_[j] = pos_[i]; vel_[j] = vel_[i]; rho_[j] = rho_[i]; type_[j] = type_[i]; id_[j] = id_[i];
      pos_prev_[j] = pos_prev_[i]; vel_prev_[j] = vel_prev_[i]; rho_prev_[j] = rho_prev_[i];
      if (has_bodies_) { body_[j] = body_[i]; origin_[j] = origin_[i]; }
      ++j;
    }
    if (has_bodies_) { body_.resize(j); origin_.resize(j); }
    pos_.resize(j); pos_prev_.resize(j); vel_.resize(j); rho_.resize(j); type_.resize(j); id_.resize(j); vel_prev_.resize(j); rho_prev_.resize(j);
    ace_.resize(j); drho_.resize(j); press_.resize(j); inv_rho_.resize(j);
    if (forces_.shifting) shift_.resize(j);
  }

  SimulationSetup setup_;
  TaitEos eos_;
  Vec3d domain_min_, domain_max_;
  Vec3f gravity_;
  ForceKernel forces_;
  CellList cells_;
  std::vector<Vec3d> pos_, pos0_, pos_prev_, origin_, scratch_d3_;
  std::vector<Vec3f> vel_, vel0_, vel_prev_, ace_, scratch_f3_;
  std::vector<real> rho_, rho0_, rho_prev_, drho_, press_, inv_rho_, scratch_f_;
  std::vector<std::uint8_t> type_, body_, scratch_u8_;
  std::vector<std::uint32_t> id_, order_, scratch_u32_;
  bool predicted_ = false;
  bool has_bodies_ = false;
  std::vector<ShiftAccum> shift_;
  ShiftLaw shift_law_;
};

}  // namespace

const char* name_of(ExclusionReason r) { return r == ExclusionReason::Density ? "density" : "position"; }

std::unique_ptr<Backend> make_cpu_backend(const SimulationSetup& setup, const Vec3d& grid_min, const Vec3d& grid_max,
                                          const Vec3d& domain_min, const Vec3d& domain_max) {
  return std::make_unique<CpuBackend>(setup, grid_min, grid_max, domain_min, domain_max);
}

}  // namespace shoal
