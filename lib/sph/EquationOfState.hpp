#pragma once
// Equations of state. Pressure is what the momentum equation uses; gaugeToDensity inverts
// the EOS for a pressure given relative to the rest state (0/p, the hydrostatic start).
#include <cmath>
#include <variant>

namespace marea {

// Tait (eq. 26 of the paper, Monaghan 1994): P = B ((rho/rho0)^gamma - 1), B = c0^2 rho0 / gamma.
struct TaitEquation {
    double rho0, c0, gamma, background;
    double B() const { return c0 * c0 * rho0 / gamma; }
    double pressure(double rho) const { return B() * (power(rho / rho0) - 1.0) + background; }
    double gaugeToDensity(double p) const { return rho0 * std::pow(1.0 + p / B(), 1.0 / gamma); }
    double soundSpeed(double rho) const { return c0 * std::sqrt(std::pow(rho / rho0, gamma - 1.0)); }

    // ratio^gamma; by multiplication for the usual whole gamma (7), which std::pow is slow at.
    double power(double ratio) const
    {
        if (gamma == 7.0) {
            const double r2 = ratio * ratio;
            return r2 * r2 * r2 * ratio;
        }
        return std::pow(ratio, gamma);
    }
};

// Morris, Fox & Zhu (1997) (eq. 25 of the paper): P = c0^2 rho. Its pressure at rest, c0^2 rho0, acts
// as a background pressure; gauge pressures are measured from it.
struct LinearEquation {
    double rho0, c0, background;
    double pressure(double rho) const { return c0 * c0 * rho + background; }
    double gaugeToDensity(double p) const { return rho0 + p / (c0 * c0); }
    double soundSpeed(double) const { return c0; }
};

using AnyEquationOfState = std::variant<TaitEquation, LinearEquation>;

} // namespace marea
