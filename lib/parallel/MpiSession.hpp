#pragma once
// MPI for the lifetime of one object (wcsph's main): MPI_Init_thread with MPI_THREAD_FUNNELED
// (OpenMP threads compute, only the main thread talks to MPI), MPI_Finalize at the end.
#include <string>

namespace marea {

class MpiSession {
public:
    MpiSession(int& argc, char**& argv);
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

    // Stops every process of the run at once with this exit status (after an error that left the
    // processes out of step, so that none waits for the others for ever).
    [[noreturn]] static void abort(int status);
};

// True when this process was started by mpirun (OpenMPI's or another launcher's environment),
// so that a run on several processes without -parallel can be refused.
bool launchedByMpirun();
// The number of processes mpirun started, from its environment (1 when none).
int mpirunProcessCount();

} // namespace marea
