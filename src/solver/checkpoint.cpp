#include "solver/checkpoint.hpp"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "output/atomic_file.hpp"
#include "shoal/core/error.hpp"

namespace shoal {

namespace {

constexpr char kMagic[8] = {'S', 'H', 'O', 'A', 'L', 'C', 'K', 'P'};
constexpr std::uint32_t kVersion = 4;  // 2: the lagged fields; 3: each frame's fluid count; 4: the active absorption's
                                       // state (1 to 3 are read too)

// Streams straight into the file (no copy of the particle arrays on the way).
class Writer {
 public:
  explicit Writer(std::ostream& out) : out_(out) {}
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable<T>::value, "plain data only");
    out_.write(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void text(const std::string& s) {
    pod(std::uint64_t(s.size()));
    out_.write(s.data(), std::streamsize(s.size()));
  }
  template <class T>
  void array(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable<T>::value, "plain data only");
    pod(std::uint64_t(v.size()));
    out_.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(T)));
  }

 private:
  std::ostream& out_;
};

class Reader {
 public:
  Reader(std::string bytes, std::string path) : bytes_(std::move(bytes)), path_(std::move(path)) {}
  template <class T>
  void pod(T& v) { take(&v, sizeof v); }
  void text(std::string& s) {
    std::uint64_t n = 0;
    pod(n);
    check(n);
    s.assign(bytes_.data() + at_, n);
    at_ += n;
  }
  template <class T>
  void array(std::vector<T>& v) {
    std::uint64_t n = 0;
    pod(n);
    if (n > (bytes_.size() - at_) / sizeof(T)) check(bytes_.size() - at_ + 1);  // (n * sizeof(T) could overflow)
    v.resize(n);
    take(v.data(), n * sizeof(T));
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  void check(std::uint64_t n) const {
    if (n > bytes_.size() - at_)
      throw CaseError(path_, 0, "checkpoint", "the file is truncated",
                      "it was not written completely; run the case again without --restart");
  }
  void take(void* dst, std::size_t n) {
    check(n);
    if (n) std::memcpy(dst, bytes_.data() + at_, n);
    at_ += n;
  }
  std::string bytes_, path_;
  std::size_t at_ = 0;
};

// Plain structs, written field by field so that their padding never reaches the file.
template <class IO, class D>
void diagnostics_fields(IO& io, D& d) {
  io.pod(d.rows); io.pod(d.rho_ratio_min); io.pod(d.rho_ratio_max); io.pod(d.mach_max); io.pod(d.div_u_max);
  io.pod(d.penetrations_max); io.pod(d.non_finite_max); io.pod(d.first_penetration_id);
  io.pod(d.first_penetration_time); io.pod(d.mass_first); io.pod(d.mass_last); io.pod(d.kinetic_energy_max);
  io.pod(d.kinetic_energy_last);
}

template <class IO, class E>
void excluded_fields(IO& io, E& e) {
  io.pod(e.id); io.pod(e.pos); io.pod(e.vel); io.pod(e.rho);
  io.pod(e.reason); io.pod(e.time); io.pod(e.step);
}

template <class IO, class C>
void scalar_fields(IO& io, C& c) {
  io.pod(c.time); io.pod(c.step); io.pod(c.next_out); io.pod(c.time_out); io.pod(c.gauge_next); io.pod(c.dt_next);
  io.pod(c.wall_s); io.pod(c.dt_min); io.pod(c.dt_max); io.pod(c.dt_min_hits);
  io.pod(c.particles_initial); io.pod(c.fluid_initial); io.pod(c.excluded_density); io.pod(c.excluded_position);
  io.pod(c.restarts);
}

template <class IO, class P>
void particle_fields(IO& io, P& p) {
  io.array(p.pos); io.array(p.vel); io.array(p.rho); io.array(p.type); io.array(p.id); io.array(p.body);
  io.array(p.psi);
}

}  // namespace

bool restart_free_key(const std::string& key) {
  return key == "TimeMax" || key == "TimeOut" || key == "backend" || key == "threads" || key == "gpu" ||
         key == "SaveFreeSurface";
}

std::string checkpoint_path(const std::string& run_dir) { return run_dir + "/checkpoint.bin"; }

void write_checkpoint(const std::string& path, const Checkpoint& c) { write_checkpoint(path, c, c.particles); }

void write_checkpoint(const std::string& path, const Checkpoint& c, const Particles& particles) {
  const std::string tmp = path + ".tmp";
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) fail_output(tmp, "cannot write " + tmp + ": " + std::strerror(errno));
  Writer w(out);
  for (char ch : kMagic) w.pod(ch);
  w.pod(kVersion);
  scalar_fields(w, c);
  diagnostics_fields(w, c.diagnostics);
  w.pod(std::uint64_t(c.frames.size()));
  for (const auto& f : c.frames) { w.text(f.file); w.pod(f.time); w.pod(f.n); w.pod(f.surface); w.pod(f.fluid); }
  w.pod(std::uint64_t(c.excluded.size()));
  for (const auto& e : c.excluded) excluded_fields(w, e);
  w.pod(std::uint64_t(c.params.size()));
  for (const auto& kv : c.params) { w.text(kv.first); w.text(kv.second); }
  particle_fields(w, particles);
  w.pod(std::uint64_t(particles.lagged.size()));
  for (const auto& l : particles.lagged) { w.text(l.name); w.array(l.bytes); }
  w.pod(std::uint64_t(c.absorption.size()));
  for (const auto& a : c.absorption) { w.pod(a.x); w.pod(a.u); w.pod(a.z0); w.pod(std::uint8_t(a.zeroed)); }
  out.close();
  if (!out) fail_output(tmp, "error writing " + tmp + " (disk full or file-size limit?)");
  commit_file(tmp, path);
}

Checkpoint read_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw CaseError(path, 0, "--restart", "there is no checkpoint to restart from (the file cannot be read)",
                    "restart only a run directory that an earlier 'shoal run' of this version wrote, or drop --restart");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  Reader r(bytes.str(), path);
  char magic[8] = {};
  for (char& ch : magic) r.pod(ch);
  std::uint32_t version = 0;
  r.pod(version);
  if (std::memcmp(magic, kMagic, sizeof magic) != 0)
    throw CaseError(path, 0, "--restart", "this is not a Shoal checkpoint", "point -o at the run directory");
  if (version < 1 || version > kVersion)
    throw CaseError(path, 0, "--restart",
                    "checkpoint format " + std::to_string(version) + ", this shoal reads " + std::to_string(kVersion),
                    "restart with the shoal version that wrote it, or run the case again");
  Checkpoint c;
  scalar_fields(r, c);
  diagnostics_fields(r, c.diagnostics);
  std::uint64_t n = 0;
  r.pod(n);
  for (std::uint64_t i = 0; i < n; ++i) {
    FrameRecord f;
    r.text(f.file); r.pod(f.time); r.pod(f.n); r.pod(f.surface);
    if (version >= 3) r.pod(f.fluid);
    c.frames.push_back(f);
  }
  r.pod(n);
  for (std::uint64_t i = 0; i < n; ++i) {
    ExcludedParticle e{};
    excluded_fields(r, e);
    c.excluded.push_back(e);
  }
  r.pod(n);
  for (std::uint64_t i = 0; i < n; ++i) {
    std::pair<std::string, std::string> kv;
    r.text(kv.first); r.text(kv.second);
    c.params.push_back(kv);
  }
  particle_fields(r, c.particles);
  if (version >= 2) {
    r.pod(n);
    for (std::uint64_t i = 0; i < n; ++i) {
      Particles::Lagged l;
      r.text(l.name);
      r.array(l.bytes);
      c.particles.lagged.push_back(std::move(l));
    }
  }
  if (version >= 4) {
    r.pod(n);
    for (std::uint64_t i = 0; i < n; ++i) {
      AbsorptionState a;
      std::uint8_t zeroed = 0;
      r.pod(a.x); r.pod(a.u); r.pod(a.z0); r.pod(zeroed);
      a.zeroed = zeroed != 0;
      c.absorption.push_back(a);
    }
  }
  if (!r.done()) throw CaseError(path, 0, "--restart", "the file has bytes after its end", "run the case again");
  return c;
}

}  // namespace shoal
