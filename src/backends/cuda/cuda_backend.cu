// CUDA backend: device arrays for the fields the active terms need, the GPU cell list, the force kernel
// of the selected term combination, and the integration stages. Host <-> device copies happen only when
// the solver downloads (output steps; gauges bring back only their sums) and for the few scalars each step needs (time-step
// maxima, the invalid-particle scan).
#include <algorithm>
#include <cub/device/device_radix_sort.cuh>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "backends/common/stage_setup.hpp"
#include "backends/common/term_selection.hpp"
#include "backends/cuda/gpu_cell_list.cuh"
#include "backends/cuda/kernels.cuh"
#include "neighbours/cell_list.hpp"
#include "solver/backend.hpp"

#ifndef SHOAL_CELL_DIVISOR
#define SHOAL_CELL_DIVISOR 2
#endif

namespace shoal {

namespace {

using cuda::blocks_for;
using cuda::check;
using cuda::DeviceArray;
using cuda::kThreads;

using LaunchFn = void (*)(const void* terms, const cuda::DeviceGrid&, const InteractionInput&,
                          const InteractionOutput&, unsigned* maxima);

template <class Terms>
void launch_forces(const void* terms, const cuda::DeviceGrid& grid, const InteractionInput& in,
                   const InteractionOutput& out, unsigned* maxima) {
  cuda::forces_kernel<Terms><<<blocks_for(in.n), kThreads>>>(*static_cast<const Terms*>(terms), grid, in, out, maxima);
}

struct DeviceForces {
  std::shared_ptr<void> terms;
  LaunchFn launch = nullptr;
  std::string description;
  bool shifting = false;
  bool cleaning = false;
  bool ale = false, ncpress = false;
};

DeviceForces select_device_forces(const SimulationSetup& s) {
  return with_force_terms(s, [&](const auto& terms) {
    using Terms = std::decay_t<decltype(terms)>;
    return DeviceForces{std::make_shared<Terms>(terms), &launch_forces<Terms>, describe(s, terms),
                        Terms::ShiftingType::active, Terms::CleaningType::active, Terms::AleType::active,
                        Terms::PressureType::active};
  });
}

template <class T>
void permute(DeviceArray<T>& a, DeviceArray<T>& scratch, const DeviceArray<std::uint32_t>& order) {
  const std::uint32_t n = std::uint32_t(order.size());
  scratch.resize(n);
  if (n) cuda::gather_kernel<T><<<blocks_for(n, 256), 256>>>(a.data(), scratch.data(), order.data(), n);
  check(cudaGetLastError(), "gather");
  a.swap(scratch);
}

class CudaBackend final : public Backend {
 public:
  CudaBackend(const SimulationSetup& s, const Vec3d& grid_min, const Vec3d& grid_max, const Vec3d& domain_min,
              const Vec3d& domain_max)
      : setup_(s), eos_(s.constants.rho0, s.constants.gamma, s.constants.c0, s.constants.background_pressure) {
    int count = 0;
    const cudaError_t e = cudaGetDeviceCount(&count);
    if (e != cudaSuccess || count == 0)
      throw std::runtime_error(std::string("no CUDA device is available (") +
                               (e != cudaSuccess ? cudaGetErrorString(e) : "none found") + ")");
    if (s.run.gpu < 0 || s.run.gpu >= count)
      throw std::runtime_error("GPU " + std::to_string(s.run.gpu) + " does not exist: this machine has " +
                               std::to_string(count) + " (numbered from 0)");
    check(cudaSetDevice(s.run.gpu), "select device");
    cudaDeviceProp prop{};
    check(cudaGetDeviceProperties(&prop, s.run.gpu), "device properties");
    device_name_ = prop.name;
    forces_ = select_device_forces(s);
    cells_.configure(make_grid(grid_min, grid_max, s.constants.support(), s.constants.dim, SHOAL_CELL_DIVISOR,
                               s.constants.periodic),
                     SHOAL_CELL_DIVISOR);
    shift_law_ = make_shift_law(s);
    advanced_ = s.formulation.advanced_shifting();
    if (advanced_) {
      adv_law_ = make_advanced_shift_law(s);
      surface_params_ = make_surface_params(s);
    }
    limits_ = make_limits(s, domain_min, domain_max);
    counters_.resize(4);
    if (!s.damping.empty()) {
      zones_.upload(s.damping);
    }
  }

  std::string name() const override {
    return "cuda (" + device_name_ + ", GPU " + std::to_string(setup_.run.gpu) + "): " + forces_.description;
  }

  void upload(const Particles& p) override {
    n_ = std::uint32_t(p.size());
    pos_.upload(p.pos); vel_.upload(p.vel); rho_.upload(p.rho); type_.upload(p.type); id_.upload(p.id);
    has_bodies_ = false;
    for (auto b : p.body) has_bodies_ = has_bodies_ || b != 0;
    if (has_bodies_) {
      body_.upload(p.body);
      origin_.upload(p.pos);
      body_count_ = 0;
      for (auto b : p.body) body_count_ = b > body_count_ ? b : body_count_;
      body_disp_.resize(body_count_);
      body_vel_.resize(body_count_);
    } else {
      body_.release(); origin_.release();
    }
    if (setup_.formulation.step == StepAlgorithm::Verlet) {
      pos_prev_.copy_from(pos_); vel_prev_.copy_from(vel_); rho_prev_.copy_from(rho_);
    }
    ace_.resize(n_); drho_.resize(n_); press_.resize(n_); inv_rho_.resize(n_);
    if (forces_.shifting) shift_.resize(n_);  // allocated only when shifting is on
    if (forces_.cleaning) {  // only with divergence cleaning: psi starts at 0, or where a checkpoint left it
      psi_.resize(n_); dpsi_.resize(n_);
      if (p.psi.size() == n_) psi_.upload(p.psi);
      else check(cudaMemset(psi_.data(), 0, n_ * sizeof(real)), "psi reset");
      check(cudaMemset(dpsi_.data(), 0, n_ * sizeof(real)), "dpsi reset");
    }
    predicted_ = false;
    check(cudaDeviceSynchronize(), "upload");
  }

  void download(Particles& p) const override {
    pos_.download(p.pos); vel_.download(p.vel); rho_.download(p.rho); type_.download(p.type); id_.download(p.id);
    if (has_bodies_) body_.download(p.body);
    else p.body.assign(n_, 0);
    if (forces_.cleaning) psi_.download(p.psi);
    else p.psi.clear();
    p.surface_type.clear();
    p.surface_normal.clear();
    if (advanced_ && setup_.run.save_free_surface) {
      p.surface_type.assign(n_, kIsolated);
      p.surface_normal.assign(n_, Vec3f());
      if (surface_.size() == n_) {  // before the first step nothing is classified yet
        std::vector<SurfaceState> s;
        surface_.download(s);
        for (std::uint32_t i = 0; i < n_; ++i) { p.surface_type[i] = s[i].type; p.surface_normal[i] = s[i].normal; }
      }
    }
  }
  std::size_t size() const override { return n_; }
  std::size_t memory_bytes() const override {
    return pos_.bytes() + vel_.bytes() + rho_.bytes() + type_.bytes() + id_.bytes() + body_.bytes() + origin_.bytes() +
           pos0_.bytes() + vel0_.bytes() + rho0_.bytes() + pos_prev_.bytes() + vel_prev_.bytes() + rho_prev_.bytes() +
           ace_.bytes() + drho_.bytes() + press_.bytes() + inv_rho_.bytes() + shift_.bytes() + order_.bytes() +
           scratch_d3_.bytes() + scratch_f3_.bytes() + scratch_f_.bytes() + scratch_u8_.bytes() + scratch_u32_.bytes() +
           cells_.bytes() + classified_.bytes() + surface_.bytes() + scratch_surface_.bytes() + surface_type_.bytes() +
           adv_shift_.bytes() + psi_.bytes() + psi0_.bytes() + dpsi_.bytes();
  }

  void begin_step(double dt) override { step_dt_ = dt; }

  StepMaxima interact() override {
    sort_by_cell();
    launch_forces_only(advanced_ && !predicted_);
    unsigned m[4];
    check(cudaMemcpy(m, counters_.data(), sizeof m, cudaMemcpyDeviceToHost), "step maxima");
    return {double(bits_to_float(m[0])), double(bits_to_float(m[1])), double(bits_to_float(m[2])),
            double(bits_to_float(m[3]))};
  }

  void symplectic_predictor(double dt) override {
    pos0_.copy_from(pos_); vel0_.copy_from(vel_); rho0_.copy_from(rho_);
    if (n_) cuda::predictor_kernel<<<blocks_for(n_), kThreads>>>(n_, type_.data(), pos_.data(), vel_.data(), rho_.data(),
                                                             ace_.data(), drho_.data(), make_stage_params(setup_, dt));
    if (forces_.cleaning && n_) {
      psi0_.copy_from(psi_);
      cuda::psi_predictor_kernel<<<blocks_for(n_), kThreads>>>(n_, type_.data(), psi_.data(), dpsi_.data(), real(dt));
    }
    check(cudaGetLastError(), "predictor");
    predicted_ = true;
  }

  void symplectic_corrector(double dt) override {
    if (!predicted_) throw std::logic_error("corrector without predictor");
    if (n_)
      cuda::corrector_kernel<<<blocks_for(n_), kThreads>>>(n_, type_.data(), pos0_.data(), vel0_.data(), rho0_.data(),
                                                           pos_.data(), vel_.data(), rho_.data(), ace_.data(), drho_.data(),
                                                           forces_.shifting ? shift_.data() : nullptr, shift_law_,
                                                           advanced_ ? adv_shift_.data() : nullptr,
                                                           make_stage_params(setup_, dt));
    if (forces_.cleaning && n_)
      cuda::psi_corrector_kernel<<<blocks_for(n_), kThreads>>>(n_, type_.data(), psi0_.data(), psi_.data(),
                                                               dpsi_.data(), real(dt));
    check(cudaGetLastError(), "corrector");
    predicted_ = false;
  }

  void verlet_step(double dt, bool euler) override {
    if (n_)
      cuda::verlet_kernel<<<blocks_for(n_), kThreads>>>(n_, type_.data(), pos_.data(), vel_.data(), rho_.data(),
                                                        pos_prev_.data(), vel_prev_.data(), rho_prev_.data(), ace_.data(),
                                                        drho_.data(), forces_.shifting ? shift_.data() : nullptr,
                                                        shift_law_, make_stage_params(setup_, dt), euler);
    check(cudaGetLastError(), "verlet");
  }

  InvalidParticle exclude_invalid(double time, long step, std::vector<ExcludedParticle>& excluded) override {
    if (n_ == 0) return {};
    const unsigned init[2] = {n_, 0};
    check(cudaMemcpy(counters_.data(), init, sizeof init, cudaMemcpyHostToDevice), "scan reset");
    cuda::scan_invalid_kernel<<<blocks_for(n_, 256), 256>>>(n_, type_.data(), pos_.data(), vel_.data(), rho_.data(),
                                                            limits_, counters_.data());
    unsigned found[2];
    check(cudaMemcpy(found, counters_.data(), sizeof found, cudaMemcpyDeviceToHost), "scan result");
    if (found[0] < n_) {
      const std::uint32_t i = found[0];
      return {true, id_.get(i), pos_.get(i), vel_.get(i), rho_.get(i)};
    }
    if (found[1] == 0) return {};
    // Rare: fetch the state, pick the particles on the host, keep the others in order on the device.
    std::vector<Vec3d> pos;
    std::vector<Vec3f> vel;
    std::vector<real> rho;
    std::vector<std::uint8_t> type;
    std::vector<std::uint32_t> id, keep;
    pos_.download(pos); vel_.download(vel); rho_.download(rho); type_.download(type); id_.download(id);
    keep.reserve(n_);
    for (std::uint32_t i = 0; i < n_; ++i) {
      if (type[i] == kFluid && limits_.outside(pos[i], rho[i])) {
        excluded.push_back({id[i], pos[i], vel[i], rho[i],
                            limits_.density_out(rho[i]) ? ExclusionReason::Density : ExclusionReason::Position, time,
                            step});
      } else {
        keep.push_back(i);
      }
    }
    order_.upload(keep);
    permute_state(true);
    n_ = std::uint32_t(keep.size());
    ace_.shrink(n_); drho_.shrink(n_); press_.shrink(n_); inv_rho_.shrink(n_); shift_.shrink(n_); dpsi_.shrink(n_);
    return {};
  }

  void move_bodies(const std::vector<Vec3d>& displacement, const std::vector<Vec3d>& velocity) override {
    if (!has_bodies_ || n_ == 0) return;
    check(cudaMemcpy(body_disp_.data(), displacement.data(), body_count_ * sizeof(Vec3d), cudaMemcpyHostToDevice),
          "body displacement");
    check(cudaMemcpy(body_vel_.data(), velocity.data(), body_count_ * sizeof(Vec3d), cudaMemcpyHostToDevice),
          "body velocity");
    cuda::move_bodies_kernel<<<blocks_for(n_), kThreads>>>(n_, body_.data(), origin_.data(), body_disp_.data(),
                                                           body_vel_.data(), pos_.data(), vel_.data());
    check(cudaGetLastError(), "move bodies");
  }

  void apply_damping(double dt) override {
    if (zones_.empty() || n_ == 0) return;
    cuda::damping_kernel<<<blocks_for(n_), kThreads>>>(n_, type_.data(), pos_.data(), vel_.data(), zones_.data(),
                                                       int(zones_.size()), dt);
    check(cudaGetLastError(), "damping");
  }

  void gauge_sums(const std::vector<GaugeProbe>& probes, const ProbeContext& c, std::vector<double>& sums) override {
    use_probes(probes);
    const int count = int(probes.size());
    std::vector<unsigned>& counts = probe_counts_host_;
    for (;;) {  // the lists grow until every probe's particles fit (twice at most after the first sample)
      probe_counts_.resize(probes.size());
      probe_lists_.resize(probes.size() * probe_capacity_);
      check(cudaMemset(probe_counts_.data(), 0, probes.size() * sizeof(unsigned)), "clear gauge counts");
      if (n_)
        cuda::probe_select_kernel<<<blocks_for(n_, 256), 256>>>(n_, type_.data(), pos_.data(), probes_.data(), count, c,
                                                                probe_counts_.data(), probe_lists_.data(),
                                                                unsigned(probe_capacity_));
      check(cudaGetLastError(), "gauge selection");
      probe_counts_.download(counts);
      unsigned most = 0;
      for (auto x : counts) most = std::max(most, x);
      if (most <= probe_capacity_) break;
      probe_capacity_ = std::size_t(most) + most / 2 + 64;
    }
    sort_probe_lists(counts);
    probe_sums_.resize(std::size_t(probe_samples_) * kProbeSums);
    if (probe_samples_)
      cuda::probe_sum_kernel<<<blocks_for(probe_samples_, 64), 64>>>(probes_.data(), count, probe_first_.data(), c,
                                                                  probe_counts_.data(), probe_sorted_.data(),
                                                                  unsigned(probe_capacity_), pos_.data(), vel_.data(),
                                                                  rho_.data(), probe_sums_.data());
    check(cudaGetLastError(), "gauge sums");
    probe_sums_.download(sums);
  }

  // The selection fills each probe's list in whatever order the threads reach their atomics; sorted by particle
  // index, the sums run in the CPU backend's order and come out the same, bit for bit, every time (restarts too).
  void sort_probe_lists(const std::vector<unsigned>& counts) {
    probe_sorted_.resize(probe_lists_.size());
    int end_bit = 1;
    while (end_bit < 32 && (std::uint64_t(1) << end_bit) <= n_) ++end_bit;
    for (std::size_t p = 0; p < counts.size(); ++p) {
      const int m = int(counts[p]);
      if (m == 0) continue;
      const std::uint32_t* in = probe_lists_.data() + p * probe_capacity_;
      std::uint32_t* out = probe_sorted_.data() + p * probe_capacity_;
      std::size_t bytes = 0;
      check(cub::DeviceRadixSort::SortKeys(nullptr, bytes, in, out, m, 0, end_bit), "gauge list sort size");
      probe_sort_temp_.resize(bytes);
      check(cub::DeviceRadixSort::SortKeys(probe_sort_temp_.data(), bytes, in, out, m, 0, end_bit), "gauge list sort");
    }
  }

  // The gauges are the run's: their probes and first samples go to the device when they change (once).
  void use_probes(const std::vector<GaugeProbe>& probes) {
    if (probes.size() == probe_host_.size() &&
        (probes.empty() || std::memcmp(probes.data(), probe_host_.data(), probes.size() * sizeof(GaugeProbe)) == 0))
      return;
    probe_host_ = probes;
    std::vector<std::uint32_t> first(probes.size() + 1, 0);
    for (std::size_t p = 0; p < probes.size(); ++p) first[p + 1] = first[p] + std::uint32_t(probes[p].samples);
    probe_samples_ = first.back();
    probes_.upload(probes);
    probe_first_.upload(first);
  }

  void rewind_last_step() override {
    if (setup_.formulation.step == StepAlgorithm::Verlet) {
      pos_.copy_from(pos_prev_); vel_.copy_from(vel_prev_); rho_.copy_from(rho_prev_);
    } else if (!pos0_.empty()) {
      pos_.copy_from(pos0_); vel_.copy_from(vel0_); rho_.copy_from(rho0_);
      if (forces_.cleaning) psi_.copy_from(psi0_);
    }
    check(cudaDeviceSynchronize(), "rewind");
  }

  InteractionTimes time_interaction(int repeats) override {
    cudaEvent_t e0, e1, e2;
    check(cudaEventCreate(&e0), "event");
    check(cudaEventCreate(&e1), "event");
    check(cudaEventCreate(&e2), "event");
    float sort_ms = 0, force_ms = 0;
    for (int r = 0; r < repeats; ++r) {
      check(cudaEventRecord(e0), "event");
      sort_by_cell();
      check(cudaEventRecord(e1), "event");
      launch_forces_only();
      check(cudaEventRecord(e2), "event");
      check(cudaEventSynchronize(e2), "event");
      float a = 0, b = 0;
      check(cudaEventElapsedTime(&a, e0, e1), "event");
      check(cudaEventElapsedTime(&b, e1, e2), "event");
      sort_ms += a;
      force_ms += b;
    }
    cudaEventDestroy(e0); cudaEventDestroy(e1); cudaEventDestroy(e2);
    return {1e-3 * sort_ms / repeats, 1e-3 * force_ms / repeats};
  }

  void check_capacity(std::size_t particles) const override {
    // Worst case per particle: state (pos, vel, rho, type, id, body, origin), the saved state of the step,
    // interaction outputs, sort keys and the reorder scratch of the widest field.
    const std::size_t per = 2 * 24 + 2 * 12 + 2 * 4 + 1 + 4 + 1 + 24 + 12 + 4 + 4 + 4 +
                            (forces_.shifting ? sizeof(ShiftAccum) : 0) + (forces_.cleaning ? 3 * 4 : 0) + 4 * 4 + 24;
    std::size_t free_b = 0, total_b = 0;
    check(cudaMemGetInfo(&free_b, &total_b), "memory info");
    const double need = double(per) * double(particles) + double(cells_.geometry().cell_count()) * 4;
    if (need > 0.9 * double(free_b)) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "the case needs about %.2f GiB of GPU memory but %s has %.2f GiB free",
                    need / 1073741824.0, device_name_.c_str(), double(free_b) / 1073741824.0);
      throw std::runtime_error(buf);
    }
  }

 private:
  // Advanced shifting: the free-surface pass on the state at t^n (sorted, with its 1/rho) and the
  // displacement the corrector adds.
  void advanced_shift_pass(const InteractionInput& in) {
    if (n_ == 0) return;
    const NeighbourCells cells{cells_.geometry(), cells_.span(), cells_.cell_begin()};
    classified_.resize(n_);
    surface_type_.resize(n_);
    surface_.resize(n_);
    adv_shift_.resize(n_);
    const unsigned grid = blocks_for(n_);
    const auto run = [&](const auto& w) {
      cuda::surface_classify_kernel<<<grid, kThreads>>>(w, surface_params_, cells, in, classified_.data());
      cuda::surface_scan_kernel<<<grid, kThreads>>>(surface_params_, cells, in, classified_.data(), surface_type_.data());
      cuda::surface_smooth_kernel<<<grid, kThreads>>>(w, surface_params_, cells, in, classified_.data(),
                                                      surface_type_.data(), surface_.data(), adv_law_, adv_shift_.data());
    };
    const Constants& c = setup_.constants;
    if (setup_.formulation.kernel == KernelKind::Wendland) run(WendlandC2(c.h, c.dim));
    else run(CubicSpline(c.h, c.dim));
    check(cudaGetLastError(), "free-surface pass");
  }

  static float bits_to_float(unsigned u) {
    float f;
    std::memcpy(&f, &u, sizeof f);
    return f;
  }

  // EOS and the force kernel on the current (sorted) state; maxima land in counters_[0..3]. surface_pass:
  // advanced shifting's pass first (at t^n).
  void launch_forces_only(bool surface_pass = false) {
    check(cudaMemsetAsync(counters_.data(), 0, 4 * sizeof(unsigned)), "maxima reset");
    if (n_ == 0) return;
    cuda::eos_kernel<<<blocks_for(n_, 256), 256>>>(n_, rho_.data(), eos_, press_.data(), inv_rho_.data());
    InteractionInput in{n_, pos_.data(), vel_.data(), rho_.data(), press_.data(), inv_rho_.data(), type_.data(),
                        forces_.cleaning ? psi_.data() : nullptr};
    if (advanced_) {
      if (surface_pass || adv_shift_.size() != n_) advanced_shift_pass(in);  // (the latter: a benchmark's)
      if (forces_.ale) {
        in.shift_disp = adv_shift_.data();
        in.inv_dt = step_dt_ > 0 ? real(1 / step_dt_) : real(0);
      }
      if (forces_.ncpress) in.surface = surface_.data();
    }
    const InteractionOutput out{ace_.data(), drho_.data(), forces_.shifting ? shift_.data() : nullptr,
                                forces_.cleaning ? dpsi_.data() : nullptr};
    const cuda::DeviceGrid grid{cells_.geometry(), cells_.span(), cells_.cell_begin()};
    forces_.launch(forces_.terms.get(), grid, in, out, counters_.data());
    check(cudaGetLastError(), "force kernel");
  }

  void sort_by_cell() {
    cells_.build(pos_.data(), n_, order_);
    permute_state(false);
  }

  // Reorders every per-particle array that carries state with order_ (which may also drop particles).
  void permute_state(bool excluding) {
    const auto kinematics = [&](DeviceArray<Vec3d>& pos, DeviceArray<Vec3f>& vel, DeviceArray<real>& rho) {
      permute(pos, scratch_d3_, order_);
      permute(vel, scratch_f3_, order_);
      permute(rho, scratch_f_, order_);
    };
    kinematics(pos_, vel_, rho_);
    permute(type_, scratch_u8_, order_);
    permute(id_, scratch_u32_, order_);
    if (forces_.cleaning) permute(psi_, scratch_f_, order_);
    if (has_bodies_) {
      permute(body_, scratch_u8_, order_);
      permute(origin_, scratch_d3_, order_);
    }
    if (setup_.formulation.step == StepAlgorithm::Verlet) {
      kinematics(pos_prev_, vel_prev_, rho_prev_);
    } else if (predicted_ && !excluding) {
      kinematics(pos0_, vel0_, rho0_);
      if (forces_.cleaning) permute(psi0_, scratch_f_, order_);
      if (advanced_) {
        permute(adv_shift_, scratch_f3_, order_);
        permute(surface_, scratch_surface_, order_);
      }
    }
  }

  SimulationSetup setup_;
  TaitEos eos_;
  std::string device_name_;
  DeviceForces forces_;
  cuda::GpuCellList cells_;
  ShiftLaw shift_law_;
  stage::Limits limits_;
  std::uint32_t n_ = 0;
  bool predicted_ = false, has_bodies_ = false;
  double step_dt_ = 0;  // the Symplectic step being taken (begin_step)
  int body_count_ = 0;
  DeviceArray<Vec3d> pos_, pos0_, pos_prev_, origin_, scratch_d3_, body_disp_, body_vel_;
  DeviceArray<Vec3f> vel_, vel0_, vel_prev_, ace_, scratch_f3_;
  DeviceArray<real> rho_, rho0_, rho_prev_, drho_, press_, inv_rho_, scratch_f_;
  DeviceArray<std::uint8_t> type_, body_, scratch_u8_;
  DeviceArray<std::uint32_t> id_, order_, scratch_u32_;
  DeviceArray<ShiftAccum> shift_;
  DeviceArray<real> psi_, psi0_, dpsi_;  // divergence cleaning only
  DeviceArray<unsigned> counters_;
  DeviceArray<DampingZone> zones_;
  // Gauges: the probes, their first samples, the per-probe particle lists and counts, the sums that come back.
  DeviceArray<GaugeProbe> probes_;
  DeviceArray<std::uint32_t> probe_first_, probe_lists_, probe_sorted_;
  DeviceArray<unsigned char> probe_sort_temp_;
  DeviceArray<unsigned> probe_counts_;
  DeviceArray<double> probe_sums_;
  std::vector<GaugeProbe> probe_host_;      // what probes_ holds
  std::vector<unsigned> probe_counts_host_;
  std::uint32_t probe_samples_ = 0;
  std::size_t probe_capacity_ = 1024;
  bool advanced_ = false;  // advanced shifting: the arrays below exist only then
  AdvancedShiftLaw adv_law_;
  SurfaceParams surface_params_;
  DeviceArray<SurfaceState> classified_, surface_, scratch_surface_;
  DeviceArray<std::uint8_t> surface_type_;
  DeviceArray<Vec3f> adv_shift_;
};

}  // namespace

std::unique_ptr<Backend> make_cuda_backend(const SimulationSetup& setup, const Vec3d& grid_min, const Vec3d& grid_max,
                                           const Vec3d& domain_min, const Vec3d& domain_max) {
  return std::make_unique<CudaBackend>(setup, grid_min, grid_max, domain_min, domain_max);
}

bool cuda_backend_compiled() { return true; }

}  // namespace shoal
