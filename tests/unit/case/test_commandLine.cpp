// Command-line errors in marea's words: the option, what it takes, and -help.
#include "case/CommandLine.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace marea;

namespace {

struct Parsed {
    std::optional<std::string> error;
    int threads = 0;
    bool latestTime = false;
    std::string caseDir;
};

Parsed parse(std::vector<std::string> args)
{
    Parsed out;
    CLI::App app{"test"};
    app.add_option("--case", out.caseDir, "case directory");
    app.add_option("--threads", out.threads, "OpenMP threads")->check(wholeNumberAtLeast(1));
    app.add_flag("--latestTime", out.latestTime, "only the newest time");
    args.insert(args.begin(), "/usr/bin/wcsph");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    out.error = commandLineError(app, static_cast<int>(argv.size()), argv.data());
    return out;
}

bool mentions(const std::optional<std::string>& text, const std::string& word)
{
    return text && text->find(word) != std::string::npos;
}

} // namespace

TEST(CommandLine, OpenFoamStyleOptionsParse)
{
    const auto p = parse({"-case", "damBreak", "-threads", "4", "-latestTime"});
    EXPECT_FALSE(p.error) << *p.error;
    EXPECT_EQ(p.caseDir, "damBreak");
    EXPECT_EQ(p.threads, 4);
}

TEST(CommandLine, UnknownOptionSuggestsTheNearest)
{
    const auto p = parse({"-thread", "1"});
    EXPECT_TRUE(mentions(p.error, "wcsph: unknown option '-thread'")) << p.error.value_or("no error");
    EXPECT_TRUE(mentions(p.error, "did you mean '-threads'")) << *p.error;
    EXPECT_TRUE(mentions(p.error, "wcsph -help")) << *p.error;
}

TEST(CommandLine, OutOfRangeNamesTheOptionAndTheRange)
{
    const auto p = parse({"-threads", "0"});
    EXPECT_TRUE(mentions(p.error, "option -threads: expected a whole number >= 1, got '0'"))
        << p.error.value_or("no error");
    EXPECT_FALSE(mentions(p.error, "1.8e308")) << *p.error;
    EXPECT_TRUE(mentions(p.error, "OpenMP threads")) << *p.error;
    EXPECT_TRUE(mentions(parse({"-threads", "two"}).error, "got 'two'"));
}

TEST(CommandLine, MissingValueNamesTheOption)
{
    const auto p = parse({"-case"});
    EXPECT_TRUE(mentions(p.error, "option -case")) << p.error.value_or("no error");
    EXPECT_FALSE(mentions(p.error, "--case")) << *p.error;
}

TEST(CommandLine, NegativeNumbersAreValuesNotOptions)
{
    EXPECT_TRUE(mentions(parse({"-threads", "-2"}).error, "expected a whole number >= 1, got '-2'"));
}

TEST(CommandLine, UnexpectedArgumentIsNamed)
{
    const auto p = parse({"-case", "a", "b"});
    EXPECT_TRUE(mentions(p.error, "wcsph: unexpected argument 'b'")) << p.error.value_or("no error");
    EXPECT_FALSE(mentions(p.error, "following argument")) << *p.error;
}

TEST(CommandLine, OneLetterOptionsAreKnown)
{
    int n = 0;
    CLI::App app{"test"};
    app.add_option("-n,--particles", n, "particles")->check(wholeNumberAtLeast(1));
    std::vector<std::string> args{"benchmarkOutput", "-n", "5"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    EXPECT_FALSE(commandLineError(app, 3, argv.data()));
    EXPECT_EQ(n, 5);
}
