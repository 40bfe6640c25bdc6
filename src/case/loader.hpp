// Reading a case XML file into a CaseSpec. Every error is a CaseError naming file, line and element.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "case/case_spec.hpp"

namespace shoal {

// overrides: key=value pairs from --set, applied after the file (they win).
CaseSpec load_case(const std::string& path, const std::vector<std::pair<std::string, std::string>>& overrides = {});
CaseSpec load_case_from_string(const std::string& xml, const std::string& name,
                               const std::vector<std::pair<std::string, std::string>>& overrides = {});
// "key=value" -> pair; throws CaseError on a malformed argument.
std::pair<std::string, std::string> parse_override(const std::string& arg);

}  // namespace shoal
