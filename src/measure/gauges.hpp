// Gauges evaluated in the solver at their own interval, each writing gauges/<name>.csv (a header of
// name_unit columns, the first time_s; one row per sample, flushed as written). All use the Wendland
// kernel over fluid particles only, whatever kernel the run uses (as DualSPHysics' gauges do), so that
// gauge histories are comparable between formulations.
//  - elevation: free surface along a vertical line: the kernel sum S(z) = sum_b V_b W(|x - x_b|) sampled
//    every dz from zmin up; the surface is where S first drops below the threshold (0.4 in 2D, 0.5 in
//    3D; DualSPHysics' masslimit), linearly interpolated between the two samples.
//  - velocity, pressure: Shepard interpolation sum_b V_b W f_b / sum_b V_b W at a point (DualSPHysics'
//    velocity gauge does not normalise; normalising keeps the value right near the surface). Pressure
//    needs a kernel sum of at least 0.5 (MeasureTool's kclimit), otherwise the row says nan.
//  - maxz: the highest fluid particle within distlimit (default 2h) of a vertical line.
// The sums behind each value are measure/gauge_probe.hpp's, computed by the backend where the particles are
// (Backend::gauge_sums; on the GPU only the sums come back), the rows here from them.
#pragma once
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "case/case_spec.hpp"
#include "measure/gauge_probe.hpp"
#include "model/particles.hpp"
#include "model/setup.hpp"

namespace shoal {

ProbeContext make_probe_context(const Constants& c);
GaugeProbe make_probe(const GaugeSpec& g, const Constants& c);
// Number of accumulators of a set of probes (samples x kProbeSums, probe after probe).
std::size_t probe_sum_count(const std::vector<GaugeProbe>& probes);
// The accumulators of every probe over the fluid particles of n arrays (the host loop; the CUDA backend runs the
// same gauge_probe.hpp functions in its kernels).
void accumulate_probes(const std::vector<GaugeProbe>& probes, const ProbeContext& c, const Vec3d* pos,
                       const Vec3f* vel, const real* rho, const std::uint8_t* type, std::size_t n,
                       std::vector<double>& sums);
// The CSV row of a gauge (without the time) from its probe's accumulators.
std::vector<double> probe_row(const GaugeSpec& g, const GaugeProbe& p, const Constants& c, const double* sums);

class GaugeRecorder {
 public:
  // dir: the run directory (gauges/ is created in it); empty: keep rows in memory only. resume_time >= 0:
  // a restart at that time, whose next sample is due at resume_next: the files keep their rows up to
  // resume_time and are appended to (rows() holds only the new ones).
  GaugeRecorder(const GaugeSet& set, const Constants& c, const std::string& dir, double resume_time = -1,
                double resume_next = 0);
  double next_time() const { return next_; }
  bool empty() const { return gauges_.empty(); }
  bool due(double t) const { return !gauges_.empty() && t >= next_ * (1 - 1e-12); }
  // Writes a row per gauge from the accumulators a backend computed for probes() (Backend::gauge_sums).
  void record(double t, const std::vector<double>& sums);
  const std::vector<GaugeProbe>& probes() const { return probes_; }
  const ProbeContext& context() const { return context_; }
  std::size_t size() const { return gauges_.size(); }
  const std::string& name(std::size_t g) const { return gauges_[g].spec.name; }
  const std::vector<std::vector<double>>& rows(std::size_t g) const { return gauges_[g].rows; }
  static std::vector<std::string> columns(GaugeSpec::Kind kind);
  // One gauge, evaluated now (tests).
  static std::vector<double> evaluate(const GaugeSpec& g, const Constants& c, const Particles& p);

 private:
  struct Gauge {
    GaugeSpec spec;
    std::unique_ptr<std::ofstream> file;
    std::vector<std::vector<double>> rows;
  };
  std::vector<Gauge> gauges_;
  std::vector<GaugeProbe> probes_;
  Constants constants_;
  ProbeContext context_;
  double interval_ = 0, next_ = 0;
};

}  // namespace shoal
