#include "functionObjects/Probes.hpp"

#include "sph/KernelRegistry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <variant>

namespace marea {

namespace {

template <int Dim>
std::vector<Vector<Dim>> readPoints(const Dictionary& dict)
{
    const char* example =
        Dim == 2 ? "write them as points: [(0.5 0.1), (1 0.2)]" : "write them as points: [(0.5 0.1 0), (1 0.2 0)]";
    dict.require("points");
    std::vector<std::string> items;
    try {
        items = dict.getStringList("points");
    } catch (const InputError&) {
        dict.fail("points", "expected a list of points", example);
    }
    // YAML splits "[(0.5, 0.1)]" at the comma, and getStringList has already taken the
    // parentheses off a single string "(0.5 0.1) (1 0.2)": joining the items again and
    // reading "( ... )" groups, or else plain numbers in groups of Dim, reads every spelling.
    std::string text;
    for (const auto& item : items) text += item + " ";
    std::vector<std::string> groups;
    if (text.find('(') == std::string::npos) {
        const auto numbers = parseNumberList(text);
        if (!numbers || numbers->size() % Dim != 0)
            dict.fail("points", fmt::format("every point needs {} coordinates", Dim), example);
        for (std::size_t k = 0; k < numbers->size(); k += Dim) {
            std::string group;
            for (int d = 0; d < Dim; ++d) group += fmt::format("{} ", (*numbers)[k + d]);
            groups.push_back(group);
        }
    } else {
        std::size_t at = 0;
        while ((at = text.find_first_not_of(" \t", at)) != std::string::npos) {
            const std::size_t close = text.find(')', at);
            if (text[at] != '(' || close == std::string::npos)
                dict.fail("points", fmt::format("cannot read '{}' as a list of points", text), example);
            groups.push_back(text.substr(at, close - at + 1));
            at = close + 1;
        }
    }
    if (groups.empty()) dict.fail("points", "the list of points is empty", example);
    std::vector<Vector<Dim>> points;
    for (const auto& group : groups) {
        const auto numbers = parseNumberList(group);
        if (!numbers || static_cast<int>(numbers->size()) != Dim)
            dict.fail("points", fmt::format("'{}' is not a point of {} coordinates", group, Dim), example);
        Vector<Dim> x;
        for (int d = 0; d < Dim; ++d) x[d] = (*numbers)[static_cast<std::size_t>(d)];
        if (!x.allFinite()) dict.fail("points", "every coordinate must be a finite number");
        points.push_back(x);
    }
    return points;
}

std::string pointName(const double* x, int dim)
{
    std::string out = "(";
    for (int d = 0; d < dim; ++d) out += fmt::format("{}{:g}", d ? "," : "", x[d]);
    return out + ")";
}

} // namespace

template <int Dim>
Probes<Dim>::Probes(const FunctionObjectSettings& settings, const FunctionObjectCase& on)
    : TabulatedFunctionObject<Dim>(settings, {"points", "fields"}), kernel_(on.kernel)
{
    const Dictionary& dict = settings.dict;
    const std::vector<std::string> kernels = kernelNames();
    if (std::find(kernels.begin(), kernels.end(), kernel_) == kernels.end())
        throw std::invalid_argument(fmt::format("probes: unknown kernel '{}'", kernel_)); // sphSchemes checked it
    points_ = readPoints<Dim>(dict);

    const std::vector<std::string> valid{"p", "U", "rho", "T"};
    dict.require("fields");
    const std::vector<std::string> names = dict.getStringList("fields");
    if (names.empty()) dict.fail("fields", "the list of fields is empty", "for example fields: [p, U]");
    for (const auto& name : names) {
        const auto it = std::find(valid.begin(), valid.end(), name);
        if (it == valid.end())
            dict.fail("fields", fmt::format("'{}' is not a field probes can sample", name),
                      fmt::format("did you mean '{}'? fields: p, U, rho, T", nearestWord(name, valid)));
        const Field field = static_cast<Field>(it - valid.begin());
        if (std::find(fields_.begin(), fields_.end(), field) != fields_.end())
            dict.fail("fields", fmt::format("'{}' is listed twice", name));
        fields_.push_back(field);
        valuesPerPoint_ += field == Field::U ? Dim : 1;
    }

    this->describe("fields", fmt::format("{}", fmt::join(names, " ")));
    this->describe("interpolation", fmt::format("Shepard over fluid within the kernel support, {} kernel", kernel_));
    for (std::size_t k = 0; k < points_.size(); ++k)
        this->describe(fmt::format("point {}", k), formatVector<Dim>(points_[k]));
    const char* axes[] = {"x", "y", "z"};
    for (const auto& x : points_) {
        const std::string at = pointName(x.data(), Dim);
        for (const Field field : fields_) {
            switch (field) {
            case Field::p: this->addColumn("p" + at, "Pa"); break;
            case Field::rho: this->addColumn("rho" + at, "kg/m^3"); break;
            case Field::T: this->addColumn("T" + at, "K"); break;
            case Field::U:
                for (int d = 0; d < Dim; ++d) this->addColumn(fmt::format("U_{}{}", axes[d], at), "m/s");
                break;
            }
        }
    }
}

template <int Dim>
void Probes<Dim>::sample(const ParticleSet<Dim>& particles, std::vector<double>& values)
{
    if (!(particles.h > 0.0)) return;
    std::visit([&](const auto& kernel) { interpolate(kernel, particles, values); },
               makeKernel<Dim>(kernel_, particles.h));
}

template <int Dim>
template <class Kernel>
void Probes<Dim>::interpolate(const Kernel& kernel, const ParticleSet<Dim>& particles, std::vector<double>& values)
{
    const double radius2 = kernel.radius() * kernel.radius();
    const bool hasT = particles.temperature.size() >= particles.fluidCount;
    const std::size_t stride = static_cast<std::size_t>(valuesPerPoint_);

    // values holds the weighted sums until they are normalised at the end.
    std::fill(values.begin(), values.end(), 0.0);
    weight_.assign(points_.size(), 0.0);
    for (std::size_t i = 0; i < particles.fluidCount; ++i) {
        const Vector<Dim>& xi = particles.position[i];
        for (std::size_t k = 0; k < points_.size(); ++k) {
            const double r2 = (points_[k] - xi).squaredNorm();
            if (r2 >= radius2) continue;
            const double w = kernel.value(std::sqrt(r2)) * particles.mass[i] / particles.density[i];
            weight_[k] += w;
            double* out = values.data() + k * stride;
            for (const Field field : fields_) {
                switch (field) {
                case Field::p: *out++ += w * particles.pressure[i]; break;
                case Field::rho: *out++ += w * particles.density[i]; break;
                case Field::T: *out++ += hasT ? w * particles.temperature[i] : 0.0; break;
                case Field::U:
                    for (int d = 0; d < Dim; ++d) *out++ += w * particles.velocity[i][d];
                    break;
                }
            }
        }
    }
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k = 0; k < points_.size(); ++k) {
        double* out = values.data() + k * stride;
        for (const Field field : fields_) {
            const int components = field == Field::U ? Dim : 1;
            const bool known = weight_[k] > 0.0 && (field != Field::T || hasT);
            for (int c = 0; c < components; ++c, ++out) *out = known ? *out / weight_[k] : nan;
        }
    }
}

template class Probes<2>;
template class Probes<3>;

} // namespace marea
