#include "case/motion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shoal {

BodyState evaluate_motion(const MotionSpec& m, double t) {
  BodyState s;
  switch (m.kind) {
    case MotionSpec::Kind::Piston: {
      double x = 0, v = 0;
      m.piston.motion(t, x, v);
      s.displacement = m.direction * x;
      s.velocity = m.direction * v;
      break;
    }
    case MotionSpec::Kind::Sinusoidal: {
      if (t <= m.start) break;
      const double w = 2 * kPi * m.frequency, th = w * (t - m.start) + m.phase;
      s.displacement = m.amplitude * (std::sin(th) - std::sin(m.phase));  // zero at the start
      s.velocity = m.amplitude * (w * std::cos(th));
      break;
    }
    case MotionSpec::Kind::TimeSeries: {
      const auto& ts = m.times;
      if (t <= ts.front()) { s.displacement = m.displacements.front(); break; }
      if (t >= ts.back()) { s.displacement = m.displacements.back(); break; }
      const std::size_t i = std::size_t(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin());
      const double dt = ts[i] - ts[i - 1], f = (t - ts[i - 1]) / dt;
      s.displacement = m.displacements[i - 1] + (m.displacements[i] - m.displacements[i - 1]) * f;
      s.velocity = (m.displacements[i] - m.displacements[i - 1]) * (1.0 / dt);
      break;
    }
  }
  return s;
}

std::vector<std::string> motion_warnings(const MotionSpec& m) {
  std::vector<std::string> w;
  if (m.kind == MotionSpec::Kind::Piston && m.piston.order >= 2 && !m.piston.within_madsen_limit()) {
    char buf[300];
    std::snprintf(buf, sizeof buf,
                  "warning: %s:%d: <piston name=\"%s\">: H L^2/d^3 = %.1f is beyond Madsen's second-order limit "
                  "8 pi^2/3 = %.1f; the second-order correction is unreliable", m.src.file.c_str(), m.src.line,
                  m.name.c_str(), m.piston.ursell(), 8 * kPi * kPi / 3);
    w.push_back(buf);
  }
  return w;
}

}  // namespace shoal
