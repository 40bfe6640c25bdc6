// Variable time step (Monaghan & Kos 1999, J. Waterway Port Coastal Ocean Eng. 125:145; as in
// DualSPHysics 5.4):
//   dt_f  = sqrt(h / max_a |a_a|)                         (force criterion, a without gravity)
//   dt_cv = h / (max(c0, 10 max_a |u_a|) + h max_ab (u_ab . x_ab)/(r^2 + eta^2))
//   dt_psi = h / max_a c_a                                (divergence cleaning's damping rate, when on)
//   dt    = CFL min(dt_f, dt_cv, dt_psi),  then DtFixed replaces it and DtMin bounds it from below.
// XML keys: CFLnumber, DtIni, DtMin, CoefDtMin, DtFixed.
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>

#include "shoal/core/hd.hpp"

namespace shoal {

// Maxima gathered during one interaction (reduced over particles, and over MPI ranks later).
struct StepMaxima {
  double ace = 0;      // max |a| of fluid particles (SPH part, without gravity)
  double vel = 0;      // max |u| of fluid particles
  double visc_dt = 0;  // max over pairs of (u_ab . x_ab)/(r^2 + eta^2), positive values only
  double clean_speed = 0;  // max c_a of divergence cleaning (0 when off)
};

inline StepMaxima combine(const StepMaxima& a, const StepMaxima& b) {
  return {std::max(a.ace, b.ace), std::max(a.vel, b.vel), std::max(a.visc_dt, b.visc_dt),
          std::max(a.clean_speed, b.clean_speed)};
}

inline double cfl_time_step(const StepMaxima& m, double h, double c0, double cfl) {
  const double dt_f = m.ace > 0 ? std::sqrt(h / m.ace) : std::numeric_limits<double>::infinity();
  const double dt_cv = h / (std::max(c0, 10.0 * m.vel) + h * m.visc_dt);
  const double dt_psi = m.clean_speed > 0 ? h / m.clean_speed : std::numeric_limits<double>::infinity();
  return cfl * std::min(dt_f, std::min(dt_cv, dt_psi));
}

}  // namespace shoal
