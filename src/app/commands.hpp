#pragma once
#include <csignal>
#include <string>
#include <vector>

namespace shoal {
// Parses and runs one command line (without the program name); returns the exit code.
int run_command_line(const std::vector<std::string>& args, const volatile std::sig_atomic_t* stop);
std::string usage();
}  // namespace shoal
