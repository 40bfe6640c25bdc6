#include "measure/gauges.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "output/atomic_file.hpp"
#include "shoal/physics/eos.hpp"
#include "shoal/physics/kernels.hpp"

namespace shoal {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Distances between a particle and a gauge point take the nearest periodic image (where the domain is periodic).
double horizontal_dist2(const Vec3d& a, const Vec3d& b, const Constants& c) {
  const Vec3d d = c.periodic.nearest(a - b);
  const double dx = d.x, dy = c.dim == 3 ? d.y : 0.0;
  return dx * dx + dy * dy;
}

std::vector<double> elevation(const GaugeSpec& g, const Constants& c, const Particles& p) {
  const WendlandC2 w(c.h, c.dim);
  const double support = c.support(), s2 = support * support;
  const double dz = g.dz > 0 ? g.dz : 0.25 * c.dp;
  const double threshold = g.threshold > 0 ? g.threshold : (c.dim == 2 ? 0.4 : 0.5);
  std::vector<std::size_t> near;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.type[i] == kFluid && horizontal_dist2(p.pos[i], g.point, c) <= s2 && p.pos[i].z >= g.zmin - support &&
        p.pos[i].z <= g.zmax + support)
      near.push_back(i);
  const auto kernel_sum = [&](double z) {
    const Vec3d x(g.point.x, g.point.y, z);
    double s = 0;
    for (auto i : near) {
      const double r2 = norm2(c.periodic.nearest(p.pos[i] - x));
      if (r2 <= s2) s += c.mass_fluid / p.rho[i] * w.w(real(std::sqrt(r2)));
    }
    return s;
  };
  const long n = long(std::floor((g.zmax - g.zmin) / dz)) + 1;
  double prev = kernel_sum(g.zmin);
  bool wet = prev >= threshold;
  for (long i = 1; i < n; ++i) {
    const double z = g.zmin + i * dz, s = kernel_sum(z);
    if (wet && s < threshold) {
      const double zp = z - dz;
      return {zp + dz * (prev - threshold) / (prev - s)};
    }
    wet = wet || s >= threshold;
    prev = s;
  }
  return {wet ? g.zmax : g.zmin};
}

// Shepard interpolation of velocity (3 values) or pressure (1) at a point, plus the kernel sum.
std::vector<double> point_value(const GaugeSpec& g, const Constants& c, const Particles& p, bool velocity) {
  const WendlandC2 w(c.h, c.dim);
  const TaitEos eos(c.rho0, c.gamma, c.c0, c.background_pressure);
  const double s2 = c.support() * c.support();
  double sum = 0, vx = 0, vy = 0, vz = 0, pr = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.type[i] != kFluid) continue;
    const double r2 = norm2(c.periodic.nearest(p.pos[i] - g.point));
    if (r2 > s2) continue;
    const double k = c.mass_fluid / p.rho[i] * w.w(real(std::sqrt(r2)));
    sum += k;
    if (velocity) { vx += k * p.vel[i].x; vy += k * p.vel[i].y; vz += k * p.vel[i].z; }
    else pr += k * eos.pressure(p.rho[i]);
  }
  if (velocity) {
    if (sum <= 0) return {0, 0, 0, 0};
    return {vx / sum, vy / sum, vz / sum, sum};
  }
  return {sum >= 0.5 ? pr / sum : kNaN, sum};
}

std::vector<double> max_z(const GaugeSpec& g, const Constants& c, const Particles& p) {
  const double d = g.distlimit > 0 ? g.distlimit : c.support();
  double top = kNaN;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.type[i] == kFluid && horizontal_dist2(p.pos[i], g.point, c) <= d * d && !(p.pos[i].z <= top))
      top = p.pos[i].z;
  return {top};
}

}  // namespace

std::vector<std::string> GaugeRecorder::columns(GaugeSpec::Kind kind) {
  switch (kind) {
    case GaugeSpec::Kind::Elevation: return {"time_s", "elevation_m"};
    case GaugeSpec::Kind::Velocity: return {"time_s", "vx_m_s", "vy_m_s", "vz_m_s", "kernel_sum_1"};
    case GaugeSpec::Kind::Pressure: return {"time_s", "pressure_Pa", "kernel_sum_1"};
    case GaugeSpec::Kind::MaxZ: return {"time_s", "zmax_m"};
  }
  return {};
}

std::vector<double> GaugeRecorder::evaluate(const GaugeSpec& g, const Constants& c, const Particles& p) {
  switch (g.kind) {
    case GaugeSpec::Kind::Elevation: return elevation(g, c, p);
    case GaugeSpec::Kind::Velocity: return point_value(g, c, p, true);
    case GaugeSpec::Kind::Pressure: return point_value(g, c, p, false);
    case GaugeSpec::Kind::MaxZ: return max_z(g, c, p);
  }
  return {};
}

GaugeRecorder::GaugeRecorder(const GaugeSet& set, const Constants& c, const std::string& dir)
    : constants_(c), interval_(set.interval) {
  if (!dir.empty() && !set.gauges.empty()) make_directories(dir + "/gauges");
  for (const auto& spec : set.gauges) {
    Gauge g;
    g.spec = spec;
    if (!dir.empty()) {
      const std::string path = dir + "/gauges/" + spec.name + ".csv";
      g.file = std::make_unique<std::ofstream>(path, std::ios::trunc);
      if (!*g.file) throw std::runtime_error("cannot write " + path);
      const auto cols = columns(spec.kind);
      for (std::size_t i = 0; i < cols.size(); ++i) *g.file << (i ? "," : "") << cols[i];
      *g.file << "\n" << std::flush;
      g.file->precision(9);
    }
    gauges_.push_back(std::move(g));
  }
}

void GaugeRecorder::sample(double t, const Particles& p) {
  for (auto& g : gauges_) {
    std::vector<double> row = evaluate(g.spec, constants_, p);
    row.insert(row.begin(), t);
    if (g.file) {
      for (std::size_t i = 0; i < row.size(); ++i) *g.file << (i ? "," : "") << row[i];
      *g.file << "\n" << std::flush;
    }
    g.rows.push_back(std::move(row));
  }
  if (interval_ <= 0) return;
  while (next_ <= t * (1 + 1e-12)) next_ += interval_;
}

}  // namespace shoal
