#include "formats/StateFile.hpp"

#include "core/InputError.hpp"
#include "formats/Hdf5.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace marea {

namespace {

const char* corruptHint = "the file is damaged or incomplete (copied in part, or written by another program); "
                          "restart from an earlier time directory or from the start";

void checkSizes(const StateFileView& d)
{
    if (d.dimension < 2 || d.dimension > 3) {
        throw std::invalid_argument("writeStateFile: dimension must be 2 or 3");
    }
    const std::size_t n = d.size();
    const std::size_t nd = n * static_cast<std::size_t>(d.dimension);
    auto check = [](const char* name, std::size_t actual, std::size_t expected) {
        if (actual != expected) {
            throw std::invalid_argument("writeStateFile: " + std::string(name) + " holds " + std::to_string(actual) +
                                        " values, expected " + std::to_string(expected));
        }
    };
    check("position", d.position.size(), nd);
    check("velocity", d.velocity.size(), nd);
    check("normal", d.normal.size(), nd);
    check("density", d.density.size(), n);
    check("pressure", d.pressure.size(), n);
    if (!d.temperature.empty()) check("temperature", d.temperature.size(), n);
    if (!d.transportCorrection.empty()) check("transportCorrection", d.transportCorrection.size(), nd);
    check("kind", d.kind.size(), n);
    check("region", d.region.size(), n);
    check("id", d.id.size(), n);
    check("regionKinds", d.regionKinds.size(), d.regionNames.size());
    if (!d.regionPlacements.empty()) check("regionPlacements", d.regionPlacements.size(), d.regionNames.size());
    if (!d.previousVelocity.empty() || !d.previousDensity.empty()) {
        check("previousVelocity", d.previousVelocity.size(), nd);
        check("previousDensity", d.previousDensity.size(), n);
    }
    if (!d.previousTemperature.empty()) check("previousTemperature", d.previousTemperature.size(), n);
}

} // namespace

StateFileView view(const StateFileData& d)
{
    StateFileView v;
    v.dimension = d.dimension;
    v.time = d.time;
    v.deltaT = d.deltaT;
    v.h = d.h;
    v.dx = d.dx;
    v.step = d.step;
    v.writeIndex = d.writeIndex;
    v.particlesFingerprint = d.particlesFingerprint;
    v.integratorSteps = d.integratorSteps;
    v.position = d.position;
    v.velocity = d.velocity;
    v.normal = d.normal;
    v.mass = d.mass;
    v.density = d.density;
    v.pressure = d.pressure;
    v.temperature = d.temperature;
    v.transportCorrection = d.transportCorrection;
    v.kind = d.kind;
    v.region = d.region;
    v.id = d.id;
    v.regionNames = d.regionNames;
    v.regionKinds = d.regionKinds;
    v.regionPlacements = d.regionPlacements;
    v.previousVelocity = d.previousVelocity;
    v.previousDensity = d.previousDensity;
    v.previousTemperature = d.previousTemperature;
    return v;
}

void writeStateFile(const std::filesystem::path& file, const StateFileView& d)
{
    checkSizes(d);
    const hdf5::Silence silence;
    const auto dim = static_cast<std::size_t>(d.dimension);
    hdf5::Writer out(file, file.string());
    out.attribute("format", std::string(stateFileFormat));
    out.attribute("dimension", std::int32_t{d.dimension});
    out.attribute("time", d.time);
    out.attribute("deltaT", d.deltaT);
    out.attribute("step", d.step);
    out.attribute("h", d.h);
    out.attribute("dx", d.dx);
    out.attribute("writeIndex", d.writeIndex);
    out.attribute("particlesFingerprint", d.particlesFingerprint);
    out.attribute("integratorSteps", d.integratorSteps);

    out.dataset("position", d.position, dim);
    out.dataset("velocity", d.velocity, dim);
    out.dataset("normal", d.normal, dim);
    out.dataset("mass", d.mass);
    out.dataset("density", d.density);
    out.dataset("pressure", d.pressure);
    if (!d.temperature.empty()) out.dataset("temperature", d.temperature);
    if (!d.transportCorrection.empty()) out.dataset("transportCorrection", d.transportCorrection, dim);
    out.dataset("kind", d.kind);
    out.dataset("region", d.region);
    out.dataset("id", d.id);
    out.strings("regionNames", d.regionNames);
    out.dataset("regionKinds", d.regionKinds);
    if (!d.regionPlacements.empty()) {
        std::vector<std::string> placements;
        for (const RegionPlacement p : d.regionPlacements) placements.emplace_back(placementName(p));
        out.strings("regionPlacements", placements);
    }
    if (!d.previousVelocity.empty()) {
        out.dataset("previousVelocity", d.previousVelocity, dim);
        out.dataset("previousDensity", d.previousDensity);
    }
    if (!d.previousTemperature.empty()) out.dataset("previousTemperature", d.previousTemperature);
    out.close();
}

StateFileData readStateFile(const std::filesystem::path& file)
{
    const hdf5::Silence silence;
    const hdf5::Reader in(file, file.string(), "the state file does not exist",
                          "a restart reads <time>/state.h5 as wcsph writes it; restart from a time directory that "
                          "has one",
                          corruptHint);
    const std::string format = in.stringAttribute("format");
    if (format != stateFileFormat)
        in.fail("format", "is '" + format + "', this version reads '" + stateFileFormat + "'");
    StateFileData d;
    d.dimension = in.dimension();
    d.time = in.attribute<double>("time");
    d.deltaT = in.attribute<double>("deltaT");
    d.step = in.attribute<std::int64_t>("step");
    d.h = in.attribute<double>("h");
    d.dx = in.attribute<double>("dx");
    // Absent from states written before exact restarts: those resume as they always did.
    if (in.hasAttribute("writeIndex")) d.writeIndex = in.attribute<std::int64_t>("writeIndex");
    if (in.hasAttribute("particlesFingerprint"))
        d.particlesFingerprint = in.attribute<std::uint64_t>("particlesFingerprint");
    if (in.hasAttribute("integratorSteps")) d.integratorSteps = in.attribute<std::int64_t>("integratorSteps");

    const auto dim = static_cast<std::size_t>(d.dimension);
    std::size_t n = 0;
    d.mass = in.anyDataset<double>("mass", 0, n);
    d.position = in.dataset<double>("position", dim, n);
    d.velocity = in.dataset<double>("velocity", dim, n);
    d.normal = in.dataset<double>("normal", dim, n);
    d.density = in.dataset<double>("density", 0, n);
    d.pressure = in.dataset<double>("pressure", 0, n);
    if (in.hasDataset("temperature")) d.temperature = in.dataset<double>("temperature", 0, n);
    if (in.hasDataset("transportCorrection")) d.transportCorrection = in.dataset<double>("transportCorrection", dim, n);
    d.kind = in.dataset<std::uint8_t>("kind", 0, n);
    d.region = in.dataset<std::int32_t>("region", 0, n);
    d.id = in.dataset<std::int64_t>("id", 0, n);
    d.regionNames = in.strings("regionNames");
    d.regionKinds = in.dataset<std::uint8_t>("regionKinds", 0, d.regionNames.size());
    if (in.hasDataset("regionPlacements")) {
        const std::vector<std::string> placements = in.strings("regionPlacements");
        if (placements.size() != d.regionNames.size())
            in.fail("regionPlacements", "has " + std::to_string(placements.size()) + " entries for " +
                                            std::to_string(d.regionNames.size()) + " regions");
        for (const auto& name : placements) d.regionPlacements.push_back(placementFromName(name));
    }
    if (in.hasDataset("previousVelocity")) {
        d.previousVelocity = in.dataset<double>("previousVelocity", dim, n);
        d.previousDensity = in.dataset<double>("previousDensity", 0, n);
    }
    if (in.hasDataset("previousTemperature")) d.previousTemperature = in.dataset<double>("previousTemperature", 0, n);

    const auto regionCount = static_cast<std::int32_t>(d.regionNames.size());
    const auto bad = std::find_if(d.region.begin(), d.region.end(),
                                  [regionCount](std::int32_t r) { return r < 0 || r >= regionCount; });
    if (bad != d.region.end())
        in.fail("region", "particle " + std::to_string(bad - d.region.begin()) + " is in region " +
                              std::to_string(*bad) + ", the file names " + std::to_string(regionCount) + " regions");
    return d;
}

} // namespace marea
