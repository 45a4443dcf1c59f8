#include "time/TimeStepControl.hpp"
#include "time/WriteSchedule.hpp"

#include "formulation/SchemeModels.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

marea::ControlSettings runTimeWrites(double interval, double end)
{
    marea::ControlSettings c;
    c.writeControl = marea::WriteControl::adjustableRunTime;
    c.writeInterval = interval;
    c.endTime = end;
    return c;
}

} // namespace

// 47 * 0.01 is not the double 0.47: a run to endTime 0.47 must end where a longer run writes.
TEST(WriteSchedule, EndTimeOnAWriteTimeIsThatWriteTime)
{
    ASSERT_NE(47 * 0.01, 0.47);
    const auto c = runTimeWrites(0.01, 0.47);
    const marea::WriteSchedule schedule(c, 0.0, 0.0);
    EXPECT_EQ(schedule.stopTime(), 47 * 0.01);
    const auto between = runTimeWrites(0.01, 0.475);
    EXPECT_EQ(marea::WriteSchedule(between, 0.0, 0.0).stopTime(), 0.475);
    auto steps = c;
    steps.writeControl = marea::WriteControl::timeStep;
    steps.writeInterval = 10;
    EXPECT_EQ(marea::WriteSchedule(steps, 0.0, 0.0).stopTime(), 0.47);
}

TEST(WriteSchedule, StoredIndexIsKeptWhenItAgreesWithTheStart)
{
    const auto c = runTimeWrites(0.01, 1.0);
    const marea::WriteSchedule resumed(c, 47 * 0.01, 0.0, 47);
    EXPECT_EQ(resumed.index(), 47);
    EXPECT_EQ(resumed.nextWriteTime(), 48 * 0.01);
    // An index that does not fit the start (writeInterval changed since) is worked out again.
    const marea::WriteSchedule changed(c, 47 * 0.01, 0.0, 12);
    EXPECT_EQ(changed.index(), 47);
}

TEST(WriteSchedule, DueAdvancesTheIndexOnWriteTimes)
{
    const auto c = runTimeWrites(0.01, 1.0);
    marea::WriteSchedule schedule(c, 0.0, 0.0);
    EXPECT_FALSE(schedule.due(0.005, 1, 0.0));
    EXPECT_TRUE(schedule.due(0.01, 2, 0.0));
    EXPECT_EQ(schedule.index(), 1);
    EXPECT_EQ(schedule.nextWriteTime(), 2 * 0.01);
}

TEST(TimeStepControl, InputsOfACaseHoldEveryLimitTheSolverApplies)
{
    marea::CaseSetup setup;
    setup.control.maxCo = 0.25;
    setup.control.maxDeltaT = 1e-3;
    setup.physics.c0 = 20.0;
    setup.physics.rho0 = 1000.0;
    setup.physics.nu = 1e-6;
    setup.physics.k = 0.6;
    setup.physics.Cv = 4000.0;
    setup.T = marea::FieldSpec{};
    const double h = 0.01;
    auto modelsOf = [&](const std::string& sphSchemes) {
        return marea::readSchemeModels(marea::Dictionary::fromString(sphSchemes, "system/sphSchemes"),
                                       marea::modelContextOf(setup, 2, 0.0075, h));
    };
    marea::TimeStepInputs in = marea::timeStepInputsOf(setup, h, modelsOf("viscosity: { type: artificial }\n"));
    EXPECT_EQ(in.maxCo, 0.25);
    EXPECT_EQ(in.h, h);
    EXPECT_EQ(in.c0, 20.0);
    EXPECT_EQ(in.maxDeltaT, 1e-3);
    EXPECT_TRUE(std::isinf(in.viscousLimit)); // no viscous limit without the Morris viscosity
    EXPECT_TRUE(std::isinf(in.conductionLimit));
    in = marea::timeStepInputsOf(setup, h, modelsOf("viscosity: { type: morris }\nenergy: { type: conduction }\n"));
    EXPECT_EQ(in.viscousLimit, 0.125 * h * h / 1e-6);
    EXPECT_DOUBLE_EQ(in.conductionLimit, 0.125 * h * h / (0.6 / (1000.0 * 4000.0)));
    // The conduction limit is the one that binds when it is the smallest.
    in.conductionLimit = 1e-9;
    EXPECT_STREQ(marea::chooseTimeStep(in, 0.0, 0.0).criterion, "conduction");
}
