#pragma once
// Gaussian kernel truncated at 3h (Monaghan 1992), shifted down by its value at the cut-off
// so it reaches zero continuously (a jump there would bias gradients by about 1e-3), and
// renormalised so the truncated kernel still integrates to one.
#include "core/Pack.hpp"

#include <cmath>
#include <numbers>

namespace marea {

template <int Dim>
class Gaussian {
public:
    static constexpr const char* name = "gaussian";
    static constexpr double supportInH = 3.0;

    explicit Gaussian(double h) : h_(h), invH_(1.0 / h), sigma_(normalisation(h)) {}

    double h() const { return h_; }
    double radius() const { return supportInH * h_; }

    double value(double r) const
    {
        const double q = r * invH_;
        return q < supportInH ? sigma_ * (std::exp(-q * q) - tail()) : 0.0;
    }

    // Value and derivative together, for the pair loop that needs both.
    // T is double or Pack (core/Pack.hpp); exp lane by lane.
    template <class T>
    void evaluate(T r, T& w, T& dwdr) const
    {
        const T q = r * invH_;
        const Mask<T> inside = q < supportInH;
        const T e = eachLane(-q * q, [](double x) { return std::exp(x); });
        const T zero = splat<T>(0.0);
        w = select(inside, sigma_ * (e - tail()), zero);
        dwdr = select(inside, -2.0 * q * sigma_ * invH_ * e, zero);
    }

    double derivative(double r) const
    {
        const double q = r * invH_;
        return q < supportInH ? -2.0 * q * sigma_ * invH_ * std::exp(-q * q) : 0.0;
    }

private:
    static double tail() { return std::exp(-supportInH * supportInH); }

    // 1 / integral of (exp(-q^2) - exp(-9)) over the ball of radius 3 (in units of h).
    static double normalisation(double h)
    {
        const double pi = std::numbers::pi;
        const double e = tail();
        if constexpr (Dim == 2) {
            return 1.0 / (pi * (1.0 - 10.0 * e) * h * h);
        } else {
            const double integral = std::pow(pi, 1.5) * std::erf(supportInH) - 42.0 * pi * e;
            return 1.0 / (integral * h * h * h);
        }
    }
    double h_, invH_, sigma_;
};

} // namespace marea
