// Restarting a run from its checkpoint (solver/checkpoint.hpp): what must match, and the state to upload.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "case/case_spec.hpp"
#include "solver/checkpoint.hpp"
#include "model/particles.hpp"

namespace shoal {

// The physics parameters of a case as (key, value) pairs, numbers printed to 15 digits ("0.0150" and "0.015" are
// the same); the run-control keys of restart_free_key are left out.
std::vector<std::pair<std::string, std::string>> physics_parameters(const ParameterSet& params);

// Throws CaseError naming the checkpoint and the first parameter that differs (or the particle counts
// when the geometry changed), with the fix.
void check_restart_matches(const Checkpoint& ck, const std::string& ck_path, const ParameterSet& params,
                           const Particles& initial);

// The checkpoint's particles ready for Backend::upload: moving-boundary particles go back to their initial
// positions (the backend keeps those as the origins that Backend::move_bodies displaces).
Particles particles_to_resume(const Checkpoint& ck, const Particles& initial);

}  // namespace shoal
