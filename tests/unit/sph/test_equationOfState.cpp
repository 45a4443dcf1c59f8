// Equations of state against hand-computed values (eqs. 25 of the paper, 26 and 38).
#include "sph/EquationOfState.hpp"

#include <gtest/gtest.h>

using namespace marea;

TEST(EquationOfState, TaitValues)
{
    // B = c0^2 rho0 / gamma = 22^2 * 1000 / 7 = 69142.857...
    const TaitEquation tait{1000.0, 22.0, 7.0, 0.0};
    EXPECT_NEAR(tait.B(), 69142.857142857, 1e-6);
    EXPECT_DOUBLE_EQ(tait.pressure(1000.0), 0.0);
    EXPECT_NEAR(tait.pressure(1010.0), 4987.6443456847, 1e-8);
    EXPECT_NEAR(tait.pressure(990.0), -4697.1959447167, 1e-8);
    EXPECT_NEAR(tait.soundSpeed(1000.0), 22.0, 1e-12);
}

TEST(EquationOfState, TaitInverseIsTheCorrectedHydrostaticStart)
{
    // Corrected eq. 38 of the paper: rho = rho0 (1 + rho0 g (H - y) / B)^(1/gamma).
    const TaitEquation tait{1000.0, 22.0, 7.0, 0.0};
    const double p = 1000.0 * 9.81 * 2.0; // 2 m of water
    const double rho = tait.gaugeToDensity(p);
    EXPECT_NEAR(rho, 1000.0 * std::pow(1.0 + p / tait.B(), 1.0 / 7.0), 1e-12);
    EXPECT_NEAR(tait.pressure(rho), p, 1e-8);
}

TEST(EquationOfState, BackgroundPressureShiftsOnly)
{
    const TaitEquation tait{1000.0, 10.0, 7.0, 500.0};
    EXPECT_DOUBLE_EQ(tait.pressure(1000.0), 500.0);
}

TEST(EquationOfState, MorrisLinear)
{
    // eq. 25 of the paper: P = c^2 rho; gauge pressures are measured from c^2 rho0.
    const LinearEquation linear{1000.0, 0.01, 0.0};
    EXPECT_NEAR(linear.pressure(1000.0), 0.1, 1e-15);
    EXPECT_NEAR(linear.gaugeToDensity(1e-4), 1001.0, 1e-9);
    EXPECT_NEAR(linear.pressure(linear.gaugeToDensity(2e-4)) - linear.pressure(1000.0), 2e-4, 1e-15);
}
