// shoal: the command line. `shoal run CASE [-o DIR] [--set key=value]...`, `shoal check CASE`,
// `shoal params [--markdown]`, `shoal version`. Exit codes: 0 ok, 1 physics failed, 2 bad input, 3 interrupted.
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "shoal/core/error.hpp"

namespace {
volatile std::sig_atomic_t g_stop = 0;  // the only global: a signal handler can reach nothing else
void on_signal(int) { g_stop = 1; }

// OpenMP's threads spin between parallel loops unless told otherwise (libgomp: about 0.3 M spins). On a machine
// whose cores are shared with other jobs, the spinning threads take the cores from the working ones: 200 steps of
// PistonWaves took 29-30 s with the default and 11 s with OMP_WAIT_POLICY=passive (issue 38). libgomp reads the
// variable once, before main, so Shoal sets it and starts itself again; a user's own setting is kept.
void choose_openmp_wait_policy(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;
  if (setenv("OMP_WAIT_POLICY", "passive", 1) != 0 || setenv("SHOAL_WAIT_POLICY_SET", "1", 1) != 0) return;
  execv("/proc/self/exe", argv);  // returns only if it failed: go on with the default policy
  unsetenv("OMP_WAIT_POLICY");
  unsetenv("SHOAL_WAIT_POLICY_SET");
}
}  // namespace

int main(int argc, char** argv) {
  choose_openmp_wait_policy(argv);
  std::vector<std::string> args(argv + 1, argv + argc);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGHUP, on_signal);  // a closed terminal or ssh session: write the state and stop, as for SIGTERM
  std::signal(SIGXFSZ, SIG_IGN);   // a file-size limit (ulimit -f) fails the write (exit 1) instead of killing
  try {
    return shoal::run_command_line(args, &g_stop);
  } catch (const shoal::CaseError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const shoal::OutputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
}
