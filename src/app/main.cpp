// shoal: the command line. `shoal run CASE [-o DIR] [--set key=value]...`, `shoal check CASE`,
// `shoal params [--markdown]`, `shoal version`. Exit codes: 0 ok, 1 physics failed, 2 bad input, 3 interrupted.
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "parallel/comm.hpp"
#include "shoal/core/error.hpp"

namespace {
volatile std::sig_atomic_t g_stop = 0;  // the only global: a signal handler can reach nothing else
void on_signal(int) { g_stop = 1; }

// Other runnable threads on the machine now, besides this one (the running count of /proc/loadavg, the median of
// five looks 2 ms apart); -1 when it cannot be read.
int other_runnable_threads() {
  int looks[5];
  for (int& r : looks) {
    r = -1;
    if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
      double l1, l5, l15;
      int running = 0, total = 0;
      if (std::fscanf(f, "%lf %lf %lf %d/%d", &l1, &l5, &l15, &running, &total) == 5) r = running - 1;
      std::fclose(f);
    }
    usleep(2000);
  }
  std::sort(looks, looks + 5);
  return looks[2];
}

// OpenMP's threads spin between parallel loops unless told otherwise (libgomp: about 0.3 M spins). On a machine
// whose cores are busy with other jobs the spinning threads take the cores from the working ones; on an idle
// machine spinning is what makes the loops fast. Measured on 2 cores, 200 steps of PistonWaves with 2 threads
// (bench/shared_machine.sh): idle, 2.1 s spinning and 5.7 s passive; beside two busy processes, 10.0 s spinning
// and 5.0 s passive. So Shoal looks once at the start: if other threads are running on the cores its threads
// would use, it sets OMP_WAIT_POLICY=passive and starts itself again (libgomp reads the variable before main);
// otherwise it leaves libgomp's default. A user's own OMP_WAIT_POLICY or GOMP_SPINCOUNT is kept. The choice is
// named in the backend line of `shoal check` and the run log.
void choose_openmp_wait_policy(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;
  const int others = other_runnable_threads();
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  if (others < 0 || cores < 1 || others == 0) return;  // an idle machine (or unknown): spinning is fastest
  const std::string why = std::to_string(others) + " other running thread" + (others > 1 ? "s" : "") + " on " +
                          std::to_string(cores) + " cores at the start";
  if (setenv("OMP_WAIT_POLICY", "passive", 1) != 0 || setenv("SHOAL_WAIT_POLICY_SET", why.c_str(), 1) != 0) return;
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
  std::unique_ptr<shoal::Comm> comm;
  try {
    comm = shoal::make_comm(&argc, &argv);  // MPI only when mpirun started this process
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  const bool several = comm->size() > 1;
  // An error every rank meets alike (bad input) is said once, by rank 0; one that a single rank meets stops them
  // all (MPI_Abort), since the others would wait for it for ever.
  const auto say = [&](const char* what) {
    if (several) std::cerr << "error (rank " << comm->rank() << "): " << what << "\n";
    else std::cerr << "error: " << what << "\n";
  };
  try {
    return shoal::run_command_line(args, &g_stop, comm.get());
  } catch (const shoal::QuietExit& q) {
    return q.code;
  } catch (const shoal::CaseError& e) {
    if (comm->rank() == 0) std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const shoal::OutputError& e) {
    say(e.what());
    if (several) comm->abort(1);
    return 1;
  } catch (const std::exception& e) {
    say(e.what());
    if (several) comm->abort(2);
    return 2;
  }
}
