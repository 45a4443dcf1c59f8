#pragma once
// The body of the pair loop (sph/FluidRates.hpp) for a block of fluid particles: each gathers its
// neighbours' places into a buffer, testing the candidates of a row of cells four at a time, then
// evaluates the pair terms on packs of four neighbours (core/Pack.hpp) from their records in
// NeighbourFields. The loop computes what the terms share once per pack (sph/pair/PairContext.hpp)
// and folds over the terms of sph/PairTermList.hpp in their order (sph/terms/PairTerm.hpp). The
// instruction-set variants of sph/PairLoopTargets.hpp each inline it whole.
#include "core/Pack.hpp"
#include "core/ParallelFor.hpp"
#include "neighbours/CellList.hpp"
#include "particles/ParticleSet.hpp"
#include "sph/NeighbourFields.hpp"
#include "sph/PairTerms.hpp"
#include "sph/RateFields.hpp"
#include "sph/pair/PackVector.hpp"
#include "sph/pair/PairContext.hpp"
#include "sph/pair/PairSources.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <tuple>

namespace marea::detail {

template <int Dim, class List>
struct TermStatesOf;
template <int Dim, class... Terms>
struct TermStatesOf<Dim, TypeList<Terms...>> {
    using type = std::tuple<TermState<Terms, Dim>...>;
};

// The rates of a block of fluid particles: what one thread does at a time. Viscosity is the
// viscosity model that is on (sph/PairTermList.hpp).
template <int Dim, class Kernel, class Viscosity>
class FluidPairLoop {
public:
    FluidPairLoop(const ParticleSet<Dim>& p, const CellList<Dim>& cells, const Kernel& kernel, const PairTerms& terms,
                  const WallFields<Dim>& walls, RateFields<Dim>& out)
        : p_(p), cells_(cells), kernel_(kernel), terms_(terms),
          sources_(pairSourcesOf(p, walls)), out_{out.acceleration.data(), out.densityRate.data(), out.xsph.data(),
                                                  out.temperatureRate.data(),
                                                  out.backgroundAcceleration.empty()
                                                      ? nullptr
                                                      : out.backgroundAcceleration.data()},
          nb_(out.neighbours)
    {
        forEachLoopTerm([&](auto t) __attribute__((always_inline)) {
            if (termAt<t>().on) active_ |= std::uint32_t{1} << t;
            auto& pointers = std::get<t>(columns_).column;
            const auto& columns = nb_.template columnsOf<LoopTerm<t>>();
            for (std::size_t c = 0; c < pointers.size(); ++c) pointers[c] = columns[c].data();
        });
    }

    // Fluid particles [begin, end); returns their largest |a| and their neighbours within the
    // support, walls included (the pairs evaluated, for the log's rate).
    BlockSummary ratesOf(std::size_t begin, std::size_t end) const
    {
        BlockSummary block;
        for (std::size_t i = begin; i < end; ++i) {
            const double a = rateOf(i, block.count);
            block.largest = std::max(block.largest, a);
        }
        return block;
    }

private:
    using Terms = LoopTermList<Viscosity>;
    using States = typename TermStatesOf<Dim, Terms>::type;
    template <std::size_t k>
    using LoopTerm = std::tuple_element_t<k, typename Terms::Tuple>;

    // Term k of this loop's list, with its numbers.
    template <std::size_t k>
    [[gnu::always_inline]] const LoopTerm<k>& termAt() const
    {
        return terms_.template get<LoopTerm<k>>();
    }
    template <class F>
    [[gnu::always_inline]] static void forEachLoopTerm(F&& f)
    {
        forEachIndex<Terms::size>(f);
    }
    using Fields = NeighbourFields<Dim>;
    static constexpr std::uint32_t capacity = 256; // neighbours evaluated per pass

    // The neighbour fields as raw pointers, made once per particle: the compiler keeps them in
    // registers.
    struct Columns {
        const std::uint32_t* index;
        const double* records;
        const double* x[Dim];
        const double* viscousVelocity[Dim];
    };
    // What the loop keeps for particle i while it visits its neighbours.
    struct Visit {
        std::uint32_t active; // bit k: term k of the list is on (a copy the compiler keeps at hand)
        PairParticle<Dim> own;
        States states;                     // each term's columns, what it reads of i, its sums
        AccelerationSum<Dim> acceleration; // the momentum terms' sum
    };
    // A buffer of neighbours' places in the cell order (with their periodic shifts).
    struct Buffer {
        std::uint32_t places[capacity + packWidth];
        double shifts[Dim][capacity + packWidth]; // with periodic axes only
        std::uint32_t count = 0;
    };

    // Is term k on? The terms that are always on need no test.
    template <std::size_t k>
    [[gnu::always_inline]] static bool isOn(const Visit& visit)
    {
        return LoopTerm<k>::alwaysOn || (visit.active >> k & 1u);
    }

    // Adds i's neighbours to pairs; returns |a|.
    double rateOf(std::size_t i, std::uint64_t& pairs) const
    {
        const ParticleSet<Dim>& p = p_;
        const NeighbourFields<Dim>& nb = nb_;
        Columns columns{nb.index.data(), nb.record.data(), {}, {}};
        for (int d = 0; d < Dim; ++d) {
            columns.x[d] = nb.x[d].data();
            columns.viscousVelocity[d] = nb.viscousVelocity[d].data();
        }
        Visit visit{active_,
                    {i, p.position[i], p.velocity[i], p.mass[i], p.density[i], p.mass[i] / p.density[i]},
                    columns_,
                    {}};
        forEachLoopTerm([&](auto t) __attribute__((always_inline)) {
            const auto& term = termAt<t>();
            if (isOn<t>(visit)) std::get<t>(visit.states).local = term.local(sources_, i);
        });
        // Usually one pass; where more candidates crowd around i than the buffer holds, each pass
        // takes the next packsPerPass packs of candidates (in the same order, so the same sums).
        // One call of evaluate: the compiler inlines the pair terms once.
        constexpr std::uint32_t packsPerPass = capacity / packWidth;
        Buffer buffer;
        std::uint32_t firstPack = 0, packs = 0;
        do {
            packs = gatherNeighbours(visit.own, columns, firstPack, buffer);
            pairs += buffer.count;
            evaluate(visit, columns, buffer);
            firstPack += packsPerPass;
        } while (packs > firstPack);
        return finish(visit);
    }

    // The places of i's neighbours among the candidates of packs [firstPack, firstPack +
    // packsPerPass) into the buffer, four candidates at a time; returns the number of packs of
    // candidates.
    [[gnu::always_inline]] std::uint32_t gatherNeighbours(const PairParticle<Dim>& own, const Columns& c,
                                                          std::uint32_t firstPack, Buffer& buffer) const
    {
        constexpr std::uint32_t packsPerPass = capacity / packWidth;
        const Vector<Dim>& xi = own.x;
        const double radius2 = cells_.radius() * cells_.radius();
        const long self = static_cast<long>(own.index);
        const bool periodic = cells_.periodic();
        const LanePack lane = {0, 1, 2, 3};
        std::uint32_t packs = 0;
        cells_.forEachCandidateRange(xi, [&](std::uint32_t first, std::uint32_t last, const Vector<Dim>& shift) {
            for (std::uint32_t k = first; k < last; k += packWidth, ++packs) {
                if (packs - firstPack >= packsPerPass) continue; // another pass's (unsigned: also before)
                const LanePack j = loadLanes(c.index + k);
                Pack r2 = splat<Pack>(0.0);
                for (int d = 0; d < Dim; ++d) {
                    const Pack rd = xi[d] - (loadPack(c.x[d] + k) + shift[d]);
                    r2 += rd * rd;
                }
                const PackMask near =
                    (lane + static_cast<long>(k) < static_cast<long>(last)) & (j != self) & (r2 < radius2);
                // Each lane's place is written and kept if the lane is a neighbour (-1 in the mask).
                long keep[packWidth];
                std::memcpy(keep, &near, sizeof keep);
                for (int l = 0; l < packWidth; ++l) {
                    buffer.places[buffer.count] = k + static_cast<std::uint32_t>(l);
                    if (periodic)
                        for (int d = 0; d < Dim; ++d) buffer.shifts[d][buffer.count] = shift[d];
                    buffer.count -= static_cast<std::uint32_t>(keep[l]);
                }
            }
        });
        return packs;
    }

    // Every neighbour in the buffer, four at a time; empties the buffer.
    [[gnu::always_inline]] void evaluate(Visit& visit, const Columns& c, Buffer& buffer) const
    {
        // The lanes past count read the padding place (far away, masked) and, with periodic axes,
        // a zero shift: every lane must hold finite values, since the terms rely on grad W = 0
        // there and 0 * inf would be NaN (uninitialised stack once read as one).
        const std::uint32_t paddingPlace = static_cast<std::uint32_t>(nb_.index.size() - packWidth);
        const bool periodic = cells_.periodic();
        const std::uint32_t count = buffer.count;
        for (int l = 0; l < packWidth; ++l) {
            buffer.places[count + static_cast<std::uint32_t>(l)] = paddingPlace;
            if (periodic)
                for (int d = 0; d < Dim; ++d) buffer.shifts[d][count + static_cast<std::uint32_t>(l)] = 0.0;
        }
        const LanePack lane = {0, 1, 2, 3};
        for (std::uint32_t b = 0; b < count; b += packWidth) {
            const PackMask near = lane + static_cast<long>(b) < static_cast<long>(count);
            addPack(visit, c, buffer, b, near);
        }
        buffer.count = 0;
    }

    // The pair terms of the four neighbours at buffer places [b, b + 4).
    [[gnu::always_inline]] void addPack(Visit& visit, const Columns& c, const Buffer& buffer, std::uint32_t b,
                                        PackMask near) const
    {
        constexpr std::size_t recordLength = Fields::recordLength;
        const PairParticle<Dim>& own = visit.own;
        const Pack zero = splat<Pack>(0.0);
        const std::uint32_t* const kk = buffer.places + b;
        const LanePack jIndex = {c.index[kk[0]], c.index[kk[1]], c.index[kk[2]], c.index[kk[3]]};
        // The four neighbours' records, turned into one pack per field.
        Pack field[Fields::recordLength];
        for (int q = 0; q < Fields::recordPacks; ++q) {
            Pack a = loadPack(c.records + kk[0] * recordLength + q * packWidth);
            Pack b1 = loadPack(c.records + kk[1] * recordLength + q * packWidth);
            Pack c2 = loadPack(c.records + kk[2] * recordLength + q * packWidth);
            Pack e = loadPack(c.records + kk[3] * recordLength + q * packWidth);
            transpose(a, b1, c2, e);
            field[q * packWidth] = a;
            field[q * packWidth + 1] = b1;
            field[q * packWidth + 2] = c2;
            field[q * packWidth + 3] = e;
        }
        NeighbourPack<Dim> j;
        j.places = kk;
        j.near = near;
        j.r2 = zero;
        const bool periodic = cells_.periodic();
        for (int d = 0; d < Dim; ++d) {
            const Pack xj = field[Fields::positionAt + d];
            j.rij[d] = periodic ? own.x[d] - (xj + loadPack(buffer.shifts[d] + b)) : own.x[d] - xj;
            j.r2 += j.rij[d] * j.rij[d];
        }
        j.fluid = jIndex < static_cast<long>(p_.fluidCount);
        j.r = squareRoot(j.r2);
        j.mj = field[Fields::massAt];

        // The terms that act on every neighbour within the support (walls too).
        forEachLoopTerm([&](auto t) __attribute__((always_inline)) {
            const auto& term = termAt<t>();
            if constexpr (std::decay_t<decltype(term)>::beforeKernel)
                if (isOn<t>(visit)) term.add(own, std::get<t>(visit.states), j, visit.acceleration);
        });

        j.pair = terms_.wallsInSums ? j.near : j.near & j.fluid;
        if (!anyLane(j.pair)) return;
        kernel_.evaluate(j.r, j.w, j.dWdr);
        // grad W is zero outside the pairs, so every term below that is proportional to it
        // vanishes there without a mask of its own (the lanes hold finite values).
        const Pack factor = select(j.pair & (j.r > 0.0), j.dWdr / j.r, zero);
        const bool mirrored = terms_.mirroredWallVelocity;
        for (int d = 0; d < Dim; ++d) {
            j.gradW[d] = factor * j.rij[d];
            j.vj[d] = field[Fields::velocityAt + d];
            j.vij[d] = own.v[d] - j.vj[d];
            // The viscous velocity of a wall particle may differ from the one continuity
            // sees (the no-slip mirror of the generalised wall).
            j.vijViscous[d] = mirrored ? own.v[d] - gather(c.viscousVelocity[d], kk) : j.vij[d];
        }
        j.rhoj = field[Fields::densityAt];
        j.Vj = field[Fields::volumeAt];
        j.pressureTermj = field[Fields::pressureTermAt];
        j.rDotGrad = dot<Dim>(j.rij, j.gradW);
        j.fluidPair = j.pair & j.fluid;

        // The pressure term with the terms that join it: one vector update for all.
        Pack coefficient = zero;
        forEachLoopTerm([&](auto t) __attribute__((always_inline)) {
            const auto& term = termAt<t>();
            if constexpr (std::decay_t<decltype(term)>::joinsPressure)
                if (isOn<t>(visit)) coefficient += term.coefficient(own, std::get<t>(visit.states), j);
        });
        for (int d = 0; d < Dim; ++d) visit.acceleration[d] -= (j.mj * coefficient) * j.gradW[d];

        forEachLoopTerm([&](auto t) __attribute__((always_inline)) {
            const auto& term = termAt<t>();
            if constexpr (!std::decay_t<decltype(term)>::beforeKernel)
                if (isOn<t>(visit)) term.add(own, std::get<t>(visit.states), j, visit.acceleration);
        });
    }

    // The rates of particle i from its sums; returns |a|.
    [[gnu::always_inline]] double finish(Visit& visit) const
    {
        Vector<Dim> a;
        for (int d = 0; d < Dim; ++d) a[d] = laneSum(visit.acceleration[d]);
        forEachLoopTerm([&](auto t) __attribute__((always_inline)) {
            termAt<t>().finish(visit.own, std::get<t>(visit.states), a, out_);
        });
        out_.acceleration[visit.own.index] = a;
        return a.norm();
    }

    const ParticleSet<Dim>& p_;
    const CellList<Dim>& cells_;
    const Kernel& kernel_;
    const PairTerms& terms_;
    const PairSources<Dim> sources_;
    const RateView<Dim> out_;
    const NeighbourFields<Dim>& nb_;
    States columns_;           // each term's column pointers (its locals and sums unused)
    std::uint32_t active_ = 0; // bit k: term k of the list is on
};

} // namespace marea::detail
