// The one table of case parameters: names, types, defaults, ranges, units and help.
// The loader validates against it, `shoal check` prints from it and docs/xml-reference.md is generated
// from it (`shoal params --markdown`). Keys keep DualSPHysics' names wherever it has one.
#pragma once
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "shoal/core/vec.hpp"

namespace shoal {

enum class ParamType { Real, Int, Enum, Vec3, String };

struct ParamDef {
  std::string key;
  ParamType type;
  std::string default_value;  // "" means required
  double min = -1e300, max = 1e300;
  std::string units;
  std::string help;
  std::vector<std::pair<std::string, int>> choices;  // Enum: readable name -> DualSPHysics number
};

const std::vector<ParamDef>& parameter_table();
const ParamDef* find_parameter(const std::string& key);
// Closest known key by edit distance, for "did you mean" (empty if nothing is close).
std::string suggest_key(const std::string& key, const std::vector<std::string>& known);
std::vector<std::string> parameter_keys();
// DualSPHysics keys Shoal knows of but does not implement yet, with what to do instead.
std::string unsupported_reason(const std::string& key);

// Validated parameter values: every key of the table, parsed. Where a value came from is kept so that
// errors and `shoal check` can point at it.
struct ParamValue {
  double number = 0;  // Real, Int and Enum (the DualSPHysics number)
  Vec3d vec;          // Vec3
  std::string text;   // String, and the text as written
  bool given = false; // set by the case or --set (not a default)
  std::string origin; // "case.xml:12" or "--set"
};

class ParameterSet {
 public:
  // Parse `text` for `key`; throws CaseError naming origin on bad values.
  void set(const std::string& key, const std::string& text, const std::string& file, int line);
  void fill_defaults(const std::string& file);
  double number(const std::string& key) const;
  int integer(const std::string& key) const { return int(number(key)); }
  const Vec3d& vec(const std::string& key) const;
  const std::string& text(const std::string& key) const;
  bool given(const std::string& key) const;
  const ParamValue& value(const std::string& key) const;
  const std::map<std::string, ParamValue>& all() const { return values_; }

 private:
  std::map<std::string, ParamValue> values_;
};

}  // namespace shoal
