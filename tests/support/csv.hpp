// Reads a numeric CSV with one header row (the gauge files): rows of doubles; header optional out.
#pragma once
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace shoal::testing {

inline std::vector<std::vector<double>> read_csv(const std::filesystem::path& p, std::string* header = nullptr) {
  std::ifstream in(p);
  std::vector<std::vector<double>> rows;
  std::string line;
  if (!std::getline(in, line)) return rows;
  if (header) *header = line;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::vector<double> r;
    std::string tok;
    while (std::getline(ss, tok, ',')) r.push_back(std::strtod(tok.c_str(), nullptr));
    rows.push_back(r);
  }
  return rows;
}

}  // namespace shoal::testing
