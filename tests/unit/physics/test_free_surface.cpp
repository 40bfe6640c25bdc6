// Free-surface detection and normals (advanced shifting, issue 4), against geometry known exactly:
//  - a still-water block on the lattice: the surface is exactly the top layer, plus the side layers where
//    there is no wall (2D and 3D);
//  - a circular drop: every surface normal within 5 degrees of the radial direction (the geometric normal);
//  - a lattice perturbed by up to +-0.1 dp: at least 98 % of particles keep their classification (at the
//    surface: type 2 or 3, or not).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "backends/cpu/free_surface_pass.hpp"
#include "shoal/physics/kernels.hpp"
#include "support/particle_arrays.hpp"

namespace shoal {
namespace {

using Arrays = testing::ParticleArrays;

struct Block {
  Arrays a;
  SurfaceParams p;
  std::vector<SurfaceState> state;
};

// nx x nz (x ny in 3D) fluid lattice at (i + 1/2) dp, with `walls` layers of wall particles under it and,
// if side_walls, beside it.
Block make_block(int dim, int nx, int ny, int nz, int walls, bool side_walls, double dp, double hdp,
                 double jitter = 0, unsigned seed = 1) {
  std::vector<Vec3d> pos;
  std::vector<std::uint8_t> type;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter * dp, jitter * dp);
  const int side = side_walls ? walls : 0;
  for (int k = -walls; k < nz; ++k)
    for (int j = (dim == 3 ? -side : 0); j < (dim == 3 ? ny + side : 1); ++j)
      for (int i = -side; i < nx + side; ++i) {
        const bool fluid = k >= 0 && i >= 0 && i < nx && (dim == 2 || (j >= 0 && j < ny));
        Vec3d x((i + 0.5) * dp, dim == 3 ? (j + 0.5) * dp : 0, (k + 0.5) * dp);
        if (fluid && jitter > 0) x = x + Vec3d(u(rng), dim == 3 ? u(rng) : 0, u(rng));
        pos.push_back(x);
        type.push_back(fluid ? kFluid : kFixedBound);
      }
  Block b;
  const double h = hdp * dp;
  const double pad = (walls + 2) * dp;
  b.a.cells.configure(Vec3d(-pad, dim == 3 ? -pad : 0, -pad),
                      Vec3d(nx * dp + pad, dim == 3 ? ny * dp + pad : 0, nz * dp + pad), 2 * h, dim, 2);
  b.a.place(pos, type);
  b.p.h = real(h);
  b.p.support2 = real(4 * h * h);
  b.p.mass_fluid = b.p.mass_bound = real(1000 * std::pow(dp, dim));
  b.p.two_d = dim == 2;
  b.p.thresholds = SurfaceThresholds::for_dim(dim);
  SurfaceScratch scratch;
  detect_free_surface(WendlandC2(h, dim), b.p, b.a.cells, b.a.in(), b.state, scratch);
  return b;
}

void expect_surface_is(const Block& b, int dim, int nx, int ny, int nz, bool side_walls, double dp) {
  int wrong = 0, surface = 0;
  for (std::size_t i = 0; i < b.a.pos.size(); ++i) {
    if (b.a.type[i] != kFluid) continue;
    const Vec3d& x = b.a.pos[i];
    const int ix = int(std::floor(x.x / dp)), iy = int(std::floor(x.y / dp)), iz = int(std::floor(x.z / dp));
    bool expected = iz == nz - 1;
    if (!side_walls) expected = expected || ix == 0 || ix == nx - 1 || (dim == 3 && (iy == 0 || iy == ny - 1));
    // Corners of a free block have div r below the isolated threshold: type 3 is "at the surface" too.
    const bool got = b.state[i].type == kSurface || b.state[i].type == kIsolated;
    surface += got;
    if (got != expected) {
      ++wrong;
      if (wrong <= 5)
        ADD_FAILURE() << "particle at (" << x.x << ", " << x.y << ", " << x.z << ") is "
                      << (got ? "surface" : "not surface") << ", expected the opposite (type "
                      << int(b.state[i].type) << ")";
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(surface, 0);
}

TEST(FreeSurface, StillWaterTankTopLayerOnly2D) {
  const double dp = 0.01;
  const Block b = make_block(2, 40, 1, 20, 3, true, dp, 1.5);
  expect_surface_is(b, 2, 40, 1, 20, true, dp);
  // The top layer's normals point up.
  for (std::size_t i = 0; i < b.a.pos.size(); ++i)
    if (b.state[i].type == kSurface && b.a.pos[i].x > 0.1 && b.a.pos[i].x < 0.3) {
      EXPECT_GT(b.state[i].normal.z, 0.999);
    }
}

TEST(FreeSurface, BlockOnAFloorAlsoHasSideSurfaces2D) {
  const double dp = 0.01;
  const Block b = make_block(2, 30, 1, 15, 3, false, dp, 1.5);
  expect_surface_is(b, 2, 30, 1, 15, false, dp);
}

TEST(FreeSurface, StillWaterTankTopLayerOnly3D) {
  const double dp = 0.02;
  const Block b = make_block(3, 12, 12, 8, 3, true, dp, 1.5);
  expect_surface_is(b, 3, 12, 12, 8, true, dp);
}

TEST(FreeSurface, NearSurfaceLayerLiesBelowTheSurface) {
  const double dp = 0.01, h = 1.5 * dp;
  const Block b = make_block(2, 40, 1, 20, 3, true, dp, 1.5);
  for (std::size_t i = 0; i < b.a.pos.size(); ++i) {
    if (b.a.type[i] != kFluid) continue;
    const double depth = 20 * dp - b.a.pos[i].z;  // below the top of the block
    if (b.state[i].type == kNearSurface) {
      EXPECT_LT(depth, 2 * h + dp) << "near-surface particle too deep";
      EXPECT_GT(b.state[i].normal.z, 0.99) << b.a.pos[i].x << " " << b.a.pos[i].z << " dmin " << b.state[i].d_min;
    }
    if (depth > 2 * h + dp) {
      EXPECT_EQ(b.state[i].type, kInterior);
    }
  }
}

TEST(FreeSurface, DropNormalsAreRadialWithinFiveDegrees) {
  const double dp = 0.01, radius = 0.2, h = 1.5 * dp;
  // Concentric rings at radius (k + 1/2) dp, each with round(2 pi r / dp) particles: a drop whose outer
  // ring is the surface (a square lattice cut by a circle would give a staircase, whose normals are not
  // radial).
  std::vector<Vec3d> pos;
  const int rings = int(radius / dp);
  for (int k = 0; k < rings; ++k) {
    const double r = (k + 0.5) * dp;
    const int count = std::max(1, int(std::lround(2 * kPi * r / dp)));
    for (int j = 0; j < count; ++j) {
      const double phi = 2 * kPi * (j + 0.5 * (k % 2)) / count;
      pos.emplace_back(r * std::cos(phi), 0, r * std::sin(phi));
    }
  }
  Arrays a;
  a.cells.configure(Vec3d(-0.3, 0, -0.3), Vec3d(0.3, 0, 0.3), 2 * h, 2, 2);
  a.place(pos, std::vector<std::uint8_t>(pos.size(), kFluid));
  SurfaceParams p;
  p.h = real(h);
  p.support2 = real(4 * h * h);
  p.mass_fluid = p.mass_bound = real(1000 * dp * dp);
  p.thresholds = SurfaceThresholds::for_dim(2);
  std::vector<SurfaceState> state;
  SurfaceScratch scratch;
  detect_free_surface(WendlandC2(h, 2), p, a.cells, a.in(), state, scratch);
  int surface = 0;
  double worst = 0;
  for (std::size_t i = 0; i < a.pos.size(); ++i) {
    if (state[i].type != kSurface) continue;
    ++surface;
    const Vec3d radial = a.pos[i] * (1.0 / norm(a.pos[i]));
    const double c = std::min(1.0, double(dot(Vec3f(radial), state[i].normal)));
    worst = std::max(worst, std::acos(c) * 180 / kPi);
  }
  std::printf("drop: %d surface particles, worst normal error %.2f degrees\n", surface, worst);
  const int outer = int(std::lround(2 * kPi * (rings - 0.5) * dp / dp));
  EXPECT_EQ(surface, outer);  // exactly the outer ring
  EXPECT_LT(worst, 5.0);
}

TEST(FreeSurface, PerturbedLatticeKeepsItsClassification) {
  const double dp = 0.01;
  const Block ref = make_block(2, 40, 1, 20, 3, true, dp, 1.5);
  const Block pert = make_block(2, 40, 1, 20, 3, true, dp, 1.5, 0.1, 42);
  // Same generation order, so particle ids line up after sorting: compare by nearest lattice site.
  std::vector<int> ref_type(40 * 20, -1), pert_type(40 * 20, -1);
  const auto site = [&](const Vec3d& x) { return int(std::floor(x.z / dp)) * 40 + int(std::floor(x.x / dp)); };
  for (std::size_t i = 0; i < ref.a.pos.size(); ++i)
    if (ref.a.type[i] == kFluid) ref_type[site(ref.a.pos[i])] = ref.state[i].type >= kSurface;
  for (std::size_t i = 0; i < pert.a.pos.size(); ++i)
    if (pert.a.type[i] == kFluid) pert_type[site(pert.a.pos[i])] = pert.state[i].type >= kSurface;
  int same = 0;
  for (std::size_t s = 0; s < ref_type.size(); ++s) same += ref_type[s] == pert_type[s];
  const double fraction = double(same) / double(ref_type.size());
  std::printf("perturbed lattice (+-0.1 dp): %.2f %% of particles keep their classification\n", 100 * fraction);
  EXPECT_GE(fraction, 0.98);
}

}  // namespace
}  // namespace shoal
