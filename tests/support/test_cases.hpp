// Small in-memory cases for tests.
#pragma once
#include <string>

namespace shoal::testing {

// A 2D fluid box [0, w] x [0, d] in an open tank, with parameters appended verbatim.
inline std::string tank_case_2d(double w, double d, double dp, const std::string& extra_params = "",
                                int layers = 3) {
  return "<case name=\"t\" dim=\"2\"><parameters>"
         "<parameter key=\"dp\" value=\"" + std::to_string(dp) + "\"/>"
         "<parameter key=\"hdp\" value=\"1.5\"/>"
         "<parameter key=\"Visco\" value=\"0.01\"/>"
         "<parameter key=\"TimeMax\" value=\"1\"/><parameter key=\"TimeOut\" value=\"0.1\"/>" + extra_params +
         "</parameters><geometry>"
         "<domain min=\"-0.5 -0.5\" max=\"" + std::to_string(w + 0.5) + " " + std::to_string(2 * d + 0.5) + "\"/>"
         "<tank min=\"0 0\" max=\"" + std::to_string(w) + " " + std::to_string(2 * d) + "\" layers=\"" +
         std::to_string(layers) + "\"/>"
         "<fluid min=\"0 0\" max=\"" + std::to_string(w) + " " + std::to_string(d) + "\"/>"
         "</geometry></case>";
}

}  // namespace shoal::testing
