// Active wave absorption at a piston (AWAS): linear long-wave theory, the time-domain scheme Schaffer &
// Klopman (2000, J. Waterway Port Coastal Ocean Eng. 126(2):88-97) review and DualSPHysics uses (Altomare et
// al. 2017, Coastal Eng. 127:37-54).
//   Under a long wave travelling towards the paddle, eta_R, the depth-averaged velocity is u = -sqrt(g/d) eta_R. A
//   paddle that adds this velocity to its generation motion takes the wave out instead of reflecting it:
//     U_c = gain sqrt(g/d) (eta_T - eta_M)
//   eta_M the elevation measured just in front of the paddle (an elevation gauge that moves with it, zeroed on its
//   still-water reading), eta_T the elevation the generation theory asks for there, so eta_M - eta_T is the wave
//   coming back. Exact for long waves (kd -> 0); for kd ~ 1 it absorbs most but not all (Schaffer & Klopman's
//   figures: about 90 % of the energy at kd = 1).
//   The correction is low-pass filtered (first order, time constant `filter`: the measured surface carries the
//   particles' noise) and drawn back to the paddle's mean position over `drift` seconds (long-wave theory lets the
//   paddle wander with the mean level):
//     du/dt = (U_c - X/drift - u) / filter,   dX/dt = u
//   stepped with the run's dt: u += dt/(filter + dt) (U_c - X/drift - u) (implicit in u, so stable for any dt;
//   filter 0: u = U_c - X/drift), then X += u dt.
//   X and u are added to the paddle's generation displacement and velocity.
// Host code (the paddle's motion is evaluated on the host once a step).
#pragma once
#include <cmath>

namespace shoal {

struct WaveAbsorption {
  bool on = false;
  double offset = 0;           // how far in front of the paddle's face the gauge stands (m)
  double zmin = 0, zmax = 0;   // the gauge's vertical range (m)
  double gain = 1, filter = 0.05, drift = 10, depth = 1, gravity = 9.81, start = 0;
};

struct AbsorptionState {
  double x = 0, u = 0;    // the correction's displacement and velocity
  double z0 = 0;          // the gauge's still-water reading
  bool zeroed = false;
};

// One step of the correction: eta_measured and eta_target at the gauge, dt the step just taken.
inline void absorb_step(const WaveAbsorption& a, double eta_measured, double eta_target, double dt, AbsorptionState& s) {
  const double uc = a.gain * std::sqrt(a.gravity / a.depth) * (eta_target - eta_measured) - (a.drift > 0 ? s.x / a.drift : 0.0);
  s.u = a.filter > 0 ? s.u + dt / (a.filter + dt) * (uc - s.u) : uc;
  s.x += s.u * dt;
}

}  // namespace shoal
