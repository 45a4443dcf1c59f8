#pragma once
// The command line of every marea application. OpenFOAM users type single-dash long options
// (-case, -help, -parallel); CLI11 reads a single dash as a cluster of one-letter flags, so
// the arguments are rewritten before CLI11 sees them. CLI11's own error texts ("The
// following argument was not expected", "Value 0 not in range 1 to 1.8e308") become marea's:
// the option, what it expects, and where to look.
#include "core/InputError.hpp"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace marea {

// argv with "-name" and "-name=value" turned into "--name", "--name=value" for every name in
// longNames (given without dashes); other arguments are kept. The program name stays first,
// so the result can be handed to CLI11 as an argc/argv pair (see argumentPointers).
std::vector<std::string> openFoamStyleArguments(int argc, char** argv, const std::vector<std::string>& longNames);

// argv-style pointers into arguments, valid while arguments lives and is not changed.
std::vector<char*> argumentPointers(std::vector<std::string>& arguments);

// Parses argv into app, whose options are declared with "--name" (and may be typed -name).
// Returns nullopt when the application should go on, or the exit status to return: 0 after
// -help or -version (printed), 1 after a bad command line, with the message on stderr.
std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv);

// The message parseCommandLine prints for a bad command line (without the leading
// "--> marea error: "), or nullopt when argv is good; for tests. Parses into app.
std::optional<std::string> commandLineError(CLI::App& app, int argc, char** argv);

// Runs an application's work (body returns its exit status) and turns what it throws into
// marea's message on stderr and exit status: 1 for bad input (InputError), 3 for anything else.
template <class Body>
int runReportingErrors(Body&& body)
{
    try {
        return body();
    } catch (const InputError& e) {
        std::cerr << "\n--> marea error: " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "\n--> marea error: " << e.what() << "\n";
        return 3;
    }
}

// Validators with marea's wording: "expected a whole number >= 1, got '0'".
CLI::Validator wholeNumberAtLeast(long long min);
CLI::Validator numberAtLeast(double min);

} // namespace marea
