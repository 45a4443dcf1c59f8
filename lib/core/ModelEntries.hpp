#pragma once
// The entries of one model's sub-dictionary (sphSchemes' `viscosity: { type: artificial, alpha: 0.1 }`),
// as a model reads them. lib/case implements it on the YAML dictionary; the models of lib/sph read
// through it and so stay free of YAML. Every failure names the file, line and key.
#include <limits>
#include <string>
#include <vector>

namespace marea {

class ModelEntries {
public:
    static constexpr double infinity = std::numeric_limits<double>::infinity();

    virtual ~ModelEntries() = default;

    virtual bool has(const std::string& key) const = 0;
    // A number in [min, max]; fallback when the key is absent.
    virtual double number(const std::string& key, double fallback, double min = -infinity,
                          double max = infinity) const = 0;
    // A number that must be given, in [min, max].
    virtual double requiredNumber(const std::string& key, double min = -infinity, double max = infinity) const = 0;
    virtual int integer(const std::string& key, int fallback, int min, int max) const = 0;
    // One of choices; fallback when absent.
    virtual std::string choice(const std::string& key, const std::vector<std::string>& choices,
                               const std::string& fallback) const = 0;
    // Stops with an error at key (or at the dictionary when key is empty).
    [[noreturn]] virtual void fail(const std::string& key, const std::string& problem,
                                   const std::string& hint) const = 0;
};

} // namespace marea
