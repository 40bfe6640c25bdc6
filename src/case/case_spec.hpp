// What a case file says, as plain validated data (SI units). Nothing downstream touches XML.
#pragma once
#include <string>
#include <vector>

#include "case/parameters.hpp"
#include "shoal/core/vec.hpp"

namespace shoal {

struct SourceRef {  // where a geometry item was written, for error messages
  std::string file;
  int line = 0;
};

struct BoxSpec {  // axis-aligned box [min, max]
  Vec3d min, max;
  SourceRef src;
};

// Walls drawn as `layers` layers of boundary particles around the interior box, outside it; the top
// is open unless closed_top.
struct TankSpec {
  BoxSpec interior;
  int layers = 1;
  bool closed_top = false;
};

struct GeometrySpec {
  BoxSpec domain;                  // particles leaving it are excluded
  std::vector<BoxSpec> fluid;      // filled with fluid on the lattice
  std::vector<TankSpec> tanks;     // walls
  std::vector<BoxSpec> solids;     // solid boxes filled with fixed boundary particles
};

struct CaseSpec {
  std::string file;  // path as given
  std::string name;
  int dim = 2;       // 2: x-z plane, 3
  ParameterSet params;
  GeometrySpec geometry;
};

}  // namespace shoal
