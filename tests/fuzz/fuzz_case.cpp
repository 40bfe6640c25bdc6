// libFuzzer target: the case loader, the parameter table and the set-up's validation, and the generator's size
// checks, on arbitrary bytes as a case file. A bad case must end in a CaseError (exit 2 in `shoal`); anything
// else — a crash, a sanitizer report, another exception, a hang — is a defect. A case that passes and would
// make at most 20,000 particles is also generated.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "case/generate.hpp"
#include "case/loader.hpp"
#include "shoal/core/error.hpp"
#include "solver/setup.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    const shoal::CaseSpec spec = shoal::load_case_from_string(xml, "fuzz.xml");
    const shoal::SimulationSetup setup = shoal::make_setup(spec);
    const double estimate = shoal::estimate_particle_count(spec, setup.constants.dp);
    if (estimate >= 0 && estimate <= 2e4) (void)shoal::generate_particles(spec, setup.constants);
  } catch (const shoal::CaseError&) {
    // the expected answer to a bad case
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_case: not a CaseError: %s\n", e.what());
    std::abort();
  }
  return 0;
}
