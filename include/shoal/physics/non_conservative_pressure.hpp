// Non-conservative pressure gradient (Michel et al. 2023, Phys. Fluids; the seed's "Non-conservative
// pressure formulation"; DualSPHysics ShiftAdvNCPress, reference §5.4). XML key: ShiftAdvNCPress=1 (needs
// advanced shifting and its ALE terms).
//
//   interior particles (free-surface type 0, Shepard sum > 0.95, L_a invertible):
//     (du_a/dt)_P = -(1/rho_a) L_a^-1 sum_b V_b (P_b - P_a) grad_a W_ab           first-order consistent
//   all others (surface, near-surface, isolated, poorly supported):
//     (du_a/dt)_P = -sum_b m_b (P_a + P_b)/(rho_a rho_b) grad_a W_ab             symmetric (pressure_gradient.hpp)
// with the Bonet & Lok (1999) correction matrix L_a = sum_b V_b grad_a W_ab (x) (x_b - x_a) (so that
// L_a^-1 sum_b V_b (f_b - f_a) grad_a W_ab is exact for a linear f; free_surface.hpp uses the same L) and the
// Shepard sum  sum_b V_b W_ab + V_a W(0)  (the particle's own volume included). Both sums run over fluid and
// wall neighbours, with the wall pressures of the DBC particles. The difference form is not antisymmetric
// in a, b, so it does not conserve momentum; near the surface the support is cut (and nothing there says
// P = 0 beyond it), which is why those particles keep the symmetric form.
// Optional wall rule (ShiftAdvNCPressWalls=symmetric; the default, difference, is the paper's and DualSPHysics'
// free-surface type alone): particles with a wall neighbour keep the symmetric form too. With dynamic boundary
// particles the wall force *is* the symmetric pressure sum (P_a + P_b) over the wall particles, which repels
// at equal pressures; the difference form has no such force, and on PistonWaves (dp 0.015, h/dp 1.5 and 1.3,
// 12 s, GPU) with the seed's ALE form fluid got behind the piston and the end wall and left the density range
// (2 and 21 particles, within 2h of a vertical wall, at 5-19 m/s). With the paired ALE form none is excluded
// either way, and the rule's seam along the walls drives a circulation that makes still water gain energy
// (docs/stability.md), hence the default.
// A singular L (|det| <= 1e-3; L = I in a full support) falls back to the symmetric form (DualSPHysics
// divides without a check). L is symmetric here because grad W is parallel to x_ab.
#pragma once
#include <cstdint>

#include "shoal/core/mat3.hpp"
#include "shoal/core/vec.hpp"
#include "shoal/physics/free_surface.hpp"
#include "shoal/physics/pressure_gradient.hpp"
#include "shoal/physics/term.hpp"

namespace shoal {

// L is symmetric (grad W = F x_ab, so L = -sum_b V_b F x_ab (x) x_ab): six sums in 3D, three in 2D.
struct NcPressureAccum {
  Vec3f symmetric;   // sum of the symmetric pressure pair terms (an acceleration)
  Vec3f difference;  // sum_b V_b (P_b - P_a) grad W
  real lxx = 0, lyy = 0, lzz = 0, lxy = 0, lxz = 0, lyz = 0;
  real shepard = 0;  // sum_b V_b W_ab, without a's own term
};

struct NonConservativePressure : TermBase {
  using Family = family::Pressure;
  static constexpr const char* name = "NcPressureMichel2023";
  struct Own {
    bool interior = false;  // the free-surface state admits the difference form (interior(), below)
  };
  using Sums = NcPressureAccum;
  real shepard_min = real(0.95);
  real w0 = 0;          // W(0), for a's own term of the Shepard sum
  real mass_fluid = 0;  // with 1/rho_a, a's own volume in that sum
  bool two_d = true;
  bool symmetric_at_walls = false;  // the wall rule (above), ShiftAdvNCPressWalls=symmetric

  // x_ab = x_a - x_b, grad_w = grad_factor * x_ab; symmetric_term: the symmetric pair acceleration of the
  // pressure of b on a.
  SHOAL_PAIR void add(NcPressureAccum& s, const Vec3f& symmetric_term, real volume_b, real press_a, real press_b,
                       const Vec3f& grad_w, const Vec3f& x_ab, real w_ab) const {
    s.symmetric += symmetric_term;
    s.difference += grad_w * (volume_b * (press_b - press_a));
    const Vec3f g = grad_w * (-volume_b);  // L += V_b grad W (x) (x_b - x_a)
    s.lxx += g.x * x_ab.x; s.lxz += g.x * x_ab.z; s.lzz += g.z * x_ab.z;
    if (!two_d) { s.lyy += g.y * x_ab.y; s.lxy += g.x * x_ab.y; s.lyz += g.y * x_ab.z; }
    s.shepard += volume_b * w_ab;
  }

  // The term's hooks (term.hpp): chosen with advanced shifting, its ALE terms and ShiftAdvNCPress=1.
  template <class Setup>
  static bool chosen(const Setup& s) { return !SymmetricPressure::chosen(s); }
  template <class Setup, class Kernel>
  static NonConservativePressure build(const Setup& s, const Kernel& w) {
    NonConservativePressure t;
    t.w0 = w.w(real(0));
    t.mass_fluid = real(s.constants.mass_fluid);
    t.two_d = s.constants.dim == 2;
    t.symmetric_at_walls = s.formulation.ncpress_symmetric_at_walls;
    return t;
  }
  template <class List>
  static constexpr bool fits() { return List::template has<family::Ale>; }  // (it needs the free-surface pass)
  template <class C>
  SHOAL_HD void load(const C& c, const PairSide& a, Own& own) const { own.interior = interior(c.in.surface[a.index]); }
  template <class C>
  SHOAL_PAIR void pair(const C& c, const PairSide& a, const Own&, const Pair& p, Sums& s, Vec3f&) const {
    add(s, p.grad_w * (-p.mass_b * pressure_gradient::pair_coef(c.kernel, a, p)), p.volume_b, a.press, p.press_b,
        p.grad_w, p.r, c.kernel.w(p.dist));
  }
  template <class C>
  SHOAL_HD void finish(const C&, const PairSide& a, const Own& own, const Sums& s, const CoreSums&,
                       PairResult& out) const {
    if (a.fluid) out.ace += acceleration(s, own.interior, mass_fluid * a.inv_rho, a.inv_rho);
  }

  SHOAL_HD Mat3f matrix(const NcPressureAccum& s) const {
    Mat3f l;
    l.m[0][0] = s.lxx; l.m[2][2] = s.lzz; l.m[0][2] = l.m[2][0] = s.lxz;
    if (two_d) {
      l.m[1][1] = 1;  // 2D: the y row and column are the identity
    } else {
      l.m[1][1] = s.lyy; l.m[0][1] = l.m[1][0] = s.lxy; l.m[1][2] = l.m[2][1] = s.lyz;
    }
    return l;
  }

  // The corrected gradient L^-1 g, or false when L is singular.
  SHOAL_HD bool corrected(const NcPressureAccum& s, const Vec3f& g, Vec3f& out) const {
    Mat3f inv;
    if (!matrix(s).inverse(inv, real(1e-3))) return false;
    out = inv * g;
    if (two_d) out.y = 0;
    return true;
  }

  // Whether a particle's free-surface state admits the difference form: interior, and no wall in its support.
  // With symmetric_at_walls off (ShiftAdvNCPressWalls=difference), DualSPHysics' rule: the type alone.
  SHOAL_HD bool interior(const SurfaceState& s) const {
    return s.type == kInterior && !(symmetric_at_walls && s.touches_wall);
  }

  SHOAL_HD bool uses_difference_form(const NcPressureAccum& s, bool interior, real volume_a) const {
    return interior && s.shepard + w0 * volume_a > shepard_min;
  }

  // The pressure acceleration of particle a (interior: its free-surface type is 0).
  SHOAL_HD Vec3f acceleration(const NcPressureAccum& s, bool interior, real volume_a, real inv_rho_a) const {
    Vec3f grad;
    if (uses_difference_form(s, interior, volume_a) && corrected(s, s.difference, grad)) return grad * (-inv_rho_a);
    return s.symmetric;
  }
};

}  // namespace shoal
