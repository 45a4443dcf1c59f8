#include "functionObjects/SteadyState.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace marea {

template <int Dim>
SteadyState<Dim>::SteadyState(const FunctionObjectSettings& settings, const FunctionObjectCase& on)
    : TabulatedFunctionObject<Dim>(settings, {"region", "window", "timeScale", "tolerance"}),
      selection_(settings.dict, on.regions), window_(settings.dict.getNumber("window", Range::positive())),
      timeScale_(settings.dict.getNumber("timeScale", window_, Range::positive())),
      tolerance_(settings.dict.getNumber("tolerance", Range::positive())), change_(window_, timeScale_)
{
    if (this->writeInterval() > 0.25 * window_)
        settings.dict.fail("writeInterval",
                           fmt::format("a sample every {:g} s gives fewer than 4 per window of {:g} s, too few "
                                       "for its mean",
                                       this->writeInterval(), window_),
                           "give a writeInterval of at most a quarter of the window, or 0 for every time step");
    this->describe("region", selection_.describe());
    this->describe("window", fmt::format("{:g} s", window_));
    this->describe("timeScale", fmt::format("{:g} s", timeScale_));
    this->describe("tolerance", fmt::format("{:g}", tolerance_));
    this->addColumn("kineticEnergy", perDepth(Dim, "J"), true); // exact: a restart reads it back
    this->addColumn("windowMean", perDepth(Dim, "J"));
    this->addColumn("relativeChange", "-");
}

template <int Dim>
void SteadyState<Dim>::sample(const ParticleSet<Dim>& particles, std::vector<double>& values)
{
    double kinetic = 0.0;
    for (std::size_t i = particles.fluid().begin; i < particles.fluid().end; ++i)
        if (selection_.contains(particles, i)) kinetic += 0.5 * particles.mass[i] * particles.velocity[i].squaredNorm();
    values = {kinetic, 0.0, 0.0}; // the last two follow() the combined energy
}

template <int Dim>
std::vector<Reduction> SteadyState<Dim>::combines() const
{
    using enum Reduction;
    return {sum, sum, sum};
}

template <int Dim>
void SteadyState<Dim>::opened(const std::filesystem::path& directory)
{
    directory_ = directory;
}

namespace {

// The (time, first column) rows of a table of a function object, in its order.
std::vector<std::pair<double, double>> tableRows(const std::filesystem::path& file)
{
    std::vector<std::pair<double, double>> rows;
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream words(line);
        double time = 0.0, value = 0.0;
        if (words >> time >> value) rows.emplace_back(time, value);
    }
    return rows;
}

} // namespace

template <int Dim>
bool SteadyState<Dim>::restoreEarlierSamples(double startTime)
{
    if (directory_.empty()) return true;
    const std::filesystem::path all = directory_.parent_path();
    // The earlier runs' tables, in the order of their first time (their start).
    std::vector<std::vector<std::pair<double, double>>> tables;
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(all, error)) {
        if (!entry.is_directory() || entry.path().filename() == directory_.filename()) continue;
        auto rows = tableRows(entry.path() / (this->name() + ".dat"));
        if (!rows.empty() && rows.front().first < startTime) tables.push_back(std::move(rows));
    }
    std::sort(tables.begin(), tables.end(),
              [](const auto& a, const auto& b) { return a.front().first < b.front().first; });
    // A later run's rows replace an earlier one's from its start on (it restarted from there).
    std::map<double, double> samples;
    for (const auto& rows : tables) {
        samples.erase(samples.lower_bound(rows.front().first), samples.end());
        for (const auto& [time, value] : rows)
            if (time <= startTime) samples[time] = value;
    }
    for (const auto& [time, value] : samples) change_.add(time, value);
    return samples.empty() || samples.count(startTime) > 0;
}

template <int Dim>
void SteadyState<Dim>::follow(double time, std::vector<double>& values)
{
    constexpr double none = std::numeric_limits<double>::quiet_NaN();
    const bool takeThis = !first_ || restoreEarlierSamples(time);
    first_ = false;
    if (takeThis)
        change_.add(time, values[0]);
    else
        values[0] = none; // not a sample of the uninterrupted run: a later restart leaves it out too
    const std::optional<double> mean = change_.lastMean();
    const std::optional<double> change = change_.relativeChange();
    values[1] = mean.value_or(none);
    values[2] = change.value_or(none);
    if (change && !stopRequest_ && std::abs(*change) < tolerance_)
        stopRequest_ = fmt::format("steadyState '{}': the kinetic energy's mean changed by {:.3g} of itself per "
                                   "{:g} s between the last two windows of {:g} s (tolerance {:g})",
                                   this->name(), *change, timeScale_, window_, tolerance_);
}

template class SteadyState<2>;
template class SteadyState<3>;

} // namespace marea
