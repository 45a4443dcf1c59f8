#pragma once
// The common shape of marea's function objects: a few numbers per write, one line of a
// .dat table. This base reads the keys every function object has (type, writeInterval),
// keeps the write schedule, and writes the header and the lines; a function object only
// names its settings and columns in its constructor and computes its numbers in sample().
#include "case/ControlDict.hpp"
#include "functionObjects/DatFile.hpp"
#include "functionObjects/FunctionObject.hpp"

#include <string>
#include <vector>

namespace marea {

struct TableColumn {
    std::string name; // one word: the header's last line is split on whitespace
    std::string unit;
    bool exact = false; // written with the digits that read back to the same double, not 10
};

template <int Dim>
class TabulatedFunctionObject : public FunctionObject<Dim> {
public:
    using FunctionObject<Dim>::execute;
    void open(const std::filesystem::path& directory) final;
    void execute(const ParticleSet<Dim>& particles, double time, long long step, const Communicator& processes) final;
    bool dueAt(double time) const final;
    bool needsAllParticles() const final { return combines().empty(); }
    void write(const ParticleSet<Dim>& particles, double time) final;
    void finish() final;

    const std::vector<TableColumn>& columns() const { return columns_; }
    double writeInterval() const { return writeInterval_; }

protected:
    // Stops with an InputError on any key that is neither common nor in ownKeys.
    TabulatedFunctionObject(const FunctionObjectSettings& settings, const std::vector<std::string>& ownKeys);

    // A "# key: value" line of the header, so the file says how it was made.
    void describe(const std::string& key, const std::string& value);
    void addColumn(std::string name, std::string unit, bool exact = false);

    // One value per column after time, in the order of addColumn; NaN where there is none.
    virtual void sample(const ParticleSet<Dim>& particles, std::vector<double>& values) = 0;

    // How each value of sample() combines over processes, for a function object whose sample()
    // reads only the owned particles (particles.fluid(), particles.walls(); a process's ghosts are
    // another's own) and whose values are sums, minima or maxima of them. Empty (the default):
    // sample() needs every particle, and sees them gathered on the master.
    virtual std::vector<Reduction> combines() const { return {}; }
    // The values as written, from the combined ones (e.g. the maximum over no particle, -inf, to NaN).
    virtual void finalise(std::vector<double>& /*values*/) const {}
    // The values of a time as they are about to be written (combined, finalised), for a function
    // object that follows them in time (steadyState) and fills columns from what it has seen.
    virtual void follow(double /*time*/, std::vector<double>& /*values*/) {}
    // After open(directory) has written the header: for a function object that carries on what
    // it followed before a restart (steadyState reads its earlier tables beside directory).
    virtual void opened(const std::filesystem::path& /*directory*/) {}

private:
    // The interval index of time; due when it is past the last one written (or at the first call).
    long long intervalOf(double time) const;
    void writeSample(const ParticleSet<Dim>& particles, double time, const Communicator& processes);

    std::string type_;
    double writeInterval_ = 0.0;
    std::vector<std::pair<std::string, std::string>> settings_;
    std::vector<TableColumn> columns_;
    DatFile file_;
    bool started_ = false;
    long long intervalIndex_ = 0;
    std::vector<double> values_; // kept between calls: no allocation per step
    std::string line_;
};

// Helpers the function objects share for their headers and keys.
template <int Dim>
std::string formatVector(const Vector<Dim>& v);

// The unit of mass, and of what scales with it, per unit depth in 2D (m = rho dx^2).
std::string perDepth(int dim, const std::string& unit);

} // namespace marea
