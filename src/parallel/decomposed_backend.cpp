#include "parallel/decomposed_backend.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace shoal {

namespace {

using clock_type = std::chrono::steady_clock;
double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}
double along(const Vec3d& p, int axis) { return axis == 0 ? p.x : axis == 1 ? p.y : p.z; }

// Host particles to bytes and back (download's gather).
Bytes to_bytes(const Particles& p) {
  Bytes b;
  put_array(b, p.pos); put_array(b, p.vel); put_array(b, p.rho); put_array(b, p.type); put_array(b, p.id);
  put_array(b, p.body); put_array(b, p.surface_type); put_array(b, p.surface_normal); put_array(b, p.psi);
  put(b, std::uint64_t(p.lagged.size()));
  for (const auto& l : p.lagged) {
    put_array(b, std::vector<char>(l.name.begin(), l.name.end()));
    put_array(b, l.bytes);
  }
  return b;
}

template <class T>
void append_to(std::vector<T>& to, const std::vector<T>& from) { to.insert(to.end(), from.begin(), from.end()); }

void append_bytes(Particles& to, const Bytes& b) {
  ByteReader r{b};
  Particles p;
  r.get_array(p.pos); r.get_array(p.vel); r.get_array(p.rho); r.get_array(p.type); r.get_array(p.id);
  r.get_array(p.body); r.get_array(p.surface_type); r.get_array(p.surface_normal); r.get_array(p.psi);
  const auto lagged = r.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < lagged; ++k) {
    std::vector<char> name;
    Particles::Lagged l;
    r.get_array(name);
    l.name.assign(name.begin(), name.end());
    r.get_array(l.bytes);
    p.lagged.push_back(std::move(l));
  }
  append_to(to.pos, p.pos); append_to(to.vel, p.vel); append_to(to.rho, p.rho); append_to(to.type, p.type);
  append_to(to.id, p.id); append_to(to.body, p.body); append_to(to.surface_type, p.surface_type);
  append_to(to.surface_normal, p.surface_normal); append_to(to.psi, p.psi);
  for (auto& l : p.lagged) {
    auto same = std::find_if(to.lagged.begin(), to.lagged.end(), [&](const auto& t) { return t.name == l.name; });
    if (same == to.lagged.end()) to.lagged.push_back(std::move(l));
    else append_to(same->bytes, l.bytes);
  }
}

}  // namespace

DecomposedBackend::DecomposedBackend(std::unique_ptr<Backend> local, Comm& comm, int axis, double grid_lo,
                                     double grid_hi, double halo, int bodies)
    : local_(std::move(local)), comm_(comm), lo_(grid_lo), hi_(grid_hi), halo_(halo) {
  slabs_.axis = axis;
  local_->expect_bodies(bodies);
  counts_.assign(std::size_t(comm_.size()), 0);
}

std::string DecomposedBackend::name() const {
  return local_->name() + " on each of " + std::to_string(comm_.size()) + " MPI ranks (" + comm_.library() +
         "; slabs along " + std::string(1, "xyz"[slabs_.axis]) + ", halo " + std::to_string(halo_) + " m)";
}

bool DecomposedBackend::cut(std::string& why) {
  std::vector<std::uint64_t> hist(kBins, 0);
  local_->positions(pos_);
  add_to_histogram(pos_, slabs_.axis, lo_, hi_, hist);
  comm_.sum(hist.data(), kBins);
  Slabs s;
  if (!balanced_slabs(hist, lo_, hi_, comm_.size(), slabs_.axis, s, why)) return false;
  slabs_ = s;
  return true;
}

void DecomposedBackend::upload(const Particles& particles) {
  local_->upload(comm_.rank() == 0 ? particles : Particles());
  std::string why;
  if (!cut(why)) throw std::runtime_error(why + ": run on fewer ranks");
  migrate();
  if (std::find(counts_.begin(), counts_.end(), 0) != counts_.end())
    throw std::runtime_error("a rank was left with no particle: run on fewer ranks");
}

void DecomposedBackend::download(Particles& particles) const {
  Particles mine;
  local_->download(mine);
  const std::vector<Bytes> all = comm_.gather(to_bytes(mine), 0);
  particles = Particles();
  for (const auto& b : all) append_bytes(particles, b);
}

void DecomposedBackend::count() {
  std::fill(counts_.begin(), counts_.end(), 0);
  counts_[std::size_t(comm_.rank())] = local_->size();
  comm_.sum(counts_.data(), int(counts_.size()));
  global_ = 0;
  for (auto c : counts_) global_ += c;
}

void DecomposedBackend::start_lists() {
  lists_.resize(std::size_t(comm_.size()));
  for (auto& l : lists_) l.clear();  // (their memory is kept from step to step)
  leaving_.clear();
}

void DecomposedBackend::send_lists(bool halo) {
  const int me = comm_.rank(), ranks = comm_.size();
  std::vector<Bytes> send(static_cast<std::size_t>(ranks));
  for (int r = 0; r < ranks; ++r) {
    if (r == me) continue;
    const auto& list = lists_[std::size_t(r)];
    put(send[std::size_t(r)], std::uint32_t(list.size()));
    if (halo) times_.halo_particles += double(list.size());
    if (!list.empty()) local_->pack(list, halo, send[std::size_t(r)]);
  }
  local_->remove(leaving_);
  const std::vector<Bytes> recv = comm_.exchange(send);
  for (int r = 0; r < ranks; ++r) {
    if (r == me || recv[std::size_t(r)].empty()) continue;
    ByteReader head{recv[std::size_t(r)]};
    const auto n = head.get<std::uint32_t>();
    std::size_t at = head.at;
    if (n || halo) local_->append(recv[std::size_t(r)], at, n, halo);  // (a halo of 0 still marks it as held)
  }
}

void DecomposedBackend::migrate() {
  const auto t0 = clock_type::now();
  local_->positions(pos_);
  start_lists();
  for (std::uint32_t i = 0; i < pos_.size(); ++i) {
    const int o = slabs_.owner(along(pos_[i], slabs_.axis));
    if (o == comm_.rank()) continue;
    lists_[std::size_t(o)].push_back(i);
    leaving_.push_back(i);
  }
  send_lists(false);
  count();
  ++times_.migrations;
  times_.migrate_s += seconds_since(t0);
}

void DecomposedBackend::exchange_halo() {
  const auto t0 = clock_type::now();
  local_->positions(pos_);
  start_lists();
  for (std::uint32_t i = 0; i < pos_.size(); ++i) {
    int first, last;
    slabs_.near(along(pos_[i], slabs_.axis), halo_, first, last);
    for (int r = first; r <= last; ++r)
      if (r != comm_.rank()) lists_[std::size_t(r)].push_back(i);
  }
  send_lists(true);
  times_.halo_s += seconds_since(t0);
}

StepMaxima DecomposedBackend::interact() {
  exchange_halo();
  const auto t0 = clock_type::now();
  const StepMaxima m = local_->interact();
  local_->drop_halo();
  times_.interact_s += seconds_since(t0);
  ++times_.interactions;
  double v[4] = {m.ace, m.vel, m.visc_dt, m.clean_speed};
  comm_.max(v, 4);
  return {v[0], v[1], v[2], v[3]};
}

InvalidParticle DecomposedBackend::exclude_invalid(double time, long step, std::vector<ExcludedParticle>& excluded) {
  const std::size_t before = excluded.size();
  const InvalidParticle bad = local_->exclude_invalid(time, step, excluded);
  // Every rank's new exclusions (in rank order) and its non-finite particle, on every rank.
  Bytes mine;
  put(mine, bad);
  put_array(mine, std::vector<ExcludedParticle>(excluded.begin() + long(before), excluded.end()));
  const std::vector<Bytes> all = comm_.all_gather(mine);
  excluded.resize(before);
  InvalidParticle first;
  for (const auto& b : all) {
    ByteReader r{b};
    const auto rank_bad = r.get<InvalidParticle>();
    std::vector<ExcludedParticle> e;
    r.get_array(e);
    excluded.insert(excluded.end(), e.begin(), e.end());
    if (rank_bad.found && !first.found) first = rank_bad;
  }
  if (first.found) return first;  // the run fails: every rank rewinds its own particles
  migrate();
  const double mean = double(global_) / comm_.size();
  const double largest = double(*std::max_element(counts_.begin(), counts_.end()));
  if (largest > kRebalance * mean) {
    const auto t0 = clock_type::now();
    std::string why;
    if (cut(why)) {
      migrate();
      ++times_.rebalances;
    }
    times_.rebalance_s += seconds_since(t0);
  }
  return {};
}

void DecomposedBackend::gauge_sums(const std::vector<GaugeProbe>& probes, const ProbeContext& c,
                                   std::vector<double>& sums) {
  local_->gauge_sums(probes, c, sums);
  // The highest-z probes: NaN (no particle) as -inf through a maximum; the others summed.
  std::vector<double> highest(sums.size(), -std::numeric_limits<double>::infinity());
  std::size_t at = 0;
  for (const auto& g : probes) {
    for (int k = 0; k < g.samples * kProbeSums; ++k, ++at) {
      if (g.kind != kProbeMaxZ) continue;
      if (!std::isnan(sums[at])) highest[at] = sums[at];
      sums[at] = 0;
    }
  }
  comm_.sum(sums.data(), int(sums.size()));
  comm_.max(highest.data(), int(highest.size()));
  at = 0;
  for (const auto& g : probes)
    for (int k = 0; k < g.samples * kProbeSums; ++k, ++at)
      if (g.kind == kProbeMaxZ) sums[at] = std::isinf(highest[at]) ? NAN : highest[at];
}

std::string DecomposedBackend::report() const {
  char buf[400];
  const double per = times_.interactions ? times_.halo_particles / double(times_.interactions) : 0;
  std::snprintf(buf, sizeof buf,
                "rank %d of %d: %zu particles now; interaction %.2f s, halo %.2f s (%.0f copies sent an "
                "interaction), migration %.2f s, re-balance %.2f s (%ld times)",
                comm_.rank(), comm_.size(), local_->size(), times_.interact_s, times_.halo_s, per, times_.migrate_s,
                times_.rebalance_s, times_.rebalances);
  return buf;
}

}  // namespace shoal
