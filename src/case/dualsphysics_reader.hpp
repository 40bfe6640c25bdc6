// DualSPHysics case definitions (`*_Def.xml`: <case><casedef>...</casedef><execution>...</execution></case>)
// read into Shoal's CaseSpec: the constants with their `auto` rules, the lattice and its drawing commands,
// the execution parameters and the simulation domain. What Shoal cannot do yet is refused (exit 2) with the
// file, line and element; what it can leave out without changing the physics is listed in CaseSpec::notes.
// The format's facts come from DualSPHysics 5.4's format files (../shared/dualsphysics-cases/);
// docs/dualsphysics-cases.md says what is read and what is refused.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "case/case_spec.hpp"

namespace tinyxml2 {
class XMLDocument;
}

namespace shoal {

// Whether the document is a DualSPHysics case definition (its root <case> holds a <casedef>).
bool is_dualsphysics_case(const tinyxml2::XMLDocument& doc);

CaseSpec read_dualsphysics_case(const tinyxml2::XMLDocument& doc, const std::string& file,
                                const std::vector<std::pair<std::string, std::string>>& overrides);

// "default", "default + 50%", "default - 10%", "default-1", "2.5": a bound of <simulationdomain> along an axis
// whose drawn particles span [lo, hi]; `upper` picks hi as the default. A percentage is of hi - lo. Returns
// false on a text it does not know.
bool domain_bound(const std::string& text, double lo, double hi, bool upper, double& out);

}  // namespace shoal
