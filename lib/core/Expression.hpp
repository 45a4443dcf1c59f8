#pragma once
// A formula of x, y, z (and t) for initial fields, parsed once with muParser. Several
// comma-separated formulas give the components of a vector: "10*x, -10*y".
#include <memory>
#include <string>
#include <vector>

namespace marea {

class Expression {
public:
    // source names where the text came from ("0/U: internalField") for error messages.
    Expression(const std::string& text, int components, const std::string& source);
    ~Expression();
    Expression(const Expression&) = delete;
    Expression& operator=(const Expression&) = delete;

    // Values at a point; throws InputError when a value is not finite.
    std::vector<double> evaluate(double x, double y, double z, double t = 0.0) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace marea
