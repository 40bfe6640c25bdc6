// Laminar viscosity with the sub-particle-scale (SPS) turbulence closure, ViscoTreatment=2 (Dalrymple & Rogers
// 2006, Coastal Eng. 53:141, after Gotoh et al. 2001; the eddy viscosity of Smagorinsky 1963):
//   (du_a/dt)_V = laminar (viscosity.hpp, Lo & Shao) + sum_b m_b (tau_a / rho_a^2 + tau_b / rho_b^2) . grad_a W_ab
//   tau_ij / rho = 2 nu_t S_ij - (2/3) nu_t S_kk delta_ij - (2/3) C_I Delta^2 |S|^2 delta_ij
//   nu_t = (C_s Delta)^2 |S|,   |S| = sqrt(2 S_ij S_ij),   S_ij = (du_i/dx_j + du_j/dx_i) / 2
// with C_s = 0.12 (Smagorinsky), C_I = 0.0066 (Blin et al. 2002) and the filter width Delta = dp, the paper's
// particle spacing. The deviatoric part 2 nu_t (S - S_kk/3 I) is the Smagorinsky stress; the isotropic part is
// the SPS turbulence energy's (2/3) k with Yoshizawa's k = C_I Delta^2 |S|^2.
// The velocity gradient is the SPH one, du_i/dx_j = -sum_b V_b (u_a - u_b)_i d_j W_ab, over fluid and wall
// neighbours (a wall's velocity shears the fluid next to it). Walls carry no stress (tau_b = 0 for a wall b).
// tau is lagged by one interaction: each interaction uses the stresses the previous one left (in.sps_tau) and
// stores its own strain rates (in.sps_strain), from which the pass after it computes the next stresses; the
// first interaction of a run has tau = 0.
// DualSPHysics 5.4 (reference §3.4) differs: Delta = dp/sqrt(2) in 2D and dp/sqrt(3) in 3D, and its eddy
// viscosity has a factor 2/3 with -nu_t div u on the diagonal. Shoal follows the paper.
#pragma once
#include <cmath>

#include "shoal/core/sym_tensor.hpp"
#include "shoal/core/vec.hpp"
#include "shoal/physics/term.hpp"
#include "shoal/physics/viscosity.hpp"

namespace shoal {

struct SpsClosure {
  real smagorinsky = 0;  // (C_s Delta)^2
  real yoshizawa = 0;    // (2/3) C_I Delta^2

  static constexpr double kCs = 0.12, kCi = 0.0066;
  static SpsClosure for_spacing(double dp) {
    return {real(kCs * kCs * dp * dp), real(2.0 / 3.0 * kCi * dp * dp)};
  }
  SHOAL_HD real eddy_viscosity(const SymTensor3f& strain) const {
    return smagorinsky * std::sqrt(real(2) * strain.contract());
  }
  // tau / rho of a particle with strain rate S.
  SHOAL_HD SymTensor3f stress_over_rho(const SymTensor3f& s) const {
    const real s2 = real(2) * s.contract();  // |S|^2
    const real nu_t = smagorinsky * std::sqrt(s2);
    const real iso = real(-2.0 / 3.0) * nu_t * s.trace() - yoshizawa * s2;
    SymTensor3f t = s * (real(2) * nu_t);
    t.xx += iso; t.yy += iso; t.zz += iso;
    return t;
  }
};

struct LaminarSpsViscosity : TermBase {
  using Family = family::Viscosity;
  static constexpr const char* name = "LoShao2002+SPS (DalrympleRogers2006)";
  static constexpr const char* fields = "sps_tau sps_strain";
  static constexpr bool has_after = true;
  struct Own {
    SymTensor3f tau;  // tau_a / rho_a^2 from the previous interaction
  };
  using Sums = SymTensor3f;  // the strain rate S of a
  LaminarViscosity laminar;
  SpsClosure closure;
  bool two_d = true;

  template <class Setup>
  static bool chosen(const Setup& s) { return s.formulation.visco == decltype(s.formulation.visco)::LaminarSps; }
  template <class Setup, class Kernel>
  static LaminarSpsViscosity build(const Setup& s, const Kernel& w) {
    LaminarSpsViscosity t;
    t.laminar = LaminarViscosity::build(s, w);
    t.closure = SpsClosure::for_spacing(s.constants.dp);
    t.two_d = s.constants.dim == 2;
    return t;
  }
  template <class C>
  SHOAL_HD void load(const C& c, const PairSide& a, Own& own) const { own.tau = c.in.sps_tau[a.index]; }
  template <class C>
  SHOAL_PAIR void pair(const C& c, const PairSide& a, const Own& own, const Pair& p, Sums& s, Vec3f& ace) const {
    ace += laminar.acceleration(p.r, p.inv_r2_eta2, p.vel_ab, a.rho, p.rho_b, p.mass_b, p.grad_w, p.wall_b);
    add_strain(s, p.volume_b, p.vel_ab, p.grad_w);
    const SymTensor3f tau_b = p.wall_b ? SymTensor3f() : c.in.sps_tau[p.b];
    ace += ((own.tau + tau_b) * p.grad_w) * p.mass_b;
  }
  template <class C>
  SHOAL_HD void finish(const C& c, const PairSide& a, const Own&, const Sums& s, const CoreSums&, PairResult&) const {
    c.in.sps_strain[a.index] = a.fluid ? s : SymTensor3f();
  }
  // After the interaction: the stresses the next one uses, tau / rho^2 at this interaction's density.
  template <class C>
  SHOAL_HD void after(const C& c, std::uint32_t i) const {
    c.in.sps_tau[i] = closure.stress_over_rho(c.in.sps_strain[i]) * c.in.inv_rho[i];
  }

  // S_ij += -V_b ((u_ab)_i d_j W + (u_ab)_j d_i W) / 2
  SHOAL_PAIR void add_strain(SymTensor3f& s, real volume_b, const Vec3f& vel_ab, const Vec3f& grad_w) const {
    const real v = -volume_b, half = real(0.5) * v;
    s.xx += v * vel_ab.x * grad_w.x;
    s.zz += v * vel_ab.z * grad_w.z;
    s.xz += half * (vel_ab.x * grad_w.z + vel_ab.z * grad_w.x);
    if (!two_d) {
      s.yy += v * vel_ab.y * grad_w.y;
      s.xy += half * (vel_ab.x * grad_w.y + vel_ab.y * grad_w.x);
      s.yz += half * (vel_ab.y * grad_w.z + vel_ab.z * grad_w.y);
    }
  }
};

}  // namespace shoal
