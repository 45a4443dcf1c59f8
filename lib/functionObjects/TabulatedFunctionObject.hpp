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
};

template <int Dim>
class TabulatedFunctionObject : public FunctionObject<Dim> {
public:
    void open(const std::filesystem::path& directory) final;
    void execute(const ParticleSet<Dim>& particles, double time, long long step) final;
    void write(const ParticleSet<Dim>& particles, double time) final;
    void finish() final;

    const std::vector<TableColumn>& columns() const { return columns_; }
    double writeInterval() const { return writeInterval_; }

protected:
    // Stops with an InputError on any key that is neither common nor in ownKeys.
    TabulatedFunctionObject(const FunctionObjectSettings& settings, const std::vector<std::string>& ownKeys);

    // A "# key: value" line of the header, so the file says how it was made.
    void describe(const std::string& key, const std::string& value);
    void addColumn(std::string name, std::string unit);

    // One value per column after time, in the order of addColumn; NaN where there is none.
    virtual void sample(const ParticleSet<Dim>& particles, std::vector<double>& values) = 0;

private:
    bool due(double time);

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
