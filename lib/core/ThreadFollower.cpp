#include "core/ThreadFollower.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace marea {

int threadsForFreeCores(int most, int cores, double othersBusy)
{
    const int free = static_cast<int>(std::floor(static_cast<double>(cores) - othersBusy + 0.5));
    return std::clamp(free, 1, std::max(most, 1));
}

std::optional<int> ThreadChoice::next(int cores, double othersBusy)
{
    const int want = threadsForFreeCores(most_, cores, othersBusy);
    if (want == current_) {
        wanted_ = 0;
        return std::nullopt;
    }
    if (want != wanted_) {
        wanted_ = want;
        return std::nullopt;
    }
    current_ = want;
    wanted_ = 0;
    return current_;
}

ThreadFollower::ThreadFollower(int most) : most_(std::max(most, 1)), choice_(most_, most_)
{
    omp_set_num_threads(most_);
}

std::optional<ThreadFollower::Change> ThreadFollower::update(double clockSeconds)
{
    constexpr double interval = 0.5; // seconds between readings: a switch within a second
    ++stepsByThreads_[threads()];
    if (!following() || clockSeconds - lastReading_ < interval) return std::nullopt;
    lastReading_ = clockSeconds; // also when the reading says nothing: /proc/stat is read twice a second at most
    const std::optional<double> others = load_.othersBusySinceLastReading();
    if (!others) return std::nullopt;
    const std::optional<int> threads = choice_.next(load_.cores(), *others);
    if (!threads) return std::nullopt;
    omp_set_num_threads(*threads);
    return Change{*threads, *others, load_.cores()};
}

} // namespace marea
