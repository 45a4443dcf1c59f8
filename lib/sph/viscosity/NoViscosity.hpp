#pragma once
// No viscosity: the Euler equations (the paper's inviscid circular patch).
#include "sph/viscosity/ViscosityModel.hpp"

namespace marea {

struct NoViscosity : ViscosityModel {
    static constexpr const char* name = "none";
    static constexpr bool laminar = false;

    static NoViscosity read(const ModelEntries&, const ModelContext&) { return {}; }
    std::string describe() const { return "none (Euler)"; }
    template <class T>
    T pi(T, T, T, T) const
    {
        return splat<T>(0.0);
    }
    template <class T>
    T laminarFactor(T, T, T, T, T) const
    {
        return splat<T>(0.0);
    }
};

} // namespace marea
