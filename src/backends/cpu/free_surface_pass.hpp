// The free-surface pre-interaction pass on the CPU (advanced shifting): three gather loops over the cell
// list, each calling the per-particle functions of shoal/physics/free_surface.hpp.
//   1. sums (div r, grad C, L) over all neighbours -> type and normal of every fluid particle;
//   2. the scan-region test for surface candidates;
//   3. normal smoothing over surface neighbours and the near-surface layer (type 1, d_min).
// Wall particles get type interior and no normal.
#pragma once
#include <cmath>
#include <vector>

#include "backends/common/particle_view.hpp"
#include "neighbours/cell_list.hpp"
#include "shoal/physics/free_surface.hpp"
#include "solver/particles.hpp"

namespace shoal {

struct SurfaceParams {
  real h = 0, support2 = 0, mass_fluid = 0, mass_bound = 0;
  bool two_d = true;
  SurfaceThresholds thresholds;
};

template <class Kernel>
void detect_free_surface(const Kernel& w, const SurfaceParams& p, const CellList& cells, const InteractionInput& in,
                         std::vector<SurfaceState>& state) {
  const long n = long(in.n);
  state.assign(in.n, SurfaceState{});
  const auto volume = [&](std::uint32_t b) { return (in.type[b] == kFluid ? p.mass_fluid : p.mass_bound) * in.inv_rho[b]; };

  // 1. classification and normals
#pragma omp parallel for schedule(dynamic, 256)
  for (long a = 0; a < n; ++a) {
    SurfaceState& s = state[a];
    if (in.type[a] != kFluid) { s.type = kInterior; continue; }
    SurfaceSums sums;
    bool wall = false;
    cells.for_each_neighbour_range(in.pos[a], [&](std::uint32_t first, std::uint32_t last) {
      for (std::uint32_t b = first; b < last; ++b) {
        const Vec3f r(in.pos[a] - in.pos[b]);
        const real r2 = norm2(r);
        if (r2 > p.support2 || r2 < real(1e-18)) continue;
        wall = wall || in.type[b] != kFluid;
        add_surface_pair(sums, volume(b), r, r * w.grad_factor(std::sqrt(r2)));
      }
    });
    s.type = classify_surface(sums.div_r, p.thresholds);
    s.touches_wall = wall;
    if (s.type != kInterior) s.normal = surface_normal(sums, p.two_d);
  }

  // 2. scan region: a surface candidate with a neighbour in its region is interior
  std::vector<std::uint8_t> type(in.n);
#pragma omp parallel for schedule(dynamic, 256)
  for (long a = 0; a < n; ++a) {
    type[a] = state[a].type;
    if (state[a].type != kSurface) continue;
    const Vec3f nrm = state[a].normal;
    bool occupied = false;
    cells.for_each_neighbour_range(in.pos[a], [&](std::uint32_t first, std::uint32_t last) {
      for (std::uint32_t b = first; b < last && !occupied; ++b) {
        const Vec3f d(in.pos[b] - in.pos[a]);
        const real r2 = norm2(d);
        if (r2 > p.support2 || r2 < real(1e-18)) continue;
        occupied = in_scan_region(d, nrm, p.h, p.two_d);
      }
    });
    if (occupied) type[a] = kInterior;
  }

  // 3. smoothing over surface neighbours; the near-surface layer
  std::vector<SurfaceState> out(state);
#pragma omp parallel for schedule(dynamic, 256)
  for (long a = 0; a < n; ++a) {
    if (in.type[a] != kFluid) continue;
    SurfaceState& s = out[a];
    s.type = type[a];
    if (s.type == kInterior) s.normal = Vec3f();
    Vec3f sum = s.type == kSurface ? state[a].normal * (w.w(0) * volume(std::uint32_t(a))) : Vec3f();
    real d_min = std::sqrt(p.support2);
    bool near = false;
    cells.for_each_neighbour_range(in.pos[a], [&](std::uint32_t first, std::uint32_t last) {
      for (std::uint32_t b = first; b < last; ++b) {
        if (in.type[b] != kFluid || type[b] != kSurface) continue;
        const Vec3f r(in.pos[a] - in.pos[b]);
        const real r2 = norm2(r);
        // A neighbour at (float-rounded) exactly 2h has W ~ 0: not part of the surface's support.
        if (r2 > real(0.999) * p.support2 || r2 < real(1e-18)) continue;
        const real dist = std::sqrt(r2);
        const real weight = w.w(dist) * volume(b);
        sum += state[b].normal * weight;
        d_min = dist < d_min ? dist : d_min;
        near = true;
      }
    });
    s.d_min = d_min;
    if (s.type == kSurface) {
      s.normal = unit_or_zero(sum);
    } else if (s.type == kInterior && near) {
      s.type = kNearSurface;
      s.normal = unit_or_zero(sum);
    }
  }
  state.swap(out);
}

}  // namespace shoal
