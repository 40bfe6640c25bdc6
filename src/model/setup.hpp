// The run's constants, formulation and run settings: plain data, made from a case by make_setup
// (solver/setup.hpp) and read by every layer below the solver.
#pragma once
#include <string>
#include <vector>

#include "shoal/core/periodic_box.hpp"
#include "shoal/core/vec.hpp"
#include "shoal/physics/damping.hpp"

namespace shoal {

enum class KernelKind : int { Cubic = 1, Wendland = 2 };
enum class StepAlgorithm : int { Verlet = 1, Symplectic = 2 };
enum class ViscoKind : int { Artificial = 1, LaminarSps = 2, Laminar = 3 };
enum class DiffusionKind : int { None = 0, Molteni = 1, Fourtakas = 2, FourtakasFull = 3 };
enum class BackendKind : int { Cpu = 0, Cuda = 1 };

struct Constants {
  int dim = 2;
  double dp = 0, h = 0, rho0 = 1000, gamma = 7, c0 = 0, b = 0, hswl = 0;
  double background_pressure = 0;  // added to the Tait pressure (BackgroundPressure)
  double mass_fluid = 0, mass_bound = 0;
  Vec3d gravity;
  bool hydrostatic_init = true;
  PeriodicBox periodic;  // the domain's periodic axes (none by default)
  double eta2() const { return 0.01 * h * h; }
  double support() const { return 2.0 * h; }
};

struct Formulation {
  KernelKind kernel = KernelKind::Wendland;
  ViscoKind visco = ViscoKind::Artificial;
  double visco_value = 0, visco_bound_factor = 1;
  DiffusionKind diffusion = DiffusionKind::None;
  double diffusion_delta = 0.1;
  int shifting = 0;  // 0 none, 1 ignore walls, 2 ignore fixed walls, 3 full, 4 advanced
  double shift_adv_coef = -0.01;
  bool shift_adv_ale = false;      // ALE corrective terms (advanced shifting only)
  bool shift_adv_ale_paired = false;  // their paired form (ShiftAdvALE=2, shoal/physics/ale.hpp)
  bool ncpress_symmetric_at_walls = false;  // ShiftAdvNCPressWalls (non_conservative_pressure.hpp)
  bool shift_adv_ncpress = false;  // non-conservative pressure (advanced shifting + ALE only)
  bool advanced_shifting() const { return shifting == 4; }
  double shift_coef = -2, shift_tfs = 0;
  double div_clean_kp = 0;     // divergence cleaning kappa (0 = off)
  double div_clean_sigma = 0;  // floor of its damping speed as a fraction of c0 (0 = local rate alone)
  bool divergence_cleaning() const { return div_clean_kp > 0; }
  bool shift_lind = false;
  StepAlgorithm step = StepAlgorithm::Symplectic;
  int verlet_steps = 40;
  double cfl = 0.2, dt_ini = 0, dt_min = 0, dt_fixed = 0;
  double rho_out_min = 700, rho_out_max = 1300;
  bool mdbc = false;  // Boundary=mdbc (shoal/physics/mdbc.hpp)
  int slip_mode = 1;  // its SlipMode: 1 vel0, 2 no-slip, 3 free-slip (shoal::SlipMode)
};

struct RunSettings {
  double time_max = 0, time_out = 0;
  BackendKind backend = BackendKind::Cpu;
  int threads = 0;
  int gpu = 0;  // CUDA device index
  // A decomposed run: this rank's place among the ranks on its machine. Rank k there takes GPU (gpu + k) modulo
  // the GPUs present (one rank per GPU when there are as many ranks as GPUs; several share one when not).
  int local_rank = 0;
  bool save_free_surface = false;
};

struct SimulationSetup {
  Constants constants;
  Formulation formulation;
  RunSettings run;
  std::vector<DampingZone> damping;
  std::vector<std::string> warnings;  // what the run log and `shoal check` say about the chosen parameters
};

const char* name_of(KernelKind k);
const char* name_of(ViscoKind k);
const char* name_of(DiffusionKind k);
const char* name_of(StepAlgorithm k);

}  // namespace shoal
