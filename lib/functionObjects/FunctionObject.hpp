#pragma once
// What the time loop sees of a function object (OpenFOAM's term): something that looks at
// the particles after each step and writes what it finds under postProcessing/.
//
// With a domain decomposition every process calls execute() at the same times. A function object
// that needsAllParticles() is handed every particle, gathered on the master (the others get an
// empty set); one that does not samples each process's own particles (fluid() and walls(), not the
// ghosts) and combines the results over the processes, so that nothing is gathered for it.
#include "parallel/Communicator.hpp"
#include "particles/ParticleSet.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace marea {

// The velocity the solver's viscous terms see of a wall particle: its own, or the generalised
// wall's mirror of the fluid's around it (sph/walls/GeneralisedWalls.hpp), no-slip or slip.
enum class WallViscousVelocity { own, noSlipMirror, slipMirror };

// What a function object knows of the case besides its own entry: the regions, for a
// `region` key, the kernel of system/sphSchemes, so that what it interpolates is
// interpolated as the solver does, gravity (constant/g), which says where up is and how
// pressure grows with depth, the pressure of the equation of state at rest, so that wall
// pressures are gauge pressures (0 in air) whatever the equation of state, and the laminar
// viscosity with the walls' velocity as the viscous terms see it, for the shear on a wall.
struct FunctionObjectCase {
    std::vector<Region> regions;
    std::string kernel = "cubicSpline";
    std::vector<double> gravity; // m/s^2, one component per dimension; empty: no gravity
    double restPressure = 0.0;   // Pa: p(rho0), 0 for Tait without a background pressure
    double rho0 = 1000.0;        // kg/m^3, constant/physicalProperties
    double nu = 0.0;             // m^2/s, constant/physicalProperties; 0: no laminar shear
    WallViscousVelocity wallVelocity = WallViscousVelocity::own;

    template <int Dim>
    Vector<Dim> gravityVector() const
    {
        return vectorOf<Dim>(gravity);
    }
};

template <int Dim>
class FunctionObject {
public:
    explicit FunctionObject(std::string name) : name_(std::move(name)) {}
    virtual ~FunctionObject() = default;
    FunctionObject(const FunctionObject&) = delete;
    FunctionObject& operator=(const FunctionObject&) = delete;

    // The entry name under functions: in system/controlDict.
    const std::string& name() const { return name_; }

    // Construction only validates; the output is created here, once every entry of the
    // controlDict passed validation, so that a case with one bad entry writes nothing.
    // directory is postProcessing/<name>/<startTimeName>/ of the case.
    virtual void open(const std::filesystem::path& directory) = 0;

    // Called once at the start time and after every time step; writes when the function
    // object's own write control says so. processes: those the particles are spread over.
    virtual void execute(const ParticleSet<Dim>& particles, double time, long long step,
                         const Communicator& processes) = 0;
    void execute(const ParticleSet<Dim>& particles, double time, long long step)
    {
        execute(particles, time, step, Communicator::single());
    }

    // Would execute() at this time write? Changes nothing: the caller gathers the particles
    // only when a function object that needs them all is due.
    virtual bool dueAt(double time) const = 0;
    virtual bool needsAllParticles() const = 0;

    // Writes at this time whatever the write control says: postProcess, on the written times
    // (one process).
    virtual void write(const ParticleSet<Dim>& particles, double time) = 0;

    // Why the run should end now, after this time's execute() (steadyState): the time loop then
    // stops and writes its last state. Alike on every process, from values combined over them.
    virtual std::optional<std::string> stopRequest() const { return std::nullopt; }

    // End of the run: flush and close.
    virtual void finish() {}

private:
    std::string name_;
};

} // namespace marea
