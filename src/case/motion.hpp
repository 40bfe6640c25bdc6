// Prescribed rigid motions of boundary blocks: displacement from the initial position and velocity at
// time t (absolute, so that nothing drifts over a long run).
#pragma once
#include <string>
#include <vector>

#include "case/case_spec.hpp"

namespace shoal {

struct BodyState {
  Vec3d displacement;
  Vec3d velocity;
};

BodyState evaluate_motion(const MotionSpec& m, double t);
// Warnings about a motion (e.g. outside Madsen's validity limit); empty if none.
std::vector<std::string> motion_warnings(const MotionSpec& m);

}  // namespace shoal
