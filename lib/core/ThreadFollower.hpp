#pragma once
// A run's thread count that follows the free cores. OpenMP's threads meet at the end of every
// parallel loop, so a thread whose core another process holds keeps its partners waiting: on a
// 2-core machine with one core held, two threads ran at 0.70x one thread (docs/performance.md).
// So between steps the run looks at how busy other processes keep its cores (core/CoreLoad.hpp)
// twice a second and uses as many threads as there are free cores, between one and the
// most it was given. The results do not depend on the thread count (every sum is taken in an
// order of the cells and ids), so a change costs nothing but the time it saves.
#include "core/CoreLoad.hpp"

#include <map>
#include <optional>

namespace marea {

// The threads for `cores` cores of which others keep `othersBusy` busy: the free cores rounded
// to the nearest, at least 1, at most `most`.
int threadsForFreeCores(int most, int cores, double othersBusy);

// The choice with its hysteresis: a new count is taken when two readings running want it, so a
// short burst of another process does not make the run switch back and forth.
class ThreadChoice {
public:
    ThreadChoice(int most, int current) : most_(most), current_(current) {}

    // The new count after a reading, when it changes.
    std::optional<int> next(int cores, double othersBusy);
    int current() const { return current_; }

private:
    int most_;
    int current_;
    int wanted_ = 0; // the count the last reading wanted, where it differed from current_
};

class ThreadFollower {
public:
    // Starts at `most` threads (omp_set_num_threads).
    explicit ThreadFollower(int most);

    struct Change {
        int threads;       // the new count
        double othersBusy; // the cores other processes kept busy
        int cores;         // the cores the process may run on
    };
    // After each step, at the run's clock time: counts the step on its thread count; every half
    // second, a reading and, when the count changes, omp_set_num_threads and what changed.
    std::optional<Change> update(double clockSeconds);
    // The steps counted by update(), by the thread count they ran on.
    const std::map<int, long long>& stepsByThreads() const { return stepsByThreads_; }

    int threads() const { return choice_.current(); }
    int most() const { return most_; }
    // False where the cores' load cannot be read (no /proc): the count stays at most().
    bool following() const { return load_.usable(); }

private:
    int most_;
    CoreLoad load_;
    ThreadChoice choice_;
    double lastReading_ = 0.0;
    std::map<int, long long> stepsByThreads_;
};

} // namespace marea
