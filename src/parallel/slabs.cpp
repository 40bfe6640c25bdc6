#include "parallel/slabs.hpp"

#include <algorithm>
#include <cmath>

namespace shoal {

namespace {
double coordinate(const Vec3d& p, int axis) { return axis == 0 ? p.x : axis == 1 ? p.y : p.z; }
}  // namespace

int Slabs::owner(double x) const { return int(std::upper_bound(cuts.begin(), cuts.end(), x) - cuts.begin()); }

void add_to_histogram(const std::vector<Vec3d>& pos, int axis, double lo, double hi, std::vector<std::uint64_t>& counts) {
  const long bins = long(counts.size());
  const double scale = double(bins) / (hi - lo);
  for (const auto& p : pos) {
    const double b = std::floor((coordinate(p, axis) - lo) * scale);
    const long k = b < 0 ? 0 : b >= double(bins) ? bins - 1 : long(b);
    ++counts[std::size_t(k)];
  }
}

bool balanced_slabs(const std::vector<std::uint64_t>& counts, double lo, double hi, int ranks, int axis, Slabs& out,
                    std::string& why) {
  std::uint64_t total = 0;
  for (auto c : counts) total += c;
  const std::size_t bins = counts.size();
  const double width = (hi - lo) / double(bins);
  Slabs s;
  s.axis = axis;
  std::uint64_t below = 0;  // particles in bins [0, b)
  std::size_t b = 0;
  std::uint64_t prev_below = 0;
  for (int k = 1; k < ranks; ++k) {
    const double target = double(total) * k / ranks;
    // The edge whose count below is nearest the target, above the previous cut.
    while (b < bins && double(below + counts[b]) <= target) below += counts[b++];
    std::size_t edge = b;
    std::uint64_t at = below;
    if (b < bins && double(below + counts[b]) - target < target - double(below)) {
      edge = b + 1;
      at = below + counts[b];
    }
    if (at <= prev_below || edge >= bins) {
      why = "the particles along the " + std::string(1, "xyz"[axis]) + " axis cannot be cut into " +
            std::to_string(ranks) + " slabs that each hold particles (slab " + std::to_string(k) + " would be empty)";
      return false;
    }
    s.cuts.push_back(lo + double(edge) * width);
    prev_below = at;
  }
  if (ranks > 1 && total - prev_below == 0) {
    why = "the last of " + std::to_string(ranks) + " slabs along " + std::string(1, "xyz"[axis]) + " would be empty";
    return false;
  }
  out = s;
  return true;
}

int slab_axis(const Vec3d& extent, const PeriodicBox& periodic, int dim) {
  int best = -1;
  double longest = -1;
  for (int a = 0; a < 3; ++a) {
    if (dim == 2 && a == 1) continue;
    const bool wraps = coordinate(periodic.len, a) > 0;
    const double e = coordinate(extent, a);
    if (!wraps && e > longest) { longest = e; best = a; }
  }
  return best;
}

double halo_width(double support, bool advanced_shifting) { return support * ((advanced_shifting ? 4 : 1) + 0.25); }

}  // namespace shoal
