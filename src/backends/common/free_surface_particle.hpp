// The free-surface pre-interaction pass for one particle, written once for both backends (the CPU loops
// in backends/cpu/, the CUDA kernels in backends/cuda/): three gathers over the neighbour cells, each a
// SHOAL_HD function of particle a.
//   1. surface_classify: sums (div r, grad C, L) over all neighbours -> type, normal, grad C;
//   2. surface_scan: the scan-region test for surface candidates (returns the type after it);
//   3. surface_smooth: normal smoothing over surface neighbours, the near-surface layer (type 1, d_min),
//      and the curvature flag (a surface neighbour's normal more than 30 degrees away).
// Wall particles get type interior and no normal. Formulas: shoal/physics/free_surface.hpp.
#pragma once
#include <cmath>

#include "backends/common/particle_view.hpp"
#include "neighbours/grid_geometry.hpp"
#include "shoal/physics/free_surface.hpp"
#include "model/particles.hpp"

namespace shoal {

struct SurfaceParams {
  real h = 0, support2 = 0, mass_fluid = 0, mass_bound = 0;
  bool two_d = true;
  SurfaceThresholds thresholds;
};

struct NeighbourCells {
  GridGeometry geo;
  int span = 1;
  const std::uint32_t* begin = nullptr;
};

SHOAL_HD inline real surface_volume(const SurfaceParams& p, const ParticleView& in, std::uint32_t b) {
  return (in.type[b] == kFluid ? p.mass_fluid : p.mass_bound) * in.inv_rho[b];
}

template <class Kernel>
SHOAL_HD inline SurfaceState surface_classify(const Kernel& w, const SurfaceParams& p, const NeighbourCells& cells,
                                              const ParticleView& in, std::uint32_t a) {
  SurfaceState s;
  if (in.type[a] != kFluid) { s.type = kInterior; return s; }
  SurfaceSums sums;
  bool wall = false;
  for_each_neighbour_row(cells.geo, cells.span, cells.begin, in.pos[a],
                         [&](std::uint32_t first, std::uint32_t last, const Vec3d& shift) {
    const Vec3d pa = in.pos[a] + shift;
    for (std::uint32_t b = first; b < last; ++b) {
      const Vec3f r(pa - in.pos[b]);
      const real r2 = norm2(r);
      if (r2 > p.support2 || r2 < real(1e-18)) continue;
      wall = wall || in.type[b] != kFluid;
      add_surface_pair(sums, surface_volume(p, in, b), r, r * w.grad_factor(std::sqrt(r2)));
    }
  });
  s.type = classify_surface(sums.div_r, p.thresholds);
  s.touches_wall = wall;
  s.grad_c = sums.grad_c;
  if (p.two_d) s.grad_c.y = 0;
  if (s.type != kInterior) s.normal = surface_normal(sums, p.two_d);
  return s;
}

// The type of a after the scan-region test (state: the results of surface_classify for every particle).
SHOAL_HD inline std::uint8_t surface_scan(const SurfaceParams& p, const NeighbourCells& cells,
                                          const ParticleView& in, const SurfaceState* state, std::uint32_t a) {
  if (state[a].type != kSurface) return state[a].type;
  const Vec3f nrm = state[a].normal;
  bool occupied = false;
  for_each_neighbour_row(cells.geo, cells.span, cells.begin, in.pos[a],
                         [&](std::uint32_t first, std::uint32_t last, const Vec3d& shift) {
    const Vec3d pa = in.pos[a] + shift;
    for (std::uint32_t b = first; b < last && !occupied; ++b) {
      const Vec3f d(in.pos[b] - pa);
      const real r2 = norm2(d);
      if (r2 > p.support2 || r2 < real(1e-18)) continue;
      occupied = in_scan_region(d, nrm, p.h, p.two_d);
    }
  });
  return occupied ? std::uint8_t(kInterior) : std::uint8_t(kSurface);
}

// Final state of a from the classified states and the types after the scan.
template <class Kernel>
SHOAL_HD inline SurfaceState surface_smooth(const Kernel& w, const SurfaceParams& p, const NeighbourCells& cells,
                                            const ParticleView& in, const SurfaceState* state,
                                            const std::uint8_t* type, std::uint32_t a) {
  SurfaceState s = state[a];
  if (in.type[a] != kFluid) return s;
  s.type = type[a];
  if (s.type == kInterior) s.normal = Vec3f();
  const Vec3f own = state[a].normal;
  Vec3f sum = s.type == kSurface ? own * (w.w(real(0)) * surface_volume(p, in, a)) : Vec3f();
  real d_min = std::sqrt(p.support2);
  bool near = false, sharp = false;
  for_each_neighbour_row(cells.geo, cells.span, cells.begin, in.pos[a],
                         [&](std::uint32_t first, std::uint32_t last, const Vec3d& shift) {
    const Vec3d pa = in.pos[a] + shift;
    for (std::uint32_t b = first; b < last; ++b) {
      if (in.type[b] != kFluid || type[b] != kSurface) continue;
      const Vec3f r(pa - in.pos[b]);
      const real r2 = norm2(r);
      // A neighbour at (float-rounded) exactly 2h has W ~ 0: not part of the surface's support.
      if (r2 > real(0.999) * p.support2 || r2 < real(1e-18)) continue;
      const real dist = std::sqrt(r2);
      sum += state[b].normal * (w.w(dist) * surface_volume(p, in, b));
      d_min = dist < d_min ? dist : d_min;
      near = true;
      if (s.type == kSurface && dot(own, state[b].normal) < real(0.8678)) sharp = true;  // > 0.52 rad apart
    }
  });
  s.d_min = d_min;
  s.sharp = sharp;
  if (s.type == kSurface) {
    s.normal = unit_or_zero(sum);
  } else if (s.type == kInterior && near) {
    s.type = kNearSurface;
    s.normal = unit_or_zero(sum);
  }
  return s;
}

}  // namespace shoal
