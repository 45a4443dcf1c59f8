#include "functionObjects/TabulatedFunctionObject.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace marea {

template <int Dim>
TabulatedFunctionObject<Dim>::TabulatedFunctionObject(const FunctionObjectSettings& settings,
                                                      const std::vector<std::string>& ownKeys)
    : FunctionObject<Dim>(settings.name), type_(settings.type)
{
    std::vector<std::string> keys{"type", "writeInterval"};
    keys.insert(keys.end(), ownKeys.begin(), ownKeys.end());
    settings.dict.allowOnly(keys);
    writeInterval_ = settings.dict.getNumber("writeInterval", 0.0, Range::nonNegative());
    describe("writeInterval",
             writeInterval_ > 0.0 ? fmt::format("{:g} s", writeInterval_) : std::string("0 (every time step)"));
}

template <int Dim>
void TabulatedFunctionObject<Dim>::describe(const std::string& key, const std::string& value)
{
    settings_.emplace_back(key, value);
}

template <int Dim>
void TabulatedFunctionObject<Dim>::addColumn(std::string name, std::string unit, bool exact)
{
    columns_.push_back({std::move(name), std::move(unit), exact});
}

template <int Dim>
void TabulatedFunctionObject<Dim>::open(const std::filesystem::path& directory)
{
    file_ = DatFile(directory / (this->name() + ".dat"));
    file_.writeLine(fmt::format("# Function object: {}", this->name()));
    file_.writeLine(fmt::format("# Type: {}", type_));
    for (const auto& [key, value] : settings_) file_.writeLine(fmt::format("# {}: {}", key, value));
    file_.writeLine("# Column 1: time [s]");
    for (std::size_t c = 0; c < columns_.size(); ++c)
        file_.writeLine(fmt::format("# Column {}: {} [{}]", c + 2, columns_[c].name, columns_[c].unit));
    std::string names = "# time";
    for (const auto& column : columns_) names += "\t" + column.name;
    file_.writeLine(names);
    values_.assign(columns_.size(), std::nan(""));
    opened(directory);
}

template <int Dim>
long long TabulatedFunctionObject<Dim>::intervalOf(double time) const
{
    // Writes land on multiples of writeInterval, as OpenFOAM's runTime control does, so a
    // restarted run continues the same sequence of times.
    const double tolerance = 1e-9 * writeInterval_;
    return writeInterval_ > 0.0 ? static_cast<long long>(std::floor((time + tolerance) / writeInterval_)) : 0;
}

template <int Dim>
bool TabulatedFunctionObject<Dim>::dueAt(double time) const
{
    return !started_ || writeInterval_ <= 0.0 || intervalOf(time) > intervalIndex_;
}

template <int Dim>
void TabulatedFunctionObject<Dim>::execute(const ParticleSet<Dim>& particles, double time, long long /*step*/,
                                           const Communicator& processes)
{
    // Every process keeps the schedule, so that all of them sample (and combine) at the same times.
    if (!dueAt(time)) return;
    started_ = true;
    intervalIndex_ = intervalOf(time);
    writeSample(particles, time, processes);
}

template <int Dim>
void TabulatedFunctionObject<Dim>::write(const ParticleSet<Dim>& particles, double time)
{
    writeSample(particles, time, Communicator::single());
}

template <int Dim>
void TabulatedFunctionObject<Dim>::writeSample(const ParticleSet<Dim>& particles, double time,
                                               const Communicator& processes)
{
    const std::vector<Reduction> how = combines();
    if (how.empty() && !processes.isMaster()) return; // the master alone holds the particles
    values_.assign(columns_.size(), std::nan(""));
    sample(particles, values_);
    if (!how.empty()) {
        for (const Reduction op : {Reduction::sum, Reduction::min, Reduction::max}) {
            std::vector<double> part;
            for (std::size_t c = 0; c < how.size(); ++c)
                if (how[c] == op) part.push_back(values_[c]);
            processes.allReduce(part, op);
            std::size_t k = 0;
            for (std::size_t c = 0; c < how.size(); ++c)
                if (how[c] == op) values_[c] = part[k++];
        }
        finalise(values_);
    }
    follow(time, values_);
    if (!file_.isOpen()) return;
    line_.clear();
    auto out = std::back_inserter(line_);
    // With an exact column the time is exact too: what reads the rows back meets the same times.
    const bool exact = std::any_of(columns_.begin(), columns_.end(), [](const TableColumn& c) { return c.exact; });
    if (exact)
        fmt::format_to(out, "{}", time);
    else
        fmt::format_to(out, "{:.10g}", time);
    for (std::size_t c = 0; c < values_.size(); ++c) {
        if (columns_[c].exact)
            fmt::format_to(out, "\t{}", values_[c]);
        else
            fmt::format_to(out, "\t{:.10g}", values_[c]);
    }
    file_.writeLine(line_);
}

template <int Dim>
void TabulatedFunctionObject<Dim>::finish()
{
    file_.close();
}

template <int Dim>
std::string formatVector(const Vector<Dim>& v)
{
    std::string out = "(";
    for (int d = 0; d < Dim; ++d) out += fmt::format("{}{:g}", d ? " " : "", v[d]);
    return out + ")";
}

std::string perDepth(int dim, const std::string& unit)
{
    return dim == 2 ? unit + "/m" : unit;
}

template class TabulatedFunctionObject<2>;
template class TabulatedFunctionObject<3>;
template std::string formatVector<2>(const Vector<2>&);
template std::string formatVector<3>(const Vector<3>&);

} // namespace marea
