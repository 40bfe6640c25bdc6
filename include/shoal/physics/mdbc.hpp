// Modified dynamic boundary conditions, mDBC (English, Dominguez, Vacondio, Crespo, Stansby, Lind, Chiapponi,
// Gomez-Gesteira, "Modified dynamic boundary conditions (mDBC) for general-purpose smoothed particle
// hydrodynamics (SPH): application to tank sloshing, dam break and fish pass problems", Comp. Part. Mech. 9
// (2022) 1-15), with the slip modes vel0, no-slip and free-slip (DualSPHysics' SlipMode 1, 2, 3).
//
// Each boundary particle a has a ghost node x_g = x_a + g_a: its mirror image across the wall's interface with
// the fluid (through the nearest point of the interface; at a corner, through the corner). At the start of each
// step the fluid around the ghost node gives the density there and its gradient by a first-order corrected
// (Liu & Liu 2006) interpolation over fluid neighbours b (r_gb = x_g - x_b, V_b = m_b / rho_b):
//
//   [ sum V_b W_gb        sum V_b W_gb r_gb^T       ] [ rho_g ]   [ sum m_b W_gb      ]
//   [ sum V_b grad W_gb   sum V_b grad W_gb r_gb^T  ] [  q    ] = [ sum m_b grad W_gb ],   q = -grad rho_g,
//
// exact for a density linear in space (rho_b = rho_g - grad rho_g . r_gb). The boundary particle then takes the
// value extrapolated back to its own position,
//
//   rho_a = rho_g + grad rho_g . (x_a - x_g) = rho_g - q . (x_a - x_g),
//
// so a wall under still water carries the hydrostatic density of its own depth. When the matrix is
// ill-conditioned (|det A| < 1e-3, the paper's threshold; det A is dimensionless) the Shepard value
// sum m_b W / sum V_b W is used instead, and rho0 when the ghost node has no fluid at all. As a DBC wall, the
// result is clamped to rho >= rho0 (a wall never pulls the fluid).
//
// Velocity. vel0: the wall moves with its motion v_m (zero for a fixed wall). no-slip and free-slip: the same
// matrix, with right-hand sides [sum V_b u_b W_gb, sum V_b u_b grad W_gb] per component, gives the fluid velocity
// at the ghost node u_g (the Shepard value, and then v_m, under the same fallbacks). Its part along the wall,
// relative to the wall's motion, u_t = (u_g - v_m) - ((u_g - v_m) . n) n with n = g_a / |g_a|, is mirrored for
// no-slip and copied for free-slip:
//
//   no-slip   v_a = v_m - u_t     (the velocity varies linearly through the interface, where it is v_m)
//   free-slip v_a = v_m + u_t     (no shear across the interface)
//
// The normal part stays the wall's motion, so that no fluid is let through. The wall particle carries v_a into
// every pair with the fluid (the viscous term sees the slip condition; continuity sees v_a too, where
// DualSPHysics keeps v_m in continuity: on a straight wall with a uniform u_t the tangential part cancels
// between the pairs on either side, docs/formulation.md).
//
// XML: Boundary = dbc (1, default) | mdbc (2); SlipMode = vel0 (1) | noslip (2) | freeslip (3).
#pragma once
#include <cmath>

#include "shoal/core/hd.hpp"
#include "shoal/core/vec.hpp"

namespace shoal {

struct MdbcSums {
  // Row 0: (sum V W, sum V W r^T); rows 1-3: (sum V grad W, sum V grad W r^T); rhs: (sum m W, sum m grad W).
  // Double: the 4x4 solve cancels terms of the order of 1/h against each other.
  double a[4][4] = {};
  double rhs[4] = {};
  double shepard = 0;  // sum V W (= a[0][0])
};

// Adds fluid neighbour b of the ghost node: mass m, volume v = m / rho_b, r = x_g - x_b, w = W(|r|),
// f = (1/r) dW/dr (so that grad_g W = f r).
SHOAL_HD inline void add_mdbc_pair(MdbcSums& s, real m, real v, const Vec3f& r, real w, real f) {
  const double rr[3] = {r.x, r.y, r.z};
  const double vw = double(v) * w, vf = double(v) * f;
  s.a[0][0] += vw;
  for (int j = 0; j < 3; ++j) s.a[0][j + 1] += vw * rr[j];
  for (int i = 0; i < 3; ++i) {
    const double gi = vf * rr[i];  // V grad_i W
    s.a[i + 1][0] += gi;
    for (int j = 0; j < 3; ++j) s.a[i + 1][j + 1] += gi * rr[j];
    s.rhs[i + 1] += double(m) * f * rr[i];
  }
  s.rhs[0] += double(m) * w;
  s.shepard += vw;
}

// The fluid velocity's sums at the ghost node: row c of component c, (sum V u_c W, sum V u_c grad W).
struct MdbcVelocitySums {
  double rhs[3][4] = {};  // rhs[c][0] = sum V u_c W, the Shepard numerator
};

SHOAL_HD inline void add_mdbc_velocity(MdbcVelocitySums& s, real v, const Vec3f& u, const Vec3f& r, real w, real f) {
  const double rr[3] = {r.x, r.y, r.z}, uu[3] = {u.x, u.y, u.z};
  const double vw = double(v) * w, vf = double(v) * f;
  for (int c = 0; c < 3; ++c) {
    s.rhs[c][0] += vw * uu[c];
    for (int i = 0; i < 3; ++i) s.rhs[c][i + 1] += vf * rr[i] * uu[c];
  }
}

// Solves A x = rhs for `cols` right-hand sides (rhs[k], of 4 entries each) by Gaussian elimination with partial
// pivoting, n x n (n = 3 in 2D over the axes x, z; 4 in 3D); returns det A (0 when singular) and leaves the
// solutions in x[k] as (value, q_x, q_y, q_z). Each column is eliminated by the same operations whatever the
// others, so the density's solution does not depend on whether the velocity is solved with it.
SHOAL_HD inline double solve_mdbc_columns(const double (&a)[4][4], const double (*rhs)[4], int cols, bool two_d,
                                          double (*x)[4]) {
  const int n = two_d ? 3 : 4, width = n + cols;
  const int axis[4] = {0, 1, two_d ? 3 : 2, 3};  // 2D: unknowns value, q_x, q_z
  double m[4][8];
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) m[i][j] = a[axis[i]][axis[j]];
    for (int k = 0; k < cols; ++k) m[i][n + k] = rhs[k][axis[i]];
  }
  double det = 1;
  for (int c = 0; c < n; ++c) {
    int p = c;
    for (int i = c + 1; i < n; ++i) if (std::fabs(m[i][c]) > std::fabs(m[p][c])) p = i;
    if (m[p][c] == 0) return 0;
    if (p != c) {
      for (int j = 0; j < width; ++j) { const double t = m[c][j]; m[c][j] = m[p][j]; m[p][j] = t; }
      det = -det;
    }
    det *= m[c][c];
    for (int i = c + 1; i < n; ++i) {
      const double k = m[i][c] / m[c][c];
      for (int j = c; j < width; ++j) m[i][j] -= k * m[c][j];
    }
  }
  for (int k = 0; k < cols; ++k) {
    for (int i = n - 1; i >= 0; --i) {
      double v = m[i][n + k];
      for (int j = i + 1; j < n; ++j) v -= m[i][j] * x[k][j];
      x[k][i] = v / m[i][i];
    }
    if (two_d) { x[k][3] = x[k][2]; x[k][2] = 0; }  // back to (value, q_x, q_y, q_z)
  }
  return det;
}

// The density system alone (x = rho_g, q_x, q_y, q_z).
SHOAL_HD inline double solve_mdbc(const MdbcSums& s, bool two_d, double x[4]) {
  double out[1][4] = {{0, 0, 0, 0}};
  const double det = solve_mdbc_columns(s.a, &s.rhs, 1, two_d, out);
  for (int i = 0; i < 4; ++i) x[i] = out[0][i];
  return det;
}

enum class SlipMode : int { Vel0 = 1, NoSlip = 2, FreeSlip = 3 };

inline const char* slip_name(SlipMode m) {
  return m == SlipMode::NoSlip ? "no-slip" : m == SlipMode::FreeSlip ? "free-slip" : "vel0";
}

// The wall velocity of the slip mode from the fluid velocity at the ghost node u_g, the wall's motion v_m at the
// particle and its ghost offset g (pointing from the wall into the fluid).
SHOAL_HD inline Vec3f slip_velocity(SlipMode mode, const Vec3d& u_g, const Vec3d& v_m, const Vec3f& g) {
  if (mode == SlipMode::Vel0) return Vec3f(v_m);
  const Vec3d n = Vec3d(g) * (1.0 / norm(Vec3d(g)));
  const Vec3d u = u_g - v_m;
  const Vec3d t = u - n * dot(u, n);
  return Vec3f(mode == SlipMode::NoSlip ? v_m - t : v_m + t);
}

struct MdbcLaw {
  real rho0 = 1000;
  bool two_d = true;
  double det_min = 1e-3;  // the paper's threshold on |det A|

  // The density of boundary particle a from the sums at its ghost node; d = x_a - x_g.
  SHOAL_HD real density(const MdbcSums& s, const Vec3f& d) const {
    double x[4] = {0, 0, 0, 0};
    const double det = s.shepard > 0 ? solve_mdbc(s, two_d, x) : 0.0;
    return density_from(s, x, det, d);
  }

  // The density and the fluid velocity at the ghost node, from one elimination (the density is the same
  // number density() gives). Without fluid at the ghost node u_g is `rest` (the wall's motion).
  SHOAL_HD real density_and_velocity(const MdbcSums& s, const MdbcVelocitySums& v, const Vec3f& d, const Vec3d& rest,
                                     Vec3d& u_g) const {
    double rhs[4][4], x[4][4] = {};
    for (int i = 0; i < 4; ++i) rhs[0][i] = s.rhs[i];
    for (int c = 0; c < 3; ++c)
      for (int i = 0; i < 4; ++i) rhs[c + 1][i] = v.rhs[c][i];
    const double det = s.shepard > 0 ? solve_mdbc_columns(s.a, rhs, 4, two_d, x) : 0.0;
    if (std::fabs(det) >= det_min) u_g = Vec3d(x[1][0], x[2][0], x[3][0]);
    else if (s.shepard > 0) u_g = Vec3d(v.rhs[0][0], v.rhs[1][0], v.rhs[2][0]) * (1.0 / s.shepard);
    else u_g = rest;
    return density_from(s, x[0], det, d);
  }

 private:
  SHOAL_HD real density_from(const MdbcSums& s, const double x[4], double det, const Vec3f& d) const {
    double rho = rho0;
    if (std::fabs(det) >= det_min) rho = x[0] - (x[1] * d.x + x[2] * d.y + x[3] * d.z);
    else if (s.shepard > 0) rho = s.rhs[0] / s.shepard;
    return rho > double(rho0) ? real(rho) : rho0;
  }
};

}  // namespace shoal
