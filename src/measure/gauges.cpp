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

double elevation_threshold(const GaugeSpec& g, const Constants& c) {
  return g.threshold > 0 ? g.threshold : (c.dim == 2 ? 0.4 : 0.5);
}

// The surface on the line: the first sample where the kernel sum drops below the threshold after having been
// at or above it, linearly interpolated between that sample and the one before; zmax if it never drops, zmin
// if the line is dry.
double elevation_from_sums(const GaugeSpec& g, const GaugeProbe& p, const double* sums, double threshold) {
  double prev = sums[0];
  bool wet = prev >= threshold;
  for (int k = 1; k < p.samples; ++k) {
    const double s = sums[k * kProbeSums];
    if (wet && s < threshold) return g.zmin + (k - 1) * p.dz + p.dz * (prev - threshold) / (prev - s);
    wet = wet || s >= threshold;
    prev = s;
  }
  return wet ? g.zmax : g.zmin;
}

// The same along any line: the surface point (x, y, z) where the kernel sum first drops below the threshold
// after having been at or above it; the line's end if it never drops, its start if it is dry.
std::vector<double> line_surface_from_sums(const GaugeSpec& g, const GaugeProbe& p, const double* sums, double threshold) {
  double prev = sums[0], at = 0;
  bool wet = prev >= threshold, found = false;
  for (int k = 1; k < p.samples && !found; ++k) {
    const double s = sums[k * kProbeSums];
    if (wet && s < threshold) {
      at = (k - 1) + (prev - threshold) / (prev - s);
      found = true;
    }
    wet = wet || s >= threshold;
    prev = s;
  }
  if (!found) at = wet ? double(p.samples - 1) : 0.0;
  const Vec3d x = found || !wet ? p.point + p.step * at : g.to;
  return {x.x, x.y, x.z};
}

}  // namespace

ProbeContext make_probe_context(const Constants& c) {
  ProbeContext x;
  x.w = WendlandC2(c.h, c.dim);
  x.eos = TaitEos(c.rho0, c.gamma, c.c0, c.background_pressure);
  x.periodic = c.periodic;
  x.mass = c.mass_fluid;
  x.mass_wall = c.mass_bound;
  x.support2 = c.support() * c.support();
  x.three_d = c.dim == 3;
  return x;
}

GaugeProbe make_probe(const GaugeSpec& g, const Constants& c) {
  GaugeProbe p;
  p.point = g.point;
  const double support = c.support();
  p.reach2 = support * support;
  p.zlo = -std::numeric_limits<double>::infinity();
  p.zhi = std::numeric_limits<double>::infinity();
  switch (g.kind) {
    case GaugeSpec::Kind::Elevation:
      p.kind = kProbeElevation;
      p.zmin = g.zmin;
      p.dz = g.dz > 0 ? g.dz : 0.25 * c.dp;
      p.samples = int(std::floor((g.zmax - g.zmin) / p.dz)) + 1;
      p.zlo = g.zmin - support;
      p.zhi = g.zmax + support;
      break;
    case GaugeSpec::Kind::Line: {
      p.kind = kProbeLine;
      const Vec3d span = g.to - g.point;
      const double len = norm(span), dz = g.dz > 0 ? g.dz : 0.25 * c.dp;
      p.samples = int(std::floor(len / dz)) + 1;
      p.step = len > 0 ? span * (dz / len) : Vec3d();
      break;
    }
    case GaugeSpec::Kind::Velocity: p.kind = kProbeVelocity; break;
    case GaugeSpec::Kind::Pressure: p.kind = g.walls ? kProbeWallPressure : kProbePressure; break;
    case GaugeSpec::Kind::MaxZ: {
      p.kind = kProbeMaxZ;
      const double d = g.distlimit > 0 ? g.distlimit : support;
      p.reach2 = d * d;
      break;
    }
  }
  return p;
}

std::size_t probe_sum_count(const std::vector<GaugeProbe>& probes) {
  std::size_t n = 0;
  for (const auto& p : probes) n += std::size_t(p.samples) * kProbeSums;
  return n;
}

void accumulate_probes(const std::vector<GaugeProbe>& probes, const ProbeContext& c, const Vec3d* pos,
                       const Vec3f* vel, const real* rho, const std::uint8_t* type, std::size_t n,
                       std::vector<double>& sums) {
  sums.assign(probe_sum_count(probes), 0);
  std::vector<std::size_t> near;
  std::size_t offset = 0;
  for (const auto& g : probes) {
    near.clear();
    for (std::size_t i = 0; i < n; ++i)
      if (probe_reads(g, type[i]) && probe_selects(g, c, pos[i])) near.push_back(i);
    for (int k = 0; k < g.samples; ++k) {
      double* s = sums.data() + offset + std::size_t(k) * kProbeSums;
      probe_start(g, s);
      for (auto i : near) probe_add(g, k, c, pos[i], vel[i], rho[i], s);
    }
    offset += std::size_t(g.samples) * kProbeSums;
  }
}

std::vector<double> probe_row(const GaugeSpec& g, const GaugeProbe& p, const Constants& c, const double* sums) {
  switch (g.kind) {
    case GaugeSpec::Kind::Elevation: return {elevation_from_sums(g, p, sums, elevation_threshold(g, c))};
    case GaugeSpec::Kind::Velocity:
      if (sums[0] <= 0) return {0, 0, 0, 0};
      return {sums[1] / sums[0], sums[2] / sums[0], sums[3] / sums[0], sums[0]};
    case GaugeSpec::Kind::Pressure: {
      const double least = g.threshold > 0 ? g.threshold : 0.5;
      return {sums[0] >= least && sums[0] > 0 ? sums[1] / sums[0] : kNaN, sums[0]};
    }
    case GaugeSpec::Kind::MaxZ: return {sums[0]};
    case GaugeSpec::Kind::Line: return line_surface_from_sums(g, p, sums, elevation_threshold(g, c));
  }
  return {};
}

std::vector<std::string> GaugeRecorder::columns(GaugeSpec::Kind kind) {
  switch (kind) {
    case GaugeSpec::Kind::Elevation: return {"time_s", "elevation_m"};
    case GaugeSpec::Kind::Velocity: return {"time_s", "vx_m_s", "vy_m_s", "vz_m_s", "kernel_sum_1"};
    case GaugeSpec::Kind::Pressure: return {"time_s", "pressure_Pa", "kernel_sum_1"};
    case GaugeSpec::Kind::MaxZ: return {"time_s", "zmax_m"};
    case GaugeSpec::Kind::Line: return {"time_s", "x_m", "y_m", "z_m"};
  }
  return {};
}

std::vector<double> GaugeRecorder::evaluate(const GaugeSpec& g, const Constants& c, const Particles& p) {
  const std::vector<GaugeProbe> probe{make_probe(g, c)};
  std::vector<double> sums;
  accumulate_probes(probe, make_probe_context(c), p.pos.data(), p.vel.data(), p.rho.data(), p.type.data(), p.size(),
                    sums);
  return probe_row(g, probe[0], c, sums.data());
}

GaugeRecorder::GaugeRecorder(const GaugeSet& set, const Constants& c, const std::string& dir, double resume_time,
                             double resume_next)
    : constants_(c), context_(make_probe_context(c)), interval_(set.interval), next_(resume_time >= 0 ? resume_next : 0) {
  if (!dir.empty() && !set.gauges.empty()) make_directories(dir + "/gauges");
  for (const auto& spec : set.gauges) {
    Gauge g;
    g.spec = spec;
    if (!dir.empty()) {
      const std::string path = dir + "/gauges/" + spec.name + ".csv";
      const bool append = resume_time >= 0 && keep_csv_rows_until(path, resume_time);
      g.file = std::make_unique<std::ofstream>(path, append ? std::ios::app : std::ios::trunc);
      if (!*g.file) throw std::runtime_error("cannot write " + path);
      if (!append) {
        const auto cols = columns(spec.kind);
        for (std::size_t i = 0; i < cols.size(); ++i) *g.file << (i ? "," : "") << cols[i];
        *g.file << "\n" << std::flush;
      }
      g.file->precision(9);
    }
    probes_.push_back(make_probe(spec, c));
    gauges_.push_back(std::move(g));
  }
}

void GaugeRecorder::record(double t, const std::vector<double>& sums) {
  if (sums.size() != probe_sum_count(probes_)) throw std::logic_error("gauge sums of the wrong size");
  std::size_t offset = 0;
  for (std::size_t i = 0; i < gauges_.size(); ++i) {
    auto& g = gauges_[i];
    std::vector<double> row = probe_row(g.spec, probes_[i], constants_, sums.data() + offset);
    offset += std::size_t(probes_[i].samples) * kProbeSums;
    row.insert(row.begin(), t);
    if (g.file) {
      for (std::size_t k = 0; k < row.size(); ++k) *g.file << (k ? "," : "") << row[k];
      *g.file << "\n" << std::flush;
    }
    g.rows.push_back(std::move(row));
  }
  if (interval_ <= 0) return;
  while (next_ <= t * (1 + 1e-12)) next_ += interval_;
}

}  // namespace shoal
