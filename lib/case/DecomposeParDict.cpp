#include "case/DecomposeParDict.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace marea {

namespace {

std::string axesOf(int dimension)
{
    return dimension == 2 ? "xy" : "xyz";
}

std::string cutsExample(int dimension, int subdomains)
{
    return dimension == 2 ? fmt::format("({} 1)", subdomains) : fmt::format("({} 1 1)", subdomains);
}

std::vector<int> readCuts(const Dictionary& coeffs, int dimension, int subdomains)
{
    const std::vector<double> n = coeffs.getNumbers("n");
    const std::string example = cutsExample(dimension, subdomains);
    if (static_cast<int>(n.size()) != dimension)
        coeffs.fail("n", fmt::format("expected {} numbers of subdomains, one per axis, got {}", dimension, n.size()),
                    "write it as " + example);
    std::vector<int> cuts;
    long long product = 1;
    for (const double v : n) {
        if (!(v >= 1.0) || v != std::floor(v) || v > 1e6)
            coeffs.fail("n", fmt::format("expected whole numbers >= 1, got {}", v), "write it as " + example);
        cuts.push_back(static_cast<int>(v));
        product *= cuts.back();
    }
    if (product != subdomains)
        coeffs.fail("n", fmt::format("the cuts make {} subdomains, but numberOfSubdomains is {}", product, subdomains),
                    "make the product of n equal numberOfSubdomains, e.g. " + example);
    return cuts;
}

std::vector<int> readOrder(const Dictionary& coeffs, int dimension)
{
    const std::string axes = axesOf(dimension);
    const std::string text = coeffs.getString("order", axes);
    std::vector<int> order;
    for (const char c : text) {
        const auto at = axes.find(c);
        if (at == std::string::npos || std::find(order.begin(), order.end(), static_cast<int>(at)) != order.end())
            coeffs.fail(
                "order", fmt::format("expected each of the axes {} once, got '{}'", axes, text),
                fmt::format("write it as {} (cut along x first) or, e.g., {}", axes, dimension == 2 ? "yx" : "zxy"));
        order.push_back(static_cast<int>(at));
    }
    if (static_cast<int>(order.size()) != dimension)
        coeffs.fail("order", fmt::format("expected each of the axes {} once, got '{}'", axes, text),
                    "write it as " + axes);
    return order;
}

} // namespace

DecompositionSettings parseDecomposeParDict(const Dictionary& dict, int dimension)
{
    dict.allowOnly({"numberOfSubdomains", "method", "coeffs", "balance"});
    DecompositionSettings s;
    s.subdomains = dict.getInteger("numberOfSubdomains", Range::between(1, 1e6));
    s.subdomainsLine = dict.lineOf("numberOfSubdomains");
    const std::string method = dict.getChoice("method", {"rcb", "simple", "hierarchical"});
    s.method = method == "rcb"      ? DecompositionMethod::rcb
               : method == "simple" ? DecompositionMethod::simple
                                    : DecompositionMethod::hierarchical;
    for (int d = 0; d < dimension; ++d) s.order.push_back(d);
    if (s.method == DecompositionMethod::rcb) {
        if (dict.has("coeffs"))
            dict.fail("coeffs", "method rcb takes no coeffs: it cuts where the particles balance",
                      "remove 'coeffs', or choose 'method: simple' or 'method: hierarchical' to give the cuts");
    } else {
        if (!dict.has("coeffs"))
            dict.fail("coeffs", fmt::format("method {} needs the cuts per axis", method),
                      fmt::format("add 'coeffs: {{ n: {} }}'", cutsExample(dimension, s.subdomains)));
        const Dictionary coeffs = dict.subDict("coeffs");
        coeffs.allowOnly(s.method == DecompositionMethod::simple ? std::vector<std::string>{"n"}
                                                                 : std::vector<std::string>{"n", "order"});
        s.cuts = readCuts(coeffs, dimension, s.subdomains);
        if (s.method == DecompositionMethod::hierarchical) s.order = readOrder(coeffs, dimension);
    }
    if (dict.has("balance")) {
        const Dictionary balance = dict.subDict("balance");
        balance.allowOnly({"every", "threshold"});
        s.balanceEvery = balance.getInteger("every", Range::between(1, 1e9));
        s.balanceThreshold = balance.getNumber("threshold", 1.1, Range::between(1.0, 1e3));
    }
    return s;
}

DecompositionSettings readDecomposeParDict(const std::filesystem::path& caseDir, int dimension,
                                           const std::vector<Override>& overrides)
{
    const std::filesystem::path path = caseDir / "system" / "decomposeParDict";
    if (!std::filesystem::exists(path))
        throw InputError(decomposeParDictName, 0, "", "is missing: a parallel run needs it",
                         "write system/decomposeParDict with 'numberOfSubdomains: N' (the processes of mpirun -np N) "
                         "and 'method: rcb'; docs/parallel.md explains the keys");
    return parseDecomposeParDict(Dictionary::fromFile(path, decomposeParDictName, overrides), dimension);
}

} // namespace marea
