#pragma once
#include <csignal>
#include <string>
#include <vector>

namespace shoal {
class Comm;
// Parses and runs one command line (without the program name); returns the exit code. comm: the ranks of a
// decomposed run (parallel/comm.hpp); null: one process.
int run_command_line(const std::vector<std::string>& args, const volatile std::sig_atomic_t* stop,
                     Comm* comm = nullptr);
// Thrown on the ranks that leave because another one failed (that one reports the error): exit with `code`.
struct QuietExit {
  int code;
};
std::string usage();
}  // namespace shoal
