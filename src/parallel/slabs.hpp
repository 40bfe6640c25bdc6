// The space partition of a decomposed run: slabs along one axis, one per rank, cut so that each holds about the
// same number of particles (a histogram of the particles along the axis, summed over the ranks, so that no rank
// needs every position). Rank r owns [cut[r-1], cut[r]) (the first and last slabs are open); a particle exactly
// on a cut belongs to the slab above it. Pure functions: tests/unit/test_slabs.cpp.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "shoal/core/periodic_box.hpp"
#include "shoal/core/vec.hpp"

namespace shoal {

struct Slabs {
  int axis = 0;              // 0 x, 1 y, 2 z
  std::vector<double> cuts;  // ranks - 1 interior cuts, ascending

  int ranks() const { return int(cuts.size()) + 1; }
  // The rank whose slab holds coordinate x (along the axis).
  int owner(double x) const;
  // The ranks whose slab, widened by w on both sides, holds x: [first, last] (contiguous), this rank included.
  void near(double x, double w, int& first, int& last) const {
    first = owner(x - w);
    last = owner(x + w);
  }
};

// Particles per bin of `bins` equal bins over [lo, hi) along the axis (the coordinates outside go to the end
// bins), added to `counts` (sized bins).
void add_to_histogram(const std::vector<Vec3d>& pos, int axis, double lo, double hi, std::vector<std::uint64_t>& counts);

// Cuts at bin edges that split the histogram's particles into `ranks` parts as equal as the bins allow.
// Returns false (and says why in `why`) when some rank would be left with no particle.
bool balanced_slabs(const std::vector<std::uint64_t>& counts, double lo, double hi, int ranks, int axis, Slabs& out,
                    std::string& why);

// The axis to cut: the longest extent of the domain among the axes that are not periodic (2D: x or z).
// Returns -1 when every candidate axis is periodic.
int slab_axis(const Vec3d& extent, const PeriodicBox& periodic, int dim);

// How far around its slab a rank needs the particles of the others: the interaction's support, times the
// chain of passes that read their neighbours' results within one interaction (advanced shifting's free-surface
// pass: classify -> scan -> smooth -> the displacement an ALE neighbour reads, so 4 supports), plus what the
// particles can drift between two migrations (a quarter support: a step moves a particle by less than
// CFL h / 10).
double halo_width(double support, bool advanced_shifting);

}  // namespace shoal
