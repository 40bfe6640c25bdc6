// The parts of a DualSPHysics case definition that move walls, absorb waves and measure:
//   <casedef><motion>       each <objreal ref="MK"> becomes a motion of the boundary drawn with mk MK: a chain of
//                           movements from <begin mov start finish> (mvrect, mvrectsinu, wait, mvnull; `next`
//                           chains them, in loops too), expanded into time segments up to TimeMax;
//   <execution><special>    <wavepaddles><piston> (regular waves, first or second order) takes over the motion of
//                           its mkbound; <damping><dampingzone> becomes a damping zone; <gauges> velocity, swl
//                           (vertical lines) and maxz become Shoal's gauges.
// Anything else is refused with file:line and what to do (docs/dualsphysics-cases.md).
#pragma once
#include <map>

#include "case/case_spec.hpp"
#include "case/dsph_xml.hpp"

namespace shoal::dsph {

// Motions by boundary mk (the mk of <setmkbound>).
std::map<int, MotionSpec> read_motions(const Xml& x, const XMLElement* motion, double time_max);

struct SpecialContext {
  double dp = 0, rho0 = 1000, gravity = 9.81, time_out = 0;
  int dim = 2;
};

// Wave paddles replace (or add) the motion of their mk; damping zones and gauges go into `spec`.
void read_special(const Xml& x, const XMLElement* special, const SpecialContext& c,
                  std::map<int, MotionSpec>& motions, CaseSpec& spec);

}  // namespace shoal::dsph
