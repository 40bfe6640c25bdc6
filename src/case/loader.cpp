#include "case/loader.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "case/dualsphysics_reader.hpp"
#include "case/lattice_drawing.hpp"
#include "case/motion.hpp"
#include "shoal/core/error.hpp"

namespace shoal {

namespace {

constexpr double kMaxCoordinate = 1e6;  // m: a case beyond 1000 km of the origin is a unit mistake

using tinyxml2::XMLElement;

struct Reader {
  std::string file;
  int dim = 2;
  std::vector<MotionSpec> motions;

  [[noreturn]] void fail(const XMLElement* e, const std::string& msg, const std::string& hint = "") const {
    throw CaseError(file, e ? e->GetLineNum() : 0, e ? "<" + std::string(e->Name()) + ">" : "", msg, hint);
  }

  // The hint for a name that is not in `allowed`: the closest one, or the whole list.
  static std::string name_hint(const std::string& name, const std::vector<std::string>& allowed, const char* open,
                               const char* close) {
    const std::string guess = suggest_key(name, allowed);
    if (!guess.empty()) return std::string("did you mean ") + open + guess + close + "?";
    std::string list;
    for (const auto& k : allowed) list += std::string(list.empty() ? "" : ", ") + open + k + close;
    return "allowed: " + list;
  }
  static bool contains(const std::vector<std::string>& v, const std::string& x) {
    return std::find(v.begin(), v.end(), x) != v.end();
  }

  void check_attributes(const XMLElement* e, const std::vector<std::string>& allowed) const {
    for (auto* a = e->FirstAttribute(); a; a = a->Next())
      if (!contains(allowed, a->Name()))
        fail(e, "unknown attribute '" + std::string(a->Name()) + "'", name_hint(a->Name(), allowed, "'", "'"));
  }

  void check_children(const XMLElement* e, const std::vector<std::string>& allowed) const {
    for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
      if (!contains(allowed, c->Name()))
        throw CaseError(file, c->GetLineNum(), "<" + std::string(c->Name()) + ">",
                        "unknown element inside <" + std::string(e->Name()) + ">", name_hint(c->Name(), allowed, "<", ">"));
  }

  std::string required(const XMLElement* e, const char* attr) const {
    const char* v = e->Attribute(attr);
    if (!v) fail(e, std::string("missing attribute '") + attr + "'");
    return v;
  }

  // "x y z", or "x z" in 2D (any_y: a 2D drawing's boxes may reach across y, as DualSPHysics' do).
  Vec3d point(const XMLElement* e, const char* attr, bool any_y = false) const {
    const std::string text = required(e, attr);
    std::istringstream is(text);
    std::vector<double> c;
    std::string tok;
    while (is >> tok) {
      char* end = nullptr;
      const double x = std::strtod(tok.c_str(), &end);
      if (*end != '\0' || !std::isfinite(x))
        fail(e, std::string("attribute '") + attr + "': '" + text + "' is not a list of numbers");
      if (std::abs(x) > kMaxCoordinate)
        fail(e, std::string("attribute '") + attr + "': " + tok + " m is beyond +-1e6 m",
             "write coordinates in metres, within 1000 km of the origin");
      c.push_back(x);
    }
    if (dim == 2 && c.size() == 2) return Vec3d(c[0], 0, c[1]);
    if (c.size() != 3)
      fail(e, std::string("attribute '") + attr + "': expected 3 numbers 'x y z'" + (dim == 2 ? " or 2 'x z'" : ""),
           "got '" + text + "'");
    if (dim == 2 && c[1] != 0 && !any_y) fail(e, std::string("attribute '") + attr + "': y must be 0 in a 2D case");
    return Vec3d(c[0], c[1], c[2]);
  }

  BoxSpec box(const XMLElement* e) const {
    BoxSpec b;
    b.min = point(e, "min");
    b.max = point(e, "max");
    b.src = {file, e->GetLineNum()};
    const bool flat = b.max.x <= b.min.x || b.max.z <= b.min.z || (dim == 3 && b.max.y <= b.min.y);
    if (flat) fail(e, "max must be greater than min on every axis" + std::string(dim == 2 ? " (x and z)" : ""));
    return b;
  }

  int integer(const XMLElement* e, const char* attr, int def, int lo, int hi) const {
    const char* v = e->Attribute(attr);
    if (!v) return def;
    int x = 0;
    if (e->QueryIntAttribute(attr, &x) != tinyxml2::XML_SUCCESS)
      fail(e, std::string("attribute '") + attr + "': '" + v + "' is not an integer");
    if (x < lo || x > hi)
      fail(e, std::string("attribute '") + attr + "': " + v + " is out of range [" + std::to_string(lo) + ", " +
                  std::to_string(hi) + "]");
    return x;
  }

  double number(const XMLElement* e, const char* attr, double def, double lo, double hi, bool required = false) const {
    const char* v = e->Attribute(attr);
    if (!v) {
      if (required) fail(e, std::string("missing attribute '") + attr + "'");
      return def;
    }
    char* end = nullptr;
    const double x = std::strtod(v, &end);
    if (end == v || *end != '\0' || !std::isfinite(x))
      fail(e, std::string("attribute '") + attr + "': '" + v + "' is not a number");
    if (x < lo || x > hi) {
      std::ostringstream os;
      os << "attribute '" << attr << "': " << v << " is out of range [" << lo << ", " << hi << "]";
      fail(e, os.str());
    }
    return x;
  }

  std::string name_of(const XMLElement* e, const std::vector<std::string>& taken) const {
    const std::string n = required(e, "name");
    for (char ch : n)
      if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.'))
        fail(e, "attribute 'name': '" + n + "' may only hold letters, digits, '_', '-' and '.'", "it names a file");
    for (const auto& t : taken)
      if (t == n) fail(e, "the name '" + n + "' is used twice");
    return n;
  }

  void read_motions(const XMLElement* e) {
    check_attributes(e, {});
    check_children(e, {"piston", "flap", "sinusoidal", "timeseries", "chain"});
    std::vector<std::string> names;
    for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      MotionSpec m;
      m.name = name_of(c, names);
      names.push_back(m.name);
      m.src = {file, c->GetLineNum()};
      const std::string kind = c->Name();
      if (kind == "piston") {
        read_piston(c, m);
      } else if (kind == "flap") {
        read_flap(c, m);
      } else if (kind == "sinusoidal") {
        check_attributes(c, {"name", "amplitude", "frequency", "phase", "start", "comment"});
        m.kind = MotionSpec::Kind::Sinusoidal;
        m.amplitude = point(c, "amplitude");
        m.frequency = number(c, "frequency", 0, 0, 1e4, true);
        m.phase = number(c, "phase", 0, -100, 100) * kPi;
        m.start = number(c, "start", 0, 0, 1e7);
      } else if (kind == "chain") {
        read_chain(c, m);
      } else {
        check_attributes(c, {"name", "file", "comment"});
        m.kind = MotionSpec::Kind::TimeSeries;
        read_time_series(c, m);
      }
      motions.push_back(m);
    }
  }

  // <piston wave="regular|irregular|focused|solitary" ...>: the paddle's motion along `direction`
  // (include/shoal/physics/wavemaker.hpp, wave_spectrum.hpp, solitary_wave.hpp; docs/xml-reference.md).
  void read_piston(const XMLElement* c, MotionSpec& m) const {
    const std::string wave = c->Attribute("wave") ? c->Attribute("wave") : "regular";
    std::vector<std::string> attrs = {"name", "wave", "depth", "start", "direction", "gravity", "comment"};
    const std::vector<std::string> spectral = {"height", "period", "spectrum", "peakcoef", "waves", "fmin", "fmax",
                                               "randomseed", "discretization", "ramptime", "duration", "gain", "order"};
    if (wave == "regular")
      attrs.insert(attrs.end(), {"height", "period", "order", "phase", "duration", "ramp", "rampdown", "gain"});
    else if (wave == "irregular") attrs.insert(attrs.end(), spectral.begin(), spectral.end());
    else if (wave == "focused") {
      attrs.insert(attrs.end(), spectral.begin(), spectral.end());
      attrs.insert(attrs.end(), {"amplitude", "xfocus", "tfocus"});
      attrs.erase(std::find(attrs.begin(), attrs.end(), "height"));
    } else if (wave == "solitary") attrs.push_back("height");
    else fail(c, "attribute 'wave': '" + wave + "' is not a wave this piston makes", "regular, irregular, focused or solitary");
    check_attributes(c, attrs);
    check_children(c, {"awas"});
    const double depth = number(c, "depth", 0, 1e-4, 1e4, true), start = number(c, "start", 0, 0, 1e7);
    const double gravity = number(c, "gravity", 9.81, 0.01, 1e3);
    if (c->Attribute("direction")) m.direction = point(c, "direction");
    const double len = norm(m.direction);
    if (len == 0) fail(c, "attribute 'direction' must not be zero");
    m.direction = m.direction * (1.0 / len);
    if (wave == "regular") {
      read_regular(c, depth, start, gravity, false, m);
    } else if (wave == "solitary") {
      m.kind = MotionSpec::Kind::Solitary;
      SolitaryWave& w = m.solitary;
      w.height = number(c, "height", 0, 1e-6, 100, true);
      if (w.height > 0.6 * depth)
        fail(c, "a solitary wave of H/d = " + std::to_string(w.height / depth) + " breaks or is beyond Goring's method",
             "H/d up to 0.6");
      w.depth = depth;
      w.start = start;
      w.gravity = gravity;
      w.derive();
    } else {
      m.kind = MotionSpec::Kind::Spectral;
      read_spectral(c, wave == "focused", depth, start, gravity, m.spectral);
    }
    if (const XMLElement* a = c->FirstChildElement("awas")) {
      if (a->NextSiblingElement("awas")) fail(a->NextSiblingElement("awas"), "a second <awas> in one <piston>");
      read_awas(a, depth, start, gravity, m.absorption);
    }
  }

  // The regular-wave attributes of a <piston> or <flap> (include/shoal/physics/wavemaker.hpp).
  void read_regular(const XMLElement* c, double depth, double start, double gravity, bool flap, MotionSpec& m) const {
    m.kind = MotionSpec::Kind::Piston;
    PistonWave& w = m.piston;
    w.flap = flap;
    w.height = number(c, "height", 0, 1e-6, 100, true);
    w.period = number(c, "period", 0, 1e-3, 1e4, true);
    w.depth = depth;
    w.order = integer(c, "order", flap ? 1 : 2, 1, 2);
    if (flap && w.order != 1)
      fail(c, "second-order generation by a flap is not implemented", "order=\"1\" (or a piston for second order)");
    w.phase = number(c, "phase", 0, -100, 100) * kPi;  // given in units of pi
    w.start = start;
    w.duration = number(c, "duration", 0, 0, 1e7);
    w.ramp_periods = number(c, "ramp", 0, 0, 1e4);
    w.rampdown_periods = number(c, "rampdown", 0, 0, 1e4);
    if (w.rampdown_periods > 0 && w.duration <= 0)
      fail(c, "attribute 'rampdown' needs a 'duration' (the train it ends)", "give duration in seconds or drop rampdown");
    if (w.rampdown_periods > 0 && (w.ramp_periods + w.rampdown_periods) * w.period > w.duration)
      fail(c, "attribute 'duration' is shorter than the two ramps ((ramp + rampdown) period)",
           "lengthen duration or shorten the ramps");
    w.gain = number(c, "gain", 1, 0, 100);
    w.gravity = gravity;
    w.derive();
  }

  // <flap name hinge depth height period ...>: a flap hinged at the bottom turning about the horizontal axis
  // across `direction`, first-order regular waves (include/shoal/physics/wavemaker.hpp).
  void read_flap(const XMLElement* c, MotionSpec& m) const {
    if (const XMLElement* a = c->FirstChildElement("awas"))
      fail(a, "active absorption (<awas>) works with a <piston> only", "drop <awas> or use a piston");
    check_attributes(c, {"name", "hinge", "depth", "start", "direction", "gravity", "height", "period", "order",
                         "phase", "duration", "ramp", "rampdown", "gain", "comment"});
    check_children(c, {});
    const double depth = number(c, "depth", 0, 1e-4, 1e4, true), start = number(c, "start", 0, 0, 1e7);
    const double gravity = number(c, "gravity", 9.81, 0.01, 1e3);
    if (c->Attribute("direction")) m.direction = point(c, "direction");
    if (m.direction.z != 0 || norm(m.direction) == 0)
      fail(c, "attribute 'direction' of a flap must be horizontal and not zero", "e.g. direction=\"1 0 0\"");
    m.direction = m.direction * (1.0 / norm(m.direction));
    if (!c->Attribute("hinge")) fail(c, "missing attribute 'hinge'", "the point of the flap's axis on the bottom, x y z");
    m.hinge = point(c, "hinge");
    read_regular(c, depth, start, gravity, true, m);
  }

  // <awas offset zmin zmax gain filter drift start/>: active absorption (include/shoal/physics/wave_absorption.hpp).
  void read_awas(const XMLElement* a, double depth, double start, double gravity, WaveAbsorption& w) const {
    check_attributes(a, {"offset", "zmin", "zmax", "gain", "filter", "drift", "start", "comment"});
    w.on = true;
    w.offset = number(a, "offset", 0, 0, 100, true);
    w.zmin = number(a, "zmin", 0, -kMaxCoordinate, kMaxCoordinate, true);
    w.zmax = number(a, "zmax", 0, -kMaxCoordinate, kMaxCoordinate, true);
    if (w.zmax <= w.zmin) fail(a, "attribute 'zmax' must be above 'zmin'", "the gauge's line spans the surface's range");
    w.gain = number(a, "gain", 1, 0, 10);
    w.filter = number(a, "filter", 0.05, 0, 100);
    w.drift = number(a, "drift", 10, 0, 1e6);
    w.start = number(a, "start", start, 0, 1e7);
    w.depth = depth;
    w.gravity = gravity;
  }

  void read_spectral(const XMLElement* c, bool focused, double depth, double start, double gravity, SpectralWave& w) const {
    w.kind = focused ? SpectralWave::Kind::Focused : SpectralWave::Kind::Irregular;
    if (focused) w.crest = number(c, "amplitude", 0, 1e-6, 100, true);
    else w.hs = number(c, "height", 0, 1e-6, 100, true);
    w.tp = number(c, "period", 0, 1e-3, 1e4, true);
    const std::string spectrum = c->Attribute("spectrum") ? c->Attribute("spectrum") : "jonswap";
    if (spectrum == "jonswap") w.spectrum = SpectralWave::Spectrum::Jonswap;
    else if (spectrum == "pierson-moskowitz") w.spectrum = SpectralWave::Spectrum::PiersonMoskowitz;
    else fail(c, "attribute 'spectrum': '" + spectrum + "' is not a spectrum Shoal knows", "jonswap or pierson-moskowitz");
    if (c->Attribute("peakcoef") && w.spectrum != SpectralWave::Spectrum::Jonswap)
      fail(c, "attribute 'peakcoef' is JONSWAP's", "drop it, or write spectrum=\"jonswap\"");
    w.gamma = number(c, "peakcoef", 3.3, 1, 20);
    w.components = integer(c, "waves", 128, 1, 100000);
    w.fmin = number(c, "fmin", 0.5 / w.tp, 1e-6, 1e4);
    w.fmax = number(c, "fmax", 3 / w.tp, 1e-6, 1e4);
    if (w.fmax <= w.fmin) fail(c, "attribute 'fmax' must be above 'fmin'", "the band of frequencies made, Hz");
    if (1 / w.tp < w.fmin || 1 / w.tp > w.fmax)
      fail(c, "the peak frequency 1/period lies outside the band [fmin, fmax]", "widen the band");
    const std::string disc = c->Attribute("discretization") ? c->Attribute("discretization") : "regular";
    if (disc == "regular") w.discretisation = SpectralWave::Discretisation::Regular;
    else if (disc == "random") w.discretisation = SpectralWave::Discretisation::Random;
    else fail(c, "attribute 'discretization': '" + disc + "' is not one Shoal makes",
              "regular (equal bins, bin centres) or random (a random frequency in each bin)");
    w.seed = std::uint64_t(integer(c, "randomseed", 1, 0, 2147483647));
    if (integer(c, "order", 1, 1, 2) == 2)
      fail(c, "second-order generation of irregular and focused waves is not implemented yet", "order=\"1\"");
    w.ramp_time = number(c, "ramptime", 0, 0, 1e7);
    w.duration = number(c, "duration", 0, 0, 1e7);
    if (w.duration > 0 && w.duration < 2 * w.ramp_time)
      fail(c, "attribute 'duration' is shorter than the two ramps (2 ramptime)", "lengthen it or shorten ramptime");
    w.gain = number(c, "gain", 1, 0, 100);
    if (focused) {
      w.focus_x = number(c, "xfocus", 0, 0, 1e6, true);
      w.focus_t = number(c, "tfocus", 0, 0, 1e7, true);
      if (w.focus_t <= start + w.ramp_time)
        fail(c, "attribute 'tfocus' must come after start + ramptime", "the group must be made before it focuses");
    }
    w.depth = depth;
    w.start = start;
    w.gravity = gravity;
    w.derive();
  }

  // A chain of movements (a DualSPHysics <motion>, as `shoal convert` writes it): <chain name first start
  // finish> of <rest|rect|sine id duration next> (rect: velocity; sine: amplitude, frequency, phase in radians),
  // expanded up to TimeMax (read_motions comes after the parameters).
  double time_max = 0;
  void read_chain(const XMLElement* c, MotionSpec& m) const {
    check_attributes(c, {"name", "first", "start", "finish", "comment"});
    check_children(c, {"rest", "rect", "sine"});
    m.kind = MotionSpec::Kind::Segments;
    m.chain.first = integer(c, "first", 0, -1000000000, 1000000000);
    if (!c->Attribute("first")) fail(c, "missing attribute 'first'", "the id of the movement the chain starts with");
    m.chain.start = number(c, "start", 0, 0, 1e7);
    m.chain.finish = number(c, "finish", 0, 0, 1e7);
    if (m.chain.finish > 0 && m.chain.finish <= m.chain.start) fail(c, "attribute 'finish' must be after 'start'");
    for (auto* v = c->FirstChildElement(); v; v = v->NextSiblingElement()) {
      const std::string k = v->Name();
      ChainMovement mv;
      mv.line = v->GetLineNum();
      std::vector<std::string> attrs = {"id", "duration", "next", "comment"};
      if (k == "rect") attrs.push_back("velocity");
      if (k == "sine") attrs.insert(attrs.end(), {"amplitude", "frequency", "phase"});
      check_attributes(v, attrs);
      mv.kind = k == "rect" ? ChainMovement::Kind::Rect : k == "sine" ? ChainMovement::Kind::Sine : ChainMovement::Kind::Rest;
      mv.id = integer(v, "id", 0, -1000000000, 1000000000);
      if (!v->Attribute("id")) fail(v, "missing attribute 'id'");
      mv.duration = number(v, "duration", 0, 0, 1e7);
      mv.next = integer(v, "next", -1, -1, 1000000000);
      if (k == "rect") mv.velocity = point(v, "velocity");
      if (k == "sine") {
        mv.amplitude = point(v, "amplitude");
        mv.frequency = point(v, "frequency");
        if (v->Attribute("phase")) mv.phase = point(v, "phase");
      }
      for (const auto& o : m.chain.movements)
        if (o.id == mv.id) fail(v, "a second movement with id " + std::to_string(mv.id), "ids are unique in a chain");
      m.chain.movements.push_back(mv);
    }
    m.segments = expand_chain(m.chain, time_max, file, c->GetLineNum());
  }

  // CSV: a header row, then time_s, x_m, y_m, z_m (displacement from the initial position).
  void read_time_series(const XMLElement* c, MotionSpec& m) const {
    std::string path = required(c, "file");
    if (!path.empty() && path[0] != '/') {
      const auto slash = file.find_last_of('/');
      if (slash != std::string::npos) path = file.substr(0, slash + 1) + path;
    }
    std::ifstream in(path);
    if (!in) fail(c, "cannot read the motion file '" + path + "'", "the path is relative to the case file");
    std::string line;
    int row = 0;
    while (std::getline(in, line)) {
      ++row;
      if (line.empty() || line[0] == '#' || row == 1) continue;
      std::replace(line.begin(), line.end(), ',', ' ');
      std::istringstream is(line);
      double t, x, y, z;
      if (!(is >> t >> x >> y >> z))
        throw CaseError(path, row, "", "expected four numbers: time_s, x_m, y_m, z_m", "referenced by " + file);
      if (!m.times.empty() && t <= m.times.back())
        throw CaseError(path, row, "", "times must increase", "referenced by " + file);
      m.times.push_back(t);
      m.displacements.emplace_back(x, y, z);
    }
    if (m.times.size() < 2) fail(c, "the motion file '" + path + "' needs at least two rows of data");
  }

  void read_damping(const XMLElement* e, std::vector<DampingZone>& zones) const {
    check_attributes(e, {});
    check_children(e, {"zone"});
    for (auto* z = e->FirstChildElement("zone"); z; z = z->NextSiblingElement("zone")) {
      check_attributes(z, {"limitmin", "limitmax", "overlimit", "redumax", "factor", "comment"});
      DampingZone d;
      d.origin = point(z, "limitmin");
      const Vec3d to = point(z, "limitmax");
      d.length = norm(to - d.origin);
      if (d.length <= 0) fail(z, "limitmax must differ from limitmin");
      d.normal = (to - d.origin) * (1.0 / d.length);
      d.overlimit = number(z, "overlimit", 0, 0, 1e6);
      d.redumax = number(z, "redumax", 10, 0, 1e6);
      if (z->Attribute("factor")) d.factor = point(z, "factor");
      zones.push_back(d);
    }
  }

  void read_gauges(const XMLElement* e, GaugeSet& set) const {
    check_attributes(e, {"interval", "comment"});
    check_children(e, {"elevation", "velocity", "pressure", "maxz", "line"});
    set.interval = number(e, "interval", 0, 0, 1e6, true);
    std::vector<std::string> names;
    for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      GaugeSpec g;
      g.name = name_of(c, names);
      names.push_back(g.name);
      g.src = {file, c->GetLineNum()};
      const std::string kind = c->Name();
      if (kind == "elevation") {
        check_attributes(c, {"name", "x", "y", "zmin", "zmax", "dz", "threshold", "comment"});
        g.kind = GaugeSpec::Kind::Elevation;
        g.point = Vec3d(number(c, "x", 0, -1e7, 1e7, true), dim == 3 ? number(c, "y", 0, -1e7, 1e7, true) : 0.0, 0);
        g.zmin = number(c, "zmin", 0, -1e7, 1e7, true);
        g.zmax = number(c, "zmax", 0, -1e7, 1e7, true);
        if (g.zmax <= g.zmin) fail(c, "zmax must be above zmin");
        g.dz = number(c, "dz", 0, 0, 1e3);
        g.threshold = number(c, "threshold", 0, 0, 1);
      } else if (kind == "line") {
        check_attributes(c, {"name", "from", "to", "dz", "threshold", "comment"});
        g.kind = GaugeSpec::Kind::Line;
        g.point = point(c, "from");
        g.to = point(c, "to");
        if (norm(g.to - g.point) == 0) fail(c, "'from' and 'to' are the same point");
        g.dz = number(c, "dz", 0, 0, 1e3);
        g.threshold = number(c, "threshold", 0, 0, 1);
      } else if (kind == "velocity") {
        check_attributes(c, {"name", "point", "comment"});
        g.kind = GaugeSpec::Kind::Velocity;
        g.point = point(c, "point");
      } else if (kind == "pressure") {
        check_attributes(c, {"name", "point", "threshold", "of", "comment"});
        g.kind = GaugeSpec::Kind::Pressure;
        g.point = point(c, "point");
        g.threshold = number(c, "threshold", 0, 0, 1);
        const std::string of = c->Attribute("of") ? c->Attribute("of") : "fluid";
        if (of != "fluid" && of != "walls") fail(c, "attribute 'of': '" + of + "' must be 'fluid' or 'walls'");
        g.walls = of == "walls";
      } else {
        check_attributes(c, {"name", "x", "y", "distlimit", "comment"});
        g.kind = GaugeSpec::Kind::MaxZ;
        g.point = Vec3d(number(c, "x", 0, -1e7, 1e7, true), dim == 3 ? number(c, "y", 0, -1e7, 1e7, true) : 0.0, 0);
        g.distlimit = number(c, "distlimit", 0, 0, 1e3);
      }
      set.gauges.push_back(g);
    }
  }

  void parameters(const XMLElement* e, ParameterSet& params) const {
    check_attributes(e, {});
    check_children(e, {"parameter"});
    for (auto* p = e->FirstChildElement("parameter"); p; p = p->NextSiblingElement("parameter")) {
      check_attributes(p, {"key", "value", "comment", "units"});
      const std::string key = required(p, "key");
      const std::string value = required(p, "value");
      if (params.all().count(key) && params.value(key).given)
        fail(p, "parameter '" + key + "' is given twice", "first at " + params.value(key).origin);
      params.set(key, value, file, p->GetLineNum());
    }
  }

  void geometry(const XMLElement* e, GeometrySpec& g) const {  // after read_motions
    check_attributes(e, {});
    check_children(e, {"domain", "fluid", "tank", "solid", "slope", "drawing"});
    const XMLElement* domain = e->FirstChildElement("domain");
    if (!domain) fail(e, "missing <domain min=\"...\" max=\"...\"/>", "the box particles may not leave");
    if (domain->NextSiblingElement("domain")) fail(domain->NextSiblingElement("domain"), "only one <domain> allowed");
    check_attributes(domain, {"min", "max", "periodic", "comment"});
    g.domain = box(domain);
    if (const char* axes = domain->Attribute("periodic")) {
      std::istringstream in(axes);
      std::string a;
      while (in >> a) {
        const int axis = a == "x" ? 0 : a == "y" ? 1 : a == "z" ? 2 : -1;
        if (axis < 0) fail(domain, "attribute 'periodic': '" + a + "' is not an axis", "a list of x, y, z: periodic=\"x z\"");
        if (axis == 1 && dim == 2) fail(domain, "attribute 'periodic': a 2D case (x-z plane) cannot be periodic along y");
        if (g.periodic[axis]) fail(domain, "attribute 'periodic': axis " + a + " is given twice");
        g.periodic[axis] = true;
      }
    }
    for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string n = c->Name();
      if (n == "fluid") {
        check_attributes(c, {"min", "max", "velocity", "field", "amplitude", "comment"});
        FluidSpec f;
        static_cast<BoxSpec&>(f) = box(c);
        if (c->Attribute("velocity")) f.velocity = point(c, "velocity");
        const std::string field = c->Attribute("field") ? c->Attribute("field") : "uniform";
        if (field == "taylorgreen") {
          if (dim != 2) fail(c, "attribute 'field': the Taylor-Green field is 2D (x-z plane)");
          if (c->Attribute("velocity")) fail(c, "give either 'velocity' or field=\"taylorgreen\", not both");
          f.field = FluidSpec::Field::TaylorGreen;
          f.amplitude = number(c, "amplitude", 0, 0, 1e4, true);
        } else if (field != "uniform") {
          fail(c, "attribute 'field': '" + field + "' is not a field", "'uniform' (default) or 'taylorgreen'");
        } else if (c->Attribute("amplitude")) {
          fail(c, "attribute 'amplitude' belongs to field=\"taylorgreen\"");
        }
        g.fluid.push_back(f);
      } else if (n == "solid") {
        check_attributes(c, {"min", "max", "motion", "comment"});
        SolidSpec sol;
        sol.box = box(c);
        if (const char* m = c->Attribute("motion")) {
          for (std::size_t i = 0; i < motions.size(); ++i)
            if (motions[i].name == m) sol.motion = int(i);
          if (sol.motion < 0) {
            std::vector<std::string> names;
            for (const auto& mm : motions) names.push_back(mm.name);
            const std::string guess = suggest_key(m, names);
            fail(c, std::string("attribute 'motion': no motion named '") + m + "' in <motions>",
                 guess.empty() ? "define it in <motions> before <geometry>" : "did you mean '" + guess + "'?");
          }
        }
        g.solids.push_back(sol);
      } else if (n == "slope") {
        check_attributes(c, {"from", "to", "layers", "comment"});
        if (dim != 2) fail(c, "<slope> is 2D only");
        SlopeSpec sl;
        sl.from = point(c, "from");
        sl.to = point(c, "to");
        sl.layers = integer(c, "layers", 3, 1, 20);
        sl.src = {file, c->GetLineNum()};
        if (sl.to.x <= sl.from.x) fail(c, "'to' must lie at larger x than 'from'");
        g.slopes.push_back(sl);
      } else if (n == "tank") {
        check_attributes(c, {"min", "max", "layers", "top", "comment"});
        if (g.periodic[0] || g.periodic[1] || g.periodic[2])
          fail(c, "a <tank> draws walls across the periodic axes of <domain>",
               "draw the walls of a periodic case with <solid> boxes");
        TankSpec t;
        t.interior = box(c);
        t.layers = integer(c, "layers", 1, 1, 20);
        const std::string top = c->Attribute("top") ? c->Attribute("top") : "open";
        if (top != "open" && top != "closed") fail(c, "attribute 'top': '" + top + "' must be 'open' or 'closed'");
        t.closed_top = top == "closed";
        g.tanks.push_back(t);
      }
    }
    if (const XMLElement* d = e->FirstChildElement("drawing")) {
      if (!g.fluid.empty() || !g.tanks.empty() || !g.solids.empty() || !g.slopes.empty())
        fail(d, "a <drawing> draws the whole geometry", "leave out <fluid>, <tank>, <solid> and <slope>, or the drawing");
      if (d->NextSiblingElement("drawing")) fail(d->NextSiblingElement("drawing"), "only one <drawing> allowed");
      read_drawing(d, g.drawing);
      return;
    }
    if (g.fluid.empty()) fail(e, "no <fluid> box", "a case needs at least one fluid box");
  }

  // A drawing on a lattice (DualSPHysics' GenCase rule, case/lattice_drawing.hpp), as `shoal convert` writes
  // a DualSPHysics case: <drawing pointmin pointmax> of <box draw="fluid|bound|void" mk min max faces> in order,
  // and <moving mk motion> for the boundaries a motion moves.
  void read_drawing(const XMLElement* e, LatticeDrawing& d) const {
    check_attributes(e, {"pointmin", "pointmax", "comment"});
    check_children(e, {"box", "moving"});
    d.pointmin = point(e, "pointmin", true);
    d.pointmax = point(e, "pointmax", true);
    if (dim == 2 && d.pointmin.y != d.pointmax.y) fail(e, "a 2D drawing has pointmin.y == pointmax.y");
    d.src = {file, e->GetLineNum()};
    for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (std::string(c->Name()) == "moving") {
        check_attributes(c, {"mk", "motion", "comment"});
        const int mk = integer(c, "mk", 0, 0, 65535);
        const std::string name = required(c, "motion");
        int index = -1;
        for (std::size_t i = 0; i < motions.size(); ++i) if (motions[i].name == name) index = int(i);
        if (index < 0) fail(c, "attribute 'motion': no motion named '" + name + "' in <motions>");
        for (const auto& [m, i] : d.moving) if (m == mk) fail(c, "mk " + std::to_string(mk) + " moves already");
        d.moving.push_back({mk, index});
        continue;
      }
      check_attributes(c, {"draw", "mk", "min", "max", "faces", "seed", "comment"});
      DrawOp op;
      const std::string draw = required(c, "draw");
      if (draw == "fluid") op.kind = DrawOp::Kind::Fluid;
      else if (draw == "bound") op.kind = DrawOp::Kind::Bound;
      else if (draw == "void") op.kind = DrawOp::Kind::Void;
      else fail(c, "attribute 'draw': '" + draw + "' must be fluid, bound or void");
      op.mk = integer(c, "mk", 0, 0, 65535);
      op.min = point(c, "min", true);
      op.max = point(c, "max", true);
      if (op.max.x < op.min.x || op.max.y < op.min.y || op.max.z < op.min.z) fail(c, "max must not be below min");
      std::string bad;
      if (c->Attribute("faces") && !parse_faces(c->Attribute("faces"), op.faces, bad))
        fail(c, "attribute 'faces': '" + bad + "' is not a face", "solid, left, right, front, back, bottom, top, joined by |");
      if (c->Attribute("seed")) {
        if (c->Attribute("faces")) fail(c, "give 'faces' or 'seed' (a fill from that point), not both");
        op.fill = true;
        op.seed = point(c, "seed", true);
      }
      op.src = {file, c->GetLineNum()};
      d.ops.push_back(op);
    }
    if (d.ops.empty()) fail(e, "draws nothing", "add a <box draw=\"fluid\" .../>");
    for (const auto& [mk, i] : d.moving) {
      bool drawn = false;
      for (const auto& op : d.ops) drawn |= op.kind == DrawOp::Kind::Bound && op.mk == mk;
      if (!drawn) fail(e, "mk " + std::to_string(mk) + " moves, but no boundary box is drawn with it");
    }
  }
};

CaseSpec parse(tinyxml2::XMLDocument& doc, const std::string& file,
               const std::vector<std::pair<std::string, std::string>>& overrides) {
  if (is_dualsphysics_case(doc)) return read_dualsphysics_case(doc, file, overrides);
  Reader r;
  r.file = file;
  const XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "case")
    throw CaseError(file, root ? root->GetLineNum() : 0, "", "the root element must be <case>");
  r.check_attributes(root, {"name", "dim", "comment"});
  r.check_children(root, {"parameters", "motions", "geometry", "damping", "gauges"});
  CaseSpec spec;
  spec.file = file;
  spec.name = root->Attribute("name") ? root->Attribute("name") : "case";
  const std::string dim = r.required(root, "dim");
  if (dim != "2" && dim != "3") r.fail(root, "attribute 'dim': '" + dim + "' must be 2 or 3");
  spec.dim = r.dim = std::stoi(dim);

  const XMLElement* params = root->FirstChildElement("parameters");
  if (!params) r.fail(root, "missing <parameters>");
  r.parameters(params, spec.params);
  for (const auto& [key, value] : overrides) spec.params.set(key, value, "--set " + key, 0);
  spec.params.fill_defaults(file);

  r.time_max = spec.params.number("TimeMax");
  if (const XMLElement* m = root->FirstChildElement("motions")) r.read_motions(m);
  const XMLElement* geometry = root->FirstChildElement("geometry");
  if (!geometry) r.fail(root, "missing <geometry>");
  r.geometry(geometry, spec.geometry);
  spec.geometry.drawing.dp = spec.params.number("dp");
  spec.motions = r.motions;
  if (const XMLElement* d = root->FirstChildElement("damping")) r.read_damping(d, spec.damping);
  if (const XMLElement* g = root->FirstChildElement("gauges")) r.read_gauges(g, spec.gauges);
  for (const char* once : {"parameters", "motions", "geometry", "damping", "gauges"})
    if (const XMLElement* first = root->FirstChildElement(once))
      if (first->NextSiblingElement(once)) r.fail(first->NextSiblingElement(once), std::string("only one <") + once + "> allowed");
  return spec;
}

}  // namespace

std::pair<std::string, std::string> parse_override(const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size())
    throw CaseError("", 0, "--set", "'" + arg + "' is not key=value", "e.g. --set dp=0.01");
  return {arg.substr(0, eq), arg.substr(eq + 1)};
}

namespace {

constexpr std::size_t kMaxCaseBytes = std::size_t(64) << 20;  // a case file; long series go in their own files

// The line of the first byte that is not UTF-8 (XML's encoding), or 0 when the text is valid.
int first_bad_utf8_line(const std::string& s) {
  int line = 1;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c == '\n') ++line;
    int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
    if (c == 0xC0 || c == 0xC1 || c > 0xF4) extra = -1;  // overlong or beyond U+10FFFF
    if (extra < 0 || i + std::size_t(extra) >= s.size() + (extra == 0 ? 1 : 0)) return line;
    for (int k = 1; k <= extra; ++k)
      if ((static_cast<unsigned char>(s[i + std::size_t(k)]) >> 6) != 0x2) return line;
    i += std::size_t(extra) + 1;
  }
  return 0;
}

CaseSpec parse_text(const std::string& text, const std::string& name,
                    const std::vector<std::pair<std::string, std::string>>& overrides) {
  if (const int line = first_bad_utf8_line(text))
    throw CaseError(name, line, "", "the file is not UTF-8 text (a byte that UTF-8 does not allow)",
                    "save the case as UTF-8; names and comments may hold any UTF-8 character");
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
    throw CaseError(name, doc.ErrorLineNum(), "", std::string("malformed XML: ") + doc.ErrorName(),
                    "check the tags near that line");
  return parse(doc, name, overrides);
}

}  // namespace

CaseSpec load_case(const std::string& path, const std::vector<std::pair<std::string, std::string>>& overrides) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw CaseError(path, 0, "", "cannot read the file", "check the path and its permissions");
  const std::streamoff size = in.tellg();
  if (size < 0) throw CaseError(path, 0, "", "cannot read the file", "check the path and its permissions");
  if (std::size_t(size) > kMaxCaseBytes)
    throw CaseError(path, 0, "", "the file is " + std::to_string(std::size_t(size) >> 20) + " MiB; a case file is at most 64 MiB",
                    "is it the case file? motion and wave series go in their own files (file=\"...\")");
  in.seekg(0);
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_text(ss.str(), path, overrides);
}

CaseSpec load_case_from_string(const std::string& xml, const std::string& name,
                               const std::vector<std::pair<std::string, std::string>>& overrides) {
  return parse_text(xml, name, overrides);
}

}  // namespace shoal
