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
#pragma once
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "case/case_spec.hpp"
#include "solver/particles.hpp"
#include "solver/setup.hpp"

namespace shoal {

class GaugeRecorder {
 public:
  // dir: the run directory (gauges/ is created in it); empty: keep rows in memory only.
  GaugeRecorder(const GaugeSet& set, const Constants& c, const std::string& dir);
  bool empty() const { return gauges_.empty(); }
  bool due(double t) const { return !gauges_.empty() && t >= next_ * (1 - 1e-12); }
  void sample(double t, const Particles& p);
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
  Constants constants_;
  double interval_ = 0, next_ = 0;
};

}  // namespace shoal
