// The per-particle arrays of a backend, declared once. Every operation that touches "all the fields" (upload,
// download, reordering by cell, dropping excluded particles, saving and rewinding a step, the memory estimate,
// and the MPI halo and migration to come) iterates this list: a new field is one line here, and no backend
// names it unless a stage computes it.
//
// Each field has a role in the time step and a need (which runs allocate it):
//   state      the particle's own state: sent up from the host particles and back, reordered at every sort,
//              kept (in order) when other particles are excluded;
//   previous   Verlet's state of the step before: reordered and kept like the state;
//   step_start Symplectic's state at t^n, saved by the predictor: reordered while a step is open (between the
//              predictor and the corrector), put back by a rewind;
//   step_pass  computed at t^n for the whole step (advanced shifting's free-surface pass): reordered while a
//              step is open;
//   lagged     carried from one interaction to the next and kept by the host particles by name
//              (Particles::lagged): a term's state (the SPS stress, zero at the start of a run) or mDBC's ghost
//              offsets (made by the generator); reordered and kept like the state, kept in checkpoints;
//   scratch    written and read within one interaction or stage: sized with the particles, never reordered.
// Need Term: allocated when a compiled term names the field in its `fields` (shoal/physics/term.hpp), so a
// term's own fields are one line here and nothing else.
// `halo` marks what a neighbour's interaction reads of a particle (an MPI halo copy carries it); `migrate` what a
// particle carries when it moves to another rank between steps (its state and Verlet's previous state).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <tuple>
#include <type_traits>

#include "shoal/core/sym_tensor.hpp"
#include "shoal/core/vec.hpp"
#include "shoal/physics/free_surface.hpp"
#include "shoal/physics/shifting.hpp"

namespace shoal {

enum class FieldRole : std::uint8_t { State, Previous, StepStart, StepPass, Lagged, Scratch };

enum class FieldNeed : std::uint8_t {
  Always,
  Bodies,            // the case has moving boundaries
  Verlet,            // StepAlgorithm=verlet
  Symplectic,        // StepAlgorithm=symplectic
  Shifting,          // standard shifting (its sums come out of the force loop)
  Cleaning,          // divergence cleaning (DivCleanKp > 0)
  CleaningSymplectic,
  Advanced,          // advanced shifting (its free-surface pass)
  Term,              // a compiled term names it (its `fields`)
  Halo,              // a decomposed run (parallel/decomposed_backend.hpp): the rank holds halo copies
  Mdbc,              // Boundary=mdbc (shoal/physics/mdbc.hpp)
  MdbcSlip,          // and its SlipMode is noslip or freeslip
};

struct FieldInfo {
  const char* name;
  FieldRole role;
  FieldNeed need;
  bool halo;
  bool migrate;
};

// What a run has, for FieldNeed.
struct FieldNeeds {
  bool bodies = false, verlet = false, shifting = false, cleaning = false, advanced = false, halo = false;
  bool mdbc = false, mdbc_slip = false;
  std::string term_fields;  // the fields the compiled terms name, space-separated
  bool operator()(const FieldInfo& f) const {
    if (f.need == FieldNeed::Term) return named(f.name);
    return (*this)(f.need);
  }
  bool named(const char* field) const {
    const std::string padded = " " + term_fields + " ", word = " " + std::string(field) + " ";
    return padded.find(word) != std::string::npos;
  }
  bool operator()(FieldNeed n) const {
    switch (n) {
      case FieldNeed::Always: return true;
      case FieldNeed::Bodies: return bodies;
      case FieldNeed::Verlet: return verlet;
      case FieldNeed::Symplectic: return !verlet;
      case FieldNeed::Shifting: return shifting;
      case FieldNeed::Cleaning: return cleaning;
      case FieldNeed::CleaningSymplectic: return cleaning && !verlet;
      case FieldNeed::Advanced: return advanced;
      case FieldNeed::Term: return false;  // by name: operator()(FieldInfo)
      case FieldNeed::Halo: return halo;
      case FieldNeed::Mdbc: return mdbc;
      case FieldNeed::MdbcSlip: return mdbc_slip;
    }
    return false;
  }
};

// type, name, role, need, halo, migrate
#define SHOAL_PARTICLE_FIELDS(X)                                                                 \
  X(Vec3d, pos, State, Always, true, true)                                                       \
  X(Vec3f, vel, State, Always, true, true)                                                       \
  X(real, rho, State, Always, true, true)                                                        \
  X(std::uint8_t, type, State, Always, true, true)                                               \
  X(std::uint32_t, id, State, Always, true, true)                                                \
  X(std::uint8_t, body, State, Bodies, false, true)  /* 1 + index of the particle's motion */    \
  X(Vec3d, origin, State, Bodies, false, true)       /* where a moving boundary particle began */ \
  X(real, psi, State, Cleaning, true, true)          /* divergence cleaning's psi */             \
  X(Vec3d, pos_prev, Previous, Verlet, false, true)                                              \
  X(Vec3f, vel_prev, Previous, Verlet, false, true)                                              \
  X(real, rho_prev, Previous, Verlet, false, true)                                               \
  X(Vec3d, pos0, StepStart, Symplectic, false, false)                                            \
  X(Vec3f, vel0, StepStart, Symplectic, false, false)                                            \
  X(real, rho0, StepStart, Symplectic, false, false)                                             \
  X(real, psi0, StepStart, CleaningSymplectic, false, false)                                     \
  X(SurfaceState, surface, StepPass, Advanced, false, false)  /* free-surface type and normal */ \
  X(Vec3f, adv_shift, StepPass, Advanced, true, false)        /* the step's shifting displacement */ \
  X(Vec3f, ace, Scratch, Always, false, false)                                                   \
  X(real, drho, Scratch, Always, false, false)                                                   \
  X(real, press, Scratch, Always, false, false)                                                  \
  X(real, inv_rho, Scratch, Always, false, false)                                                \
  X(ShiftAccum, shift, Scratch, Shifting, false, false)                                          \
  X(real, dpsi, Scratch, Cleaning, false, false)                                                 \
  X(SurfaceState, surface_classified, Scratch, Advanced, false, false)                           \
  X(std::uint8_t, surface_scanned, Scratch, Advanced, false, false)                              \
  X(SymTensor3f, sps_tau, Lagged, Term, true, true)      /* SPS stress tau / rho^2 (sps.hpp) */  \
  X(SymTensor3f, sps_strain, Scratch, Term, false, false) /* SPS strain rate of this interaction */ \
  X(std::uint8_t, halo, Scratch, Halo, false, false)     /* 1: a halo copy of another rank's particle */ \
  X(Vec3f, ghost, Lagged, Mdbc, true, true)  /* mDBC: x_ghost - x of a boundary particle at t = 0 (mdbc.hpp) */ \
  X(Vec3f, slip_vel, StepPass, MdbcSlip, false, false)  /* mDBC no-slip/free-slip: the wall velocity the viscous term sees */

// Every type a field has (the reorder scratch keeps one array of each); a field of a new type adds it here.
template <template <class> class Array>
using FieldTypeArrays = std::tuple<Array<Vec3d>, Array<Vec3f>, Array<real>, Array<std::uint8_t>, Array<std::uint32_t>,
                                   Array<SurfaceState>, Array<ShiftAccum>, Array<SymTensor3f>>;

// The step-start and previous-step copies of the state: (copy, original).
#define SHOAL_PARTICLE_FIELD_COPIES(X) \
  X(pos0, pos) X(vel0, vel) X(rho0, rho) X(psi0, psi) X(pos_prev, pos) X(vel_prev, vel) X(rho_prev, rho)

// The arrays, in the storage of a backend: Array<T> is std::vector-like on the host and device memory on a GPU
// (backends/common/host_array.hpp, backends/cuda/device_array.hpp).
template <template <class> class Array>
struct ParticleArrays {
#define SHOAL_DECLARE_FIELD(T, name, role, need, halo, migrate) Array<T> name;
  SHOAL_PARTICLE_FIELDS(SHOAL_DECLARE_FIELD)
#undef SHOAL_DECLARE_FIELD

  // f(array, info) for every field, in the order of the list.
  template <class F>
  void for_each(F&& f) {
#define SHOAL_VISIT_FIELD(T, name, role, need, halo, migrate) \
  f(name, FieldInfo{#name, FieldRole::role, FieldNeed::need, halo, migrate});
    SHOAL_PARTICLE_FIELDS(SHOAL_VISIT_FIELD)
#undef SHOAL_VISIT_FIELD
  }
  template <class F>
  void for_each(F&& f) const {
    const_cast<ParticleArrays*>(this)->for_each([&](const auto& a, const FieldInfo& i) { f(a, i); });
  }
  // f(copy, original, info of the copy) for the step-start and previous-step copies (the predictor calls it
  // every step: each copy's info is looked up once).
  template <class F>
  void for_each_copy(F&& f) {
#define SHOAL_VISIT_COPY(copy, original)             \
  {                                                  \
    static const FieldInfo copy##_info = info_of(#copy); \
    f(copy, original, copy##_info);                  \
  }
    SHOAL_PARTICLE_FIELD_COPIES(SHOAL_VISIT_COPY)
#undef SHOAL_VISIT_COPY
  }

  static FieldInfo info_of(const char* field) {
    FieldInfo found{"", FieldRole::Scratch, FieldNeed::Always, false, false};
    const auto same = [](const char* a, const char* b) {
      while (*a && *a == *b) ++a, ++b;
      return *a == *b;
    };
#define SHOAL_FIND_FIELD(T, name, role, need, halo, migrate) \
  if (same(field, #name)) found = FieldInfo{#name, FieldRole::role, FieldNeed::need, halo, migrate};
    SHOAL_PARTICLE_FIELDS(SHOAL_FIND_FIELD)
#undef SHOAL_FIND_FIELD
    return found;
  }
};

// Bytes per particle of the fields a run allocates (the memory estimate and the GPU's capacity check).
inline std::size_t field_bytes_per_particle(const FieldNeeds& needs) {
  std::size_t bytes = 0;
#define SHOAL_FIELD_BYTES(T, name, role, need, halo, migrate) \
  if (needs(FieldInfo{#name, FieldRole::role, FieldNeed::need, halo, migrate})) bytes += sizeof(T);
  SHOAL_PARTICLE_FIELDS(SHOAL_FIELD_BYTES)
#undef SHOAL_FIELD_BYTES
  return bytes;
}

}  // namespace shoal
