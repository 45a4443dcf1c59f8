#pragma once
// How OpenMP threads wait at the end of a parallel loop. libgomp spins for about 300,000 rounds
// before it sleeps; on a machine where another process holds a core, the thread that shares that
// core is descheduled while its partner spins, and two threads ran up to 6x slower than one
// (docs/performance.md). A short spin (GOMP_SPINCOUNT=10000, some tens of microseconds) costs
// nothing measurable on a quiet machine and keeps two threads at least as fast as one on a busy
// one. libgomp reads the setting once, when it loads, before main: so the solver sets it and starts
// itself again (the same process id, arguments and environment otherwise). A user's own
// OMP_WAIT_POLICY or GOMP_SPINCOUNT is left alone, and so is a run under a tool that follows the
// program (valgrind): set GOMP_SPINCOUNT there to skip the restart.
namespace marea {

// Call first in main: returns if the wait policy is settled, else re-executes the program.
void settleThreadWaiting(char** argv);

} // namespace marea
