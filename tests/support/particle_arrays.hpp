// Particle arrays in cell order for tests that call the force loop directly.
#pragma once
#include <random>
#include <vector>

#include "backends/cpu/forces.hpp"
#include "shoal/physics/ale.hpp"
#include "shoal/physics/density_diffusion.hpp"
#include "shoal/physics/divergence_cleaning.hpp"
#include "shoal/physics/non_conservative_pressure.hpp"
#include "shoal/physics/pressure_gradient.hpp"
#include "shoal/physics/shifting.hpp"
#include "shoal/physics/viscosity.hpp"

namespace shoal::testing {

struct ParticleArrays {
  std::vector<Vec3d> pos;
  std::vector<Vec3f> vel, ace;
  std::vector<real> rho, press, drho, inv_rho, psi, dpsi;
  std::vector<std::uint8_t> type;
  std::vector<ShiftAccum> shift;
  std::vector<Vec3f> adv_shift;      // advanced shifting's displacement (ALE terms)
  std::vector<SurfaceState> surface;  // free-surface state (non-conservative pressure)
  real inv_dt = 1;
  CellList cells;

  // Sorts `unsorted` (with its types) by cell into pos/type and sizes every other array.
  void place(const std::vector<Vec3d>& unsorted, const std::vector<std::uint8_t>& types) {
    std::vector<std::uint32_t> order;
    cells.build(unsorted, order);
    pos.clear();
    type.clear();
    for (auto i : order) { pos.push_back(unsorted[i]); type.push_back(types[i]); }
    const std::size_t n = pos.size();
    vel.assign(n, Vec3f()); ace.assign(n, Vec3f()); rho.assign(n, 1000); press.assign(n, 0); drho.assign(n, 0);
    shift.assign(n, ShiftAccum{});
    psi.assign(n, 0); dpsi.assign(n, 0);
    adv_shift.assign(n, Vec3f());
    surface.assign(n, SurfaceState{});
  }
  // The arrays as the force loop sees them (1/rho computed here); they are its outputs too.
  ParticleView in() {
    inv_rho.resize(rho.size());
    for (std::size_t i = 0; i < rho.size(); ++i) inv_rho[i] = real(1) / rho[i];
    ParticleView v;
    v.n = std::uint32_t(pos.size());
    v.inv_dt = inv_dt;
    v.pos = pos.data(); v.vel = vel.data(); v.rho = rho.data(); v.press = press.data(); v.inv_rho = inv_rho.data();
    v.type = type.data(); v.psi = psi.data(); v.adv_shift = adv_shift.data(); v.surface = surface.data();
    v.ace = ace.data(); v.drho = drho.data(); v.shift = shift.data(); v.dpsi = dpsi.data();
    return v;
  }
};

// An n x n (x n in 3D) lattice patch of spacing dp from the origin, each particle moved by up to
// jitter*dp per axis (seeded), sorted by cell for a kernel of smoothing length h; all fluid.
inline ParticleArrays lattice_patch(int n, double dp, int dim, double jitter, unsigned seed, double h) {
  ParticleArrays p;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const int ny = dim == 3 ? n : 1;
  std::vector<Vec3d> pos;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < n; ++i)
        pos.emplace_back((i + 0.5 + jitter * u(rng)) * dp, dim == 3 ? (j + 0.5 + jitter * u(rng)) * dp : 0.0,
                         (k + 0.5 + jitter * u(rng)) * dp);
  p.cells.configure(Vec3d(-dp, dim == 3 ? -dp : 0, -dp), Vec3d((n + 1) * dp, (n + 1) * dp, (n + 1) * dp), 2 * h, dim);
  p.place(pos, std::vector<std::uint8_t>(pos.size(), kFluid));
  return p;
}

// Random 2D flow state for conservation tests: fluid velocities with x and z components in [-1, 1] m/s (walls at
// rest) and densities within 2 % of rho0, drawn in that order from one seeded stream; more(i, fluid, draw) then
// draws the test's own fields of particle i from the same stream (draw() is uniform in [-1, 1]).
template <class More>
void randomise_flow(ParticleArrays& p, double rho0, unsigned seed, More more) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto draw = [&] { return u(rng); };
  for (std::size_t i = 0; i < p.pos.size(); ++i) {
    const bool fluid = p.type[i] == kFluid;
    p.vel[i] = fluid ? Vec3f(real(draw()), 0, real(draw())) : Vec3f();
    p.rho[i] = real(rho0 * (1 + 0.02 * draw()));
    more(i, fluid, draw);
  }
}

}  // namespace shoal::testing
