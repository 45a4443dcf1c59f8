#pragma once
// Wendland C2 (Wendland 1995; Dehnen & Aly 2012), DualSPHysics' default; support 2h.
#include "core/Pack.hpp"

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

    // W = sigma s^4 (2 q + 1), s = (1 - q/2)_+; T is double or Pack (core/Pack.hpp).
    template <class T>
    void evaluate(T r, T& w, T& dwdr) const
    {
        const T q = r * invH_;
        const T s = positivePart(1.0 - 0.5 * q);
        const T s3 = s * s * s;
        w = sigma_ * (s3 * s) * (2.0 * q + 1.0);
        dwdr = (-5.0 * sigma_ * invH_) * q * s3;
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
    double h_, invH_, sigma_;
};

} // namespace marea
