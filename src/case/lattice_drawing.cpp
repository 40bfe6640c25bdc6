#include "case/lattice_drawing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "shoal/core/error.hpp"

namespace shoal {

namespace {

// The node of coordinate x on an axis from a: floor((x - a)/dp + 1/2), GenCase's rounding (a tie goes up).
long node_of(double x, double a, double dp) { return long(std::floor((x - a) / dp + 0.5)); }

double axis(const Vec3d& v, int a) { return a == 0 ? v.x : a == 1 ? v.y : v.z; }

}  // namespace

long lattice_nodes(double a, double b, double dp) {
  const double n = std::floor((b - a) / dp + 1e-9);
  if (!(n >= 0)) return 0;
  return n < 1e15 ? long(n) + 1 : long(1e15);
}

LatticeNodes rasterize(const LatticeDrawing& d, double max_nodes) {
  LatticeNodes out;
  for (int a = 0; a < 3; ++a) out.n[a] = lattice_nodes(axis(d.pointmin, a), axis(d.pointmax, a), d.dp);
  const double total = double(out.n[0]) * double(out.n[1]) * double(out.n[2]);
  if (total > max_nodes || total == 0) {
    const SourceRef& src = d.ops.empty() ? SourceRef{} : d.ops.front().src;
    throw CaseError(src.file, 0, "<definition>",
                    total == 0 ? "pointmax lies below pointmin"
                               : "the lattice from pointmin to pointmax at dp = " + std::to_string(d.dp) + " has " +
                                     std::to_string(total) + " nodes (limit " + std::to_string(max_nodes) + ")",
                    total == 0 ? "give pointmax >= pointmin on every axis"
                               : "increase dp or bring pointmin and pointmax closer to what is drawn");
  }
  if (d.ops.size() > 65535)
    throw CaseError(d.ops.front().src.file, d.ops.back().src.line, "<mainlist>", "more than 65,535 drawing commands",
                    "draw fewer, larger boxes");
  out.owner.assign(std::size_t(total), 0);
  for (std::size_t o = 0; o < d.ops.size(); ++o) {
    const DrawOp& op = d.ops[o];
    long first[3], last[3], lo[3], hi[3];  // the box's node range, and the part of it on the lattice
    for (int a = 0; a < 3; ++a) {
      first[a] = node_of(axis(op.min, a), axis(d.pointmin, a), d.dp);
      last[a] = node_of(axis(op.max, a), axis(d.pointmin, a), d.dp);
      lo[a] = std::max(0L, first[a]);
      hi[a] = std::min(out.n[a] - 1, last[a]);
    }
    if (lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]) continue;
    const std::uint16_t value = op.kind == DrawOp::Kind::Void ? 0 : std::uint16_t(o + 1);
    const auto fill = [&](long i0, long i1, long j0, long j1, long k0, long k1) {
      for (long k = k0; k <= k1; ++k)
        for (long j = j0; j <= j1; ++j)
          for (long i = i0; i <= i1; ++i) out.owner[std::size_t(i + out.n[0] * (j + out.n[1] * k))] = value;
    };
    if (op.fill) {  // a flood fill from the seed through the box's empty nodes
      if (value == 0) continue;  // (void over empty nodes changes nothing)
      long s[3];
      for (int a = 0; a < 3; ++a) s[a] = node_of(axis(op.seed, a), axis(d.pointmin, a), d.dp);
      const auto inside = [&](long i, long j, long k) {
        return i >= lo[0] && i <= hi[0] && j >= lo[1] && j <= hi[1] && k >= lo[2] && k <= hi[2];
      };
      const auto at = [&](long i, long j, long k) { return std::size_t(i + out.n[0] * (j + out.n[1] * k)); };
      if (!inside(s[0], s[1], s[2]) || out.owner[at(s[0], s[1], s[2])] != 0) continue;
      std::vector<std::array<long, 3>> stack{{s[0], s[1], s[2]}};
      out.owner[at(s[0], s[1], s[2])] = value;
      while (!stack.empty()) {
        const auto [i, j, k] = stack.back();
        stack.pop_back();
        const long step[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
        for (const auto& st : step) {
          const long a = i + st[0], b = j + st[1], c = k + st[2];
          if (!inside(a, b, c) || out.owner[at(a, b, c)] != 0) continue;
          out.owner[at(a, b, c)] = value;
          stack.push_back({a, b, c});
        }
      }
      continue;
    }
    if (op.faces & kFaceSolid) { fill(lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]); continue; }
    // A face is the first or last layer of the box's range, drawn where that layer lies on the lattice (the
    // front and back faces of a 2D case lie off its one y layer).
    const auto face = [&](int a, long at) {
      if (at < 0 || at >= out.n[a]) return;
      fill(a == 0 ? at : lo[0], a == 0 ? at : hi[0], a == 1 ? at : lo[1], a == 1 ? at : hi[1], a == 2 ? at : lo[2],
           a == 2 ? at : hi[2]);
    };
    const bool flat = out.n[1] == 1;
    if (op.faces & kFaceLeft) face(0, first[0]);
    if (op.faces & kFaceRight) face(0, last[0]);
    if (!flat && (op.faces & kFaceFront)) face(1, first[1]);
    if (!flat && (op.faces & kFaceBack)) face(1, last[1]);
    if (op.faces & kFaceBottom) face(2, first[2]);
    if (op.faces & kFaceTop) face(2, last[2]);
  }
  return out;
}

DrawnExtent drawn_extent(const LatticeDrawing& d, const LatticeNodes& nodes) {
  DrawnExtent e;
  for (long k = 0; k < nodes.n[2]; ++k)
    for (long j = 0; j < nodes.n[1]; ++j)
      for (long i = 0; i < nodes.n[0]; ++i) {
        const std::int32_t o = nodes.at(i, j, k);
        if (o < 0) continue;
        const Vec3d p = nodes.node(i, j, k, d);
        e.min = Vec3d(std::min(e.min.x, p.x), std::min(e.min.y, p.y), std::min(e.min.z, p.z));
        e.max = Vec3d(std::max(e.max.x, p.x), std::max(e.max.y, p.y), std::max(e.max.z, p.z));
        if (d.ops[std::size_t(o)].kind == DrawOp::Kind::Fluid) {
          ++e.fluid;
          e.fluid_min = Vec3d(std::min(e.fluid_min.x, p.x), std::min(e.fluid_min.y, p.y), std::min(e.fluid_min.z, p.z));
          e.fluid_max = Vec3d(std::max(e.fluid_max.x, p.x), std::max(e.fluid_max.y, p.y), std::max(e.fluid_max.z, p.z));
        } else {
          ++e.bound;
        }
      }
  return e;
}

bool parse_faces(const std::string& text, unsigned& faces, std::string& bad) {
  faces = 0;
  std::string word;
  const auto take = [&]() {
    const auto a = word.find_first_not_of(" \t\r\n"), b = word.find_last_not_of(" \t\r\n");
    const std::string w = a == std::string::npos ? "" : word.substr(a, b - a + 1);
    word.clear();
    if (w == "solid" || w == "all") faces |= kFaceSolid;
    else if (w == "left") faces |= kFaceLeft;
    else if (w == "right") faces |= kFaceRight;
    else if (w == "front") faces |= kFaceFront;
    else if (w == "back") faces |= kFaceBack;
    else if (w == "bottom") faces |= kFaceBottom;
    else if (w == "top") faces |= kFaceTop;
    else { bad = w; return false; }
    return true;
  };
  for (char ch : text) {
    if (ch != '|') { word += ch; continue; }
    if (!take()) return false;
  }
  if (!take()) return false;
  return faces != 0;
}

std::string faces_text(unsigned faces) {
  if (faces & kFaceSolid) return "solid";
  std::string s;
  const std::pair<unsigned, const char*> names[] = {{kFaceLeft, "left"},     {kFaceRight, "right"}, {kFaceFront, "front"},
                                                    {kFaceBack, "back"},     {kFaceBottom, "bottom"}, {kFaceTop, "top"}};
  for (const auto& [bit, name] : names)
    if (faces & bit) s += (s.empty() ? "" : " | ") + std::string(name);
  return s;
}

}  // namespace shoal
