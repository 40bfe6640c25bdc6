#include "solver/restart.hpp"

#include <cstdio>
#include <map>

#include "case/parameters.hpp"
#include "shoal/core/error.hpp"

namespace shoal {

namespace {

std::string exact(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", x);  // what a case file can say, without binary noise
  return buf;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> physics_parameters(const ParameterSet& params) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [key, value] : params.all()) {
    if (restart_free_key(key)) continue;
    const ParamDef* def = find_parameter(key);
    std::string v = value.text;
    if (def && (def->type == ParamType::Real || def->type == ParamType::Int || def->type == ParamType::Enum))
      v = exact(value.number);
    else if (def && def->type == ParamType::Vec3)
      v = exact(value.vec.x) + " " + exact(value.vec.y) + " " + exact(value.vec.z);
    out.emplace_back(key, v);
  }
  return out;
}

void check_restart_matches(const Checkpoint& ck, const std::string& ck_path, const ParameterSet& params,
                           const Particles& initial) {
  const std::string fix = "restart with the parameters the run was started with (only TimeMax, TimeOut, backend, "
                          "threads, gpu and SaveFreeSurface may change), or run again without --restart";
  std::map<std::string, std::string> was(ck.params.begin(), ck.params.end());
  for (const auto& [key, now] : physics_parameters(params)) {
    const auto it = was.find(key);
    const std::string before = it == was.end() ? "(not set: an older parameter table)" : it->second;
    if (before != now) {
      const ParamValue& v = params.value(key);
      throw CaseError(ck_path, 0, "parameter '" + key + "'",
                      "the checkpoint ran with " + key + " = " + before + ", this run has " + key + " = " + now +
                          (v.origin.empty() ? "" : " (from " + v.origin + ")"),
                      fix);
    }
  }
  if (ck.particles_initial != initial.size() || ck.fluid_initial != initial.count(kFluid))
    throw CaseError(ck_path, 0, "<geometry>",
                    "the checkpoint's run started with " + std::to_string(ck.particles_initial) + " particles (" +
                        std::to_string(ck.fluid_initial) + " fluid), this case makes " + std::to_string(initial.size()) +
                        " (" + std::to_string(initial.count(kFluid)) + ")",
                    "restart with the case file the run was started with, or run again without --restart");
  for (auto id : ck.particles.id)
    if (id >= initial.size())
      throw CaseError(ck_path, 0, "checkpoint", "particle id " + std::to_string(id) + " is not one of this case's",
                      "run again without --restart");
}

Particles particles_to_resume(const Checkpoint& ck, const Particles& initial) {
  Particles p = ck.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (i < p.body.size() && p.body[i] != 0) p.pos[i] = initial.pos[p.id[i]];
  return p;
}

}  // namespace shoal
