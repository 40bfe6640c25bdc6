#include "output/atomic_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "shoal/core/error.hpp"

namespace shoal {

void fail_output(const std::string& tmp, const std::string& message) {
  std::error_code ec;
  std::filesystem::remove(tmp, ec);  // a partial file never stays beside the complete ones
  throw OutputError(message);
}

void commit_file(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    fail_output(tmp, "cannot rename " + tmp + " to " + path + ": " + std::strerror(errno));
}

void write_file_atomic(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) fail_output(tmp, "cannot write " + tmp + ": " + std::strerror(errno));
    out << content;
    out.close();
    if (!out) fail_output(tmp, "error writing " + tmp + " (disk full or file-size limit?)");
  }
  commit_file(tmp, path);
}

void make_directories(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) throw std::runtime_error("cannot create directory " + path + ": " + ec.message());
}

bool keep_csv_rows_until(const std::string& path, double time) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line, kept;
  bool header = true;
  // Times are written with 9 significant digits: a row at the restart time itself is kept.
  const double limit = time + 1e-8 * std::max(1.0, std::fabs(time));
  while (std::getline(in, line)) {
    if (header || std::strtod(line.c_str(), nullptr) <= limit) kept += line + "\n";
    header = false;
  }
  in.close();
  write_file_atomic(path, kept);
  return true;
}

}  // namespace shoal
