// Monaghan's repulsive wall force (eqs. 36-37 of the paper with the misprints of the printed equations corrected).
#include "sph/RepulsiveWallForce.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace marea;

TEST(RepulsiveWallForce, BranchesAreContinuousAndPositive)
{
    const RepulsiveWallForce f{0.02 * 22.0 * 22.0, 1.0, 0.5};
    auto gamma = [&](double q) { return f.magnitude(q, 0.0) * q / f.strength; }; // the bracket of eq. 37
    EXPECT_NEAR(gamma(0.3), 2.0 / 3.0, 1e-14);
    EXPECT_NEAR(gamma(2.0 / 3.0 - 1e-12), gamma(2.0 / 3.0 + 1e-12), 1e-9);
    EXPECT_NEAR(gamma(1.0 - 1e-12), gamma(1.0 + 1e-12), 1e-9);
    EXPECT_NEAR(gamma(0.8), 2 * 0.8 - 1.5 * 0.64, 1e-14); // middle branch, positive
    EXPECT_GT(gamma(0.8), 0.0);
    EXPECT_NEAR(gamma(1.5), 0.5 * 0.25, 1e-14);
    EXPECT_EQ(f.magnitude(2.0, 0.0), 0.0);
    EXPECT_EQ(f.magnitude(-0.1, 0.0), 0.0) << "no pull from behind the wall";
}

TEST(RepulsiveWallForce, TangentialHatsSumToOneAlongTheWall)
{
    // Wall particles every dp: a particle anywhere along the wall feels the same total force.
    const double dp = 0.5;
    const RepulsiveWallForce f{1.0, 1.0, dp};
    for (double x = 0.0; x < 3.0; x += 0.137) {
        double total = 0.0;
        for (int k = -10; k <= 10; ++k) total += f.magnitude(0.4, std::fabs(x - k * dp));
        EXPECT_NEAR(total, f.magnitude(0.4, 0.0), 1e-12) << "x = " << x;
    }
}
