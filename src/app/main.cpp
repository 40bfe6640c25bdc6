// shoal: the command line. `shoal run CASE [-o DIR] [--set key=value]...`, `shoal check CASE`,
// `shoal params [--markdown]`, `shoal version`. Exit codes: 0 ok, 1 physics failed, 2 bad input, 3 interrupted.
#include <csignal>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "shoal/core/error.hpp"

namespace {
volatile std::sig_atomic_t g_stop = 0;  // the only global: a signal handler can reach nothing else
void on_signal(int) { g_stop = 1; }
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    return shoal::run_command_line(args, &g_stop);
  } catch (const shoal::CaseError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}
