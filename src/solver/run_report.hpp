// run.json (what ran, how it ended) and excluded.csv (particles removed from the run, with reasons).
#pragma once
#include <string>
#include <vector>

#include "model/version.hpp"
#include "solver/simulation.hpp"

namespace shoal {

void write_run_json(const std::string& path, const Simulation& sim, const RunSummary& summary);
void write_excluded_csv(const std::string& path, const std::vector<ExcludedParticle>& excluded);

}  // namespace shoal
