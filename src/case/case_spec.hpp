// What a case file says, as plain validated data (SI units). Nothing downstream touches XML.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "case/parameters.hpp"
#include "shoal/physics/damping.hpp"
#include "shoal/physics/solitary_wave.hpp"
#include "shoal/physics/wave_absorption.hpp"
#include "shoal/physics/wave_spectrum.hpp"
#include "shoal/physics/wavemaker.hpp"
#include "shoal/core/vec.hpp"

namespace shoal {

struct SourceRef {  // where a geometry item was written, for error messages
  std::string file;
  int line = 0;
};

struct BoxSpec {  // axis-aligned box [min, max]
  Vec3d min, max;
  SourceRef src;
};

// Walls drawn as `layers` layers of boundary particles around the interior box, outside it, at (k + 1/2) dp
// from each face (src/case/generate.cpp, wall_axis); the top is open unless closed_top.
struct TankSpec {
  BoxSpec interior;
  int layers = 1;
  bool closed_top = false;
};

// One piece of a chained motion (a DualSPHysics <motion>): over [t0, t1) the displacement is
//   start + velocity (t - t0) + amplitude * (sin(2 pi frequency (t - t0) + phase) - sin(phase)),
// per axis (the sine part is zero at t0, so the chain is continuous).
struct MotionSegment {
  double t0 = 0, t1 = 0;
  Vec3d start, velocity, amplitude, frequency, phase;
};

// A chain of movements as a DualSPHysics <motion> writes it: from movement `first` at `start`, each for its
// duration (infinite: the rest of the run), then its `next` (-1: the motion ends and the wall rests), cut at
// `finish`. Expanded into MotionSpec::segments up to TimeMax (case/motion.hpp, expand_chain).
struct ChainMovement {
  enum class Kind { Rest, Rect, Sine };  // at rest (DualSPHysics' wait, mvnull), mvrect, mvrectsinu
  Kind kind = Kind::Rest;
  int id = 0, next = -1, line = 0;       // line: where it was written
  double duration = 0;                   // <= 0: the rest of the run
  Vec3d velocity, amplitude, frequency, phase;  // Rect: velocity; Sine: per axis, phase in radians
};
struct MotionChain {
  std::vector<ChainMovement> movements;
  int first = 0;
  double start = 0, finish = 0;  // finish <= 0: none
};

// A prescribed rigid motion of a block of boundary particles (displacement from the initial position).
struct MotionSpec {
  enum class Kind { Piston, Sinusoidal, TimeSeries, Segments, Spectral, Solitary };
  std::string name;
  SourceRef src;
  Kind kind = Kind::Piston;
  PistonWave piston;                 // Piston: regular waves along `direction`
  SpectralWave spectral;             // Spectral: an irregular sea or a focused group, along `direction`
  SolitaryWave solitary;             // Solitary: one solitary wave, along `direction`
  WaveAbsorption absorption;         // Piston and Spectral: active absorption (<awas>), on top of the generation
  Vec3d direction{1, 0, 0};
  Vec3d hinge;                       // Piston with piston.flap: the flap's hinge (on the bottom), it turns about
                                     // the horizontal axis across `direction` (case/motion.hpp, flap_axis)
  Vec3d amplitude;                   // Sinusoidal: x(t) = amplitude sin(2 pi frequency (t - start) + phase)
  double frequency = 0, phase = 0, start = 0;
  std::vector<double> times;         // TimeSeries: displacements at times, linear in between
  std::vector<Vec3d> displacements;
  MotionChain chain;                    // Segments: the chain as written
  std::vector<MotionSegment> segments;  // and expanded: in time order, each starting where the last ends; at rest
                                        // before the first and after the last
};

struct SolidSpec {  // a box filled with boundary particles, fixed or moved by motions[motion]
  BoxSpec box;
  int motion = -1;
};

// 2D: a straight wall from `from` to `to` (a beach or a sloping bottom), `layers` deep below it;
// fluid under it is not created.
struct SlopeSpec {
  Vec3d from, to;
  int layers = 3;
  SourceRef src;
};

// A box filled with fluid, moving at `velocity` at t = 0 (a jet, a drop); at rest by default. The
// Taylor-Green field instead gives the box the 2D vortex of period (box length along x and z) and speed
// `amplitude`: u = -U cos(kx) sin(kz), w = U sin(kx) cos(kz), with the pressure -(rho0 U^2/4)(cos 2kx + cos 2kz).
struct FluidSpec : BoxSpec {
  enum class Field { Uniform, TaylorGreen };
  Field field = Field::Uniform;
  Vec3d velocity;
  double amplitude = 0;
};

// A drawing on a lattice, as a DualSPHysics case defines its geometry (case/lattice_drawing.hpp places
// the particles; case/dualsphysics_reader.cpp reads it).
enum BoxFaces : unsigned {
  kFaceLeft = 1, kFaceRight = 2, kFaceFront = 4, kFaceBack = 8, kFaceBottom = 16, kFaceTop = 32,
  kFaceSolid = 64,  // every node of the box
};

struct DrawOp {
  enum class Kind : std::uint8_t { Void, Fluid, Bound };
  Kind kind = Kind::Fluid;
  int mk = 0;           // DualSPHysics' mk of the fluid or boundary drawn
  Vec3d min, max;       // the box, after the command's transformation (a translation)
  unsigned faces = kFaceSolid;
  bool fill = false;    // DualSPHysics' fillbox (modefill void): the empty nodes of the box reachable from the
  Vec3d seed;           // seed's node through empty nodes (6 neighbours; 4 in 2D), instead of every node
  SourceRef src;
};

struct LatticeDrawing {
  double dp = 0;
  SourceRef src;             // where the drawing was defined
  Vec3d pointmin, pointmax;  // the lattice's corners; pointmin.y == pointmax.y in 2D
  std::vector<DrawOp> ops;
  std::vector<std::pair<int, int>> moving;  // (boundary mk, index in CaseSpec::motions): walls that move
  bool empty() const { return ops.empty(); }
};

struct GeometrySpec {
  BoxSpec domain;                  // particles leaving it are excluded (on a periodic axis they re-enter)
  bool periodic[3] = {false, false, false};  // x, y, z
  std::vector<FluidSpec> fluid;    // filled with fluid on the lattice
  std::vector<TankSpec> tanks;     // walls
  std::vector<SolidSpec> solids;   // solid boxes filled with boundary particles
  std::vector<SlopeSpec> slopes;   // sloping walls (2D)
  LatticeDrawing drawing;          // a DualSPHysics case's drawing (then the lists above are empty)
};

struct GaugeSpec {
  enum class Kind { Elevation, Velocity, Pressure, MaxZ, Line };
  Kind kind = Kind::Elevation;
  std::string name;
  SourceRef src;
  Vec3d point;                  // Velocity, Pressure: the point; Elevation, MaxZ: x (and y) of the line
  double zmin = 0, zmax = 0, dz = 0;  // Elevation: the vertical line sampled every dz (Line: every dz too)
  Vec3d to;                     // Line: the surface along any line from `point` to `to` (DualSPHysics' swl)
  double threshold = 0;         // Elevation, Line: kernel-sum threshold of "water" (0 = 0.4 in 2D, 0.5 in 3D);
                                // Pressure: the least kernel sum it reads at (0 = 0.5)
  bool walls = false;           // Pressure: of="walls", read the wall particles' pressure (mDBC) instead of the fluid's
  double distlimit = 0;         // MaxZ: horizontal distance from the line
};

struct GaugeSet {
  double interval = 0;  // s between samples (0 = every step)
  std::vector<GaugeSpec> gauges;
};

struct CaseSpec {
  std::string file;  // path as given
  std::string name;
  int dim = 2;       // 2: x-z plane, 3
  ParameterSet params;
  GeometrySpec geometry;
  std::vector<MotionSpec> motions;
  std::vector<DampingZone> damping;
  GaugeSet gauges;
  std::vector<std::string> notes;  // what the loader ignored or changed, for the run log and `shoal check`
};

}  // namespace shoal
