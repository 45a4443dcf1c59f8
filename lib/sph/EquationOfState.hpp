#pragma once
// Equations of state. Pressure is what the momentum equation uses; gaugeToDensity inverts
// the EOS for a pressure given relative to the rest state (0/p, the hydrostatic start).
#include "core/ModelEntries.hpp"
#include "sph/ModelContext.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <variant>
#include <vector>

namespace marea {

// Tait (eq. 26 of the paper, Monaghan 1994): P = B ((rho/rho0)^gamma - 1), B = c0^2 rho0 / gamma.
// The models of physicalProperties' `equationOfState: { type }`, listed in
// lib/formulation/Registries.hpp; rho0 and c0 are the case's.
struct TaitEquation {
    static constexpr const char* name = "tait";
    double rho0, c0, gamma, background;

    static std::vector<std::string> keys() { return {"gamma", "backgroundPressure"}; }
    static TaitEquation read(const ModelEntries& e, const ModelContext& c)
    {
        return {c.rho0, c.c0, e.number("gamma", 7.0, 1.0, 100.0), e.number("backgroundPressure", 0.0, 0.0)};
    }
    std::string describe() const
    {
        return fmt::format("Tait, gamma = {:g}, B = {:.6g} Pa{}", gamma, B(),
                           background > 0.0 ? fmt::format(", background pressure {:.6g} Pa", background) : "");
    }
    double hydrostaticGamma() const { return gamma; } // P = B ((rho/rho0)^gamma - 1)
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
    static constexpr const char* name = "linear";
    double rho0, c0, background;

    static std::vector<std::string> keys() { return {"backgroundPressure"}; }
    static LinearEquation read(const ModelEntries& e, const ModelContext& c)
    {
        return {c.rho0, c.c0, e.number("backgroundPressure", 0.0, 0.0)};
    }
    std::string describe() const
    {
        return fmt::format("linear (Morris), P = c0^2 rho{}",
                           background > 0.0 ? fmt::format(", background pressure {:.6g} Pa", background) : "");
    }
    // As Tait with gamma = 1: P - P0 = B (rho/rho0 - 1), B = c0^2 rho0.
    double B() const { return c0 * c0 * rho0; }
    double hydrostaticGamma() const { return 1.0; }
    double pressure(double rho) const { return c0 * c0 * rho + background; }
    double gaugeToDensity(double p) const { return rho0 + p / (c0 * c0); }
    double soundSpeed(double) const { return c0; }
};

using AnyEquationOfState = std::variant<TaitEquation, LinearEquation>;

} // namespace marea
