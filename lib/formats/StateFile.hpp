#pragma once
// <time>/state.h5: the whole state of a run at one time, in double precision, so that a
// restart from it continues bit for bit as if the run had not stopped. The .vtp files are
// for looking at; this file is for continuing.
//
// Layout (HDF5, all at the root): attributes format = "marea-state-1", dimension, time,
// deltaT, step, h, dx; datasets position, velocity, normal (N x dimension), mass, density,
// pressure, temperature (N; absent when the run has no energy equation),
// transportCorrection (N x dimension, v~ - v; absent without the transport velocity), kind
// (uint8), region (int32), id (int64), regionNames (strings), regionKinds (uint8, one per name),
// regionPlacements (strings, as in particles.h5; absent from older states).
// For an exact restart also: writeIndex (int64, the write schedule's count of run-time
// writes; -1 when not kept), particlesFingerprint (uint64, of the constant/particles.h5 the
// run started from; 0 when unknown), integratorSteps (int64) and, for an integrator that
// keeps the fields one step back (Verlet), previousVelocity, previousDensity and
// previousTemperature (absent for the others).
#include "core/ParticleKind.hpp"

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace marea {

struct StateFileData {
    int dimension = 2;
    double time = 0, deltaT = 0, h = 0, dx = 0;
    std::int64_t step = 0;
    std::int64_t writeIndex = -1;
    std::uint64_t particlesFingerprint = 0;
    std::int64_t integratorSteps = 0;
    std::vector<double> position, velocity, normal;           // N * dimension
    std::vector<double> mass, density, pressure, temperature; // N (temperature may be empty)
    std::vector<double> transportCorrection;                  // N * dimension, or empty
    std::vector<std::uint8_t> kind;
    std::vector<std::int32_t> region;
    std::vector<std::int64_t> id;
    std::vector<std::string> regionNames;
    std::vector<std::uint8_t> regionKinds;
    std::vector<RegionPlacement> regionPlacements;                              // one per region, or empty (unknown)
    std::vector<double> previousVelocity, previousDensity, previousTemperature; // empty, or N*dim, N, N

    std::size_t size() const { return mass.size(); }
};

// What writeStateFile reads: the same fields as views of arrays the caller owns (the
// solver's particle set itself, so that writing a state copies nothing).
struct StateFileView {
    int dimension = 2;
    double time = 0, deltaT = 0, h = 0, dx = 0;
    std::int64_t step = 0;
    std::int64_t writeIndex = -1;
    std::uint64_t particlesFingerprint = 0;
    std::int64_t integratorSteps = 0;
    std::span<const double> position, velocity, normal;
    std::span<const double> mass, density, pressure, temperature;
    std::span<const double> transportCorrection; // N * dimension, or empty
    std::span<const std::uint8_t> kind;
    std::span<const std::int32_t> region;
    std::span<const std::int64_t> id;
    std::span<const std::string> regionNames;
    std::span<const std::uint8_t> regionKinds;
    std::span<const RegionPlacement> regionPlacements;
    std::span<const double> previousVelocity, previousDensity, previousTemperature; // empty, or N*dim, N, N

    std::size_t size() const { return mass.size(); }
};

StateFileView view(const StateFileData& data);

inline constexpr const char* stateFileFormat = "marea-state-1";

// Throws std::invalid_argument when the arrays disagree in size (a bug in the caller) and
// std::runtime_error naming the file when it cannot be written.
void writeStateFile(const std::filesystem::path& file, const StateFileView& data);

inline void writeStateFile(const std::filesystem::path& file, const StateFileData& data)
{
    writeStateFile(file, view(data));
}

// A missing, foreign, corrupt or truncated file, or arrays that disagree in size, are an
// InputError naming the file and the dataset (or attribute) at fault.
StateFileData readStateFile(const std::filesystem::path& file);

} // namespace marea
