// The particle backend, written once for the CPU and the GPU: the arrays of the field list
// (backends/common/particle_fields.hpp) in the storage of an execution policy Exec, and every stage of the
// step as a loop over particles that calls the shared per-particle functions. Exec (backends/cpu/cpu_exec.hpp,
// backends/cuda/cuda_exec.cuh) owns memory and launches only:
//   Array<T>                       host or device storage (resize, upload, download, copy_from, ...)
//   parallel_for(n, f)             f(i) for i < n (OpenMP loop or a CUDA kernel launch of the lambda)
//   scan(n, bad, flag)             the first i with bad(i) and the count of flag(i) among the others
//   configure_cells / sort / cells the cell-linked list
//   forces(terms, in, out)         the force loop of one compiled term combination, with its maxima
//   surface_pass(...)              advanced shifting's free-surface pass
//   gauge_sums(...)                the gauges' accumulators
//   describe, synchronize, check_capacity, cell_bytes
// The loops capture copies of pointers and parameters only (a CUDA lambda cannot reach the host object).
#pragma once
#include <chrono>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "backends/common/mdbc_particle.hpp"
#include "backends/common/particle_fields.hpp"
#include "backends/common/stage_setup.hpp"
#include "backends/common/term_selection.hpp"
#include "shoal/physics/eos.hpp"
#include "backends/backend.hpp"

#ifndef SHOAL_CELL_DIVISOR
#define SHOAL_CELL_DIVISOR 2
#endif

namespace shoal {

template <class Exec>
struct ForceKernel {
  using Fn = StepMaxima (*)(Exec&, const void* terms, const ParticleView&);
  std::shared_ptr<void> terms;
  Fn fn = nullptr;
  TermNames names;
  bool shifting = false, cleaning = false;  // the terms have these fields (FieldNeed)
  std::string fields;                       // the fields of need Term the terms name
};

// The force loop, then the terms' pass after it (if any has one).
template <class Exec, class Terms>
StepMaxima run_forces(Exec& exec, const void* terms, const ParticleView& in) {
  const Terms& t = *static_cast<const Terms*>(terms);
  const StepMaxima m = exec.forces(t, in);
  if constexpr (Terms::has_after) {
    const Terms copy = t;
    const ParticleView v = in;
    exec.parallel_for(in.n, [=] SHOAL_HD(std::uint32_t i) { after_interaction(copy, v, i); });
  }
  return m;
}

// The one compiled force loop of the setup's formulation (backends/common/term_selection.hpp).
template <class Exec>
ForceKernel<Exec> select_forces(const SimulationSetup& s) {
  return with_force_terms<ForceKernel<Exec>>(s, [&](const auto& terms) {
    using Terms = std::decay_t<decltype(terms)>;
    return ForceKernel<Exec>{std::make_shared<Terms>(terms), &run_forces<Exec, Terms>, term_names(s, terms),
                             Terms::template has<family::Shifting>, Terms::template has<family::Cleaning>,
                             Terms::fields()};
  });
}

template <class Exec>
class ParticleBackend final : public Backend {
 public:
  template <class T>
  using Array = typename Exec::template Array<T>;
  static constexpr int kCellDivisor = SHOAL_CELL_DIVISOR;

  ParticleBackend(const SimulationSetup& s, const Vec3d& grid_min, const Vec3d& grid_max, const Vec3d& domain_min,
                  const Vec3d& domain_max)
      : setup_(s), exec_(s),
        eos_(s.constants.rho0, s.constants.gamma, s.constants.c0, s.constants.background_pressure),
        forces_(select_forces<Exec>(s)) {
    const Constants& c = s.constants;
    exec_.configure_cells(grid_min, grid_max, c.support(), c.dim, kCellDivisor, c.periodic);
    needs_.verlet = s.formulation.step == StepAlgorithm::Verlet;
    needs_.shifting = forces_.shifting;
    needs_.cleaning = forces_.cleaning;
    needs_.term_fields = forces_.fields;
    needs_.advanced = s.formulation.advanced_shifting();
    needs_.mdbc = s.formulation.mdbc;
    needs_.mdbc_slip = s.formulation.mdbc && s.formulation.slip_mode != int(SlipMode::Vel0);
    mdbc_params_ = make_mdbc_params(s);
    slip_params_ = make_slip_pair_params(s);
    shift_law_ = make_shift_law(s);
    if (needs_.advanced) {
      adv_law_ = make_advanced_shift_law(s);
      surface_params_ = make_surface_params(s);
    }
    limits_ = make_limits(s, domain_min, domain_max);
    if (!s.damping.empty()) zones_.upload(s.damping);
  }

  std::string name() const override { return exec_.describe() + ": " + terms().joined(); }
  TermNames terms() const override {
    TermNames t = forces_.names;
    t.boundary = needs_.mdbc ? std::string("mDBC (English2022, ") + slip_name(mdbc_params_.slip) + ")" : "DBC";
    return t;
  }
  std::size_t size() const override { return n_; }

  void expect_bodies(int count) override { body_hint_ = count; }

  void upload(const Particles& p) override {
    n_ = std::uint32_t(p.size());
    has_halo_ = false;
    body_count_ = body_hint_;
    for (auto b : p.body) body_count_ = b > body_count_ ? b : body_count_;
    needs_.bodies = body_count_ > 0;
    // Fields this run does not need hold nothing; the step's saved state and pass are made by the step.
    f_.for_each([&](auto& a, const FieldInfo& info) {
      if (!needs_(info) || info.role == FieldRole::StepStart || info.role == FieldRole::StepPass) a.release();
    });
    f_.pos.upload(p.pos); f_.vel.upload(p.vel); f_.rho.upload(p.rho); f_.type.upload(p.type); f_.id.upload(p.id);
    if (needs_.bodies) {
      f_.body.upload(p.body);
      f_.origin.upload(p.pos);
      body_pose_.upload(std::vector<RigidPose>(std::size_t(body_count_)));  // at rest until the first move
    }
    if (needs_.cleaning) {  // psi starts at 0, or where a checkpoint left it
      if (p.psi.size() == n_) f_.psi.upload(p.psi);
      else zeroed(f_.psi);
    }
    f_.for_each_copy([&](auto& copy, const auto& original, const FieldInfo& info) {
      if (info.role == FieldRole::Previous && needs_(info)) copy.copy_from(original);
    });
    f_.for_each([&](auto& a, const FieldInfo& info) {
      if (info.role == FieldRole::Scratch && needs_(info)) zeroed(a);
      if (info.role == FieldRole::Lagged && needs_(info) && !upload_lagged(a, info.name, p)) zeroed(a);
    });
    predicted_ = false;
    exec_.synchronize();
  }

  void download(Particles& p) const override {
    f_.pos.download(p.pos); f_.vel.download(p.vel); f_.rho.download(p.rho); f_.type.download(p.type);
    f_.id.download(p.id);
    if (needs_.bodies) f_.body.download(p.body);
    else p.body.assign(n_, 0);
    if (needs_.cleaning) f_.psi.download(p.psi);
    else p.psi.clear();
    p.lagged.clear();
    f_.for_each([&](const auto& a, const FieldInfo& info) {
      if (info.role != FieldRole::Lagged || !needs_(info) || a.size() != n_) return;
      using T = typename std::decay_t<decltype(a)>::value_type;
      std::vector<T> host;
      a.download(host);
      Particles::Lagged l{info.name, std::vector<std::uint8_t>(host.size() * sizeof(T))};
      if (!host.empty()) std::memcpy(l.bytes.data(), host.data(), l.bytes.size());
      p.lagged.push_back(std::move(l));
    });
    p.surface_type.clear();
    p.surface_normal.clear();
    if (needs_.advanced && setup_.run.save_free_surface) {
      p.surface_type.assign(n_, kIsolated);
      p.surface_normal.assign(n_, Vec3f());
      if (f_.surface.size() == n_) {  // before the first step nothing is classified yet
        std::vector<SurfaceState> s;
        f_.surface.download(s);
        for (std::uint32_t i = 0; i < n_; ++i) { p.surface_type[i] = s[i].type; p.surface_normal[i] = s[i].normal; }
      }
    }
  }

  std::size_t memory_bytes() const override {
    std::size_t bytes = order_.bytes() + body_pose_.bytes() + zones_.bytes() + exec_.cell_bytes();
    f_.for_each([&](const auto& a, const FieldInfo&) { bytes += a.bytes(); });
    std::apply([&](const auto&... a) { ((bytes += a.bytes()), ...); }, scratch_);
    return bytes;
  }

  void check_capacity(std::size_t particles) const override {
    FieldNeeds worst = needs_;
    worst.bodies = true;
    // The fields, the sort's order and the reorder scratch of the widest field.
    const std::size_t per = field_bytes_per_particle(worst) + sizeof(std::uint32_t) + sizeof(SurfaceState);
    exec_.check_capacity(per * particles, particles);
  }

  void begin_step(double dt) override { step_dt_ = dt; }

  StepMaxima interact() override {
    sort_by_cell();
    if (has_halo_) mark_halo();
    if (needs_.mdbc && !predicted_) mdbc_pass();  // at the start of the step (Verlet) or its predictor
    const StepMaxima m = forces_only(needs_.advanced && !predicted_);
    if (needs_.mdbc_slip) slip_pass();
    return m;
  }

  // mDBC: every boundary particle's density from the fluid at its ghost node (writes boundary densities, reads
  // fluid ones: no particle is both).
  void mdbc_pass() {
    with_kernel([&](const auto& w) { mdbc_pass_with(w); });
  }
  // f(kernel) with the run's kernel (the passes outside the force loop, whose kernel the setup decides).
  template <class F>
  void with_kernel(F&& f) const {
    const Constants& c = setup_.constants;
    if (setup_.formulation.kernel == KernelKind::Wendland) f(WendlandC2(c.h, c.dim));
    else f(CubicSpline(c.h, c.dim));
  }
  template <class Kernel>
  void mdbc_pass_with(const Kernel& w) {
    if (!needs_.mdbc_slip) return mdbc_pass_slip<false>(w);
    f_.slip_vel.resize(n_);
    mdbc_pass_slip<true>(w);
  }
  // kSlip: no-slip or free-slip, the wall particles' velocities too (vel0 leaves them to the motion).
  template <bool kSlip, class Kernel>
  void mdbc_pass_slip(const Kernel& w) {
    const ParticleView in = view_of(f_, n_, 0);
    const NeighbourCells cells = exec_.cells();
    const MdbcParams p = mdbc_params_;
    const Vec3f* ghost = f_.ghost.data();
    const std::uint8_t* body = needs_.bodies ? f_.body.data() : nullptr;
    const RigidPose* pose = needs_.bodies ? body_pose_.data() : nullptr;
    real* rho = f_.rho.data();
    Vec3f* vel = kSlip ? f_.slip_vel.data() : nullptr;
    exec_.parallel_for(n_, [=] SHOAL_HD(std::uint32_t i) {
      if (in.type[i] == kFluid) return;
      const bool moving = body && body[i];
      const Vec3f g = moving ? turned_offset(pose[body[i] - 1], ghost[i]) : ghost[i];
      const Vec3d v_m(in.vel[i]);  // the motion's (move_bodies sets it; an MPI halo copy carries it), 0 if fixed
      Vec3f v;
      rho[i] = mdbc_wall<kSlip>(w, p, cells, in, g, i, v_m, v);
      if (kSlip) vel[i] = v;  // (a plain if: a CUDA lambda cannot first capture inside if constexpr)
    });
  }

  // mDBC no-slip/free-slip: the viscous acceleration of the fluid next to the walls, with the walls' slip
  // velocity in place of their motion's (which the force loop used, in continuity too). After every
  // interaction, so that a run without slip walls has no such loop.
  void slip_pass() {
    with_kernel([&](const auto& w) { slip_pass_kernel(w); });
  }
  template <class Kernel>
  void slip_pass_kernel(const Kernel& w) {
    switch (setup_.formulation.visco) {
      case ViscoKind::Artificial: return slip_pass_with(w, ArtificialViscosity::build(setup_, w));
      case ViscoKind::Laminar: return slip_pass_with(w, LaminarViscosity::build(setup_, w));
      case ViscoKind::LaminarSps: return slip_pass_with(w, LaminarViscosity::build(setup_, w));  // its laminar part
    }
  }
  template <class Kernel, class Viscosity>
  void slip_pass_with(const Kernel& w, const Viscosity& visc) {
    const ParticleView in = view_of(f_, n_, 0);
    const NeighbourCells cells = exec_.cells();
    const SlipPairParams p = slip_params_;
    exec_.parallel_for(n_, [=] SHOAL_HD(std::uint32_t i) {
      if (in.type[i] != kFluid) return;
      in.ace[i] += slip_viscosity_correction(w, visc, p, cells, in, i);
    });
  }

  // ---- domain decomposition (Backend's; parallel/decomposed_backend.hpp) ----
  void positions(std::vector<Vec3d>& pos) const override { f_.pos.download(pos); }

  void pack(const std::vector<std::uint32_t>& index, bool halo, std::vector<std::uint8_t>& out) override {
    order_.upload(index);
    f_.for_each([&](auto& a, const FieldInfo& info) {
      if (!needs_(info) || !(halo ? info.halo : info.migrate)) return;
      using T = typename std::decay_t<decltype(a)>::value_type;
      const std::size_t at = out.size(), bytes = index.size() * sizeof(T);
      out.resize(at + bytes);
      if (a.size() != n_ || index.empty()) {  // not held now (a step's pass before the first step): zeros
        std::memset(out.data() + at, 0, bytes);
        return;
      }
      std::vector<T> host;
      gathered(a, host);
      std::memcpy(out.data() + at, host.data(), bytes);
    });
  }

  void remove(const std::vector<std::uint32_t>& index) override {
    if (index.empty()) return;
    std::vector<std::uint32_t> keep;
    keep.reserve(n_ - index.size());
    std::size_t k = 0;
    for (std::uint32_t i = 0; i < n_; ++i) {
      if (k < index.size() && index[k] == i) ++k;
      else keep.push_back(i);
    }
    keep_only(keep);
  }

  void append(const std::vector<std::uint8_t>& packed, std::size_t& at, std::uint32_t count, bool halo) override {
    if (halo && !has_halo_) {
      n_owned_ = n_;
      has_halo_ = true;
      needs_.halo = true;
    }
    f_.for_each([&](auto& a, const FieldInfo& info) {
      if (!needs_(info)) return;
      using T = typename std::decay_t<decltype(a)>::value_type;
      const bool carried = halo ? info.halo : info.migrate;
      const std::size_t bytes = std::size_t(count) * sizeof(T);
      if (carried && at + bytes > packed.size()) throw std::logic_error("a halo or migration message is too short");
      std::vector<T> host;
      if (carried) {
        host.resize(count);
        if (count) std::memcpy(host.data(), packed.data() + at, bytes);
        at += bytes;
      }
      if (a.size() == n_) a.append(carried ? host.data() : nullptr, count);  // a field not held now stays so
    });
    n_ += count;
  }

  void drop_halo() override {
    if (!has_halo_) return;
    std::vector<std::uint32_t> order, keep;
    order_.download(order);
    keep.reserve(n_owned_);
    for (std::uint32_t i = 0; i < n_; ++i)
      if (order[i] < n_owned_) keep.push_back(i);
    keep_only(keep);
    has_halo_ = false;
  }

  // halo[i] = 1 where the sorted particle i is a halo copy (the sort's order_ says where each came from).
  void mark_halo() {
    f_.halo.resize(n_);
    const std::uint32_t owned = n_owned_;
    const std::uint32_t* order = order_.data();
    std::uint8_t* halo = f_.halo.data();
    exec_.parallel_for(n_, [=] SHOAL_HD(std::uint32_t i) { halo[i] = order[i] >= owned ? 1 : 0; });
  }

  // host = a[order_[k]] for the k of order_ (through the reorder scratch).
  template <class A>
  void gathered(const A& a, std::vector<typename A::value_type>& host) {
    Array<typename A::value_type>& tmp = gathered_scratch(a);
    tmp.download(host);
  }

  // Keeps particles `keep` (ascending indices), in that order, in every field held for all particles now.
  void keep_only(const std::vector<std::uint32_t>& keep) {
    order_.upload(keep);
    const std::uint32_t n = n_;
    f_.for_each([&](auto& a, const FieldInfo&) {
      if (a.size() == n && n > 0) gather(a);
    });
    n_ = std::uint32_t(keep.size());
  }

  // The equation of state and the force loop on the sorted state; surface_pass: advanced shifting's pass first.
  StepMaxima forces_only(bool surface_pass = false) {
    const std::uint32_t n = n_;
    const TaitEos eos = eos_;
    const real* rho = f_.rho.data();
    real* press = f_.press.data();
    real* inv_rho = f_.inv_rho.data();
    exec_.parallel_for(n, [=] SHOAL_HD(std::uint32_t i) {
      press[i] = eos.pressure(rho[i]);
      inv_rho[i] = real(1) / rho[i];
    });
    const real inv_dt = step_dt_ > 0 ? real(1 / step_dt_) : real(0);
    if (needs_.advanced && (surface_pass || f_.adv_shift.size() != n))  // (the latter: a benchmark's)
      advanced_shift_pass(view_of(f_, n, inv_dt));
    return forces_.fn(exec_, forces_.terms.get(), view_of(f_, n, inv_dt));
  }

  // Advanced shifting: the free-surface pass on the state at t^n (sorted, with its 1/rho) and the displacement
  // the corrector will add.
  void advanced_shift_pass(const ParticleView& in) {
    const std::uint32_t n = n_;
    f_.surface.resize(n);
    f_.surface_classified.resize(n);
    f_.surface_scanned.resize(n);
    f_.adv_shift.resize(n);
    const Constants& c = setup_.constants;
    if (setup_.formulation.kernel == KernelKind::Wendland)
      exec_.surface_pass(WendlandC2(c.h, c.dim), surface_params_, in, f_.surface_classified, f_.surface_scanned,
                         f_.surface);
    else
      exec_.surface_pass(CubicSpline(c.h, c.dim), surface_params_, in, f_.surface_classified, f_.surface_scanned,
                         f_.surface);
    const AdvancedShiftLaw law = adv_law_;
    const std::uint8_t* type = f_.type.data();
    const SurfaceState* surface = f_.surface.data();
    Vec3f* shift = f_.adv_shift.data();
    exec_.parallel_for(n, [=] SHOAL_HD(std::uint32_t i) {
      shift[i] = type[i] == kFluid ? law.displacement(surface[i]) : Vec3f();
    });
  }

  void symplectic_predictor(double dt) override {
    f_.for_each_copy([&](auto& copy, const auto& original, const FieldInfo& info) {
      if (info.role == FieldRole::StepStart && needs_(info)) copy.copy_from(original);
    });
    const stage::Params p = make_stage_params(setup_, dt);
    const std::uint8_t* type = f_.type.data();
    Vec3d* pos = f_.pos.data();
    Vec3f* vel = f_.vel.data();
    real* rho = f_.rho.data();
    const Vec3f* ace = f_.ace.data();
    const real* drho = f_.drho.data();
    exec_.parallel_for(n_, [=] SHOAL_HD(std::uint32_t i) {
      stage::predictor(type[i], pos[i], vel[i], rho[i], ace[i], drho[i], p);
    });
    if (needs_.cleaning) {
      real* psi = f_.psi.data();
      const real* dpsi = f_.dpsi.data();
      exec_.parallel_for(n_, [=] SHOAL_HD(std::uint32_t i) { stage::psi_predictor(type[i], psi[i], dpsi[i], p.dt); });
    }
    predicted_ = true;
  }

  void symplectic_corrector(double dt) override {
    if (!predicted_) throw std::logic_error("corrector without predictor");
    const stage::Params p = make_stage_params(setup_, dt);
    const ShiftLaw law = shift_law_;
    const std::uint8_t* type = f_.type.data();
    const Vec3d* pos0 = f_.pos0.data();
    const Vec3f* vel0 = f_.vel0.data();
    const real* rho0 = f_.rho0.data();
    Vec3d* pos = f_.pos.data();
    Vec3f* vel = f_.vel.data();
    real* rho = f_.rho.data();
    const Vec3f* ace = f_.ace.data();
    const real* drho = f_.drho.data();
    const ShiftAccum* shift = forces_.shifting ? f_.shift.data() : nullptr;
    const Vec3f* advanced = needs_.advanced ? f_.adv_shift.data() : nullptr;
    exec_.parallel_for(n_, [=] SHOAL_HD(std::uint32_t i) {
      stage::corrector(type[i], pos0[i], vel0[i], rho0[i], pos[i], vel[i], rho[i], ace[i], drho[i],
                       shift ? shift + i : nullptr, law, advanced ? advanced + i : nullptr, p);
    });
    if (needs_.cleaning) {
      const real* psi0 = f_.psi0.data();
      real* psi = f_.psi.data();
      const real* dpsi = f_.dpsi.data();
      exec_.parallel_for(n_, [=] SHOAL_HD(std::uint32_t i) {
        stage::psi_corrector(type[i], psi0[i], psi[i], dpsi[i], p.dt);
      });
    }
    predicted_ = false;
  }

  void verlet_step(double dt, bool euler) override {
    const stage::Params p = make_stage_params(setup_, dt);
    const ShiftLaw law = shift_law_;
    const std::uint8_t* type = f_.type.data();
    Vec3d* pos = f_.pos.data();
    Vec3f* vel = f_.vel.data();
    real* rho = f_.rho.data();
    Vec3d* pos_prev = f_.pos_prev.data();
    Vec3f* vel_prev = f_.vel_prev.data();
    real* rho_prev = f_.rho_prev.data();
    const Vec3f* ace = f_.ace.data();
    const real* drho = f_.drho.data();
    const ShiftAccum* shift = forces_.shifting ? f_.shift.data() : nullptr;
    exec_.parallel_for(n_, [=] SHOAL_HD(std::uint32_t i) {
      stage::verlet(type[i], pos[i], vel[i], rho[i], pos_prev[i], vel_prev[i], rho_prev[i], ace[i], drho[i],
                    shift ? shift + i : nullptr, law, p, euler);
    });
  }

  InvalidParticle exclude_invalid(double time, long step, std::vector<ExcludedParticle>& excluded) override {
    if (n_ == 0) return {};
    const stage::Limits limits = limits_;
    const std::uint8_t* type = f_.type.data();
    const Vec3d* pos = f_.pos.data();
    const Vec3f* vel = f_.vel.data();
    const real* rho = f_.rho.data();
    // A parallel scan (the common case: nothing to do), then the rare removal on the host.
    const stage::InvalidScan found = exec_.scan(
        n_, [=] SHOAL_HD(std::uint32_t i) { return !stage::finite_state(pos[i], vel[i], rho[i]); },
        [=] SHOAL_HD(std::uint32_t i) { return type[i] == kFluid && limits.outside(pos[i], rho[i]); });
    if (found.first_bad < n_) {
      const std::uint32_t i = found.first_bad;
      return {true, f_.id.get(i), f_.pos.get(i), f_.vel.get(i), f_.rho.get(i)};
    }
    if (found.flagged == 0) return {};
    std::vector<Vec3d> hpos;
    std::vector<Vec3f> hvel;
    std::vector<real> hrho;
    std::vector<std::uint8_t> htype;
    std::vector<std::uint32_t> hid, keep;
    f_.pos.download(hpos); f_.vel.download(hvel); f_.rho.download(hrho); f_.type.download(htype);
    f_.id.download(hid);
    keep.reserve(n_);
    for (std::uint32_t i = 0; i < n_; ++i) {
      if (htype[i] == kFluid && limits_.outside(hpos[i], hrho[i]))
        excluded.push_back({hid[i], hpos[i], hvel[i], hrho[i],
                            limits_.density_out(hrho[i]) ? ExclusionReason::Density : ExclusionReason::Position, time,
                            step});
      else
        keep.push_back(i);
    }
    order_.upload(keep);
    n_ = std::uint32_t(keep.size());
    // The others keep their order; the step is over, so its saved state and pass are not carried.
    reorder({FieldRole::State, FieldRole::Previous});
    f_.for_each([&](auto& a, const FieldInfo& info) {
      if (info.role == FieldRole::Scratch && needs_(info)) a.shrink(n_);
    });
    return {};
  }

  void move_bodies(const std::vector<RigidPose>& pose) override {
    if (!needs_.bodies || n_ == 0) return;
    body_pose_.upload(pose);
    const std::uint8_t* body = f_.body.data();
    const Vec3d* origin = f_.origin.data();
    const RigidPose* poses = body_pose_.data();
    Vec3d* pos = f_.pos.data();
    Vec3f* vel = f_.vel.data();
    exec_.parallel_for(n_, [=] SHOAL_HD(std::uint32_t i) {
      const int b = body[i];
      if (b == 0) return;
      Vec3d u;
      place_rigid(poses[b - 1], origin[i], pos[i], u);
      vel[i] = Vec3f(u);
    });
  }

  void apply_damping(double dt) override {
    if (zones_.empty() || n_ == 0) return;
    const DampingZone* zones = zones_.data();
    const int count = int(zones_.size());
    const std::uint8_t* type = f_.type.data();
    const Vec3d* pos = f_.pos.data();
    Vec3f* vel = f_.vel.data();
    exec_.parallel_for(n_, [=] SHOAL_HD(std::uint32_t i) {
      if (type[i] != kFluid) return;
      for (int z = 0; z < count; ++z) vel[i] = zones[z].damp(pos[i], vel[i], dt);
    });
  }

  void gauge_sums(const std::vector<GaugeProbe>& probes, const ProbeContext& c, std::vector<double>& sums) override {
    exec_.gauge_sums(probes, c, f_.pos.data(), f_.vel.data(), f_.rho.data(), f_.type.data(), n_, sums);
  }

  void rewind_last_step() override {
    const FieldRole saved = needs_.verlet ? FieldRole::Previous : FieldRole::StepStart;
    f_.for_each_copy([&](const auto& copy, auto& original, const FieldInfo& info) {
      if (info.role == saved && needs_(info) && !copy.empty()) original.copy_from(copy);
    });
    exec_.synchronize();
  }

  InteractionTimes time_interaction(int repeats) override {
    using clock = std::chrono::steady_clock;
    double sort_s = 0, force_s = 0;
    for (int r = 0; r < repeats; ++r) {
      exec_.synchronize();
      const auto t0 = clock::now();
      sort_by_cell();
      exec_.synchronize();
      const auto t1 = clock::now();
      forces_only();
      exec_.synchronize();
      const auto t2 = clock::now();
      sort_s += std::chrono::duration<double>(t1 - t0).count();
      force_s += std::chrono::duration<double>(t2 - t1).count();
    }
    return {sort_s / repeats, force_s / repeats};
  }

  // a[i] = a[order_[i]] for i < order_.size(), through the scratch array of a's type. (Public, as every member
  // that launches a loop: CUDA's lambdas may not be defined in a private member.)
  template <class T>
  void gather(Array<T>& a) {
    a.swap(gathered_scratch(a));
  }

  // The scratch array of a's type, holding a[order_[i]] for i < order_.size().
  template <class T>
  Array<T>& gathered_scratch(const Array<T>& a) {
    const std::uint32_t n = std::uint32_t(order_.size());
    const std::uint32_t* order = order_.data();
    Array<T>& tmp = std::get<Array<T>>(scratch_);
    tmp.resize(n);
    const T* src = a.data();
    T* dst = tmp.data();
    exec_.parallel_for(n, [=] SHOAL_HD(std::uint32_t i) { dst[i] = src[order[i]]; });
    return tmp;
  }

  void sort_by_cell() {
    exec_.sort(f_.pos, n_, order_);
    // The state always; Verlet's previous state; while a step is open, its saved state and its pass.
    if (needs_.verlet) reorder({FieldRole::State, FieldRole::Previous});
    else if (predicted_) reorder({FieldRole::State, FieldRole::StepStart, FieldRole::StepPass});
    else reorder({FieldRole::State});
  }

 private:
  // The reorder scratch, one array per field type (FieldTypeArrays): a field is gathered into it and the two
  // are swapped.
  using Scratch = FieldTypeArrays<Exec::template Array>;

  // A lagged field from the host particles (a checkpoint's), when they carry it for every particle.
  template <class A>
  bool upload_lagged(A& a, const char* name, const Particles& p) {
    using T = typename A::value_type;
    for (const auto& l : p.lagged) {
      if (l.name != name || l.bytes.size() != std::size_t(n_) * sizeof(T)) continue;
      std::vector<T> host(n_);
      if (n_) std::memcpy(host.data(), l.bytes.data(), l.bytes.size());
      a.upload(host);
      return true;
    }
    return false;
  }

  template <class A>
  void zeroed(A& a) {
    a.resize(n_);
    a.fill_zero();
  }

  // Gathers every needed field of the given roles with order_ (order_[new] = old index; it may drop particles).
  // The lagged fields go with the state.
  void reorder(std::initializer_list<FieldRole> roles) {
    f_.for_each([&](auto& a, const FieldInfo& info) {
      bool selected = false;
      for (FieldRole r : roles)
        selected = selected || r == info.role || (r == FieldRole::State && info.role == FieldRole::Lagged);
      if (selected && needs_(info)) gather(a);
    });
  }

  SimulationSetup setup_;
  Exec exec_;
  TaitEos eos_;
  ForceKernel<Exec> forces_;
  FieldNeeds needs_;
  ParticleArrays<Exec::template Array> f_;
  Scratch scratch_;
  Array<std::uint32_t> order_;
  Array<RigidPose> body_pose_;
  Array<DampingZone> zones_;
  std::uint32_t n_ = 0;
  int body_count_ = 0, body_hint_ = 0;
  bool predicted_ = false;
  bool has_halo_ = false;       // particles [n_owned_, n_) before the sort are halo copies (append .., true)
  std::uint32_t n_owned_ = 0;
  double step_dt_ = 0;  // the Symplectic step being taken (begin_step)
  ShiftLaw shift_law_;
  AdvancedShiftLaw adv_law_;
  SurfaceParams surface_params_;
  MdbcParams mdbc_params_;
  SlipPairParams slip_params_;
  stage::Limits limits_;
};

}  // namespace shoal
