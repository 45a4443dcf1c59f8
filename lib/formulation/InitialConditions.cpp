#include "formulation/InitialConditions.hpp"

#include "core/Expression.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <memory>

namespace marea {

namespace {

std::string regionList(const std::vector<Region>& regions)
{
    std::string out;
    for (const auto& r : regions) out += (out.empty() ? "" : ", ") + r.name;
    return out;
}

// The value source of every particle: the region's own entry, else internalField for fluid.
template <int Dim>
std::vector<const FieldValue*> valuePerParticle(const ParticleSet<Dim>& p, const FieldSpec& spec)
{
    std::vector<const FieldValue*> perRegion(p.regions.size(), nullptr);
    for (const auto& [name, value] : spec.regions) {
        const auto it =
            std::find_if(p.regions.begin(), p.regions.end(), [&](const Region& r) { return r.name == name; });
        if (it == p.regions.end())
            throw InputError(spec.file, spec.regionLines.at(name), "regions." + name,
                             "no region of this name in constant/particles.h5",
                             "the regions are: " + regionList(p.regions));
        perRegion[static_cast<std::size_t>(it - p.regions.begin())] = &value;
    }
    std::vector<const FieldValue*> out(p.size(), nullptr);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const FieldValue* v = perRegion[static_cast<std::size_t>(p.region[i])];
        if (!v && p.isFluid(i) && spec.internalField) v = &*spec.internalField;
        out[i] = v;
    }
    return out;
}

template <int Dim>
std::vector<double> valueAt(const FieldValue& v, const Vector<Dim>& x, int components,
                            std::map<const FieldValue*, std::unique_ptr<Expression>>& parsed)
{
    if (v.kind == FieldValue::Kind::uniform) return v.numbers;
    auto& e = parsed[&v];
    if (!e) e = std::make_unique<Expression>(v.expression, components, v.source);
    return e->evaluate(x[0], x[1], Dim == 3 ? x[2] : 0.0);
}

// p = rho0 |g| (top - height): the top is the highest particle of the region plus dx/2.
template <int Dim>
std::vector<double> hydrostaticPressure(const ParticleSet<Dim>& p, const Vector<Dim>& gravity, double rho0,
                                        const std::string& source)
{
    const double g = gravity.norm();
    if (g == 0.0) {
        const auto colon = source.find(": ");
        throw InputError(source.substr(0, colon), 0, source.substr(colon + 2),
                         "a hydrostatic start needs gravity, and constant/g is zero or missing",
                         "set value: (0 -9.81) in constant/g, or give p as 'uniform 0'");
    }
    const Vector<Dim> up = -gravity / g;
    std::vector<double> top(p.regions.size(), -1e300);
    for (std::size_t i = 0; i < p.fluidCount; ++i) {
        double& t = top[static_cast<std::size_t>(p.region[i])];
        t = std::max(t, p.position[i].dot(up) + 0.5 * p.dx);
    }
    std::vector<double> out(p.size(), 0.0);
    for (std::size_t i = 0; i < p.fluidCount; ++i)
        out[i] = rho0 * g * (top[static_cast<std::size_t>(p.region[i])] - p.position[i].dot(up));
    return out;
}

} // namespace

template <int Dim>
void applyInitialFields(ParticleSet<Dim>& p, const InitialFieldSet& fields, const AnyEquationOfState& eos,
                        const Vector<Dim>& gravity)
{
    std::map<const FieldValue*, std::unique_ptr<Expression>> parsed;
    const double rho0 = std::visit([](const auto& e) { return e.rho0; }, eos);

    p.velocity.assign(p.size(), Vector<Dim>::Zero());
    if (fields.U) {
        const auto sources = valuePerParticle(p, *fields.U);
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (!sources[i]) continue;
            const auto u = valueAt<Dim>(*sources[i], p.position[i], Dim, parsed);
            for (int d = 0; d < Dim; ++d) p.velocity[i][d] = u[static_cast<std::size_t>(d)];
        }
    }

    std::vector<double> gauge(p.size(), 0.0);
    if (fields.p) {
        const auto sources = valuePerParticle(p, *fields.p);
        std::vector<double> hydrostatic;
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (!sources[i]) continue;
            if (sources[i]->kind == FieldValue::Kind::hydrostatic) {
                if (!p.isFluid(i)) continue; // walls take theirs from the fluid next to them
                if (hydrostatic.empty()) hydrostatic = hydrostaticPressure(p, gravity, rho0, sources[i]->source);
                gauge[i] = hydrostatic[i];
            } else {
                gauge[i] = valueAt<Dim>(*sources[i], p.position[i], 1, parsed)[0];
            }
        }
    }
    p.density.resize(p.size());
    p.pressure.resize(p.size());
    std::visit(
        [&](const auto& e) {
            for (std::size_t i = 0; i < p.size(); ++i) {
                p.density[i] = e.gaugeToDensity(gauge[i]);
                p.pressure[i] = e.pressure(p.density[i]);
            }
        },
        eos);

    p.temperature.clear();
    if (fields.T) {
        p.temperature.assign(p.size(), 0.0);
        const auto sources = valuePerParticle(p, *fields.T);
        for (std::size_t i = 0; i < p.size(); ++i) {
            const FieldValue* v = sources[i];
            // An adiabatic wall carries the fluid's start value only for the look of the output.
            if (v && v->kind == FieldValue::Kind::adiabatic)
                v = fields.T->internalField ? &*fields.T->internalField : nullptr;
            if (v) p.temperature[i] = valueAt<Dim>(*v, p.position[i], 1, parsed)[0];
        }
    }
}

template void applyInitialFields<2>(ParticleSet<2>&, const InitialFieldSet&, const AnyEquationOfState&,
                                    const Vector<2>&);
template void applyInitialFields<3>(ParticleSet<3>&, const InitialFieldSet&, const AnyEquationOfState&,
                                    const Vector<3>&);

} // namespace marea
