// Leading edge of a dam-break surge: the largest x (or smallest, for a surge running towards -x) of a
// fluid particle that belongs to the connected body of water, i.e. has at least `min_neighbours` fluid
// particles within `radius`. Detached droplets ahead of the front do not count, as in the experiments
// (Koshizuka & Oka 1996 measured the front of the connected water).
#pragma once
#include "model/particles.hpp"

namespace shoal {

double surge_front_x(const Particles& p, double radius, int min_neighbours = 2);

}  // namespace shoal
