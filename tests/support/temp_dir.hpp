// An empty directory of the test's own under the system's temporary directory (the pid keeps parallel
// test processes apart).
#pragma once
#include <unistd.h>

#include <filesystem>
#include <string>

namespace shoal::testing {

inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("shoal_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace shoal::testing
