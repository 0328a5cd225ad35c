#pragma once
// Numerics/Threads against the cores the run may use.  More OpenMP threads than cores only slow
// the run down (1024 threads on 2 cores: load 198, the run crawls); they are capped, with a
// warning.  And a waiting OpenMP thread must not spin on a core another process needs: libgomp
// spins up to GOMP_SPINCOUNT (default 300,000 iterations, ~0.1-1 ms) at the end of each
// parallel region, i.e. after every force evaluation, and only throttles the spin when the
// threads outnumber the cores of the affinity mask, not when another process keeps a core busy
// (the example ran 3x slower with 2 threads beside a busy process).  libgomp reads its
// environment once, when it is loaded, before main(): setenv() in main is too late, so the
// program re-executes itself with the wait policy set (README "The command line").
#include <iosfwd>

namespace app {

/// The cores this process may run on (sched_getaffinity: a container or taskset may allow
/// fewer than the machine has), at least 1.
unsigned int available_cores();

/// min(requested, cores); prints a warning naming Numerics/Threads to `warnings` when capped.
unsigned int capped_threads(unsigned int requested, unsigned int cores, std::ostream &warnings);

/// Unless OMP_WAIT_POLICY or GOMP_SPINCOUNT is set (the user's choice is kept), sets
/// OMP_WAIT_POLICY=PASSIVE and re-executes the program (/proc/self/exe) with the same
/// arguments, so that libgomp starts with it.  Returns only when nothing was to be done or the
/// re-execution failed (the run then goes on with libgomp's default).
void reexec_with_passive_wait(char **argv);

} // namespace app
