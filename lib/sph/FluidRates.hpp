#pragma once
// The pair loop: the time derivatives of velocity, density and temperature of every particle.
// Each particle gathers its own sums over its neighbours (no scatter, no atomics: the same result
// for any thread count). The kernel, the viscosity model and the dimension are template parameters
// (and the instruction set, sph/PairLoopTargets.hpp), so the loop is compiled once per kernel and
// viscosity with everything inlined; the other terms (sph/PairTermList.hpp) are types whose `on`
// does not change during the loop.
//
// Four neighbours at a time: the candidates of a row of cells are consecutive in the cell order,
// where NeighbourFields holds a copy of what the loop reads, so each step of the loop loads four
// of them (a Pack, core/Pack.hpp) and masks the lanes that are not neighbours (outside the row,
// beyond the support, the particle itself). Each lane keeps its own sums, added up in a fixed
// order at the end: the result depends on the cells' contents, not on the thread count, the array
// order or the machine's instruction set (sph/PairLoopTargets.hpp compiles the loop for each).
//
//   drho_i/dt = rho_i sum_j m_j/rho_j v_ij . grad_i W_ij  (+ density diffusion)     (eq. 21 of the paper)
//   dv_i/dt   = - sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad_i W_ij + viscous + F   (eq. 24,
//               with the minus sign the printed equation lacks), grad_i W_ij = W'(r) r_ij / r.
// Wall particles enter the sums (virtual particles) and/or push with Monaghan's force. Each term
// is its own type in sph/terms/ or sph/viscosity/.
#include "core/ParallelFor.hpp"
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/FluidPairLoop.hpp"
#include "sph/PairLoopTargets.hpp"
#include "sph/PairTerms.hpp"
#include "sph/RateFields.hpp"
#include "sph/walls/WallContinuity.hpp"

#include <stdexcept>

namespace marea {

inline bool anyViscosityOn(const PairTerms& terms)
{
    bool any = false;
    forEachIndex<ViscosityModels::size>(
        [&](auto k) { any = any || terms.has<std::tuple_element_t<k, ViscosityModels::Tuple>>(); });
    return any;
}

// fluidCells: what the virtual walls' continuity sums the fluid from (sph/walls/WallModel.hpp): the
// solver's list of the fluid alone, or cells.
template <int Dim, class Kernel>
void computeRates(const ParticleSet<Dim>& p, const CellList<Dim>& cells, const CellList<Dim>& fluidCells,
                  const Kernel& kernel, const PairTerms& runTerms, const WallFields<Dim>& walls, RateFields<Dim>& out)
{
    // Conduction needs the particles' temperatures (a set read without 0/T has none).
    PairTerms terms = runTerms;
    terms.get<HeatConductionTerm>().on = runTerms.conduction() && !p.temperature.empty();
    out.neighbours.fill(p, cells, terms, walls);
    if (terms.transportVelocity()) out.backgroundAcceleration.assign(p.size(), Vector<Dim>::Zero());

    // The loop of the viscosity model that is on (none on: no viscosity).
    const InstructionSet isa = pairLoopInstructionSet();
    int viscositiesOn = 0;
    forEachIndex<ViscosityModels::size>([&](auto k) {
        using Viscosity = std::tuple_element_t<k, ViscosityModels::Tuple>;
        const bool on = terms.has<Viscosity>() || (std::is_same_v<Viscosity, NoViscosity> && !anyViscosityOn(terms));
        if (!on) return;
        ++viscositiesOn;
        const detail::FluidPairLoop<Dim, Kernel, Viscosity> loop(p, cells, kernel, terms, walls, out);
        const BlockSummary summary = parallelSummaryOverBlocks(
            p.fluid(), 128, [&](std::size_t begin, std::size_t end) { return ratesOfBlock(isa, loop, begin, end); });
        out.maxAcceleration = summary.largest;
        out.fluidPairs = summary.count;
    });
    if (viscositiesOn != 1) throw std::logic_error("computeRates: more than one viscosity model is on");

    detail::wallContinuityRates(p, fluidCells, kernel, terms.wallsInSums && terms.wallContinuity, out);
}

template <int Dim, class Kernel>
void computeRates(const ParticleSet<Dim>& p, const CellList<Dim>& cells, const Kernel& kernel, const PairTerms& terms,
                  const WallFields<Dim>& walls, RateFields<Dim>& out)
{
    computeRates(p, cells, cells, kernel, terms, walls, out);
}

} // namespace marea
