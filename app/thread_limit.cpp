#include "thread_limit.h"

#include <sched.h>
#include <unistd.h>

#include <cstdlib>
#include <ostream>
#include <thread>

namespace app {

unsigned int available_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0)
    return static_cast<unsigned int>(CPU_COUNT(&set));
  const unsigned int n = std::thread::hardware_concurrency();
  return n > 0 ? n : 1;
}

unsigned int capped_threads(unsigned int requested, unsigned int cores, std::ostream &warnings) {
  if (requested <= cores)
    return requested;
  warnings << "triaxial: warning: Numerics/Threads = " << requested << " is more than the " << cores
           << " cores this run may use; using " << cores << " threads\n";
  return cores;
}

void reexec_with_bounded_spin(char **argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT"))
    return;
  // The variable also marks the re-executed program, which then returns above: no loop.
  if (setenv("GOMP_SPINCOUNT", wait_spin_count, 1) != 0)
    return;
  execv("/proc/self/exe", argv);
}

} // namespace app
