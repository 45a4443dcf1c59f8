// The thread count that follows the free cores (core/ThreadFollower.hpp, core/CoreLoad.hpp):
// the count for a load, the hysteresis of the choice, /proc/stat's ticks per CPU, the load of
// others from two readings, and a reading of this machine's load that lies within its cores.
#include "core/CoreLoad.hpp"
#include "core/ThreadFollower.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <thread>

using namespace marea;

namespace {

TEST(ThreadFollower, AsManyThreadsAsFreeCoresBetweenOneAndTheMost)
{
    EXPECT_EQ(threadsForFreeCores(2, 2, 0.0), 2) << "a quiet machine";
    EXPECT_EQ(threadsForFreeCores(2, 2, 0.4), 2) << "a light load rounds away";
    EXPECT_EQ(threadsForFreeCores(2, 2, 0.67), 1) << "one core shared by three threads";
    EXPECT_EQ(threadsForFreeCores(2, 2, 1.0), 1) << "one core held";
    EXPECT_EQ(threadsForFreeCores(2, 2, 2.0), 1) << "never fewer than one";
    EXPECT_EQ(threadsForFreeCores(16, 16, 3.2), 13);
    EXPECT_EQ(threadsForFreeCores(4, 16, 0.0), 4) << "never more than the most";
    EXPECT_EQ(threadsForFreeCores(1, 2, 0.0), 1);
}

TEST(ThreadFollower, ANewCountIsTakenWhenTwoReadingsRunningWantIt)
{
    ThreadChoice choice(2, 2);
    EXPECT_EQ(choice.next(2, 1.0), std::nullopt) << "the first reading that wants 1";
    EXPECT_EQ(choice.next(2, 1.0), std::optional<int>(1)) << "the second";
    EXPECT_EQ(choice.current(), 1);
    EXPECT_EQ(choice.next(2, 0.0), std::nullopt) << "the other process may be gone";
    EXPECT_EQ(choice.next(2, 1.0), std::nullopt) << "it was back: a burst";
    EXPECT_EQ(choice.next(2, 0.0), std::nullopt) << "the count starts over";
    EXPECT_EQ(choice.next(2, 0.1), std::optional<int>(2));
    EXPECT_EQ(choice.current(), 2);
}

TEST(CoreLoad, TicksOfTheCpusOfTheAffinityMask)
{
    const std::string stat = "cpu  300 10 60 1000 20 3 2 5 0 0\n"
                             "cpu0 100 10 20 500 10 1 1 5 0 0\n"
                             "cpu1 200 0 40 500 10 2 1 0 0 0\n"
                             "intr 12345\n"
                             "ctxt 678\n";
    const auto both = coreTicksOf(stat, {0, 1});
    ASSERT_TRUE(both);
    EXPECT_EQ(both->busy, 100 + 10 + 20 + 1 + 1 + 5 + 200 + 40 + 2 + 1) << "user nice system irq softirq steal";
    EXPECT_EQ(both->all, both->busy + 500 + 10 + 500 + 10) << "and idle, iowait";
    const auto second = coreTicksOf(stat, {1});
    ASSERT_TRUE(second);
    EXPECT_EQ(second->busy, 243);
    EXPECT_EQ(coreTicksOf(stat, {0, 2}), std::nullopt) << "a CPU without a line";
    const auto noSteal = coreTicksOf("cpu0 100 0 0 50 0 0 0\n", {0});
    ASSERT_TRUE(noSteal) << "an old kernel's line without steal";
    EXPECT_EQ(noSteal->busy, 100);
}

TEST(CoreLoad, OthersAreTheBusyTicksLessTheProcesssOwnOverTheClock)
{
    // Two cores, 100 ticks a second, 1 s between the readings: 200 ticks of the two cores.
    const CoreReading before{{1000.0, 4000.0}, 3.0};
    const CoreReading oneHeld{{1150.0, 4200.0}, 3.5};
    const auto others = othersBusyBetween(before, oneHeld, 100.0, 2);
    ASSERT_TRUE(others);
    EXPECT_DOUBLE_EQ(*others, 1.0) << "150 busy ticks, 50 of them this process's 0.5 s";
    const CoreReading ownOnly{{1100.0, 4200.0}, 4.0};
    EXPECT_DOUBLE_EQ(*othersBusyBetween(before, ownOnly, 100.0, 2), 0.0) << "all the busy time was its own";
    const CoreReading roundedApart{{1100.0, 4200.0}, 4.02};
    EXPECT_DOUBLE_EQ(*othersBusyBetween(before, roundedApart, 100.0, 2), 0.0) << "never below zero";
    const CoreReading tooSoon{{1010.0, 4030.0}, 3.1};
    EXPECT_EQ(othersBusyBetween(before, tooSoon, 100.0, 2), std::nullopt) << "15 clock ticks are too few to tell";
    const CoreReading sixteenCores{{1000.0 + 16 * 100 - 150, 4000.0 + 16 * 100}, 4.5};
    EXPECT_DOUBLE_EQ(*othersBusyBetween(before, sixteenCores, 100.0, 16), 14.5 - 1.5)
        << "16 cores for 1 s, 14.5 of them busy, 1.5 this process's";
}

TEST(CoreLoad, TheLoadOfOthersLiesWithinTheCores)
{
    CoreLoad load;
    if (!load.usable()) GTEST_SKIP() << "no /proc/stat here";
    EXPECT_GE(load.cores(), 1);
    // Busy for a while on this thread: this process's own time is not the others'.
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(600);
    volatile double sink = 0.0;
    while (std::chrono::steady_clock::now() < until) sink = sink + std::sqrt(sink + 1.0);
    const std::optional<double> others = load.othersBusySinceLastReading();
    ASSERT_TRUE(others) << "0.6 s is enough to tell (0.2 s are)";
    EXPECT_GE(*others, 0.0);
    EXPECT_LE(*others, load.cores());
}

TEST(ThreadFollower, StartsAtTheMostAndReadsTwiceASecond)
{
    const int before = omp_get_max_threads();
    {
        ThreadFollower follower(3);
        EXPECT_EQ(omp_get_max_threads(), 3);
        EXPECT_EQ(follower.threads(), 3);
        EXPECT_EQ(follower.update(0.25), std::nullopt) << "under half a second since the start: no reading";
        EXPECT_EQ(follower.update(0.3), std::nullopt);
        const std::map<int, long long> twoStepsOnThree{{3, 2}};
        EXPECT_EQ(follower.stepsByThreads(), twoStepsOnThree) << "each update counts the step it follows";
    }
    omp_set_num_threads(before);
}

} // namespace
