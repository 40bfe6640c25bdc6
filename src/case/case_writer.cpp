#include "case/case_writer.hpp"

#include <charconv>
#include <sstream>

#include "case/lattice_drawing.hpp"
#include "shoal/core/error.hpp"

namespace shoal {

namespace {

// The shortest text that reads back as the same double.
std::string num(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

struct Writer {
  const CaseSpec& spec;
  std::ostringstream out;

  std::string vec(const Vec3d& v, bool keep_y = false) const {
    return spec.dim == 2 && !keep_y ? num(v.x) + " " + num(v.z) : num(v.x) + " " + num(v.y) + " " + num(v.z);
  }
  std::string attr(const char* name, const std::string& value) const {
    return std::string(" ") + name + "=\"" + escape(value) + "\"";
  }

  void parameters() {
    out << "  <parameters>\n";
    for (const auto& [key, v] : spec.params.all()) {
      if (!v.given || v.origin.rfind("auto", 0) == 0) continue;  // the auto rules are Shoal's too
      out << "    <parameter" << attr("key", key) << attr("value", v.text) << attr("comment", "from " + v.origin) << "/>\n";
    }
    out << "  </parameters>\n";
  }

  void motions() {
    if (spec.motions.empty()) return;
    out << "  <motions>\n";
    for (const auto& m : spec.motions) {
      if (m.kind == MotionSpec::Kind::Piston) {
        const PistonWave& w = m.piston;
        out << (w.flap ? "    <flap" : "    <piston") << attr("name", m.name)
            << (w.flap ? attr("hinge", vec(m.hinge)) : std::string()) << attr("height", num(w.height))
            << attr("period", num(w.period))
            << attr("depth", num(w.depth)) << attr("order", std::to_string(w.order)) << attr("phase", num(w.phase / kPi))
            << attr("start", num(w.start)) << attr("duration", num(w.duration)) << attr("ramp", num(w.ramp_periods))
            << (w.rampdown_periods > 0 ? attr("rampdown", num(w.rampdown_periods)) : std::string())
            << attr("gain", num(w.gain)) << attr("direction", vec(m.direction)) << attr("gravity", num(w.gravity)) << "/>\n";
      } else if (m.kind == MotionSpec::Kind::Spectral) {
        const SpectralWave& w = m.spectral;
        const bool focused = w.kind == SpectralWave::Kind::Focused;
        out << "    <piston" << attr("name", m.name) << attr("wave", focused ? "focused" : "irregular")
            << (focused ? attr("amplitude", num(w.crest)) : attr("height", num(w.hs))) << attr("period", num(w.tp))
            << attr("depth", num(w.depth))
            << attr("spectrum", w.spectrum == SpectralWave::Spectrum::Jonswap ? "jonswap" : "pierson-moskowitz");
        if (w.spectrum == SpectralWave::Spectrum::Jonswap) out << attr("peakcoef", num(w.gamma));
        out << attr("waves", std::to_string(w.components)) << attr("fmin", num(w.band_min())) << attr("fmax", num(w.band_max()))
            << attr("discretization", w.discretisation == SpectralWave::Discretisation::Regular ? "regular" : "random")
            << attr("randomseed", std::to_string(w.seed));
        if (focused) out << attr("xfocus", num(w.focus_x)) << attr("tfocus", num(w.focus_t));
        out << attr("start", num(w.start)) << attr("duration", num(w.duration)) << attr("ramptime", num(w.ramp_time))
            << attr("gain", num(w.gain)) << attr("direction", vec(m.direction)) << attr("gravity", num(w.gravity)) << "/>\n";
      } else if (m.kind == MotionSpec::Kind::Solitary) {
        const SolitaryWave& w = m.solitary;
        out << "    <piston" << attr("name", m.name) << attr("wave", "solitary") << attr("height", num(w.height))
            << attr("depth", num(w.depth)) << attr("start", num(w.start)) << attr("direction", vec(m.direction))
            << attr("gravity", num(w.gravity)) << "/>\n";
      } else if (m.kind == MotionSpec::Kind::Sinusoidal) {
        out << "    <sinusoidal" << attr("name", m.name) << attr("amplitude", vec(m.amplitude))
            << attr("frequency", num(m.frequency)) << attr("phase", num(m.phase / kPi)) << attr("start", num(m.start)) << "/>\n";
      } else if (m.kind == MotionSpec::Kind::Segments) {
        const MotionChain& c = m.chain;
        out << "    <chain" << attr("name", m.name) << attr("first", std::to_string(c.first)) << attr("start", num(c.start));
        if (c.finish > 0) out << attr("finish", num(c.finish));
        out << ">\n";
        for (const auto& v : c.movements) {
          const char* tag = v.kind == ChainMovement::Kind::Rect ? "rect" : v.kind == ChainMovement::Kind::Sine ? "sine" : "rest";
          out << "      <" << tag << attr("id", std::to_string(v.id));
          if (v.duration > 0) out << attr("duration", num(v.duration));
          if (v.next >= 0) out << attr("next", std::to_string(v.next));
          if (v.kind == ChainMovement::Kind::Rect) out << attr("velocity", vec(v.velocity));
          if (v.kind == ChainMovement::Kind::Sine)
            out << attr("amplitude", vec(v.amplitude)) << attr("frequency", vec(v.frequency)) << attr("phase", vec(v.phase));
          out << "/>\n";
        }
        out << "    </chain>\n";
      } else {
        throw CaseError(spec.file, m.src.line, "<timeseries>", "a motion from a file cannot be converted",
                        "write it in the converted case by hand");
      }
    }
    out << "  </motions>\n";
  }

  void geometry() {
    const GeometrySpec& g = spec.geometry;
    if (g.drawing.empty())
      throw CaseError(spec.file, 0, "", "the case is in Shoal's format already", "convert reads DualSPHysics cases");
    out << "  <geometry>\n    <domain" << attr("min", vec(g.domain.min)) << attr("max", vec(g.domain.max)) << "/>\n";
    const LatticeDrawing& d = g.drawing;
    out << "    <drawing" << attr("pointmin", vec(d.pointmin, true)) << attr("pointmax", vec(d.pointmax, true)) << ">\n";
    for (const auto& op : d.ops) {
      const char* kind = op.kind == DrawOp::Kind::Fluid ? "fluid" : op.kind == DrawOp::Kind::Bound ? "bound" : "void";
      out << "      <box" << attr("draw", kind) << attr("mk", std::to_string(op.mk)) << attr("min", vec(op.min, true))
          << attr("max", vec(op.max, true)) << (op.fill ? attr("seed", vec(op.seed, true)) : attr("faces", faces_text(op.faces)))
          << attr("comment", op.src.file + ":" + std::to_string(op.src.line)) << "/>\n";
    }
    for (const auto& [mk, index] : d.moving)
      out << "      <moving" << attr("mk", std::to_string(mk)) << attr("motion", spec.motions[std::size_t(index)].name) << "/>\n";
    out << "    </drawing>\n  </geometry>\n";
  }

  void damping() {
    if (spec.damping.empty()) return;
    out << "  <damping>\n";
    for (const auto& z : spec.damping)
      out << "    <zone" << attr("limitmin", vec(z.origin)) << attr("limitmax", vec(z.origin + z.normal * z.length))
          << attr("overlimit", num(z.overlimit)) << attr("redumax", num(z.redumax)) << attr("factor", vec(z.factor)) << "/>\n";
    out << "  </damping>\n";
  }

  void gauges() {
    const GaugeSet& s = spec.gauges;
    if (s.gauges.empty()) return;
    out << "  <gauges" << attr("interval", num(s.interval)) << ">\n";
    for (const auto& g : s.gauges) {
      const auto xy = [&] { return attr("x", num(g.point.x)) + (spec.dim == 3 ? attr("y", num(g.point.y)) : ""); };
      switch (g.kind) {
        case GaugeSpec::Kind::Elevation:
          out << "    <elevation" << attr("name", g.name) << xy() << attr("zmin", num(g.zmin)) << attr("zmax", num(g.zmax));
          if (g.dz > 0) out << attr("dz", num(g.dz));
          if (g.threshold > 0) out << attr("threshold", num(g.threshold));
          break;
        case GaugeSpec::Kind::Line:
          out << "    <line" << attr("name", g.name) << attr("from", vec(g.point)) << attr("to", vec(g.to));
          if (g.dz > 0) out << attr("dz", num(g.dz));
          if (g.threshold > 0) out << attr("threshold", num(g.threshold));
          break;
        case GaugeSpec::Kind::Velocity:
        case GaugeSpec::Kind::Pressure:
          out << "    <" << (g.kind == GaugeSpec::Kind::Velocity ? "velocity" : "pressure") << attr("name", g.name)
              << attr("point", vec(g.point));
          if (g.kind == GaugeSpec::Kind::Pressure && g.threshold > 0) out << attr("threshold", num(g.threshold));
          if (g.kind == GaugeSpec::Kind::Pressure && g.walls) out << attr("of", "walls");
          break;
        case GaugeSpec::Kind::MaxZ:
          out << "    <maxz" << attr("name", g.name) << xy();
          if (g.distlimit > 0) out << attr("distlimit", num(g.distlimit));
          break;
      }
      out << "/>\n";
    }
    out << "  </gauges>\n";
  }
};

}  // namespace

std::string write_shoal_case(const CaseSpec& spec) {
  Writer w{spec, {}};
  w.out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- Written by shoal convert from " << escape(spec.file)
        << " (docs/dualsphysics-cases.md).";
  for (const auto& n : spec.notes) {
    std::string t = n;
    for (std::size_t i; (i = t.find("--")) != std::string::npos;) t.replace(i, 2, "- -");  // (not inside a comment)
    w.out << "\n     " << t;
  }
  w.out << " -->\n<case" << w.attr("name", spec.name) << w.attr("dim", std::to_string(spec.dim)) << ">\n";
  w.parameters();
  w.motions();
  w.geometry();
  w.damping();
  w.gauges();
  w.out << "</case>\n";
  return w.out.str();
}

}  // namespace shoal
