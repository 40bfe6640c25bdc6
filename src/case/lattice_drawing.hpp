// A drawing on a lattice, the way DualSPHysics' GenCase places particles: nodes at pointmin + k dp up to
// pointmax; each command draws fluid, boundary or void onto the nodes of a box, later commands over earlier
// ones. A box covers the nodes from floor(t_min + 1/2) to floor(t_max + 1/2) on each axis, t = (x - pointmin)/dp;
// a face is the first or last layer of that range. This rule reproduces the particle counts GenCase gives for
// DualSPHysics 5.4's two dam-break examples (21,001 in 2D; 171,496 and 1,422,384 = 193,984 + 1,228,400 in 3D),
// measured with the peer's GenCase (../shared/dualsphysics-cases/README.md); the rule itself is inferred from
// those counts, GenCase's source being closed.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "case/case_spec.hpp"

namespace shoal {

// What each node holds after every command: the index of the op that drew it last, or -1 (nothing, or void).
struct LatticeNodes {
  long n[3] = {0, 0, 0};
  std::vector<std::uint16_t> owner;  // at i + n0 (j + n1 k): 1 + the op's index, 0 for nothing (2 bytes a node)
  Vec3d node(long i, long j, long k, const LatticeDrawing& d) const {
    return Vec3d(d.pointmin.x + double(i) * d.dp, d.pointmin.y + double(j) * d.dp, d.pointmin.z + double(k) * d.dp);
  }
  std::int32_t at(long i, long j, long k) const { return std::int32_t(owner[std::size_t(i + n[0] * (j + n[1] * k))]) - 1; }
};

// Nodes along one axis from a to b (inclusive): floor((b - a)/dp + 1e-9) + 1.
long lattice_nodes(double a, double b, double dp);
// dp is taken from the drawing (a --set dp changes it before this is called). Throws CaseError (naming the
// first op's file) when the lattice would exceed `max_nodes` (5e8 nodes: 1 GB) or there are over 65,535 ops.
LatticeNodes rasterize(const LatticeDrawing& d, double max_nodes = 5e8);

// The extent of what was drawn (fluid and boundary nodes) and of the fluid alone, for the domain and hswl.
struct DrawnExtent {
  Vec3d min{1e300, 1e300, 1e300}, max{-1e300, -1e300, -1e300};
  Vec3d fluid_min{1e300, 1e300, 1e300}, fluid_max{-1e300, -1e300, -1e300};
  long fluid = 0, bound = 0;
};
DrawnExtent drawn_extent(const LatticeDrawing& d, const LatticeNodes& nodes);

// "bottom | left | right", "solid", "all": the faces of a box (BoxFaces); false on a word that is not a face
// (`bad` names it) or on no face at all. faces_text writes a mask back in that form.
bool parse_faces(const std::string& text, unsigned& faces, std::string& bad);
std::string faces_text(unsigned faces);

}  // namespace shoal
