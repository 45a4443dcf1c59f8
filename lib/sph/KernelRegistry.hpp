#pragma once
// The kernels a case may name in system/sphSchemes. A kernel is one small class template
// in sph/kernels/ with a static `name`; adding one means adding it to RegisteredKernels.
// The choice becomes a std::variant alternative, visited once outside the pair loop, so
// the pair loop is compiled per kernel with no virtual call.
#include "sph/kernels/CubicSpline.hpp"
#include "sph/kernels/Gaussian.hpp"
#include "sph/kernels/QuinticSpline.hpp"
#include "sph/kernels/WendlandC2.hpp"

#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace marea {

template <template <int> class... Kernels>
struct KernelList {
    template <int Dim>
    using Variant = std::variant<Kernels<Dim>...>;

    static std::vector<std::string> names() { return {Kernels<2>::name...}; }

    template <int Dim>
    static Variant<Dim> make(const std::string& name, double h)
    {
        std::variant<std::monostate, Kernels<Dim>...> found;
        ((name == Kernels<Dim>::name ? void(found.template emplace<Kernels<Dim>>(h)) : void()), ...);
        Variant<Dim> out{std::in_place_index<0>, h};
        bool ok = false;
        std::visit(
            [&](auto& k) {
                if constexpr (!std::is_same_v<std::decay_t<decltype(k)>, std::monostate>) {
                    out = k;
                    ok = true;
                }
            },
            found);
        if (!ok) throw std::invalid_argument("unknown kernel '" + name + "'");
        return out;
    }
};

using RegisteredKernels = KernelList<CubicSpline, WendlandC2, QuinticSpline, Gaussian>;

template <int Dim>
using AnyKernel = RegisteredKernels::Variant<Dim>;

inline std::vector<std::string> kernelNames()
{
    return RegisteredKernels::names();
}

template <int Dim>
AnyKernel<Dim> makeKernel(const std::string& name, double h)
{
    return RegisteredKernels::make<Dim>(name, h);
}

} // namespace marea
