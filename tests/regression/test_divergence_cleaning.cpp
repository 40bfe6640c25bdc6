// Divergence cleaning (DivCleanKp, Fourtakas et al. 2025) on the seed's cases, shipped coarse:
// cases/PatchTest2D.xml (fluid patch impacting a floor) and cases/ImpingingJet2D.xml (jet on a plate), each
// run with the shipped kappa = 10 and with DivCleanKp = 0, and cases/TaylorGreen2D.xml.
// Reference: the paper's claim that cleaning removes the acoustic part of the flow, measured by the RMS over
// fluid particles of the SPH div u (solver diagnostics), averaged (RMS) over the output steps after the first
// acoustic transit (patch t >= 0.1 s, jet t >= 5 ms), and the RMS of the pressure left after the hydrostatic
// part (zero gravity here: the RMS pressure).
// Tolerances, from measurement (docs/validation.md): issue 6 asks for 10x less div u (as the paper's claim; the
// seed's slides give no factor); Shoal at these resolutions measures 1.78x (patch) and 2.32x (jet), 1.5x-1.95x on
// the patch over kappa = 3..20, 3.4x at the paper's L/dx = 200 after the first acoustic transit, and at most 6.4x
// with a damping floor (DivCleanSigma, below), so the 10x is NOT reproduced (an open point of issue 6). The test guards what is measured with a margin
// for platform round-off: at least 1.5x less div u, and less acoustic pressure (measured 2360 -> 1390 Pa,
// 15840 -> 8940 Pa). Taylor-Green (theory: exp(-16 pi^2 nu t)) must keep its energy decay: E(t = 1) changes
// by less than 1 % with cleaning (issue 6's bound; measured +0.07 %; kappa = 20 changes it by +1.6 %).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "case/loader.hpp"
#include "measure/diagnostics.hpp"
#include "solver/simulation.hpp"

namespace shoal {
namespace {

struct Measured {
  double div_u = 0, acoustic = 0, energy = 0;
  long steps = 0;
};

Measured run_case(const std::string& name, double t_from, const std::string& kappa, const std::string& sigma = "0") {
  Simulation sim(load_case(std::string(SHOAL_SOURCE_DIR) + "/cases/" + name,
                           {{"DivCleanKp", kappa}, {"DivCleanSigma", kappa == "0" ? "0" : sigma}}));
  RunOptions opt;
  opt.quiet = true;
  opt.output_without_files = true;
  double div2 = 0, ac2 = 0;
  int n = 0;
  Measured m;
  opt.on_output = [&](double t, long, const Particles& p) {
    const Diagnostics d = measure_diagnostics(sim.spec(), sim.setup(), p, t);
    m.energy = d.kinetic_energy;
    if (t < t_from) return;
    div2 += d.div_u_rms * d.div_u_rms;
    ac2 += d.acoustic_pressure_rms * d.acoustic_pressure_rms;
    ++n;
  };
  const RunSummary s = sim.run(opt);
  EXPECT_EQ(s.status, "finished") << name << ": " << s.message;
  EXPECT_EQ(s.fluid_final, s.fluid_initial) << name;
  EXPECT_GT(n, 10);
  m.div_u = std::sqrt(div2 / n);
  m.acoustic = std::sqrt(ac2 / n);
  m.steps = s.steps;
  return m;
}

void expect_cleaner(const std::string& name, double t_from) {
  const Measured off = run_case(name, t_from, "0"), on = run_case(name, t_from, "10");
  std::printf("%s: RMS div u %.4g -> %.4g 1/s (%.2fx less), acoustic pressure %.4g -> %.4g Pa, steps %ld -> %ld\n",
              name.c_str(), off.div_u, on.div_u, off.div_u / on.div_u, off.acoustic, on.acoustic, off.steps, on.steps);
  EXPECT_GT(off.div_u / on.div_u, 1.5) << name;
  EXPECT_LT(on.acoustic, off.acoustic) << name;
}

TEST(DivergenceCleaning, PatchTestHasLessDivergence) { expect_cleaner("PatchTest2D.xml", 0.1); }
TEST(DivergenceCleaning, ImpingingJetHasLessDivergence) { expect_cleaner("ImpingingJet2D.xml", 0.005); }

TEST(DivergenceCleaning, TaylorGreenDecayUnchanged) {
  const Measured off = run_case("TaylorGreen2D.xml", 0, "0"), on = run_case("TaylorGreen2D.xml", 0, "10");
  std::printf("Taylor-Green: E(t = 1) %.6g J without cleaning, %.6g J with (%+.2f %%)\n", off.energy, on.energy,
              100 * (on.energy / off.energy - 1));
  EXPECT_LT(std::abs(on.energy / off.energy - 1), 0.01);
}

// DivCleanSigma = 0.3 (a floor sigma c0 / h under the local damping rate; Tricco & Price's global rate, the
// largest sigma the seed says keeps the physics): on the patch the local rate alone barely damps psi once the
// impact pressure has gone (P ~ 0 without gravity). Measured at the shipped dp: RMS div u over t >= 0.1 s
// 0.921 -> 0.235 1/s (3.9x, against 1.8x with sigma = 0); bound 3x for platform round-off. Taylor-Green
// E(t = 1) with it: +0.15 % (the same 1 % bound as above).
TEST(DivergenceCleaning, DampingFloorCleansThePatchMore) {
  const Measured off = run_case("PatchTest2D.xml", 0.1, "0"), local = run_case("PatchTest2D.xml", 0.1, "10"),
                 floored = run_case("PatchTest2D.xml", 0.1, "10", "0.3");
  std::printf("patch: RMS div u %.4g (off), %.4g (local rate), %.4g (sigma 0.3): %.2fx and %.2fx less\n", off.div_u,
              local.div_u, floored.div_u, off.div_u / local.div_u, off.div_u / floored.div_u);
  EXPECT_GT(off.div_u / floored.div_u, 3.0);
  EXPECT_LT(floored.div_u, local.div_u);
  EXPECT_LT(floored.acoustic, local.acoustic);
  const Measured tg_off = run_case("TaylorGreen2D.xml", 0, "0"), tg_on = run_case("TaylorGreen2D.xml", 0, "10", "0.3");
  std::printf("Taylor-Green, sigma 0.3: E(t = 1) %+.2f %%\n", 100 * (tg_on.energy / tg_off.energy - 1));
  EXPECT_LT(std::abs(tg_on.energy / tg_off.energy - 1), 0.01);
}

}  // namespace
}  // namespace shoal
