// Reading helpers shared by the DualSPHysics case reader's parts (case/dualsphysics_reader.cpp: constants,
// drawing, parameters; case/dualsphysics_special.cpp: motions, wave paddles, damping, gauges): errors that
// name the file, line and element, attribute checks, numbers and vectors.
#pragma once
#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "shoal/core/error.hpp"
#include "shoal/core/vec.hpp"

namespace shoal::dsph {

using tinyxml2::XMLElement;

// An element DualSPHysics' files switch off by a leading underscore (`<_hdp .../>`) is not read.
inline bool switched_off(const XMLElement* e) { return e->Name()[0] == '_'; }

inline std::string trim(std::string s) {
  const auto a = s.find_first_not_of(" \t\r\n"), b = s.find_last_not_of(" \t\r\n");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

inline bool parse_number(const std::string& text, double& x) {
  const std::string t = trim(text);
  char* end = nullptr;
  x = std::strtod(t.c_str(), &end);
  return !t.empty() && *end == '\0' && std::isfinite(x);
}

inline std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

struct Xml {
  std::string file;
  std::vector<std::string>* notes = nullptr;  // CaseSpec::notes

  [[noreturn]] void fail(const XMLElement* e, const std::string& msg, const std::string& hint = "") const {
    throw CaseError(file, e ? e->GetLineNum() : 0, e ? "<" + std::string(e->Name()) + ">" : "", msg, hint);
  }
  [[noreturn]] void unsupported(const XMLElement* e, const std::string& what) const {
    fail(e, "not supported in DualSPHysics cases yet: " + what,
         "write the case in Shoal's format (docs/xml-reference.md) or leave the element out");
  }
  void note(const XMLElement* e, const std::string& msg) const {
    notes->push_back("note: " + file + ":" + std::to_string(e->GetLineNum()) + ": <" + e->Name() + ">: " + msg);
  }
  void check_attributes(const XMLElement* e, std::vector<std::string> allowed) const {
    allowed.insert(allowed.end(), {"comment", "units_comment"});
    for (auto* a = e->FirstAttribute(); a; a = a->Next())
      if (std::find(allowed.begin(), allowed.end(), a->Name()) == allowed.end())
        fail(e, "unknown attribute '" + std::string(a->Name()) + "'", "known here: " + join(allowed));
  }
  // Every child (but switched-off ones) is one of `allowed`.
  void check_children(const XMLElement* e, const std::vector<std::string>& allowed) const {
    for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
      if (!switched_off(c) && std::find(allowed.begin(), allowed.end(), c->Name()) == allowed.end())
        fail(c, "unknown element inside <" + std::string(e->Name()) + ">", "known: " + join(allowed));
  }
  std::string text_of(const XMLElement* e, const char* attr) const {
    const char* v = e->Attribute(attr);
    if (!v) fail(e, std::string("missing attribute '") + attr + "'");
    return v;
  }
  double number(const XMLElement* e, const char* attr) const {
    double x = 0;
    if (!parse_number(text_of(e, attr), x))
      fail(e, std::string("attribute '") + attr + "': '" + e->Attribute(attr) + "' is not a number");
    if (std::abs(x) > 1e6) fail(e, std::string("attribute '") + attr + "' is beyond +-1e6", "write metres");
    return x;
  }
  // A number in [lo, hi]; `fallback` when the attribute is absent.
  double number_in(const XMLElement* e, const char* attr, double lo, double hi, double fallback) const {
    if (!e->Attribute(attr)) return fallback;
    const double x = number(e, attr);
    if (x < lo || x > hi)
      fail(e, std::string("attribute '") + attr + "' = " + e->Attribute(attr) + " is out of range",
           "give a value in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return x;
  }
  // <name value="..."/> below e: its value in [lo, hi], or `fallback` when the element is absent.
  double value_of(const XMLElement* e, const char* name, double lo, double hi, double fallback) const {
    const XMLElement* c = e->FirstChildElement(name);
    if (!c) return fallback;
    check_attributes(c, {"value"});
    if (!c->Attribute("value")) fail(c, "missing attribute 'value'");
    return number_in(c, "value", lo, hi, fallback);
  }
  Vec3d xyz(const XMLElement* e) const { return Vec3d(number(e, "x"), number(e, "y"), number(e, "z")); }
  // x, y, z each optional (0 when absent), as DualSPHysics' vectors of motions and gauges.
  Vec3d xyz_or_zero(const XMLElement* e) const {
    check_attributes(e, {"x", "y", "z"});
    return Vec3d(e->Attribute("x") ? number(e, "x") : 0.0, e->Attribute("y") ? number(e, "y") : 0.0,
                 e->Attribute("z") ? number(e, "z") : 0.0);
  }
  const XMLElement* child(const XMLElement* e, const char* name) const {
    const XMLElement* c = e->FirstChildElement(name);
    if (!c) fail(e, std::string("missing <") + name + ">");
    return c;
  }
  bool flag(const XMLElement* e, const char* attr) const {
    const char* v = e->Attribute(attr);
    if (!v) return false;
    const std::string t = v;
    if (t == "true" || t == "1") return true;
    if (t == "false" || t == "0") return false;
    fail(e, std::string("attribute '") + attr + "': '" + t + "' must be true or false");
  }
  // DualSPHysics' optional active="false" switches an element off.
  bool inactive(const XMLElement* e) const { return e->Attribute("active") && !flag(e, "active"); }
};

}  // namespace shoal::dsph
