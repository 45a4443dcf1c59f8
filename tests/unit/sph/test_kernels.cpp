// Kernels: normalisation in 2D and 3D, derivative against finite differences, compact
// support, the SPH gradient of a linear field on a lattice, evaluate() against value() and
// derivative(), the gradient's normalisation and the continuity at the branch points.
#include "core/Vector.hpp"
#include "sph/KernelRegistry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

using namespace marea;

namespace {

// Radial integral of W over its support by composite Simpson with many panels.
template <int Dim, class Kernel>
double integral(const Kernel& k)
{
    const int panels = 20000;
    const double R = k.radius();
    const double step = R / panels;
    auto f = [&](double r) {
        const double shell = Dim == 2 ? 2.0 * std::numbers::pi * r : 4.0 * std::numbers::pi * r * r;
        return shell * k.value(r);
    };
    double sum = f(0.0) + f(R);
    for (int i = 1; i < panels; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(i * step);
    return sum * step / 3.0;
}

template <int Dim>
void checkEveryKernel(double h)
{
    for (const auto& name : kernelNames()) {
        SCOPED_TRACE(name + " " + std::to_string(Dim) + "D");
        const AnyKernel<Dim> any = makeKernel<Dim>(name, h);
        std::visit(
            [&](const auto& k) {
                EXPECT_NEAR(integral<Dim>(k), 1.0, 1e-6);
                EXPECT_EQ(k.value(k.radius() * 1.0001), 0.0);
                EXPECT_EQ(k.derivative(k.radius() * 1.0001), 0.0);
                for (double q = 0.05; q < k.radius() / h; q += 0.1) {
                    const double r = q * h, e = 1e-6 * h;
                    const double fd = (k.value(r + e) - k.value(r - e)) / (2.0 * e);
                    EXPECT_NEAR(k.derivative(r), fd, 1e-6 * std::fabs(k.value(0.0)) / h) << "q = " << q;
                    EXPECT_LE(k.derivative(r), 1e-12) << "kernels decrease with r";
                }
            },
            any);
    }
}

} // namespace

TEST(Kernels, IntegrateToOneAndMatchFiniteDifferences2D)
{
    checkEveryKernel<2>(0.0456);
}
TEST(Kernels, IntegrateToOneAndMatchFiniteDifferences3D)
{
    checkEveryKernel<3>(1.7);
}

TEST(Kernels, UnknownNameIsRejected)
{
    EXPECT_THROW(makeKernel<2>("spline7", 1.0), std::invalid_argument);
    EXPECT_EQ(kernelNames().front(), "cubicSpline");
}

TEST(Kernels, CubicSplineKnownValues)
{
    // Monaghan & Lattanzio: W(0) = 10/(7 pi h^2) in 2D, 1/(pi h^3) in 3D.
    const double h = 0.5;
    EXPECT_NEAR(CubicSpline<2>(h).value(0.0), 10.0 / (7.0 * std::numbers::pi * h * h), 1e-14);
    EXPECT_NEAR(CubicSpline<3>(h).value(0.0), 1.0 / (std::numbers::pi * h * h * h), 1e-14);
    // At q = 1 both branches give sigma/4.
    EXPECT_NEAR(CubicSpline<2>(h).value(h), 0.25 * 10.0 / (7.0 * std::numbers::pi * h * h), 1e-14);
}

// <grad f>_i = sum_j V_j (f_j - f_i) grad_i W_ij for a linear f in the interior of a square
// lattice. The lattice sum converges to the integral as h/dx grows: at h = 3 dx every kernel
// gives the gradient to 1e-3. At the seed's h = 1.333 dx the plain sum is off by about 1.5%
// (cubic spline 1.48%, Wendland C2 2.0%): a known discretisation error of uncorrected SPH
// gradients, checked here so that it does not grow unnoticed.
namespace {
Vector<2> latticeGradient(const std::string& name, double hOverDx, const Vector<2>& gradient)
{
    const double dx = 0.01, h = hOverDx * dx;
    Vector<2> estimate = Vector<2>::Zero();
    std::visit(
        [&](const auto& k) {
            const Vector<2> xi(0.0, 0.0);
            const int reach = static_cast<int>(std::ceil(k.radius() / dx)) + 1;
            for (int a = -reach; a <= reach; ++a)
                for (int b = -reach; b <= reach; ++b) {
                    const Vector<2> xj(a * dx, b * dx);
                    const Vector<2> rij = xi - xj;
                    const double r = rij.norm();
                    if (r == 0.0 || r >= k.radius()) continue;
                    estimate += dx * dx * gradient.dot(xj - xi) * (k.derivative(r) / r * rij);
                }
        },
        makeKernel<2>(name, h));
    return estimate;
}
} // namespace

TEST(Kernels, GradientOfLinearFieldOnLattice2D)
{
    const Vector<2> gradient(2.0, -3.0);
    for (const auto& name : kernelNames()) {
        SCOPED_TRACE(name);
        const Vector<2> wide = latticeGradient(name, 3.0, gradient);
        EXPECT_LT((wide - gradient).norm(), 1e-3 * gradient.norm());
        const Vector<2> seed = latticeGradient(name, 1.333, gradient);
        EXPECT_LT((seed - gradient).norm(), 0.021 * gradient.norm());
    }
}

// The pair loop calls evaluate(r, w, dW/dr); the other callers value(r) and derivative(r).
// Both must give the same numbers bit for bit (each kernel writes the same expressions in
// both, and the build does not contract them into FMAs), at r from 0 to 1.2 R on a fine
// grid and on the branch points (q = 1, 2, 3 and R itself) and their neighbouring doubles.
namespace {

template <int Dim>
void checkEvaluateMatches(double h)
{
    for (const auto& name : kernelNames()) {
        SCOPED_TRACE(name + " " + std::to_string(Dim) + "D");
        std::visit(
            [&](const auto& k) {
                std::vector<double> radii;
                const int samples = 12000;
                for (int s = 0; s <= samples; ++s) radii.push_back(1.2 * k.radius() * s / samples);
                for (const double q : {1.0, 2.0, 3.0})
                    for (const double r : {q * h, std::nextafter(q * h, 0.0), std::nextafter(q * h, 1e300)})
                        radii.push_back(r);
                radii.push_back(k.radius());
                radii.push_back(std::nextafter(k.radius(), 0.0));
                int mismatches = 0;
                for (const double r : radii) {
                    double w = -1.0, dwdr = -1.0;
                    k.evaluate(r, w, dwdr);
                    if (w != k.value(r) || dwdr != k.derivative(r)) {
                        if (++mismatches <= 5)
                            ADD_FAILURE() << "r/h = " << r / h << ": evaluate gives (" << w << ", " << dwdr
                                          << "), value/derivative (" << k.value(r) << ", " << k.derivative(r) << ")";
                    }
                }
                EXPECT_EQ(mismatches, 0) << "of " << radii.size() << " radii";
            },
            makeKernel<Dim>(name, h));
    }
}

// The gradient's normalisation: the integral of r . grad W over the support is -Dim (by parts,
// from the integral of W being 1), i.e. sum_j V_j (x_j - x_i) (x) grad_i W_ij -> the identity,
// what makes the SPH gradient of a linear field exact in the continuum limit.
template <int Dim, class Kernel>
double gradientMoment(const Kernel& k)
{
    const int panels = 20000;
    const double R = k.radius();
    const double step = R / panels;
    auto f = [&](double r) {
        const double shell = Dim == 2 ? 2.0 * std::numbers::pi * r : 4.0 * std::numbers::pi * r * r;
        return shell * r * k.derivative(r);
    };
    // The last point from inside: the truncated Gaussian's dW/dr drops to 0 at R itself.
    double sum = f(0.0) + f(std::nextafter(R, 0.0));
    for (int i = 1; i < panels; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(i * step);
    return sum * step / 3.0;
}

template <int Dim>
void checkGradientNormalisationAndSmoothness(double h)
{
    for (const auto& name : kernelNames()) {
        SCOPED_TRACE(name + " " + std::to_string(Dim) + "D");
        std::visit(
            [&](const auto& k) {
                EXPECT_NEAR(gradientMoment<Dim>(k), -static_cast<double>(Dim), 1e-6);
                // No force between coincident particles, and no jump anywhere: W and dW/dr are
                // continuous at the branch points and reach 0 at the support's edge (but for
                // the truncated Gaussian's dW/dr there). The
                // tolerances are the change over 1e-9 h of a slope of order W(0)/h (resp.
                // W(0)/h^2 for dW/dr).
                EXPECT_EQ(k.derivative(0.0), 0.0);
                const double w0 = k.value(0.0), e = 1e-9 * h;
                for (const double q : {1.0, 2.0, k.radius() / h}) {
                    const double r = q * h;
                    EXPECT_NEAR(k.value(r - e), k.value(r + e), 10 * e * w0 / h) << "W at q = " << q;
                    const double jump = std::fabs(k.derivative(r - e) - k.derivative(r + e));
                    if (name == "gaussian" && r == k.radius())
                        // Shifted, not smoothed: dW/dr drops from -6 exp(-9) W(0)/h to 0 at 3h.
                        EXPECT_LT(jump, 1e-3 * w0 / h) << "the Gaussian's cut-off";
                    else
                        EXPECT_LT(jump, 10 * e * w0 / (h * h)) << "dW/dr at q = " << q;
                }
                EXPECT_NEAR(k.value(k.radius() - e), 0.0, 10 * e * w0 / h);
            },
            makeKernel<Dim>(name, h));
    }
}

} // namespace

TEST(Kernels, EvaluateMatchesValueAndDerivativeExactly2D)
{
    checkEvaluateMatches<2>(0.0456);
}
TEST(Kernels, EvaluateMatchesValueAndDerivativeExactly3D)
{
    checkEvaluateMatches<3>(1.7);
}
TEST(Kernels, GradientNormalisedAndContinuous2D)
{
    checkGradientNormalisationAndSmoothness<2>(0.0456);
}
TEST(Kernels, GradientNormalisedAndContinuous3D)
{
    checkGradientNormalisationAndSmoothness<3>(1.7);
}
