// Benchmarks of the CPU backend; they print tables and never assert times (docs/performance.md).
//   bench_forces throughput   particle-steps/s and pair interactions/s, 2D dam break (the peer's set-up:
//                             Verlet, Wendland, h/dp 1.414, artificial viscosity 0.02, Fourtakas 0.1,
//                             CFL 0.2, one wall layer) at three resolutions, 1 and 2 threads
//   bench_forces terms        cost of each term: the force interaction alone, per option
//   bench_forces ddt-off      the force interaction with DensityDT=none (also built as
//                             bench_forces_without_ddt_code, where the density-diffusion code is removed
//                             from the source by the preprocessor: compare the two)
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "case/loader.hpp"
#include "neighbours/cell_list.hpp"
#include "solver/simulation.hpp"

using namespace shoal;

namespace {

std::string dam_break_case(double dp) {
  return "<case name=\"DamBreakBench\" dim=\"2\"><parameters>"
         "<parameter key=\"dp\" value=\"" + std::to_string(dp) + "\"/><parameter key=\"hdp\" value=\"1.4142\"/>"
         "<parameter key=\"StepAlgorithm\" value=\"verlet\"/><parameter key=\"Visco\" value=\"0.02\"/>"
         "<parameter key=\"DensityDT\" value=\"fourtakas\"/><parameter key=\"TimeMax\" value=\"2\"/>"
         "<parameter key=\"TimeOut\" value=\"0.01\"/></parameters><geometry>"
         "<domain min=\"-0.1 -0.1\" max=\"4.1 3.5\"/><tank min=\"0 0\" max=\"4 3\" layers=\"1\"/>"
         "<fluid min=\"0 0\" max=\"1 2\"/></geometry></case>";
}

double pairs_per_particle(const Particles& p, double h, int dim) {
  CellList cl;
  Vec3d lo(1e30, 1e30, 1e30), hi(-1e30, -1e30, -1e30);
  for (const auto& x : p.pos) {
    lo = Vec3d(std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z));
    hi = Vec3d(std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z));
  }
  cl.configure(lo, hi, 2 * h, dim);
  std::vector<std::uint32_t> order;
  cl.build(p.pos, order);
  std::vector<Vec3d> sorted;
  for (auto i : order) sorted.push_back(p.pos[i]);
  cl.build(sorted, order);
  double pairs = 0;
  for (const auto& x : sorted)
    cl.for_each_neighbour_range(x, [&](std::uint32_t f, std::uint32_t l, const Vec3d&) {
      for (std::uint32_t b = f; b < l; ++b) {
        const double r2 = norm2(x - sorted[b]);
        pairs += r2 > 1e-18 && r2 <= 4 * h * h;
      }
    });
  return pairs / double(p.size());
}

void throughput() {
  std::printf("| dp (m) | particles | threads | steps | wall (s) | particle-steps/s | interactions/s | neighbours |\n"
              "|---|---|---|---|---|---|---|---|\n");
  for (double dp : {0.02, 0.01, 0.005}) {
    for (int threads : {1, 2}) {
      omp_set_num_threads(threads);
      Simulation sim(load_case_from_string(dam_break_case(dp), "bench.xml", {{"threads", std::to_string(threads)}}));
      RunOptions opt;
      opt.max_steps = dp >= 0.02 ? 3000 : dp >= 0.01 ? 1500 : 400;
      const RunSummary s = sim.run(opt);
      const double nb = pairs_per_particle(sim.particles(), sim.setup().constants.h, 2);
      std::printf("| %.3f | %zu | %d | %ld | %.2f | %.3g | %.3g | %.1f |\n", dp, s.particles_initial, threads, s.steps,
                  s.wall_s, s.particle_steps_per_s(), s.particle_steps_per_s() * nb, nb);
      std::fflush(stdout);
    }
  }
}

double interaction_time(const std::vector<std::pair<std::string, std::string>>& set, int repeats) {
  std::vector<std::pair<std::string, std::string>> all = set;
  Simulation sim(load_case_from_string(dam_break_case(0.01), "bench.xml", all));
  RunOptions opt;
  opt.max_steps = repeats;
  const RunSummary s = sim.run(opt);
  return s.wall_s / double(s.steps);
}

void terms() {
  // Each variant's whole Verlet step (sort, EOS, forces, update) from the same initial state; rounds are
  // interleaved (ABC..ABC..) and the best round is kept, so that load changes hit every variant alike.
  const int n = 300, rounds = 3;
  const std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>> variants = {
      {"DensityDT=none", {{"DensityDT", "none"}}},
      {"DensityDT=molteni", {{"DensityDT", "molteni"}}},
      {"DensityDT=fourtakas", {{"DensityDT", "fourtakas"}}},
      {"DensityDT=fourtakasfull", {{"DensityDT", "fourtakasfull"}}},
      {"ViscoTreatment=laminar", {{"DensityDT", "none"}, {"ViscoTreatment", "laminar"}, {"Visco", "1e-6"}}},
      {"Kernel=cubic", {{"DensityDT", "none"}, {"Kernel", "cubic"}}},
      {"StepAlgorithm=symplectic", {{"DensityDT", "none"}, {"StepAlgorithm", "symplectic"}}},
      {"Shifting=nofixed", {{"DensityDT", "none"}, {"Shifting", "nofixed"}}},
      {"symplectic + DivCleanKp=10", {{"DensityDT", "none"}, {"StepAlgorithm", "symplectic"}, {"DivCleanKp", "10"}}},
      {"symplectic + Shifting=advanced", {{"DensityDT", "none"}, {"StepAlgorithm", "symplectic"}, {"Shifting", "advanced"}}},
      {"symplectic + advanced + ShiftAdvALE=1",
       {{"DensityDT", "none"}, {"StepAlgorithm", "symplectic"}, {"Shifting", "advanced"}, {"ShiftAdvALE", "1"}}},
      {"symplectic + advanced + ALE + ShiftAdvNCPress=1",
       {{"DensityDT", "none"}, {"StepAlgorithm", "symplectic"}, {"Shifting", "advanced"}, {"ShiftAdvALE", "1"},
        {"ShiftAdvNCPress", "1"}}},
  };
  interaction_time(variants[0].second, 100);  // warm-up: threads, page faults, clocks
  std::vector<double> best(variants.size(), 1e30);
  for (int r = 0; r < rounds; ++r)
    for (std::size_t v = 0; v < variants.size(); ++v) best[v] = std::min(best[v], interaction_time(variants[v].second, n));
  std::printf("| variant (dp 0.01, 21,002 particles, Verlet unless named) | ms per step | ratio to DensityDT=none |\n|---|---|---|\n");
  for (std::size_t v = 0; v < variants.size(); ++v)
    std::printf("| %s | %.3f | %.3f |\n", variants[v].first.c_str(), 1e3 * best[v], best[v] / best[0]);
}

void ddt_off() {
  double best = 1e30;
  for (int i = 0; i < 3; ++i) best = std::min(best, interaction_time({{"DensityDT", "none"}}, 400));
#ifdef SHOAL_NO_DENSITY_DIFFUSION_CODE
  std::printf("ddt-off build-without-ddt-code: %.4f ms per step (best of 3)\n", 1e3 * best);
#else
  std::printf("ddt-off DensityDT=none: %.4f ms per step (best of 3)\n", 1e3 * best);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "throughput";
  if (mode == "throughput") throughput();
  else if (mode == "terms") terms();
  else if (mode == "ddt-off") ddt_off();
  else {
    std::fprintf(stderr, "usage: bench_forces [throughput|terms|ddt-off]\n");
    return 2;
  }
  return 0;
}
