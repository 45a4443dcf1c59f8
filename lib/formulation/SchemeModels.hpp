#pragma once
// The formulation a case chose in system/sphSchemes, read into model types (each model reads its
// own entries) and checked as a whole before anything runs.
#include "case/CaseSetup.hpp"
#include "case/Dictionary.hpp"
#include "core/ParticleKind.hpp"
#include "formulation/Registries.hpp"
#include "sph/ModelContext.hpp"

#include <string>

namespace marea {

struct SchemeModels {
    std::string kernel = "cubicSpline"; // a name of sph/KernelRegistry.hpp
    AnyViscosity viscosity = ArtificialViscosity{};
    AnyWallModel walls = VirtualRepulsiveWalls{};
    bool summationDensity = false; // density: { equation: summation } (else continuity)
    AnyDensityFilter filter = NoFilter{};
    AnyDensityDiffusion diffusion = NoDensityDiffusion{};
    AnyEnergyModel energy = NoEnergy{};
    AnyShifting shifting = NoShifting{}; // after each step (sph/shifting/ParticleShifting.hpp)
    double xsphEpsilon = 0.0;            // eq. 32 of the paper; 0 switches XSPH off
    // Transport-velocity formulation (Adami, Hu & Adams 2013): the background pressure p_b that
    // keeps the particles evenly spread; 0 switches the formulation off.
    double backgroundPressure = 0.0;

    // The stability limits the models set on the time step (infinite where they set none).
    double viscousTimeStepLimit() const
    {
        return std::visit([](const auto& m) { return m.maxTimeStep(); }, viscosity);
    }
    double conductionTimeStepLimit() const
    {
        return std::visit([](const auto& m) { return m.maxTimeStep(); }, energy);
    }
    // Do the wall model (initialise, beforeRates) and the energy model (beforeRates) sum the fluid
    // around the wall particles at a fresh start / before every evaluation? The solver then lists
    // the fluid alone for them (sph/walls/WallModel.hpp).
    bool fluidCellsAtStart() const
    {
        return std::visit([](const auto& m) { return m.fluidCellsAtStart(); }, walls);
    }
    bool fluidCellsEveryEvaluation() const
    {
        return std::visit(
            [](const auto& w, const auto& e) { return w.fluidCellsEveryEvaluation() || e.fluidCellsEveryEvaluation(); },
            walls, energy);
    }
};

// sphSchemes as the models it names; context gives them the case's numbers.
SchemeModels readSchemeModels(const Dictionary& sphSchemes, const ModelContext& context);

// The numbers the models may need: the case's physical properties, the particles' spacing and
// smoothing length, and where genParticles placed the wall regions.
ModelContext modelContextOf(const CaseSetup& setup, int dimension, double dx, double h,
                            const std::vector<Region>& regions = {});

} // namespace marea
