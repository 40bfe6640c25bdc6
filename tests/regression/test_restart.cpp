// Restart (`shoal run --restart`, solver/checkpoint.hpp): a run stopped and restarted from its checkpoint
// must give what the same run gives uninterrupted. Reference: the uninterrupted run itself. Tolerances:
//  - Symplectic: none (bitwise). The checkpoint holds the full state of the time loop (positions in double,
//    velocity, density and psi as the backend holds them, the next time step), the backend's arrays come back
//    in the order they were saved in, so every sum is taken in the same order.
//  - Verlet: the backend keeps no state from before the checkpoint, so the first step after a restart is an
//    Euler step (as every VerletSteps-th step is). Bound: 1e-4 m on a gauge elevation (measured 1.3e-7 m on
//    PistonWaves at dp 0.06), a thousandth of the wave height: far below any wave-height figure we report.
// Case: cases/PistonWaves.xml at dp = 0.06 (3,750 particles; moving piston, gauges, damping zone), 0.6 s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "case/loader.hpp"
#include "shoal/core/sym_tensor.hpp"
#include "solver/checkpoint.hpp"
#include "shoal/core/error.hpp"
#include "solver/simulation.hpp"
#include "support/csv.hpp"
#include "support/temp_dir.hpp"

namespace shoal {
namespace {

namespace fs = std::filesystem;
using Overrides = std::vector<std::pair<std::string, std::string>>;

const std::string kPiston = std::string(SHOAL_SOURCE_DIR) + "/cases/PistonWaves.xml";
const std::string kTaylorGreen = std::string(SHOAL_SOURCE_DIR) + "/cases/TaylorGreen2D.xml";

using testing::fresh_dir;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Overrides with(Overrides o, const std::string& key, const std::string& value) {
  o.push_back({key, value});
  return o;
}

RunSummary run_case(const std::string& file, const Overrides& o, const fs::path& dir, bool restart,
                    Particles* final_state = nullptr, const volatile std::sig_atomic_t* stop = nullptr,
                    int stop_at_output = -1) {
  Simulation sim(load_case(file, o));
  RunOptions opt;
  opt.out_dir = dir.string();
  opt.quiet = true;
  opt.restart = restart;
  volatile std::sig_atomic_t flag = 0;
  int outputs = 0;
  if (stop_at_output >= 0) {
    opt.stop = &flag;
    opt.on_output = [&](double, long, const Particles&) { if (++outputs > stop_at_output) flag = 1; };
  } else {
    opt.stop = stop;
  }
  const RunSummary s = sim.run(opt);
  if (final_state) *final_state = sim.particles();
  return s;
}

// Particle states by id (backends keep them in cell order).
struct ById {
  std::vector<Vec3d> pos;
  std::vector<Vec3f> vel;
  std::vector<real> rho;
};
ById by_id(const Particles& p) {
  ById b;
  std::vector<std::size_t> order(p.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t c) { return p.id[a] < p.id[c]; });
  for (auto i : order) { b.pos.push_back(p.pos[i]); b.vel.push_back(p.vel[i]); b.rho.push_back(p.rho[i]); }
  return b;
}

void expect_same_state(const Particles& a, const Particles& b) {
  ASSERT_EQ(a.size(), b.size());
  const ById x = by_id(a), y = by_id(b);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < x.pos.size(); ++i)
    differ += !(x.pos[i].x == y.pos[i].x && x.pos[i].z == y.pos[i].z && x.vel[i].x == y.vel[i].x &&
                x.vel[i].z == y.vel[i].z && x.rho[i] == y.rho[i]);
  EXPECT_EQ(differ, 0u) << "particles whose state differs from the uninterrupted run";
}

const Overrides kSymplectic = {{"dp", "0.06"}, {"StepAlgorithm", "symplectic"}, {"TimeOut", "0.1"}};

TEST(Restart, SymplecticRunGoesOnAsIfNeverStopped) {
  const fs::path full = fresh_dir("full"), part = fresh_dir("part");
  Particles a, b;
  ASSERT_EQ(run_case(kPiston, with(kSymplectic, "TimeMax", "0.6"), full, false, &a).status, "finished");
  ASSERT_EQ(run_case(kPiston, with(kSymplectic, "TimeMax", "0.3"), part, false).status, "finished");
  const RunSummary s = run_case(kPiston, with(kSymplectic, "TimeMax", "0.6"), part, true, &b);
  ASSERT_EQ(s.status, "finished") << s.message;
  EXPECT_EQ(s.restarts, 1);
  expect_same_state(a, b);
  for (const auto& g : fs::directory_iterator(full / "gauges"))
    EXPECT_EQ(read_text(g.path()), read_text(part / "gauges" / g.path().filename())) << g.path().filename();
  EXPECT_EQ(read_text(full / "diagnostics.csv"), read_text(part / "diagnostics.csv"));
  EXPECT_EQ(read_text(full / "particles.xdmf"), read_text(part / "particles.xdmf"));
  const std::string json = read_text(part / "run.json");
  EXPECT_NE(json.find("\"restarts\": 1"), std::string::npos) << json;
}

TEST(Restart, InterruptedRunGoesOnFromWhereItStopped) {
  const fs::path full = fresh_dir("ifull"), part = fresh_dir("ipart");
  const Overrides o = with(kSymplectic, "TimeMax", "0.5");
  Particles a, b;
  const RunSummary whole = run_case(kPiston, o, full, false, &a);
  ASSERT_EQ(whole.status, "finished");
  const RunSummary first = run_case(kPiston, o, part, false, nullptr, nullptr, 2);  // stops after the 3rd output
  ASSERT_EQ(first.status, "interrupted");
  ASSERT_LT(first.time, 0.35);
  const RunSummary s = run_case(kPiston, o, part, true, &b);
  ASSERT_EQ(s.status, "finished") << s.message;
  EXPECT_EQ(s.steps, whole.steps);
  expect_same_state(a, b);
}

TEST(Restart, RowsWrittenAfterTheCheckpointAreDropped) {
  // A run killed between its last checkpoint and the next one leaves gauge and diagnostics rows past the
  // checkpoint; the restart rewrites that stretch, so they must go.
  const fs::path full = fresh_dir("kfull"), part = fresh_dir("kpart");
  ASSERT_EQ(run_case(kPiston, with(kSymplectic, "TimeMax", "0.4"), full, false).status, "finished");
  ASSERT_EQ(run_case(kPiston, with(kSymplectic, "TimeMax", "0.2"), part, false).status, "finished");
  std::ofstream(part / "gauges" / "eta_x2.csv", std::ios::app) << "0.25,9.99\n0.26,9.99\n";
  std::ofstream(part / "diagnostics.csv", std::ios::app) << "0.3,999,1,1,0,0,0,0,1,1,0,0,0,0,0,0,0,0\n";
  ASSERT_EQ(run_case(kPiston, with(kSymplectic, "TimeMax", "0.4"), part, true).status, "finished");
  EXPECT_EQ(read_text(full / "gauges" / "eta_x2.csv"), read_text(part / "gauges" / "eta_x2.csv"));
  EXPECT_EQ(read_text(full / "diagnostics.csv"), read_text(part / "diagnostics.csv"));
}

TEST(Restart, VerletRestartsWithOneEulerStep) {
  const Overrides o = {{"dp", "0.06"}, {"TimeOut", "0.1"}};  // the case's Verlet
  const fs::path full = fresh_dir("vfull"), part = fresh_dir("vpart");
  ASSERT_EQ(run_case(kPiston, with(o, "TimeMax", "0.6"), full, false).status, "finished");
  ASSERT_EQ(run_case(kPiston, with(o, "TimeMax", "0.3"), part, false).status, "finished");
  ASSERT_EQ(run_case(kPiston, with(o, "TimeMax", "0.6"), part, true).status, "finished");
  const auto a = testing::read_csv(full / "gauges" / "eta_x2.csv");
  const auto b = testing::read_csv(part / "gauges" / "eta_x2.csv");
  ASSERT_EQ(a.size(), b.size());
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::fabs(a[i][1] - b[i][1]));
  EXPECT_LT(worst, 1e-4) << "largest elevation difference (m) at x = 2 m after a Verlet restart";
  std::printf("Verlet restart: largest elevation difference at x = 2 m: %.3g m\n", worst);
}

TEST(Restart, DivergenceCleaningPsiComesBack) {
  const Overrides o = {{"DivCleanKp", "10"}, {"StepAlgorithm", "symplectic"}, {"TimeOut", "0.05"}};
  const fs::path full = fresh_dir("tfull"), part = fresh_dir("tpart"), zero = fresh_dir("tzero");
  ASSERT_EQ(run_case(kTaylorGreen, with(o, "TimeMax", "0.2"), full, false).status, "finished");
  for (const fs::path& d : {part, zero})
    ASSERT_EQ(run_case(kTaylorGreen, with(o, "TimeMax", "0.1"), d, false).status, "finished");
  // The control: the same restart with psi set to 0 in the checkpoint must differ, or this test proves nothing.
  Checkpoint ck = read_checkpoint(checkpoint_path(zero.string()));
  ASSERT_EQ(ck.particles.psi.size(), ck.particles.size());
  std::fill(ck.particles.psi.begin(), ck.particles.psi.end(), real(0));
  write_checkpoint(checkpoint_path(zero.string()), ck);
  for (const fs::path& d : {part, zero})
    ASSERT_EQ(run_case(kTaylorGreen, with(o, "TimeMax", "0.2"), d, true).status, "finished");
  EXPECT_EQ(read_text(full / "diagnostics.csv"), read_text(part / "diagnostics.csv"));
  EXPECT_NE(read_text(full / "diagnostics.csv"), read_text(zero / "diagnostics.csv"));
}

// The SPS stress (ViscoTreatment=2) is state of the time loop, lagged one interaction (shoal/physics/sps.hpp):
// the checkpoint keeps it (field role Lagged), so a restart goes on bit for bit. Control: the same restart with
// the stress dropped from the checkpoint (a restart that starts it at zero) must differ.
TEST(Restart, SpsStressComesBack) {
  const Overrides o = {{"ViscoTreatment", "laminarsps"}, {"Visco", "1e-4"}, {"dp", "0.04"}, {"TimeOut", "0.05"}};
  const fs::path full = fresh_dir("sfull"), part = fresh_dir("spart"), zero = fresh_dir("szero");
  ASSERT_EQ(run_case(kTaylorGreen, with(o, "TimeMax", "0.2"), full, false).status, "finished");
  for (const fs::path& d : {part, zero})
    ASSERT_EQ(run_case(kTaylorGreen, with(o, "TimeMax", "0.1"), d, false).status, "finished");
  Checkpoint ck = read_checkpoint(checkpoint_path(zero.string()));
  ASSERT_EQ(ck.particles.lagged.size(), 1u);
  EXPECT_EQ(ck.particles.lagged[0].name, "sps_tau");
  EXPECT_EQ(ck.particles.lagged[0].bytes.size(), ck.particles.size() * sizeof(SymTensor3f));
  ck.particles.lagged.clear();
  write_checkpoint(checkpoint_path(zero.string()), ck);
  for (const fs::path& d : {part, zero})
    ASSERT_EQ(run_case(kTaylorGreen, with(o, "TimeMax", "0.2"), d, true).status, "finished");
  EXPECT_EQ(read_text(full / "diagnostics.csv"), read_text(part / "diagnostics.csv"));
  EXPECT_NE(read_text(full / "diagnostics.csv"), read_text(zero / "diagnostics.csv"));
}

// Active absorption's correction (<awas>: the paddle's extra displacement and velocity, and its gauge's
// still-water reading) is state of the time loop: the checkpoint keeps it (format 4), so a restart goes on bit
// for bit. Control: the same restart with that state zeroed in the checkpoint must differ.
TEST(Restart, ActiveAbsorptionStateComesBack) {
  const fs::path full = fresh_dir("afull"), part = fresh_dir("apart"), zero = fresh_dir("azero");
  std::string xml = read_text(kPiston);
  const std::string piston = R"(ramp="1" direction="1 0 0"/>)";
  ASSERT_NE(xml.find(piston), std::string::npos);
  xml.replace(xml.find(piston), piston.size(),
              R"(ramp="1" direction="1 0 0"><awas offset="0.1" zmin="0.4" zmax="1.0" filter="0.02"/></piston>)");
  const std::string file = (full / "awas.xml").string();
  std::ofstream(file) << xml;
  Particles a, b, c;
  ASSERT_EQ(run_case(file, with(kSymplectic, "TimeMax", "0.6"), full, false, &a).status, "finished");
  for (const fs::path& d : {part, zero})
    ASSERT_EQ(run_case(file, with(kSymplectic, "TimeMax", "0.3"), d, false).status, "finished");
  Checkpoint ck = read_checkpoint(checkpoint_path(zero.string()));
  ASSERT_EQ(ck.absorption.size(), 1u);
  EXPECT_TRUE(ck.absorption[0].zeroed);
  EXPECT_NE(ck.absorption[0].x, 0.0);
  ck.absorption[0] = AbsorptionState{};
  write_checkpoint(checkpoint_path(zero.string()), ck);
  ASSERT_EQ(run_case(file, with(kSymplectic, "TimeMax", "0.6"), part, true, &b).status, "finished");
  ASSERT_EQ(run_case(file, with(kSymplectic, "TimeMax", "0.6"), zero, true, &c).status, "finished");
  expect_same_state(a, b);
  const ById x = by_id(a), y = by_id(c);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < x.pos.size() && i < y.pos.size(); ++i) differ += !(x.pos[i].x == y.pos[i].x);
  EXPECT_GT(differ, 0u) << "the restart without the absorption state should differ";
}

TEST(Restart, RefusesAnotherPhysicsOrNoCheckpoint) {
  const fs::path part = fresh_dir("refuse");
  ASSERT_EQ(run_case(kPiston, with(kSymplectic, "TimeMax", "0.05"), part, false).status, "finished");
  try {
    run_case(kPiston, with(with(kSymplectic, "TimeMax", "0.1"), "Visco", "0.02"), part, true);
    FAIL() << "a restart with another Visco must be refused";
  } catch (const CaseError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("checkpoint.bin"), std::string::npos) << m;
    EXPECT_NE(m.find("parameter 'Visco'"), std::string::npos) << m;
    EXPECT_NE(m.find("0.01"), std::string::npos) << m;
  }
  // Changing only how long it runs and where is allowed.
  EXPECT_EQ(run_case(kPiston, with(with(kSymplectic, "TimeMax", "0.1"), "threads", "1"), part, true).status,
            "finished");
  // Restarting a finished run without more time to run adds nothing: no frame or row a second time.
  const std::string xdmf = read_text(part / "particles.xdmf"), diag = read_text(part / "diagnostics.csv");
  EXPECT_EQ(run_case(kPiston, with(kSymplectic, "TimeMax", "0.1"), part, true).status, "finished");
  EXPECT_EQ(read_text(part / "particles.xdmf"), xdmf);
  EXPECT_EQ(read_text(part / "diagnostics.csv"), diag);
  EXPECT_THROW(run_case(kPiston, with(kSymplectic, "TimeMax", "0.1"), fresh_dir("empty"), true), CaseError);
  std::ofstream(checkpoint_path(part.string()), std::ios::trunc) << "SHOALCKP";  // truncated
  EXPECT_THROW(run_case(kPiston, with(kSymplectic, "TimeMax", "0.2"), part, true), CaseError);
}

}  // namespace
}  // namespace shoal
