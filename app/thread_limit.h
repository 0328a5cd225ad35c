#pragma once
// Numerics/Threads against the cores the run may use.  More OpenMP threads than cores only slow
// the run down (1024 threads on 2 cores: load 198, the run crawls); they are capped, with a
// warning.  And a waiting OpenMP thread must not spin on a core another process needs: libgomp
// spins up to GOMP_SPINCOUNT (default 300,000 iterations, ~0.1-1 ms) at the end of each
// parallel region, i.e. after every force evaluation, and only throttles the spin when the
// threads outnumber the cores of the affinity mask, not when another process keeps a core busy
// (the example ran 3x slower with 2 threads beside a busy process).  Passive waiting (sleep at
// once) costs a futex wake-up at every synchronisation, 2-3 per step, ~0.2 ms each on this VM
// (+0.43 ms on a step of 0.19 ms).
// Measured (README "The command line": 1,680 spheres, 2 threads, alternating, best of 3), a run
// of 4.0 s with libgomp's default spin took 12.9 s passive on an idle machine, while beside a
// busy process the default took 19.8 s and passive 6.5 s.  No setting is best in both; a
// bounded spin of wait_spin_count iterations took 5.7 s idle and 10.4 s beside a busy process,
// the smallest worst case (1.4x and 1.6x the best of each).  libgomp reads its environment once,
// when it is loaded, before main(): setenv() in main is too late, so the program re-executes
// itself with the spin count set.
#include <iosfwd>

namespace app {

/// The cores this process may run on (sched_getaffinity: a container or taskset may allow
/// fewer than the machine has), at least 1.
unsigned int available_cores();

/// min(requested, cores); prints a warning naming Numerics/Threads to `warnings` when capped.
unsigned int capped_threads(unsigned int requested, unsigned int cores, std::ostream &warnings);

/// GOMP_SPINCOUNT of a run: iterations a waiting thread spins before it sleeps (libgomp's
/// default is 300,000, ~0.1-1 ms; 1,000 is what it uses itself when its threads outnumber the
/// cores, measured 7.5 s idle and 8.9 s busy in the run above).
constexpr const char *wait_spin_count = "1500";

/// Unless OMP_WAIT_POLICY or GOMP_SPINCOUNT is set (the user's choice is kept), sets
/// GOMP_SPINCOUNT=wait_spin_count and re-executes the program (/proc/self/exe) with the same
/// arguments, so that libgomp starts with it.  Returns only when nothing was to be done or the
/// re-execution failed (the run then goes on with libgomp's default).
void reexec_with_bounded_spin(char **argv);

} // namespace app
