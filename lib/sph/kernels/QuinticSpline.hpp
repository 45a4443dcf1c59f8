#pragma once
// Quintic spline (Morris, Fox & Zhu 1997); support 3h.
#include <numbers>

namespace marea {

template <int Dim>
class QuinticSpline {
public:
    static constexpr const char* name = "quinticSpline";
    static constexpr double supportInH = 3.0;

    explicit QuinticSpline(double h)
        : h_(h), invH_(1.0 / h),
          sigma_(Dim == 2 ? 7.0 / (478.0 * std::numbers::pi * h * h) : 1.0 / (120.0 * std::numbers::pi * h * h * h))
    {
    }

    double h() const { return h_; }
    double radius() const { return supportInH * h_; }

    double value(double r) const
    {
        const double q = r * invH_;
        if (q >= 3.0) return 0.0;
        double w = pow5(3.0 - q);
        if (q < 2.0) w -= 6.0 * pow5(2.0 - q);
        if (q < 1.0) w += 15.0 * pow5(1.0 - q);
        return sigma_ * w;
    }

    // Value and derivative together, for the pair loop that needs both.
    void evaluate(double r, double& w, double& dwdr) const
    {
        w = value(r);
        dwdr = derivative(r);
    }

    double derivative(double r) const
    {
        const double q = r * invH_;
        if (q >= 3.0) return 0.0;
        double d = -5.0 * pow4(3.0 - q);
        if (q < 2.0) d += 30.0 * pow4(2.0 - q);
        if (q < 1.0) d -= 75.0 * pow4(1.0 - q);
        return sigma_ * invH_ * d;
    }

private:
    static double pow4(double s) { return (s * s) * (s * s); }
    static double pow5(double s) { return pow4(s) * s; }
    double h_, invH_, sigma_;
};

} // namespace marea
