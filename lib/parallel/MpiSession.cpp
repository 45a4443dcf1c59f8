#include "parallel/MpiSession.hpp"

#include <mpi.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace marea {

MpiSession::MpiSession(int& argc, char**& argv)
{
    int provided = 0;
    if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
        throw std::runtime_error("MPI_Init_thread failed");
    if (provided < MPI_THREAD_FUNNELED) {
        MPI_Finalize();
        throw std::runtime_error("this MPI library does not provide MPI_THREAD_FUNNELED, which wcsph -parallel "
                                 "needs with OpenMP threads");
    }
}

MpiSession::~MpiSession()
{
    MPI_Finalize();
}

void MpiSession::abort(int status)
{
    MPI_Abort(MPI_COMM_WORLD, status);
    std::exit(status);
}

namespace {

const char* const sizeVariables[] = {"OMPI_COMM_WORLD_SIZE", "PMIX_SIZE", "PMI_SIZE", "MPI_LOCALNRANKS"};

} // namespace

bool launchedByMpirun()
{
    for (const char* name : sizeVariables)
        if (std::getenv(name)) return true;
    return std::getenv("PMIX_RANK") != nullptr;
}

int mpirunProcessCount()
{
    for (const char* name : sizeVariables)
        if (const char* value = std::getenv(name)) return std::max(1, std::atoi(value));
    return 1;
}

} // namespace marea
