#pragma once
// steadyState: ends the run when the fluid's kinetic energy has stopped changing, as
// OpenFOAM's runTimeControl does with its `average` condition. Every sample adds the kinetic
// energy 0.5 sum m |v|^2 of the selected fluid to a WindowChange; once two windows are covered,
// the run stops (writing its last state) at the first sample where the change of the windows'
// means per timeScale, relative to the last one, is under the tolerance. Keys: window (s),
// tolerance, timeScale (s, default the window), region (one fluid region; default all). A
// restarted run carries on the windows from the tables of the runs before it (the kinetic energy
// and the times are written exactly), so it stops where the uninterrupted run does.
#include "functionObjects/FluidSelection.hpp"
#include "functionObjects/TabulatedFunctionObject.hpp"
#include "functionObjects/WindowChange.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace marea {

template <int Dim>
class SteadyState : public TabulatedFunctionObject<Dim> {
public:
    static constexpr const char* typeName = "steadyState";

    SteadyState(const FunctionObjectSettings& settings, const FunctionObjectCase& on);

    std::optional<std::string> stopRequest() const override { return stopRequest_; }

private:
    void sample(const ParticleSet<Dim>& particles, std::vector<double>& values) override;
    std::vector<Reduction> combines() const override;
    void follow(double time, std::vector<double>& values) override;
    void opened(const std::filesystem::path& directory) override;
    // At the first sample (this run's start time): the samples of the earlier runs' tables up to
    // it. Whether one of them was taken at the start time itself: if not, the uninterrupted run
    // took none there, and this run's own sample there stays out of the windows.
    bool restoreEarlierSamples(double startTime);

    FluidSelection selection_;
    double window_, timeScale_, tolerance_;
    WindowChange change_;
    std::optional<std::string> stopRequest_;
    std::filesystem::path directory_; // postProcessing/<name>/<start>/, once opened
    bool first_ = true;
};

} // namespace marea
