#include "case/loader.hpp"

#include <tinyxml2.h>

#include <fstream>
#include <set>
#include <sstream>

#include "shoal/core/error.hpp"

namespace shoal {

namespace {

using tinyxml2::XMLElement;

struct Reader {
  std::string file;
  int dim = 2;

  [[noreturn]] void fail(const XMLElement* e, const std::string& msg, const std::string& hint = "") const {
    throw CaseError(file, e ? e->GetLineNum() : 0, e ? "<" + std::string(e->Name()) + ">" : "", msg, hint);
  }

  void check_attributes(const XMLElement* e, const std::vector<std::string>& allowed) const {
    for (auto* a = e->FirstAttribute(); a; a = a->Next()) {
      const std::string name = a->Name();
      bool ok = false;
      for (const auto& k : allowed) ok = ok || k == name;
      if (!ok) {
        const std::string guess = suggest_key(name, allowed);
        std::string list;
        for (const auto& k : allowed) list += std::string(list.empty() ? "" : ", ") + k;
        fail(e, "unknown attribute '" + name + "'",
             guess.empty() ? "allowed: " + list : "did you mean '" + guess + "'?");
      }
    }
  }

  void check_children(const XMLElement* e, const std::vector<std::string>& allowed) const {
    for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string name = c->Name();
      bool ok = false;
      for (const auto& k : allowed) ok = ok || k == name;
      if (!ok) {
        const std::string guess = suggest_key(name, allowed);
        std::string list;
        for (const auto& k : allowed) list += std::string(list.empty() ? "" : ", ") + "<" + k + ">";
        throw CaseError(file, c->GetLineNum(), "<" + name + ">", "unknown element inside <" + std::string(e->Name()) + ">",
                        guess.empty() ? "allowed: " + list : "did you mean <" + guess + ">?");
      }
    }
  }

  std::string required(const XMLElement* e, const char* attr) const {
    const char* v = e->Attribute(attr);
    if (!v) fail(e, std::string("missing attribute '") + attr + "'");
    return v;
  }

  // "x y z", or "x z" in 2D.
  Vec3d point(const XMLElement* e, const char* attr) const {
    const std::string text = required(e, attr);
    std::istringstream is(text);
    std::vector<double> c;
    std::string tok;
    while (is >> tok) {
      char* end = nullptr;
      const double x = std::strtod(tok.c_str(), &end);
      if (*end != '\0') fail(e, std::string("attribute '") + attr + "': '" + text + "' is not a list of numbers");
      c.push_back(x);
    }
    if (dim == 2 && c.size() == 2) return Vec3d(c[0], 0, c[1]);
    if (c.size() != 3)
      fail(e, std::string("attribute '") + attr + "': expected 3 numbers 'x y z'" + (dim == 2 ? " or 2 'x z'" : ""),
           "got '" + text + "'");
    if (dim == 2 && c[1] != 0) fail(e, std::string("attribute '") + attr + "': y must be 0 in a 2D case");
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

  void geometry(const XMLElement* e, GeometrySpec& g) const {
    check_attributes(e, {});
    check_children(e, {"domain", "fluid", "tank", "solid"});
    const XMLElement* domain = e->FirstChildElement("domain");
    if (!domain) fail(e, "missing <domain min=\"...\" max=\"...\"/>", "the box particles may not leave");
    if (domain->NextSiblingElement("domain")) fail(domain->NextSiblingElement("domain"), "only one <domain> allowed");
    check_attributes(domain, {"min", "max"});
    g.domain = box(domain);
    for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string n = c->Name();
      if (n == "fluid") {
        check_attributes(c, {"min", "max", "comment"});
        g.fluid.push_back(box(c));
      } else if (n == "solid") {
        check_attributes(c, {"min", "max", "comment"});
        g.solids.push_back(box(c));
      } else if (n == "tank") {
        check_attributes(c, {"min", "max", "layers", "top", "comment"});
        TankSpec t;
        t.interior = box(c);
        t.layers = integer(c, "layers", 1, 1, 20);
        const std::string top = c->Attribute("top") ? c->Attribute("top") : "open";
        if (top != "open" && top != "closed") fail(c, "attribute 'top': '" + top + "' must be 'open' or 'closed'");
        t.closed_top = top == "closed";
        g.tanks.push_back(t);
      }
    }
    if (g.fluid.empty()) fail(e, "no <fluid> box", "a case needs at least one fluid box");
  }
};

CaseSpec parse(tinyxml2::XMLDocument& doc, const std::string& file,
               const std::vector<std::pair<std::string, std::string>>& overrides) {
  Reader r{file, 2};
  const XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "case")
    throw CaseError(file, root ? root->GetLineNum() : 0, "", "the root element must be <case>");
  r.check_attributes(root, {"name", "dim", "comment"});
  r.check_children(root, {"parameters", "geometry"});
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

  const XMLElement* geometry = root->FirstChildElement("geometry");
  if (!geometry) r.fail(root, "missing <geometry>");
  r.geometry(geometry, spec.geometry);
  return spec;
}

}  // namespace

std::pair<std::string, std::string> parse_override(const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size())
    throw CaseError("", 0, "--set", "'" + arg + "' is not key=value", "e.g. --set dp=0.01");
  return {arg.substr(0, eq), arg.substr(eq + 1)};
}

CaseSpec load_case(const std::string& path, const std::vector<std::pair<std::string, std::string>>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CaseError(path, 0, "", "cannot read the file", "check the path and its permissions");
  std::stringstream ss;
  ss << in.rdbuf();
  tinyxml2::XMLDocument doc;
  const std::string text = ss.str();
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
    throw CaseError(path, doc.ErrorLineNum(), "", std::string("malformed XML: ") + doc.ErrorName(),
                    "check the tags near that line");
  return parse(doc, path, overrides);
}

CaseSpec load_case_from_string(const std::string& xml, const std::string& name,
                               const std::vector<std::pair<std::string, std::string>>& overrides) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw CaseError(name, doc.ErrorLineNum(), "", std::string("malformed XML: ") + doc.ErrorName());
  return parse(doc, name, overrides);
}

}  // namespace shoal
