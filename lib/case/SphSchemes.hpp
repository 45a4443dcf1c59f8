#pragma once
// system/sphSchemes: the formulation of a case, chosen once at start (like fvSchemes).
// The choices reach the pair loop as types (see lib/formulation), never as strings.
#include "case/Dictionary.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace marea {

enum class DensityEquation { continuity, summation };
enum class DensityFilter { none, shepard, mls };
enum class ViscosityModel { none, morris, artificial, morrisArtificial };
enum class WallModel { virtualRepulsive, virtualOnly, repulsiveOnly, adami };
enum class DiffusionModel { none, molteniColagrossi, fourtakas };
enum class EnergyModel { none, conduction };
// What a wall with a prescribed temperature shows the conduction sum: its own temperature
// (right for the seed's wall particles on the wall surface), or that temperature mirrored
// about the wall surface through the fluid next to it (right for lattice rows behind it).
enum class WallTemperature { mirrored, fixed };
enum class IntegratorType { predictorCorrector, symplectic, verlet };

struct SchemeSettings {
    std::string kernel = "cubicSpline";
    DensityEquation densityEquation = DensityEquation::continuity;
    DensityFilter densityFilter = DensityFilter::none;
    int filterEvery = 30; // the seed applies Shepard every 30 steps
    DiffusionModel diffusion = DiffusionModel::none;
    double diffusionDelta = 0.1;
    ViscosityModel viscosity = ViscosityModel::artificial;
    double alpha = 0.1; // Monaghan artificial viscosity, linear term
    double beta = 0.0;  // quadratic term
    WallModel walls = WallModel::virtualRepulsive;
    double repulsiveCoefficient = 0.02; // eq. 37: Gamma = coefficient c0^2 / y ...
    double xsphEpsilon = 0.0;           // eq. 32; 0 switches XSPH off
    EnergyModel energy = EnergyModel::none;
    WallTemperature wallTemperature = WallTemperature::fixed; // parsed default: mirrored with adami walls
    IntegratorType integrator = IntegratorType::predictorCorrector;
    int verletCorrectEvery = 40; // DualSPHysics' VerletSteps
    // Transport-velocity formulation (Adami, Hu & Adams 2013): the background pressure p_b
    // that keeps the particles evenly spread; 0 switches the formulation off.
    double transportBackgroundPressure = 0.0;
};

SchemeSettings readSphSchemes(const std::filesystem::path& caseDir, const std::vector<Override>& overrides = {});
SchemeSettings parseSphSchemes(const Dictionary& dict);

} // namespace marea
