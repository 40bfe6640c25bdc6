// A case written out in Shoal's own XML format (docs/xml-reference.md): what `shoal convert` makes of a
// DualSPHysics case definition, so that a user can go on in Shoal's format. Loading the written file gives
// the same case: the same parameters, motions (a DualSPHysics chain as <chain>, a wave paddle as <piston>),
// drawing, damping zones and gauges (tests/unit/test_convert.cpp).
#pragma once
#include <string>

#include "case/case_spec.hpp"

namespace shoal {

// Throws CaseError for what Shoal's format cannot hold as written (a motion from a time-series file keeps its
// file, which is not known here; Shoal's own geometry boxes: the input is in Shoal's format already).
std::string write_shoal_case(const CaseSpec& spec);

}  // namespace shoal
