#pragma once
// The processes a run is spread over, and the reductions the solver needs across them. This is
// the serial stub (one process, rank 0): the MPI domain decomposition replaces its inside, and
// every caller that asks for a global figure (the time step's largest speed and acceleration,
// a function object's sum) already goes through it.
#include <cstddef>

namespace marea {

class Communicator {
public:
    int rank() const { return 0; }
    int size() const { return 1; }
    bool isMaster() const { return rank() == 0; }

    double max(double local) const { return local; }
    double min(double local) const { return local; }
    double sum(double local) const { return local; }
    std::size_t sum(std::size_t local) const { return local; }
};

} // namespace marea
