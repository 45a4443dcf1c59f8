#pragma once
// Cubic B-spline (Monaghan & Lattanzio 1985), the seed's kernel; support 2h.
#include <numbers>

namespace marea {

template <int Dim>
class CubicSpline {
public:
    static constexpr const char* name = "cubicSpline";
    static constexpr double supportInH = 2.0;

    explicit CubicSpline(double h)
        : h_(h), invH_(1.0 / h),
          sigma_(Dim == 2 ? 10.0 / (7.0 * std::numbers::pi * h * h) : 1.0 / (std::numbers::pi * h * h * h))
    {
    }

    double h() const { return h_; }
    double radius() const { return supportInH * h_; }

    double value(double r) const
    {
        const double q = r * invH_;
        if (q < 1.0) return sigma_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
        if (q < 2.0) {
            const double s = 2.0 - q;
            return sigma_ * 0.25 * s * s * s;
        }
        return 0.0;
    }

    // dW/dr; the gradient is derivative(r) * (x_i - x_j) / r.
    // Value and derivative together, for the pair loop that needs both.
    void evaluate(double r, double& w, double& dwdr) const
    {
        const double q = r * invH_;
        if (q < 1.0) {
            w = sigma_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
            dwdr = sigma_ * invH_ * (-3.0 * q + 2.25 * q * q);
        } else if (q < 2.0) {
            const double s = 2.0 - q;
            w = sigma_ * 0.25 * s * s * s;
            dwdr = -sigma_ * invH_ * 0.75 * s * s;
        } else {
            w = dwdr = 0.0;
        }
    }

    double derivative(double r) const
    {
        const double q = r * invH_;
        if (q < 1.0) return sigma_ * invH_ * (-3.0 * q + 2.25 * q * q);
        if (q < 2.0) {
            const double s = 2.0 - q;
            return -sigma_ * invH_ * 0.75 * s * s;
        }
        return 0.0;
    }

private:
    double h_, invH_, sigma_;
};

} // namespace marea
