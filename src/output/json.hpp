// A minimal JSON writer for run.json (objects, arrays, strings, numbers, booleans), keys kept in
// insertion order.
#pragma once
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace shoal {

class Json {
 public:
  static Json object() { Json j; j.kind_ = Kind::Object; return j; }
  static Json array() { Json j; j.kind_ = Kind::Array; return j; }
  Json() = default;
  Json(const char* s) : kind_(Kind::Raw), raw_(quote(s)) {}
  Json(const std::string& s) : kind_(Kind::Raw), raw_(quote(s)) {}
  Json(bool b) : kind_(Kind::Raw), raw_(b ? "true" : "false") {}
  Json(double x) : kind_(Kind::Raw), raw_(number(x)) {}
  Json(int x) : kind_(Kind::Raw), raw_(std::to_string(x)) {}
  Json(long x) : kind_(Kind::Raw), raw_(std::to_string(x)) {}
  Json(unsigned long x) : kind_(Kind::Raw), raw_(std::to_string(x)) {}
  Json(unsigned x) : kind_(Kind::Raw), raw_(std::to_string(x)) {}

  Json& set(const std::string& key, Json value) { members_.emplace_back(key, std::move(value)); return *this; }
  Json& push(Json value) { members_.emplace_back("", std::move(value)); return *this; }
  std::string dump(int indent = 0) const {
    if (kind_ == Kind::Raw) return raw_;
    const bool obj = kind_ == Kind::Object;
    if (members_.empty()) return obj ? "{}" : "[]";
    const std::string pad(indent + 2, ' ');
    std::string s = obj ? "{\n" : "[\n";
    for (std::size_t i = 0; i < members_.size(); ++i) {
      s += pad;
      if (obj) s += quote(members_[i].first) + ": ";
      s += members_[i].second.dump(indent + 2);
      s += i + 1 < members_.size() ? ",\n" : "\n";
    }
    return s + std::string(indent, ' ') + (obj ? "}" : "]");
  }

 private:
  enum class Kind { Raw, Object, Array };
  static std::string number(double x) {
    if (!std::isfinite(x)) return "null";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", x);
    return buf;
  }
  static std::string quote(const std::string& s) {
    std::string q = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\') { q += '\\'; q += c; }
      else if (c == '\n') q += "\\n";
      else if (static_cast<unsigned char>(c) < 0x20) { char b[8]; std::snprintf(b, sizeof b, "\\u%04x", c); q += b; }
      else q += c;
    }
    return q + "\"";
  }
  Kind kind_ = Kind::Raw;
  std::string raw_ = "null";
  std::vector<std::pair<std::string, Json>> members_;
};

}  // namespace shoal
