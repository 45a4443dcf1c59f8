// system/decomposeParDict: the settings it gives, and the messages of bad input (file, line,
// key, what was expected).
#include "../InputErrorTesting.hpp"
#include "case/DecomposeParDict.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace {

using marea::DecompositionMethod;
using marea::Dictionary;
using marea::errorOf;

marea::DecompositionSettings parse(const std::string& text, int dimension = 2)
{
    return marea::parseDecomposeParDict(Dictionary::fromString(text, "system/decomposeParDict"), dimension);
}

TEST(DecomposeParDict, Rcb)
{
    const auto s = parse("numberOfSubdomains: 3\nmethod: rcb\n");
    EXPECT_EQ(s.subdomains, 3);
    EXPECT_EQ(s.subdomainsLine, 1);
    EXPECT_EQ(s.method, DecompositionMethod::rcb);
    EXPECT_EQ(s.balanceEvery, 0);
}

TEST(DecomposeParDict, SimpleHierarchicalAndBalance)
{
    const auto simple = parse("numberOfSubdomains: 4\nmethod: simple\ncoeffs: { n: (2 2) }\n");
    EXPECT_EQ(simple.method, DecompositionMethod::simple);
    EXPECT_EQ(simple.cuts, (std::vector<int>{2, 2}));
    EXPECT_EQ(simple.order, (std::vector<int>{0, 1}));
    const auto h = parse("numberOfSubdomains: 6\nmethod: hierarchical\ncoeffs: { n: (1 2 3), order: zxy }\n"
                         "balance: { every: 100, threshold: 1.2 }\n",
                         3);
    EXPECT_EQ(h.cuts, (std::vector<int>{1, 2, 3}));
    EXPECT_EQ(h.order, (std::vector<int>{2, 0, 1}));
    EXPECT_EQ(h.balanceEvery, 100);
    EXPECT_DOUBLE_EQ(h.balanceThreshold, 1.2);
}

TEST(DecomposeParDict, BadInputNamesFileLineAndKey)
{
    struct Case {
        std::string text;
        int line;
        std::string key, says;
    };
    for (const Case& c : std::vector<Case>{
             {"method: rcb\n", 1, "numberOfSubdomains", "missing"},
             {"numberOfSubdomains: 0\nmethod: rcb\n", 1, "numberOfSubdomains", "1"},
             {"numberOfSubdomains: 2\nmethod: scotch\n", 2, "method", "rcb"},
             {"numberOfSubdomains: 2\nmethod: simple\n", 1, "coeffs", "needs the cuts"},
             {"numberOfSubdomains: 2\nmethod: simple\ncoeffs: { n: (3 1) }\n", 3, "coeffs.n", "make 3 subdomains"},
             {"numberOfSubdomains: 2\nmethod: simple\ncoeffs: { n: (2) }\n", 3, "coeffs.n", "2 numbers"},
             {"numberOfSubdomains: 2\nmethod: simple\ncoeffs: { n: (1.5 1) }\n", 3, "coeffs.n", "whole numbers"},
             {"numberOfSubdomains: 2\nmethod: hierarchical\ncoeffs: { n: (2 1), order: xx }\n", 3, "coeffs.order",
              "each of the axes xy once"},
             {"numberOfSubdomains: 2\nmethod: rcb\ncoeffs: { n: (2 1) }\n", 3, "coeffs", "takes no coeffs"},
             {"numberOfSubdomains: 2\nmethod: rcb\nbalance: { threshold: 1.1 }\n", 3, "balance.every", "missing"},
             {"numberOfSubdomains: 2\nmethod: rcb\nbalance: { every: 10, threshold: 0.9 }\n", 3, "balance.threshold",
              "out of range"},
             {"numberOfSubdomains: 2\nmethd: rcb\n", 2, "methd", "method"},
         }) {
        const marea::InputError e = errorOf([&] { parse(c.text); });
        EXPECT_EQ(e.file(), "system/decomposeParDict") << c.text;
        EXPECT_EQ(e.line(), c.line) << c.text;
        EXPECT_EQ(e.key(), c.key) << c.text;
        EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << c.text << "\n" << e.what();
    }
}

TEST(DecomposeParDict, MissingFileSaysWhatToWrite)
{
    const marea::InputError e = errorOf([] { marea::readDecomposeParDict("/nonexistent-case", 2); });
    EXPECT_EQ(e.file(), "system/decomposeParDict");
    EXPECT_NE(e.hint().find("numberOfSubdomains: N"), std::string::npos);
}

} // namespace
