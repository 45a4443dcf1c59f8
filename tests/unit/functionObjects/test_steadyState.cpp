// steadyState (functionObjects/SteadyState.hpp) and the window means it judges by
// (functionObjects/WindowChange.hpp): known means and changes of ramps, constants and
// oscillations, unequal sample intervals, and the run's stop when the kinetic energy settles.
#include "FunctionObjectTesting.hpp"

#include "functionObjects/WindowChange.hpp"

#include <cmath>
#include <numbers>

using namespace marea;
using namespace marea::testing;

namespace {

using V2 = Vector<2>;

TEST(WindowChange, ARampChangesByItsSlopeTimesTheTimeScale)
{
    // E = 2 + 0.5 t, window 1, time scale 0.1: the means over [3, 4] and [2, 3] are 3.75 and
    // 3.25, so r = 0.5 / 3.75 * 0.1 / 1.
    WindowChange change(1.0, 0.1);
    for (int k = 0; k <= 40; ++k) change.add(0.1 * k, 2.0 + 0.05 * k);
    ASSERT_TRUE(change.relativeChange());
    EXPECT_NEAR(*change.lastMean(), 3.75, 1e-12);
    EXPECT_NEAR(*change.relativeChange(), 0.5 / 3.75 * 0.1, 1e-12);
}

TEST(WindowChange, NothingUntilTheSamplesCoverTheWindows)
{
    WindowChange change(1.0, 1.0);
    change.add(0.0, 5.0);
    EXPECT_EQ(change.lastMean(), std::nullopt);
    change.add(0.5, 5.0);
    EXPECT_EQ(change.lastMean(), std::nullopt) << "half a window";
    change.add(1.0, 5.0);
    EXPECT_DOUBLE_EQ(*change.lastMean(), 5.0);
    EXPECT_EQ(change.relativeChange(), std::nullopt) << "one window";
    change.add(2.0, 5.0);
    EXPECT_DOUBLE_EQ(*change.relativeChange(), 0.0) << "a constant";
    change.add(1.5, 100.0);
    EXPECT_DOUBLE_EQ(*change.relativeChange(), 0.0) << "a sample back in time is ignored";
}

TEST(WindowChange, AnOscillationOfTheWindowsPeriodAveragesOut)
{
    // E = 1 + 0.3 sin(2 pi t / W) on a settled mean: each window holds whole periods.
    WindowChange change(0.5, 0.05);
    const double pi = std::numbers::pi;
    for (int k = 0; k <= 3000; ++k) {
        const double t = 1e-3 * k;
        change.add(t, 1.0 + 0.3 * std::sin(2.0 * pi * t / 0.5));
    }
    EXPECT_NEAR(*change.lastMean(), 1.0, 1e-5);
    EXPECT_NEAR(*change.relativeChange(), 0.0, 1e-6);
}

TEST(WindowChange, UnequalSampleIntervalsWeighByTheTimeTheyCover)
{
    // A step from 1 to 3 at t = 1.5, sampled densely before it and sparsely after: the window
    // [1, 2] has the mean 2 whatever the number of samples in each half.
    WindowChange change(1.0, 1.0);
    for (int k = 0; k <= 150; ++k) change.add(0.01 * k, 1.0);
    change.add(1.5 + 1e-9, 3.0);
    change.add(2.0, 3.0);
    EXPECT_NEAR(*change.lastMean(), 2.0, 1e-8);
    // [0, 1] has the mean 1: r = (2 - 1) / 2.
    EXPECT_NEAR(*change.relativeChange(), 0.5, 1e-8);
}

TEST(WindowChange, ZeroMeans)
{
    WindowChange still(1.0, 1.0);
    for (int k = 0; k <= 20; ++k) still.add(0.1 * k, 0.0);
    EXPECT_EQ(*still.relativeChange(), 0.0) << "at rest throughout";
    WindowChange stopped(1.0, 1.0);
    for (int k = 0; k <= 20; ++k) stopped.add(0.1 * k, k < 5 ? 1.0 : 0.0);
    EXPECT_TRUE(std::isinf(*stopped.relativeChange())) << "the energy went to zero: not settled";
}

// A fluid whose speed decays as exp(-t / tau): the energy as exp(-2 t / tau), so the
// windows' change per timeScale is known: r = (1 - exp(2 W / tau)) T / W.
TEST(SteadyState, StopsWhenTheEnergysChangeFallsUnderTheTolerance)
{
    auto p = particlesAt<2>({V2(0, 0), V2(1, 0)});
    p.mass = {2.0, 3.0};
    const double tau = 1.0, window = 0.2, timeScale = 0.1, tolerance = 0.03;
    TempCase tempCase;
    const auto settings = functionsOf("  steady:\n    type: steadyState\n    window: 0.2\n    timeScale: 0.1\n"
                                      "    tolerance: 0.03\n    writeInterval: 0.01\n");
    auto objects =
        makeFunctionObjects<2>(settings, tempCase.path(), "0", FunctionObjectCase{p.regions, "cubicSpline", {}, 0.0});
    ASSERT_EQ(objects.size(), 1u);
    FunctionObject<2>& steady = *objects[0];
    const double expected = (1.0 - std::exp(2.0 * window / tau)) * timeScale / window; // -0.246
    ASSERT_GT(std::abs(expected), tolerance) << "a decay this fast never counts as steady";
    for (int k = 0; k <= 100; ++k) {
        const double t = 0.01 * k;
        p.velocity.assign(2, V2(std::exp(-t / tau), 0.0));
        steady.execute(p, t, k);
        EXPECT_EQ(steady.stopRequest(), std::nullopt) << "at t = " << t;
    }
    steady.finish();
    const auto dat = readDat(tempCase.path() / "postProcessing/steady/0/steady.dat");
    ASSERT_EQ(dat.rows.size(), 101u);
    EXPECT_NEAR(dat.rows[0][1], 0.5 * 5.0, 1e-12) << "the kinetic energy at t = 0";
    EXPECT_TRUE(std::isnan(dat.rows[39][3])) << "two windows are not covered before t = 0.4";
    // The samples' straight lines change the means of a convex curve by O(dt^2 / tau^2).
    EXPECT_NEAR(dat.rows[100][3], expected, 1e-3 * std::abs(expected));

    // The same fluid slowing down a hundred times more slowly settles under the tolerance: the
    // first sample with two windows of data asks to stop, with the reason for the log.
    auto slower =
        makeFunctionObjects<2>(settings, tempCase.path(), "1", FunctionObjectCase{p.regions, "cubicSpline", {}, 0.0});
    for (int k = 0; k <= 40; ++k) {
        const double t = 0.01 * k;
        p.velocity.assign(2, V2(std::exp(-t / (100.0 * tau)), 0.0));
        slower[0]->execute(p, t, k);
        EXPECT_EQ(slower[0]->stopRequest().has_value(), k == 40) << "at t = " << t;
    }
    const auto reason = slower[0]->stopRequest();
    ASSERT_TRUE(reason);
    EXPECT_NE(reason->find("steadyState 'steady'"), std::string::npos) << *reason;
}

// Steps of 3 ms, samples every 10 ms (at the first step past each multiple), the energy of a
// slowing fluid; a run from 0 to the end against one stopped at step `restart` and restarted
// there (twice: once where the first run had a sample, once where it had none).
std::vector<std::vector<double>> steadyRows(const std::filesystem::path& caseDir, int from, int to,
                                            const std::string& startName)
{
    auto p = particlesAt<2>({V2(0, 0), V2(1, 0)});
    const auto settings = functionsOf("  steady: { type: steadyState, window: 0.1, tolerance: 1e-12, "
                                      "writeInterval: 0.01 }\n");
    auto objects =
        makeFunctionObjects<2>(settings, caseDir, startName, FunctionObjectCase{p.regions, "cubicSpline", {}, 0.0});
    for (int k = from; k <= to; ++k) {
        const double t = 0.003 * k;
        p.velocity.assign(2, V2(std::exp(-t) * (1.0 + 0.1 * std::sin(40.0 * t)), 0.0));
        objects[0]->execute(p, t, k);
    }
    objects[0]->finish();
    return readDat(caseDir / "postProcessing/steady" / startName / "steady.dat").rows;
}

TEST(SteadyState, ARestartCarriesOnTheWindowsExactly)
{
    TempCase uninterrupted;
    const auto whole = steadyRows(uninterrupted.path(), 0, 150, "0");
    ASSERT_GT(whole.size(), 40u);
    for (const int restart : {70, 71}) { // t = 0.21, sampled by the first run; t = 0.213, not
        TempCase restarted;
        steadyRows(restarted.path(), 0, restart, "0");
        const auto carried = steadyRows(restarted.path(), restart, 150, "restart");
        ASSERT_FALSE(carried.empty());
        EXPECT_EQ(std::isnan(carried.front()[1]), restart == 71)
            << "a start the first run did not sample is no sample of the windows";
        std::size_t compared = 0;
        for (const auto& row : carried)
            for (const auto& same : whole)
                if (same[0] == row[0] && !std::isnan(row[1])) {
                    EXPECT_EQ(row, same) << "restart at step " << restart << ", t = " << row[0];
                    ++compared;
                }
        EXPECT_EQ(compared, carried.size() - (restart == 71 ? 1 : 0))
            << "every sample after the restart is one of the uninterrupted run's";
    }
}

TEST(SteadyState, RefusesTooFewSamplesPerWindowAndMissingKeys)
{
    const std::vector<Region> regions = waterAndTank();
    const auto errorFor = [&](const std::string& entry) {
        return errorOf([&] {
            buildFunctionObjects<2>(functionsOf("  steady: " + entry + "\n"),
                                    FunctionObjectCase{regions, "cubicSpline", {}, 0.0});
        });
    };
    const auto sparse = errorFor("{ type: steadyState, window: 0.1, tolerance: 1e-3, writeInterval: 0.05 }");
    EXPECT_EQ(sparse.key(), "functions.steady.writeInterval");
    EXPECT_NE(sparse.hint().find("at most a quarter of the window"), std::string::npos) << sparse.hint();
    EXPECT_EQ(errorFor("{ type: steadyState, tolerance: 1e-3 }").key(), "functions.steady.window");
    EXPECT_EQ(errorFor("{ type: steadyState, window: 0.1, tolerance: 0 }").key(), "functions.steady.tolerance");
    EXPECT_EQ(errorFor("{ type: steadyState, window: 0.1, tolerance: 1e-3, timeScale: -1 }").key(),
              "functions.steady.timeScale");
}

} // namespace
