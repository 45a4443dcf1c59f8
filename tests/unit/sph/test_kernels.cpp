// Kernels: normalisation in 2D and 3D, derivative against finite differences, compact
// support, and the SPH gradient of a linear field on a lattice.
#include "core/Vector.hpp"
#include "sph/KernelRegistry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace marea;

namespace {

// Radial integral of W over its support by composite Simpson with many panels.
template <int Dim, class Kernel> double integral(const Kernel& k)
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

template <int Dim> void checkEveryKernel(double h)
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
