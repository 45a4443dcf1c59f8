#pragma once
// What the time loop sees of a function object (OpenFOAM's term): something that looks at
// the particles after each step and writes what it finds under postProcessing/.
#include "particles/ParticleSet.hpp"

#include <filesystem>
#include <string>
#include <utility>

namespace marea {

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
    // object's own write control says so.
    virtual void execute(const ParticleSet<Dim>& particles, double time, long long step) = 0;

    // End of the run: flush and close.
    virtual void finish() {}

private:
    std::string name_;
};

} // namespace marea
