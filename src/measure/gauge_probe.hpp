// The gauges' sums, written once for the host loop and the CUDA kernel (measure/gauges.hpp says what each
// gauge measures and with which references). A gauge is a probe with one or more sample points; each sample
// keeps kProbeSums accumulators over the fluid particles the probe selects:
//   elevation  sample k at z_k = zmin + k dz on the vertical line:  [0] sum_b V_b W(|x_k - x_b|)
//   velocity   one sample at the point:  [0] sum V_b W, [1..3] sum V_b W u_b
//   pressure   one sample at the point:  [0] sum V_b W, [1] sum V_b W P(rho_b); of="walls": over the wall
//              particles instead of the fluid (V_b = m_wall / rho_b: mDBC's walls carry the fluid's pressure)
//   maxz       one sample:               [0] the highest z of the selected particles (NaN: none)
//   line       sample k at point + k step on any line (DualSPHysics' swl):  [0] sum_b V_b W(|x_k - x_b|)
// The row written to the CSV is made from the accumulators on the host (probe_row in gauges.cpp), so the
// device copies back only kProbeSums numbers per sample.
#pragma once
#include <cmath>

#include "model/particles.hpp"
#include "shoal/core/periodic_box.hpp"
#include "shoal/core/vec.hpp"
#include "shoal/physics/eos.hpp"
#include "shoal/physics/kernels.hpp"

namespace shoal {

constexpr int kProbeSums = 4;

enum ProbeKind : int {
  kProbeElevation = 0, kProbeVelocity = 1, kProbePressure = 2, kProbeMaxZ = 3, kProbeLine = 4, kProbeWallPressure = 5
};

struct GaugeProbe {
  Vec3d point;        // the point, or x (and y) of the vertical line, or the start of a line
  Vec3d step;         // line: from one sample to the next
  double zmin = 0, dz = 0;
  double reach2 = 0;  // squared distance (horizontal for the line gauges) of the particles a probe selects
  double zlo = 0, zhi = 0;  // line gauges: z window of the particles they select
  int kind = kProbeElevation;
  int samples = 1;    // elevation: points on the line; others 1
};
// No padding, so that two probes compare bytewise (the CUDA backend uploads them only when they change).
static_assert(sizeof(GaugeProbe) == 2 * sizeof(Vec3d) + 5 * sizeof(double) + 2 * sizeof(int), "GaugeProbe has padding");

// What the sums need of the run: the Wendland kernel (gauges use it whatever the run's kernel), the equation
// of state, the periodic box (distances take the nearest image), the fluid mass and the squared support.
struct ProbeContext {
  WendlandC2 w;
  TaitEos eos;
  PeriodicBox periodic;
  double mass = 0, mass_wall = 0, support2 = 0;
  bool three_d = false;
};

SHOAL_HD inline bool probe_is_line(const GaugeProbe& g) { return g.kind == kProbeElevation || g.kind == kProbeMaxZ; }

// Whether the probe reads particles of this type: the wall pressure the walls, every other probe the fluid.
SHOAL_HD inline bool probe_reads(const GaugeProbe& g, std::uint8_t type) {
  return g.kind == kProbeWallPressure ? type != kFluid : type == kFluid;
}

// Whether the probe uses fluid particle at pos (the caller passes fluid particles only).
SHOAL_HD inline bool probe_selects(const GaugeProbe& g, const ProbeContext& c, const Vec3d& pos) {
  const Vec3d d = c.periodic.nearest(pos - g.point);
  if (g.kind == kProbeLine) {  // within reach of the segment from the first sample to the last
    const double len2 = norm2(g.step), last = double(g.samples - 1);
    double t = len2 > 0 ? dot(d, g.step) / len2 : 0.0;
    t = t < 0 ? 0.0 : (t > last ? last : t);
    return norm2(d - g.step * t) <= g.reach2 * (1 + 1e-9);  // (the slack keeps a particle at the edge of a sample)
  }
  if (!probe_is_line(g)) return norm2(d) <= g.reach2;
  const double h2 = d.x * d.x + (c.three_d ? d.y * d.y : 0.0);
  return h2 <= g.reach2 && pos.z >= g.zlo && pos.z <= g.zhi;
}

SHOAL_HD inline void probe_start(const GaugeProbe& g, double* sums) {
  for (int i = 0; i < kProbeSums; ++i) sums[i] = 0;
  if (g.kind == kProbeMaxZ) sums[0] = NAN;
}

// Adds a selected particle to sample k's accumulators.
SHOAL_HD inline void probe_add(const GaugeProbe& g, int k, const ProbeContext& c, const Vec3d& pos, const Vec3f& vel,
                               real rho, double* sums) {
  if (g.kind == kProbeMaxZ) {
    if (!(pos.z <= sums[0])) sums[0] = pos.z;
    return;
  }
  const Vec3d x = g.kind == kProbeElevation ? Vec3d(g.point.x, g.point.y, g.zmin + k * g.dz)
                 : g.kind == kProbeLine    ? g.point + g.step * double(k)
                                           : g.point;
  const double r2 = norm2(c.periodic.nearest(pos - x));
  if (r2 > c.support2) return;
  const double wv = (g.kind == kProbeWallPressure ? c.mass_wall : c.mass) / rho * c.w.w(real(sqrt(r2)));
  sums[0] += wv;
  if (g.kind == kProbeVelocity) {
    sums[1] += wv * vel.x;
    sums[2] += wv * vel.y;
    sums[3] += wv * vel.z;
  } else if (g.kind == kProbePressure || g.kind == kProbeWallPressure) {
    sums[1] += wv * c.eos.pressure(rho);
  }
}

}  // namespace shoal
