// Taylor-Green vortex, Re = 100, shipped case cases/TaylorGreen2D.xml (periodic on x and z, 50 x 50
// particles) to t = 1. Reference: the exact decay E/E0 = exp(-16 pi^2 nu t), read from
// tests/data/validation/theory/taylor_green_decay_table.csv (Re = 100, t = 1: 0.206153).
//  - The shipped formulation (Lind shifting) decays within 2 % of theory at t = 1 (issue 6's figure; the
//    measured error is +0.6 %, and at dp = 0.01 +1.9 %: the 2 % bound holds at both resolutions).
//  - Shifting keeps the particle distribution regular and so the decay right: against the same run without
//    shifting, the energy error at t = 1 is lower and the spread of the particle concentration
//    C_a = sum_b V_b W_ab (standard deviation over mean, 0 on the initial lattice) is smaller. Measured without
//    shifting: the lattice tears at the stagnation points and E/E0 is ~80 % below theory.
//  - Periodicity conserves the particle count, mass and momentum (zero initially; round-off after).
//  - The SPS turbulence closure (ViscoTreatment=2, shoal/physics/sps.hpp) at Re = 10^4 adds the Smagorinsky
//    dissipation 2 nu_t S:S, nu_t = (C_s dp)^2 |S|: for this field (|S| = 2 U k |sin kx sin kz|) its domain mean
//    gives d ln E/dt = -32 (4 / (3 pi))^2 (C_s dp)^2 U k^3 on top of the laminar -4 nu k^2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "case/loader.hpp"
#include "neighbours/cell_list.hpp"
#include "shoal/physics/kernels.hpp"
#include "solver/simulation.hpp"

namespace shoal {
namespace {

double exact_energy_ratio(double re, double t) {
  std::ifstream in(std::string(SHOAL_VALIDATION_DIR) + "/theory/taylor_green_decay_table.csv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'R') continue;
    std::istringstream row(line);
    double v[5];
    char comma;
    row >> v[0] >> comma >> v[1] >> comma >> v[2] >> comma >> v[3] >> comma >> v[4];
    if (v[0] == re && std::abs(v[1] - t) < 1e-9) return v[4];
  }
  ADD_FAILURE() << "no row Re = " << re << ", t = " << t << " in taylor_green_decay_table.csv";
  return 0;
}

// Standard deviation over mean of C_a = sum_b V_b W_ab (self included), periodic neighbours.
double concentration_spread(const SimulationSetup& s, const Particles& p) {
  const Constants& c = s.constants;
  CellList cells;
  cells.configure(c.periodic.lo, c.periodic.lo + c.periodic.len, c.support(), c.dim, 1, c.periodic);
  std::vector<std::uint32_t> order;
  cells.build(p.pos, order);
  std::vector<Vec3d> pos(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) pos[i] = p.pos[order[i]];
  const WendlandC2 w(c.h, c.dim);
  const double s2 = c.support() * c.support();
  double sum = 0, sum2 = 0;
  for (std::size_t a = 0; a < pos.size(); ++a) {
    double conc = 0;
    cells.for_each_neighbour_range(pos[a], [&](std::uint32_t f, std::uint32_t l, const Vec3d& shift) {
      for (std::uint32_t b = f; b < l; ++b) {
        const double r2 = norm2(pos[a] + shift - pos[b]);
        if (r2 <= s2) conc += c.mass_fluid / p.rho[order[b]] * w.w(real(std::sqrt(r2)));
      }
    });
    sum += conc;
    sum2 += conc * conc;
  }
  const double n = double(pos.size()), mean = sum / n;
  return std::sqrt(std::max(0.0, sum2 / n - mean * mean)) / mean;
}

struct TaylorGreenResult {
  double energy_error = 0, spread = 0;
};

TaylorGreenResult run_taylor_green(const std::vector<std::pair<std::string, std::string>>& overrides) {
  Simulation sim(load_case(std::string(SHOAL_SOURCE_DIR) + "/cases/TaylorGreen2D.xml", overrides));
  RunOptions opt;
  opt.quiet = true;
  opt.output_without_files = true;
  Particles last;
  double last_t = -1;
  opt.on_output = [&](double t, long, const Particles& p) { last = p; last_t = t; };
  const RunSummary s = sim.run(opt);
  EXPECT_EQ(s.status, "finished") << s.message;
  EXPECT_EQ(s.fluid_final, s.fluid_initial);
  EXPECT_NEAR(last_t, 1.0, 1e-3);  // the first step past t = 1 (energy changes by 3e-5 relative over 1e-3 s)
  const auto& c = sim.setup().constants;
  const auto energy = [&](const Particles& p) {
    double e = 0;
    for (const auto& u : p.vel) e += 0.5 * c.mass_fluid * norm2(Vec3d(u));
    return e;
  };
  Vec3d momentum;
  for (const auto& u : last.vel) momentum += Vec3d(u) * c.mass_fluid;
  EXPECT_LT(norm(momentum), 1e-5);  // total mass 1 kg, U = 1 m/s: round-off of the float velocities only
  TaylorGreenResult r;
  r.energy_error = energy(last) / energy(sim.initial_particles()) / exact_energy_ratio(100, 1) - 1;
  r.spread = concentration_spread(sim.setup(), last);
  return r;
}

TEST(TaylorGreen, ShiftingKeepsTheDecayWithinTwoPercentAndTheParticlesRegular) {
  const TaylorGreenResult shifted = run_taylor_green({});
  const TaylorGreenResult plain = run_taylor_green({{"Shifting", "none"}});
  std::printf("Taylor-Green Re 100, t = 1: E/E0 error %+.2f %% with Lind shifting, %+.2f %% without; "
              "concentration spread %.4f with, %.4f without\n",
              100 * shifted.energy_error, 100 * plain.energy_error, shifted.spread, plain.spread);
  EXPECT_LT(std::abs(shifted.energy_error), 0.02);
  EXPECT_LT(std::abs(shifted.energy_error), std::abs(plain.energy_error));
  EXPECT_LT(shifted.spread, plain.spread);
}

// Kinetic energy at each output of a run of the shipped case with the given overrides.
std::vector<std::pair<double, double>> energy_history(const std::vector<std::pair<std::string, std::string>>& set) {
  Simulation sim(load_case(std::string(SHOAL_SOURCE_DIR) + "/cases/TaylorGreen2D.xml", set));
  RunOptions opt;
  opt.quiet = true;
  opt.output_without_files = true;
  std::vector<std::pair<double, double>> history;
  const double m = sim.setup().constants.mass_fluid;
  opt.on_output = [&](double t, long, const Particles& p) {
    double e = 0;
    for (const auto& u : p.vel) e += 0.5 * m * norm2(Vec3d(u));
    history.emplace_back(t, e);
  };
  const RunSummary s = sim.run(opt);
  EXPECT_EQ(s.status, "finished") << s.message;
  return history;
}

// The SPS closure against its theory: the same run (dp 0.04, Re = 10^4, to t = 1) with laminar viscosity alone
// and with SPS; their energy ratio E_sps/E_lam against exp(-c int_0^t U dt), c = 32 (4/(3 pi))^2 (C_s dp)^2 k^3,
// U(t) = sqrt(4 E_lam / M) from the laminar run. The numerical dissipation of the SPH scheme is in both runs
// and cancels in the ratio. Measured: SPS takes 2.91 % of the energy by t = 1 against 3.16 % predicted (92 %).
// Tolerance +-20 % of the predicted loss: the SPH stress divergence at 25 particles per wavelength and the
// interaction with the scheme's own dissipation (the laminar run is itself 8.6 % below its theory at t = 1).
// DualSPHysics' filter width dp/sqrt(2) would halve the loss and fail.
TEST(TaylorGreen, SpsTakesTheSmagorinskyDissipation) {
  const std::vector<std::pair<std::string, std::string>> base = {
      {"dp", "0.04"}, {"Visco", "1e-4"}, {"TimeOut", "0.1"}};
  auto with = [&](const char* visco) {
    auto s = base;
    s.emplace_back("ViscoTreatment", visco);
    return energy_history(s);
  };
  const auto lam = with("laminar"), sps = with("laminarsps");
  ASSERT_EQ(lam.size(), sps.size());
  ASSERT_GE(lam.size(), 10u);
  const double pi = 3.14159265358979, k = 2 * pi, mass = lam[0].second * 4;  // E0 = M U^2 / 4, U = 1
  const double c = 32 * std::pow(4 / (3 * pi), 2) * std::pow(0.12 * 0.04, 2) * k * k * k;
  double integral = 0;
  for (std::size_t i = 1; i < lam.size(); ++i)
    integral += 0.5 * (std::sqrt(4 * lam[i - 1].second / mass) + std::sqrt(4 * lam[i].second / mass)) *
                (lam[i].first - lam[i - 1].first);
  const double predicted = 1 - std::exp(-c * integral), measured = 1 - sps.back().second / lam.back().second;
  std::printf("Taylor-Green Re 1e4, dp 0.04, t = %.3f: SPS takes %.3f %% of the energy, theory %.3f %%\n",
              lam.back().first, 100 * measured, 100 * predicted);
  EXPECT_NEAR(lam.back().first, 1.0, 2e-3);
  EXPECT_NEAR(measured, predicted, 0.2 * predicted);
}

}  // namespace
}  // namespace shoal
