#pragma once
// Quintic spline (Morris, Fox & Zhu 1997); support 3h.
#include "core/Pack.hpp"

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

    // W = sigma ((3 - q)^5_+ - 6 (2 - q)^5_+ + 15 (1 - q)^5_+), x_+ = max(x, 0): the three pieces
    // without a branch. T is double or Pack (core/Pack.hpp).
    template <class T>
    void evaluate(T r, T& w, T& dwdr) const
    {
        const T q = r * invH_;
        const T a = positivePart(3.0 - q), b = positivePart(2.0 - q), c = positivePart(1.0 - q);
        w = sigma_ * (pow5(a) - 6.0 * pow5(b) + 15.0 * pow5(c));
        dwdr = (sigma_ * invH_) * (-5.0 * pow4(a) + 30.0 * pow4(b) - 75.0 * pow4(c));
    }

    double value(double r) const
    {
        double w, dwdr;
        evaluate(r, w, dwdr);
        return w;
    }

    double derivative(double r) const
    {
        double w, dwdr;
        evaluate(r, w, dwdr);
        return dwdr;
    }

private:
    template <class T>
    static T pow4(T s)
    {
        return (s * s) * (s * s);
    }
    template <class T>
    static T pow5(T s)
    {
        return pow4(s) * s;
    }
    double h_, invH_, sigma_;
};

} // namespace marea
