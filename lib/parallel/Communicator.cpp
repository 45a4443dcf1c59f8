#include "parallel/Communicator.hpp"

#include <mpi.h>

#include <climits>
#include <numeric>
#include <stdexcept>

namespace marea {

namespace {

// Wall seconds this process spent in MPI calls (see Communicator::secondsInCalls).
double callSeconds = 0.0;

// Adds the seconds of its scope to callSeconds; in the parallel branch of each operation.
class CallTimer {
public:
    CallTimer() : start_(MPI_Wtime()) {}
    ~CallTimer() { callSeconds += MPI_Wtime() - start_; }
    CallTimer(const CallTimer&) = delete;
    CallTimer& operator=(const CallTimer&) = delete;

private:
    double start_;
};

bool mpiRunning()
{
    int initialised = 0, finalised = 0;
    MPI_Initialized(&initialised);
    MPI_Finalized(&finalised);
    return initialised && !finalised;
}

// MPI counts bytes in int: a message over 2 GiB is refused with a reason, never cut short.
std::vector<int> asInts(const std::vector<std::size_t>& counts)
{
    std::vector<int> out(counts.size());
    for (std::size_t k = 0; k < counts.size(); ++k) {
        if (counts[k] > static_cast<std::size_t>(INT_MAX))
            throw std::runtime_error("an MPI message of more than 2 GiB: run on more processes");
        out[k] = static_cast<int>(counts[k]);
    }
    return out;
}

std::vector<int> offsetsOf(const std::vector<int>& counts)
{
    std::vector<int> offsets(counts.size(), 0);
    long long total = 0;
    for (std::size_t k = 0; k < counts.size(); ++k) {
        if (total > INT_MAX) throw std::runtime_error("MPI messages of more than 2 GiB in all: run on more processes");
        offsets[k] = static_cast<int>(total);
        total += counts[k];
    }
    return offsets;
}

template <class T>
T reduce(T local, MPI_Datatype type, MPI_Op op, int size)
{
    if (size == 1) return local;
    const CallTimer timer;
    T global{};
    MPI_Allreduce(&local, &global, 1, type, op, MPI_COMM_WORLD);
    return global;
}

} // namespace

Communicator::Communicator()
{
    if (!mpiRunning()) return;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

double Communicator::max(double local) const
{
    return reduce(local, MPI_DOUBLE, MPI_MAX, size_);
}
double Communicator::min(double local) const
{
    return reduce(local, MPI_DOUBLE, MPI_MIN, size_);
}
double Communicator::sum(double local) const
{
    return reduce(local, MPI_DOUBLE, MPI_SUM, size_);
}
std::size_t Communicator::sum(std::size_t local) const
{
    return static_cast<std::size_t>(
        reduce(static_cast<unsigned long long>(local), MPI_UNSIGNED_LONG_LONG, MPI_SUM, size_));
}
long long Communicator::min(long long local) const
{
    return reduce(local, MPI_LONG_LONG, MPI_MIN, size_);
}
long long Communicator::max(long long local) const
{
    return reduce(local, MPI_LONG_LONG, MPI_MAX, size_);
}
bool Communicator::any(bool local) const
{
    return reduce(local ? 1 : 0, MPI_INT, MPI_MAX, size_) != 0;
}

void Communicator::allReduce(std::vector<double>& values, Reduction op) const
{
    if (size_ == 1 || values.empty()) return;
    const CallTimer timer;
    const MPI_Op mpiOp = op == Reduction::sum ? MPI_SUM : op == Reduction::min ? MPI_MIN : MPI_MAX;
    MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, mpiOp, MPI_COMM_WORLD);
}

void Communicator::broadcast(std::string& text, int root) const
{
    if (size_ == 1) return;
    const CallTimer timer;
    unsigned long long length = text.size();
    MPI_Bcast(&length, 1, MPI_UNSIGNED_LONG_LONG, root, MPI_COMM_WORLD);
    text.resize(length);
    MPI_Bcast(text.data(), static_cast<int>(length), MPI_CHAR, root, MPI_COMM_WORLD);
}

std::vector<std::size_t> Communicator::exchangeCounts(const std::vector<std::size_t>& sendCounts) const
{
    if (size_ == 1) return sendCounts;
    const CallTimer timer;
    std::vector<unsigned long long> send(sendCounts.begin(), sendCounts.end()), receive(sendCounts.size());
    MPI_Alltoall(send.data(), 1, MPI_UNSIGNED_LONG_LONG, receive.data(), 1, MPI_UNSIGNED_LONG_LONG, MPI_COMM_WORLD);
    return {receive.begin(), receive.end()};
}

void Communicator::exchange(const std::byte* send, const std::vector<std::size_t>& sendCounts, std::byte* receive,
                            const std::vector<std::size_t>& receiveCounts) const
{
    if (size_ == 1) {
        std::copy(send, send + sendCounts[0], receive);
        return;
    }
    const CallTimer timer;
    const std::vector<int> sc = asInts(sendCounts), rc = asInts(receiveCounts);
    const std::vector<int> so = offsetsOf(sc), ro = offsetsOf(rc);
    MPI_Alltoallv(send, sc.data(), so.data(), MPI_BYTE, receive, rc.data(), ro.data(), MPI_BYTE, MPI_COMM_WORLD);
}

std::vector<std::byte> Communicator::allGather(const std::vector<std::byte>& local,
                                               std::vector<std::size_t>* counts) const
{
    return gatherTo(local, -1, counts);
}

std::vector<std::byte> Communicator::gather(const std::vector<std::byte>& local, int root,
                                            std::vector<std::size_t>* counts) const
{
    return gatherTo(local, root, counts);
}

// root < 0: on every process.
std::vector<std::byte> Communicator::gatherTo(const std::vector<std::byte>& local, int root,
                                              std::vector<std::size_t>* counts) const
{
    if (size_ == 1) {
        if (counts) *counts = {local.size()};
        return local;
    }
    const CallTimer timer;
    const bool everywhere = root < 0;
    unsigned long long mine = local.size();
    std::vector<unsigned long long> all(static_cast<std::size_t>(size_));
    if (everywhere)
        MPI_Allgather(&mine, 1, MPI_UNSIGNED_LONG_LONG, all.data(), 1, MPI_UNSIGNED_LONG_LONG, MPI_COMM_WORLD);
    else
        MPI_Gather(&mine, 1, MPI_UNSIGNED_LONG_LONG, all.data(), 1, MPI_UNSIGNED_LONG_LONG, root, MPI_COMM_WORLD);
    std::vector<int> c(static_cast<std::size_t>(size_), 0), o(static_cast<std::size_t>(size_), 0);
    std::vector<std::byte> out;
    if (everywhere || rank_ == root) {
        c = asInts({all.begin(), all.end()});
        o = offsetsOf(c);
        out.resize(static_cast<std::size_t>(std::accumulate(c.begin(), c.end(), 0LL)));
        if (counts) counts->assign(all.begin(), all.end());
    }
    if (everywhere)
        MPI_Allgatherv(local.data(), static_cast<int>(mine), MPI_BYTE, out.data(), c.data(), o.data(), MPI_BYTE,
                       MPI_COMM_WORLD);
    else
        MPI_Gatherv(local.data(), static_cast<int>(mine), MPI_BYTE, out.data(), c.data(), o.data(), MPI_BYTE, root,
                    MPI_COMM_WORLD);
    return out;
}

void Communicator::barrier() const
{
    if (size_ == 1) return;
    const CallTimer timer;
    MPI_Barrier(MPI_COMM_WORLD);
}

double Communicator::secondsInCalls()
{
    return callSeconds;
}

} // namespace marea
