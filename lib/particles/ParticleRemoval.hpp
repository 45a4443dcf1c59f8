#pragma once
// Takes fluid particles out of the particle arrays: those that left the domain, when the case
// drops them (system/controlDict's particlesLeavingDomain: drop) instead of stopping the run. Every
// per-particle field goes through apply(), so the kept particles stay in their order and the
// walls follow the fluid as before.
#include "particles/ParticleSet.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace marea {

class ParticleRemoval {
public:
    // leaving[i] != 0 for the fluid particles to take out; total counts every particle.
    void compute(const std::vector<std::uint8_t>& leaving, std::size_t fluidCount, std::size_t total)
    {
        keep_.assign(total, 1);
        removed_ = 0;
        for (std::size_t i = 0; i < fluidCount; ++i)
            if (leaving[i]) {
                keep_[i] = 0;
                ++removed_;
            }
    }

    std::size_t removed() const { return removed_; }

    // One field indexed like the particles (or empty: a field the run does not carry). A field
    // of another length is history that no longer matches the particles: it is emptied.
    template <class T>
    void apply(std::vector<T>& values) const
    {
        if (values.empty() || removed_ == 0) return;
        if (values.size() != keep_.size()) {
            values.clear();
            return;
        }
        std::size_t k = 0;
        for (std::size_t i = 0; i < values.size(); ++i)
            if (keep_[i]) values[k++] = values[i];
        values.resize(k);
    }
    template <int Dim>
    void apply(ParticleSet<Dim>& p) const
    {
        forEachField(p, [&](auto& field) { apply(field); });
        p.fluidCount -= removed_;
    }

private:
    std::vector<std::uint8_t> keep_;
    std::size_t removed_ = 0;
};

} // namespace marea
