#include "core/Expression.hpp"

#include "core/InputError.hpp"

#include <fmt/format.h>
#include <muParser.h>

#include <cmath>

namespace marea {

struct Expression::Impl {
    mutable mu::Parser parser;
    mutable double x = 0, y = 0, z = 0, t = 0;
    int components = 1;
    std::string text, source;
};

namespace {
std::pair<std::string, std::string> splitSource(const std::string& source)
{
    const auto colon = source.find(": ");
    if (colon == std::string::npos) return {source, ""};
    return {source.substr(0, colon), source.substr(colon + 2)};
}
} // namespace

Expression::Expression(const std::string& text, int components, const std::string& source)
    : impl_(std::make_unique<Impl>())
{
    impl_->components = components;
    impl_->text = text;
    impl_->source = source;
    const auto [file, key] = splitSource(source);
    try {
        impl_->parser.DefineVar("x", &impl_->x);
        impl_->parser.DefineVar("y", &impl_->y);
        impl_->parser.DefineVar("z", &impl_->z);
        impl_->parser.DefineVar("t", &impl_->t);
        impl_->parser.DefineConst("pi", 3.14159265358979323846);
        impl_->parser.SetExpr(text);
        int n = 0;
        impl_->parser.Eval(n);
        if (n != components)
            throw InputError(file, 0, key,
                             fmt::format("the expression '{}' gives {} value{}, expected {}", text, n,
                                         n == 1 ? "" : "s", components),
                             components == 1 ? "write one formula" : "separate the components by commas: 10*x, -10*y");
    } catch (const mu::Parser::exception_type& e) {
        throw InputError(
            file, 0, key,
            fmt::format("cannot read the expression '{}': {} (at character {})", text, e.GetMsg(), e.GetPos() + 1),
            "use x, y, z, t, pi, + - * / ^ and functions such as sin, cos, sqrt, exp");
    }
}

Expression::~Expression() = default;

std::vector<double> Expression::evaluate(double x, double y, double z, double t) const
{
    impl_->x = x;
    impl_->y = y;
    impl_->z = z;
    impl_->t = t;
    int n = 0;
    const double* values = impl_->parser.Eval(n);
    std::vector<double> out(values, values + n);
    for (double v : out) {
        if (!std::isfinite(v)) {
            const auto [file, key] = splitSource(impl_->source);
            throw InputError(file, 0, key,
                             fmt::format("the expression '{}' is not finite at ({}, {}, {})", impl_->text, x, y, z),
                             "check for a division by zero or a root of a negative number");
        }
    }
    return out;
}

} // namespace marea
