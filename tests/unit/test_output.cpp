// Output: HDF5 round trip of every field, XDMF index well formed and pointing at existing files, no
// temporary files left behind, run.json written.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "case/loader.hpp"
#include "output/particle_writer.hpp"
#include "shoal/physics/eos.hpp"
#include "shoal/physics/free_surface.hpp"
#include "solver/simulation.hpp"
#include "support/temp_dir.hpp"
#include "support/test_cases.hpp"

namespace shoal {
namespace {

namespace fs = std::filesystem;

using testing::fresh_dir;

TEST(Output, Hdf5RoundTrip) {
  const fs::path dir = fresh_dir("h5");
  Particles p;
  for (int i = 0; i < 100; ++i)
    p.push(Vec3d(0.1 * i, 1e-9 * i, 3.25 + i), Vec3f(real(i), real(-i), real(0.5 * i)), real(1000 + i),
           std::uint8_t(i % 3), std::uint32_t(7 * i));
  Constants c;
  c.rho0 = 1000; c.gamma = 7; c.c0 = 50;
  ParticleWriter w(dir.string());
  w.write(p, c, 0.125, 42);
  const ParticleFrame f = read_particle_frame((dir / "particles/step_0000.h5").string());
  EXPECT_DOUBLE_EQ(f.time, 0.125);
  EXPECT_EQ(f.step, 42);
  ASSERT_EQ(f.particles.size(), p.size());
  const TaitEos eos(1000, 7, 50);
  // The file holds the fluid first, then the boundary, each in the order given: particle k of the file is
  // particle order[k] of p.
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < p.size(); ++i) if (p.type[i] == kFluid) order.push_back(i);
  for (std::size_t i = 0; i < p.size(); ++i) if (p.type[i] != kFluid) order.push_back(i);
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::size_t i = order[k];
    EXPECT_EQ(f.particles.id[k], p.id[i]);
  }
  Particles q = p;  // p in the file's order, for the comparisons below
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::size_t i = order[k];
    q.pos[k] = p.pos[i]; q.vel[k] = p.vel[i]; q.rho[k] = p.rho[i]; q.type[k] = p.type[i]; q.id[k] = p.id[i];
  }
  p = q;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(f.particles.pos[i].x, p.pos[i].x);
    EXPECT_EQ(f.particles.pos[i].y, p.pos[i].y);
    EXPECT_EQ(f.particles.pos[i].z, p.pos[i].z);
    EXPECT_EQ(f.particles.vel[i].x, p.vel[i].x);
    EXPECT_EQ(f.particles.vel[i].z, p.vel[i].z);
    EXPECT_EQ(f.particles.rho[i], p.rho[i]);
    EXPECT_EQ(f.particles.type[i], p.type[i]);
    EXPECT_EQ(f.particles.id[i], p.id[i]);
    EXPECT_EQ(f.pressure[i], eos.pressure(p.rho[i]));
  }
}

TEST(Output, XdmfIndexesEveryStep) {
  const fs::path dir = fresh_dir("xdmf");
  Simulation sim(load_case_from_string(testing::tank_case_2d(0.3, 0.15, 0.02), "t.xml",
                                       {{"TimeMax", "0.03"}, {"TimeOut", "0.01"}}));
  RunOptions opt;
  opt.out_dir = dir.string();
  opt.quiet = true;
  const RunSummary s = sim.run(opt);
  ASSERT_EQ(s.status, "finished");
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile((dir / "particles.xdmf").string().c_str()), tinyxml2::XML_SUCCESS);
  const auto* outer = doc.RootElement()->FirstChildElement("Domain")->FirstChildElement("Grid");
  int grids = 0;
  double last_t = -1;
  for (const auto* step = outer->FirstChildElement("Grid"); step; step = step->NextSiblingElement("Grid")) {
    const double t = step->FirstChildElement("Time")->DoubleAttribute("Value");
    EXPECT_GT(t, last_t);
    last_t = t;
    // Each step: the fluid block, then the boundary block, of one step file (hyperslabs of its datasets).
    EXPECT_STREQ(step->Attribute("CollectionType"), "Spatial");
    const auto* fluid = step->FirstChildElement("Grid");
    ASSERT_NE(fluid, nullptr);
    const auto* walls = fluid->NextSiblingElement("Grid");
    ASSERT_NE(walls, nullptr);
    EXPECT_STREQ(fluid->Attribute("Name"), "fluid");
    EXPECT_STREQ(walls->Attribute("Name"), "boundary");
    const auto* slab = fluid->FirstChildElement("Geometry")->FirstChildElement("DataItem");
    EXPECT_STREQ(slab->Attribute("ItemType"), "HyperSlab");
    const std::string item = slab->LastChildElement("DataItem")->GetText();
    const fs::path file = dir / item.substr(0, item.find(':'));
    EXPECT_TRUE(fs::exists(file)) << item;
    const ParticleFrame f = read_particle_frame(file.string());
    const std::size_t n_fluid = f.particles.count(kFluid);
    EXPECT_EQ(fluid->FirstChildElement("Topology")->UnsignedAttribute("NumberOfElements"), n_fluid);
    EXPECT_EQ(walls->FirstChildElement("Topology")->UnsignedAttribute("NumberOfElements"), f.particles.size() - n_fluid);
    for (std::size_t i = 0; i < f.particles.size(); ++i) EXPECT_EQ(f.particles.type[i] != kFluid, i >= n_fluid) << i;
    for (const auto* g : {fluid, walls}) {
      int attrs = 0;
      for (const auto* a = g->FirstChildElement("Attribute"); a; a = a->NextSiblingElement("Attribute")) ++attrs;
      EXPECT_EQ(attrs, 5);
    }
    ++grids;
  }
  EXPECT_EQ(grids, s.outputs);
  EXPECT_GE(grids, 4);  // t = 0, 0.01, 0.02, 0.03
  EXPECT_NEAR(last_t, 0.03, 1e-3);
  EXPECT_TRUE(fs::exists(dir / "run.json"));
  EXPECT_TRUE(fs::exists(dir / "log.txt"));
  EXPECT_TRUE(fs::exists(dir / "excluded.csv"));
  {  // the progress file holds one line, the run's last (batches read it to show where each run is)
    std::ifstream pf(dir / "progress.txt");
    std::string first, more;
    ASSERT_TRUE(std::getline(pf, first));
    EXPECT_EQ(first.rfind("finished: ", 0), 0u) << first;
    EXPECT_FALSE(std::getline(pf, more)) << more;
  }
  for (const auto& e : fs::recursive_directory_iterator(dir)) EXPECT_NE(e.path().extension(), ".tmp") << e.path();
  std::ifstream js(dir / "run.json");
  const std::string json((std::istreambuf_iterator<char>(js)), std::istreambuf_iterator<char>());
  EXPECT_NE(json.find("\"status\": \"finished\""), std::string::npos);
  EXPECT_NE(json.find("\"density_diffusion\""), std::string::npos);
}

}  // namespace
}  // namespace shoal

namespace shoal {
namespace {

// SaveFreeSurface=1 (advanced shifting): surface_type and surface_normal reach the HDF5 files and the XDMF
// index; the still-water top layer reads back as surface (type 2) with upward normals. Off by default.
TEST(Output, FreeSurfaceFieldsOnlyWhenAskedFor) {
  for (const bool save : {false, true}) {
    const fs::path dir = fresh_dir(save ? "surface_on" : "surface_off");
    std::string extra = "<parameter key=\"Shifting\" value=\"advanced\"/>";
    if (save) extra += "<parameter key=\"SaveFreeSurface\" value=\"1\"/>";
    Simulation sim(load_case_from_string(testing::tank_case_2d(0.4, 0.2, 0.02, extra), "surface.xml",
                                         {{"TimeOut", "1e-7"}}));
    RunOptions opt;
    opt.out_dir = dir.string();
    opt.quiet = true;
    opt.max_steps = 2;
    ASSERT_EQ(sim.run(opt).status, "finished");
    const ParticleFrame f = read_particle_frame((dir / "particles" / "step_0002.h5").string());
    std::ifstream xdmf(dir / "particles.xdmf");
    const std::string text((std::istreambuf_iterator<char>(xdmf)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text.find("surface_normal") != std::string::npos, save);
    if (!save) {
      EXPECT_TRUE(f.particles.surface_type.empty());
      continue;
    }
    ASSERT_EQ(f.particles.surface_type.size(), f.particles.id.size());
    ASSERT_EQ(f.particles.surface_normal.size(), f.particles.id.size());
    int top = 0;
    for (std::size_t i = 0; i < f.particles.id.size(); ++i) {
      if (f.particles.type[i] != kFluid || f.particles.pos[i].z < 0.2 - 0.02) continue;
      const double x = f.particles.pos[i].x;
      if (x < 0.05 || x > 0.35) continue;  // away from the corners
      ++top;
      EXPECT_EQ(f.particles.surface_type[i], kSurface) << "x = " << x;
      EXPECT_GT(f.particles.surface_normal[i].z, 0.99f);
    }
    EXPECT_GE(top, 14);
  }
}

}  // namespace
}  // namespace shoal

#include "solver/checkpoint.hpp"
#include "shoal/core/error.hpp"

namespace shoal {
namespace {

// Found by tools/fuzz.sh (fuzz_checkpoint, 2026-12-21): an array count n with n * sizeof(T) past 2^64 wrapped
// round the truncation check, and the reader then tried to allocate n elements (std::length_error, not the
// CaseError that makes `shoal run --restart` exit 2 naming the file). The count of positions of a one-particle
// checkpoint is set to 2^61 here (2^61 * 24 bytes wraps to 0); the reader must refuse the file by name.
TEST(Checkpoint, HugeArrayCountIsRefusedByName) {
  const fs::path dir = fresh_dir("ckpt_count");
  Checkpoint ck;
  ck.particles.pos = {Vec3d(0.125, 0, 0.375)};
  ck.particles.vel = {Vec3f()};
  ck.particles.rho = {1000};
  ck.particles.type = {0};
  ck.particles.id = {0};
  ck.particles.body = {0};
  const std::string path = (dir / "checkpoint.bin").string();
  write_checkpoint(path, ck);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  // The positions' count (uint64 1) just before their 24 bytes.
  const Vec3d p = ck.particles.pos[0];
  std::string pattern(8, '\0');
  pattern[0] = 1;
  pattern.append(reinterpret_cast<const char*>(&p), sizeof p);
  const auto at = bytes.find(pattern);
  ASSERT_NE(at, std::string::npos);
  const std::uint64_t huge = std::uint64_t(1) << 61;
  bytes.replace(at, 8, reinterpret_cast<const char*>(&huge), 8);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  try {
    (void)read_checkpoint(path);
    ADD_FAILURE() << "a checkpoint with 2^61 positions was read";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace shoal
