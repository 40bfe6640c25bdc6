// GPU benchmark (docs/performance.md): 3D dam break at about 1e5, 1e6 and 1e7 particles on the CUDA
// backend, with the 2-thread CPU backend on the same case for the ratio. Prints a markdown table; asserts
// nothing (times are never tested).
//   bench_cuda [max_particles]      (default 1.2e7)
// Per case: the force pass alone (equation of state + interaction kernel, CUDA events), the neighbour
// list (cell keys, radix sort, reorder), whole Symplectic steps (two interactions each), the mean number of
// neighbours inside 2h, and pair interactions per second.
#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "case/loader.hpp"
#include "neighbours/cell_list.hpp"
#include "solver/simulation.hpp"

using namespace shoal;

namespace {

// SPHERIC-like 3D dam break: a 1 x 1 x 0.5 m column in a 2 x 1 x 1 m tank (1 wall layer), h/dp = 1.5.
std::string dam_break_3d(double dp, const std::string& backend, const std::string& ddt) {
  return "<case name=\"DamBreak3DBench\" dim=\"3\"><parameters>"
         "<parameter key=\"dp\" value=\"" + std::to_string(dp) + "\"/><parameter key=\"hdp\" value=\"1.5\"/>"
         "<parameter key=\"Visco\" value=\"0.01\"/><parameter key=\"DensityDT\" value=\"" + ddt + "\"/>"
         "<parameter key=\"TimeMax\" value=\"1\"/><parameter key=\"TimeOut\" value=\"1\"/>"
         "<parameter key=\"backend\" value=\"" + backend + "\"/><parameter key=\"threads\" value=\"2\"/>"
         "</parameters><geometry>"
         "<domain min=\"-0.1 -0.1 -0.1\" max=\"2.1 1.1 1.1\"/><tank min=\"0 0 0\" max=\"2 1 1\" layers=\"1\"/>"
         "<fluid min=\"0 0 0\" max=\"1 1 0.5\"/></geometry></case>";
}

// Mean neighbours within 2h over a sample of fluid particles (every k-th), brute force over the cell list.
double mean_neighbours(const Particles& p, double h) {
  CellList cl;
  Vec3d lo(1e30, 1e30, 1e30), hi(-1e30, -1e30, -1e30);
  for (const auto& x : p.pos) {
    lo = Vec3d(std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z));
    hi = Vec3d(std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z));
  }
  cl.configure(lo, hi, 2 * h, 3);
  std::vector<std::uint32_t> order;
  cl.build(p.pos, order);
  std::vector<Vec3d> sorted(p.size());
  for (std::size_t i = 0; i < order.size(); ++i) sorted[i] = p.pos[order[i]];
  cl.build(sorted, order);
  const std::size_t stride = std::max<std::size_t>(1, p.size() / 20000);
  double pairs = 0, samples = 0;
  for (std::size_t a = 0; a < sorted.size(); a += stride) {
    cl.for_each_neighbour_range(sorted[a], [&](std::uint32_t f, std::uint32_t l, const Vec3d&) {
      for (std::uint32_t b = f; b < l; ++b) {
        const double r2 = norm2(sorted[a] - sorted[b]);
        pairs += r2 > 1e-18 && r2 <= 4 * h * h;
      }
    });
    ++samples;
  }
  return pairs / samples;
}

}  // namespace

int main(int argc, char** argv) {
  const double max_particles = argc > 1 ? std::atof(argv[1]) : 1.2e7;
  std::printf("| particles | DensityDT | neighbours | force pass GPU (ms) | neighbour list GPU (ms) | step GPU (ms) | "
              "particle-steps/s GPU | interactions/s GPU | force pass CPU 2 threads (ms) | GPU/CPU force pass |\n"
              "|---|---|---|---|---|---|---|---|---|---|\n");
  for (double dp : {0.0171, 0.00794, 0.00368}) {
    const double estimate = 0.5 / (dp * dp * dp) * 1.15;
    if (estimate > max_particles) break;
    for (const std::string ddt : {"none", "fourtakas"}) {
      Simulation gpu(load_case_from_string(dam_break_3d(dp, "cuda", ddt), "bench3d.xml"));
      const std::size_t n = gpu.initial_particles().size();
      const int repeats = n > 5e6 ? 10 : 30;
      const InteractionTimes g = gpu.time_interaction(repeats);
      RunOptions opt;
      opt.max_steps = n > 5e6 ? 10 : 40;
      opt.quiet = true;
      const RunSummary s = gpu.run(opt);
      const double step_s = s.wall_s / double(s.steps);
      const double nb = mean_neighbours(gpu.initial_particles(), gpu.setup().constants.h);
      double cpu_ms = 0;
      if (n < 2e6) {
        Simulation cpu(load_case_from_string(dam_break_3d(dp, "cpu", ddt), "bench3d.xml"));
        cpu_ms = 1e3 * cpu.time_interaction(n > 5e5 ? 2 : 5).forces_s;
      }
      char cpu_col[64] = "-", ratio_col[64] = "-";
      if (cpu_ms > 0) {
        std::snprintf(cpu_col, sizeof cpu_col, "%.1f", cpu_ms);
        std::snprintf(ratio_col, sizeof ratio_col, "%.0f", cpu_ms / (1e3 * g.forces_s));
      }
      std::printf("| %zu | %s | %.1f | %.3f | %.3f | %.3f | %.3g | %.3g | %s | %s |\n", n, ddt.c_str(), nb,
                  1e3 * g.forces_s, 1e3 * g.sort_s, 1e3 * step_s, double(n) / step_s, double(n) * nb / g.forces_s,
                  cpu_col, ratio_col);
      std::fflush(stdout);
    }
  }
  return 0;
}
