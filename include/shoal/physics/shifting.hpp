// Standard particle shifting (a displacement down the particle-concentration gradient that keeps the
// distribution regular). XML keys: Shifting, ShiftCoef, ShiftTFS, ShiftForm.
//   grad C_a = sum_b V_b grad_a W_ab,      (div r)_a = -sum_b V_b x_ab . grad_a W_ab
//   Skillen et al. (2013, CMAME 265:163), ShiftForm=skillen (default, as DualSPHysics):
//        dx_a = A h |u_a| dt grad C_a
//   Lind et al. (2012, J. Comput. Phys. 231:1499), ShiftForm=lind:   dx_a = A h^2 grad C_a
//   A = ShiftCoef < 0 (default -2) moves particles from crowded to sparse regions.
//   With ShiftTFS > 0 the shift is scaled by 0 if div r < TFS, else (div r - TFS)/(dim - TFS): particles at
//   a free surface (truncated support, small div r) are not pushed out of the fluid.
//   Each component is clipped to +-0.1 dp.
// Modes (Shifting=1..3, DualSPHysics' numbering): 1 ignore walls (a particle with any wall neighbour is
// not shifted; walls add nothing to grad C), 2 ignore fixed walls (only a fixed-wall neighbour cancels;
// moving walls count like fluid), 3 full (walls count like fluid). Shifting=4 (advanced) is its own issue.
#pragma once
#include "shoal/core/vec.hpp"
#include "shoal/physics/term.hpp"

namespace shoal {

// One pair's part of (div r)_a = -sum_b V_b x_ab . grad_a W_ab (also the free-surface criterion of
// advanced shifting, free_surface.hpp).
SHOAL_HD inline real position_divergence_pair(real volume_b, real r_dot_gradw) { return -volume_b * r_dot_gradw; }

struct ShiftAccum {
  Vec3f grad_c;
  real div_r = 0;
  bool cancel = false;
};

// The force loop's part of standard shifting: its sums, stored per particle (in.shift) for the step's update.
struct StandardShifting : TermBase {
  using Family = family::Shifting;
  static constexpr const char* name = "StandardShifting";
  using Sums = ShiftAccum;
  int mode = 3;  // 1 ignore walls, 2 ignore fixed walls, 3 full

  template <class Setup>
  static bool chosen(const Setup& s) { return s.formulation.shifting >= 1 && s.formulation.shifting <= 3; }
  template <class Setup, class Kernel>
  static StandardShifting build(const Setup& s, const Kernel&) {
    StandardShifting t;
    t.mode = s.formulation.shifting;
    return t;
  }
  template <class C, class Own>
  SHOAL_PAIR void pair(const C&, const PairSide&, const Own&, const Pair& p, Sums& s, Vec3f&) const {
    add(s, p.volume_b, p.grad_w, dot(p.r, p.grad_w), p.wall_b, p.fixed_b);
  }
  template <class C, class Own>
  SHOAL_HD void finish(const C& c, const PairSide& a, const Own&, const Sums& s, const CoreSums&, PairResult&) const {
    c.in.shift[a.index] = s;
  }

  // r_dot_gradw = x_ab . grad_a W_ab; wall_b / fixed_b describe the neighbour.
  SHOAL_PAIR void add(ShiftAccum& acc, real volume_b, const Vec3f& grad_w, real r_dot_gradw, bool wall_b,
                       bool fixed_b) const {
    acc.div_r += position_divergence_pair(volume_b, r_dot_gradw);
    if (wall_b) {
      if (mode == 1 || (mode == 2 && fixed_b)) { acc.cancel = true; return; }
    }
    acc.grad_c += grad_w * volume_b;
  }
};

struct ShiftLaw {
  real coef = -2;         // A
  bool lind = false;      // D = A h^2 instead of A h |u| dt
  real h = 0, tfs = 0, dim = 2, max_step = 0;  // max_step = 0.1 dp

  SHOAL_HD Vec3f displacement(const ShiftAccum& acc, real speed, real dt) const {
    if (acc.cancel) return Vec3f();
    real d = lind ? coef * h * h : coef * h * speed * dt;
    if (tfs > 0) d *= acc.div_r < tfs ? real(0) : (acc.div_r - tfs) / (dim - tfs);
    Vec3f s = acc.grad_c * d;
    const auto clip = [this](real x) { return x > max_step ? max_step : (x < -max_step ? -max_step : x); };
    return Vec3f(clip(s.x), clip(s.y), clip(s.z));
  }
};

}  // namespace shoal
