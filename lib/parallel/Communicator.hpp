#pragma once
// The processes a run is spread over (MPI_COMM_WORLD), and the few collective operations the
// solver needs across them: the reductions of the time step and the function objects, and byte
// exchanges for moving particles (parallel/ParticleExchange.hpp). Plain MPI C calls stay in
// Communicator.cpp, so no other file sees mpi.h. Where MPI was never started (every application
// but `wcsph -parallel`, the unit tests) it is one process, rank 0, and every operation is the
// identity: today's serial behaviour, with no MPI call made.
#include <cstddef>
#include <string>
#include <vector>

namespace marea {

// How values combine over the processes.
enum class Reduction { sum, min, max };

class Communicator {
public:
    // The processes of the run: MPI_COMM_WORLD where MPI was started, else one process.
    Communicator();
    // One process alone, whether or not MPI runs: for work that is not shared (the master's own).
    static Communicator single() { return Communicator(0, 1); }

    int rank() const { return rank_; }
    int size() const { return size_; }
    bool isMaster() const { return rank_ == 0; }
    bool parallel() const { return size_ > 1; }

    double max(double local) const;
    double min(double local) const;
    double sum(double local) const;
    std::size_t sum(std::size_t local) const;
    long long min(long long local) const;
    long long max(long long local) const;
    // Each element combined over the processes (the same length everywhere), on every process.
    void allReduce(std::vector<double>& values, Reduction op) const;
    // True when `local` is true on any process.
    bool any(bool local) const;

    // text of `root` on every process.
    void broadcast(std::string& text, int root) const;

    // Every process sends sendCounts[r] bytes of send (in rank order) to rank r and gets what each
    // sent it, in rank order; the counts it gets come first from exchangeCounts.
    std::vector<std::size_t> exchangeCounts(const std::vector<std::size_t>& sendCounts) const;
    void exchange(const std::byte* send, const std::vector<std::size_t>& sendCounts, std::byte* receive,
                  const std::vector<std::size_t>& receiveCounts) const;

    // The bytes of every process, in rank order, on every process (counts: each one's length).
    std::vector<std::byte> allGather(const std::vector<std::byte>& local,
                                     std::vector<std::size_t>* counts = nullptr) const;
    // The same on `root` only (empty elsewhere).
    std::vector<std::byte> gather(const std::vector<std::byte>& local, int root,
                                  std::vector<std::size_t>* counts = nullptr) const;

    void barrier() const;

    // Wall seconds this process has spent in the operations above with more than one process:
    // the transfers, and the waits for the slowest process at each collective (busy-polling).
    static double secondsInCalls();

private:
    Communicator(int rank, int size) : rank_(rank), size_(size) {}
    std::vector<std::byte> gatherTo(const std::vector<std::byte>& local, int root,
                                    std::vector<std::size_t>* counts) const;

    int rank_ = 0;
    int size_ = 1;
};

} // namespace marea
