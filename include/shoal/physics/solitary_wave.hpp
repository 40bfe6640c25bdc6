// A solitary wave from a piston wavemaker: Goring's (1978) paddle trajectory.
//   Target (Boussinesq 1872; Rayleigh 1876):  eta(x, t) = H sech^2(kappa (x - c t)),
//     kappa = sqrt(3 H / (4 d^3)),  c = sqrt(g (d + H))
//   Goring (1978, "Tsunamis - the propagation of long waves onto a shelf", Caltech report KH-R-38, ch. 3):
//   the paddle moves with the depth-averaged fluid velocity under the wave, dX/dt = c eta(X, t) / (d + eta(X, t)),
//   whose solution is  X = (H / (kappa d)) tanh(theta),  theta = kappa (c (t - t_c) - X),
//   i.e. theta + (H/d) tanh(theta) = kappa c (t - t_c) (solved by Newton; the left side grows monotonically).
//   Stroke S = 2 H / (kappa d) = sqrt(16 H d / 3).
//   The motion runs from theta = -theta0 to +theta0, where eta = H/1000 at the paddle (theta0 = acosh(sqrt(1000))):
//   it starts at `start` from rest (to 1e-3 of the peak velocity) and ends there; the crest leaves the paddle's
//   mean position (X = 0) at t_c = start + (theta0 + (H/d) tanh theta0) / (kappa c).
//   Displacement from the paddle's initial position: X(t) + (H / (kappa d)) tanh(theta0).
// Host code (the motion is evaluated once a step on the host).
#pragma once
#include <cmath>

namespace shoal {

struct SolitaryWave {
  double height = 0, depth = 1, gravity = 9.81, start = 0;
  // derived
  double kappa = 0, celerity = 0, theta0 = 0, crest_time = 0;

  void derive() {
    kappa = std::sqrt(3 * height / (4 * depth * depth * depth));
    celerity = std::sqrt(gravity * (depth + height));
    theta0 = std::acosh(std::sqrt(1000.0));
    crest_time = start + (theta0 + height / depth * std::tanh(theta0)) / (kappa * celerity);
  }
  double stroke() const { return 2 * height / (kappa * depth); }
  double end_time() const { return 2 * crest_time - start; }

  // theta at time t (Newton on theta + (H/d) tanh theta = kappa c (t - t_c)).
  double theta(double t) const {
    const double rhs = kappa * celerity * (t - crest_time), e = height / depth;
    double th = rhs / (1 + e);
    for (int i = 0; i < 60; ++i) {
      const double tn = std::tanh(th), f = th + e * tn - rhs, df = 1 + e * (1 - tn * tn);
      const double step = f / df;
      th -= step;
      if (std::abs(step) < 1e-15 * (1 + std::abs(th))) break;
    }
    return th;
  }

  // Paddle displacement from its initial position (m) and velocity (m/s).
  void motion(double t, double& x, double& v) const {
    const double te = std::fmin(std::fmax(t, start), end_time());
    const double a = height / (kappa * depth);
    if (te <= start) { x = 0; v = 0; return; }
    const double th = theta(te), sech2 = 1 / (std::cosh(th) * std::cosh(th));
    x = a * (std::tanh(th) + std::tanh(theta0));
    v = t >= end_time() ? 0.0 : celerity * height * sech2 / (depth + height * sech2);
  }

  // The target elevation at distance x from the paddle's mean position.
  double eta(double x, double t) const {
    const double s = 1 / std::cosh(kappa * (x - celerity * (t - crest_time)));
    return height * s * s;
  }
};

}  // namespace shoal
