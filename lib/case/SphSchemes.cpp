#include "case/SphSchemes.hpp"

#include "sph/KernelRegistry.hpp"

namespace marea {

namespace {

void readDensity(const Dictionary& d, SchemeSettings& s)
{
    d.allowOnly({"equation", "filter", "diffusion"});
    s.densityEquation = d.getChoice("equation", {"continuity", "summation"}, "continuity") == "summation"
                            ? DensityEquation::summation
                            : DensityEquation::continuity;
    if (auto diffusion = d.optionalSubDict("diffusion")) {
        diffusion->allowOnly({"type", "delta"});
        const std::string type = diffusion->getChoice("type", {"none", "molteniColagrossi", "fourtakas"});
        s.diffusion = type == "none"                ? DiffusionModel::none
                      : type == "molteniColagrossi" ? DiffusionModel::molteniColagrossi
                                                    : DiffusionModel::fourtakas;
        s.diffusionDelta = diffusion->getNumber("delta", 0.1, Range::between(0.0, 1.0));
    }
    if (auto filter = d.optionalSubDict("filter")) {
        filter->allowOnly({"type", "every"});
        const std::string type = filter->getChoice("type", {"none", "shepard", "mls"});
        s.densityFilter = type == "shepard" ? DensityFilter::shepard
                          : type == "mls"   ? DensityFilter::mls
                                            : DensityFilter::none;
        s.filterEvery = filter->getInteger("every", 30, {1.0, 1e9});
    }
}

void readViscosity(const Dictionary& d, SchemeSettings& s)
{
    const std::string type = d.getChoice("type", {"none", "morris", "artificial", "morrisArtificial"});
    const bool artificial = type == "artificial" || type == "morrisArtificial";
    if (artificial)
        d.allowOnly({"type", "alpha", "beta"});
    else
        d.allowOnly({"type"});
    s.viscosity = type == "none"         ? ViscosityModel::none
                  : type == "morris"     ? ViscosityModel::morris
                  : type == "artificial" ? ViscosityModel::artificial
                                         : ViscosityModel::morrisArtificial;
    if (artificial) {
        s.alpha = d.getNumber("alpha", 0.1, Range::nonNegative());
        s.beta = d.getNumber("beta", 0.0, Range::nonNegative());
    }
}

void readWalls(const Dictionary& d, SchemeSettings& s)
{
    d.allowOnly({"type", "repulsiveCoefficient"});
    const std::string type = d.getChoice("type", {"virtualRepulsive", "virtual", "repulsive", "adami"});
    s.walls = type == "virtualRepulsive" ? WallModel::virtualRepulsive
              : type == "virtual"        ? WallModel::virtualOnly
              : type == "repulsive"      ? WallModel::repulsiveOnly
                                         : WallModel::adami;
    s.repulsiveCoefficient = d.getNumber("repulsiveCoefficient", 0.02, Range::nonNegative());
}

// The default wall temperature follows where the walls' particles are: adami walls are lattice
// rows behind the wall surface (mirrored), the seed's walls particles on it (fixed).
void readEnergy(const Dictionary& d, SchemeSettings& s)
{
    const bool conduction = d.getChoice("type", {"none", "conduction"}) == "conduction";
    if (conduction)
        d.allowOnly({"type", "wallTemperature"});
    else
        d.allowOnly({"type"});
    s.energy = conduction ? EnergyModel::conduction : EnergyModel::none;
    if (conduction) {
        const char* fallback = s.walls == WallModel::adami ? "mirrored" : "fixed";
        s.wallTemperature = d.getChoice("wallTemperature", {"mirrored", "fixed"}, fallback) == "mirrored"
                                ? WallTemperature::mirrored
                                : WallTemperature::fixed;
    }
}

// The transport velocity is formulated with the density by summation (Adami et al. 2013):
// with continuity the density would follow the velocity v while the particles move with
// v~, and drift away from the particles' spacing.
void readTransportVelocity(const Dictionary& dict, SchemeSettings& s)
{
    const Dictionary d = dict.subDict("transportVelocity");
    d.allowOnly({"backgroundPressure"});
    s.transportBackgroundPressure = d.getNumber("backgroundPressure", Range::positive());
    if (s.densityEquation != DensityEquation::summation)
        dict.fail("transportVelocity", "the transport velocity needs the density by summation",
                  "set density: { equation: summation }, or remove transportVelocity");
}

} // namespace

SchemeSettings parseSphSchemes(const Dictionary& dict)
{
    dict.allowOnly({"kernel", "density", "viscosity", "walls", "xsph", "energy", "integrator", "transportVelocity"});
    SchemeSettings s;
    if (auto kernel = dict.optionalSubDict("kernel")) {
        kernel->allowOnly({"type"});
        s.kernel = kernel->getChoice("type", kernelNames());
    }
    if (auto density = dict.optionalSubDict("density")) readDensity(*density, s);
    if (auto viscosity = dict.optionalSubDict("viscosity")) readViscosity(*viscosity, s);
    if (auto walls = dict.optionalSubDict("walls")) readWalls(*walls, s);
    if (auto xsph = dict.optionalSubDict("xsph")) {
        xsph->allowOnly({"epsilon"});
        s.xsphEpsilon = xsph->getNumber("epsilon", Range::between(0.0, 1.0));
    }
    if (auto energy = dict.optionalSubDict("energy")) readEnergy(*energy, s);
    if (auto integrator = dict.optionalSubDict("integrator")) {
        const std::string type = integrator->getChoice("type", {"predictorCorrector", "symplectic", "verlet"});
        integrator->allowOnly(type == "verlet" ? std::vector<std::string>{"type", "correctEvery"}
                                               : std::vector<std::string>{"type"});
        s.integrator = type == "predictorCorrector" ? IntegratorType::predictorCorrector
                       : type == "symplectic"       ? IntegratorType::symplectic
                                                    : IntegratorType::verlet;
        s.verletCorrectEvery = integrator->getInteger("correctEvery", 40, {1.0, 1e9});
    }
    if (dict.has("transportVelocity")) readTransportVelocity(dict, s);
    return s;
}

SchemeSettings readSphSchemes(const std::filesystem::path& caseDir, const std::vector<Override>& overrides)
{
    return parseSphSchemes(Dictionary::fromFile(caseDir / "system" / "sphSchemes", "system/sphSchemes", overrides));
}

} // namespace marea
