// Constants and formulation derived from a CaseSpec: the run-time choices, checked for consistency.
#pragma once
#include "case/case_spec.hpp"
#include "model/setup.hpp"

namespace shoal {

SimulationSetup make_setup(const CaseSpec& spec);

}  // namespace shoal
