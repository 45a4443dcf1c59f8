#pragma once
// Wendland C2 (Wendland 1995; Dehnen & Aly 2012), DualSPHysics' default; support 2h.
#include <numbers>

namespace marea {

template <int Dim>
class WendlandC2 {
public:
    static constexpr const char* name = "wendlandC2";
    static constexpr double supportInH = 2.0;

    explicit WendlandC2(double h)
        : h_(h), invH_(1.0 / h),
          sigma_(Dim == 2 ? 7.0 / (4.0 * std::numbers::pi * h * h) : 21.0 / (16.0 * std::numbers::pi * h * h * h))
    {
    }

    double h() const { return h_; }
    double radius() const { return supportInH * h_; }

    double value(double r) const
    {
        const double q = r * invH_;
        if (q >= 2.0) return 0.0;
        const double s = 1.0 - 0.5 * q;
        const double s2 = s * s;
        return sigma_ * s2 * s2 * (2.0 * q + 1.0);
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
        if (q >= 2.0) return 0.0;
        const double s = 1.0 - 0.5 * q;
        return -5.0 * sigma_ * invH_ * q * s * s * s;
    }

private:
    double h_, invH_, sigma_;
};

} // namespace marea
