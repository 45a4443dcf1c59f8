#include "case/CommandLine.hpp"

#include "case/Dictionary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iostream>

namespace marea {

std::vector<std::string> openFoamStyleArguments(int argc, char** argv, const std::vector<std::string>& longNames)
{
    std::vector<std::string> out;
    for (int i = 0; i < argc; ++i) {
        std::string arg = argv[i];
        const bool singleDash = i > 0 && arg.size() > 2 && arg[0] == '-' && arg[1] != '-';
        if (singleDash) {
            const std::string name = arg.substr(1, arg.find('=') - 1);
            if (std::find(longNames.begin(), longNames.end(), name) != longNames.end()) arg.insert(arg.begin(), '-');
        }
        out.push_back(std::move(arg));
    }
    return out;
}

std::vector<char*> argumentPointers(std::vector<std::string>& arguments)
{
    std::vector<char*> pointers;
    for (auto& a : arguments) pointers.push_back(a.data());
    pointers.push_back(nullptr);
    return pointers;
}

namespace {

std::vector<std::string> longNames(const CLI::App& app)
{
    std::vector<std::string> names{"help"};
    for (const CLI::Option* option : app.get_options())
        for (const auto& name : option->get_lnames())
            if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    return names;
}

// One-letter names (-n), which CLI11 reads with one dash as they are.
std::vector<std::string> shortNames(const CLI::App& app)
{
    std::vector<std::string> names;
    for (const CLI::Option* option : app.get_options())
        for (const auto& name : option->get_snames()) names.push_back(name);
    return names;
}

bool isNumber(const std::string& text)
{
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc() && end == text.data() + text.size();
}

std::string optionList(const std::vector<std::string>& names)
{
    std::string out;
    for (const auto& name : names) out += (out.empty() ? "-" : ", -") + name;
    return out;
}

std::string replaceAll(std::string text, const std::string& from, const std::string& to)
{
    for (std::size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size())
        text.replace(at, from.size(), to);
    return text;
}

// What an option takes, from its declaration: "a value (INT): OpenMP threads ...".
std::string expects(const CLI::Option& option)
{
    if (option.get_type_size_max() == 0) return "no value (it is a flag): " + option.get_description();
    std::string type = option.get_type_name();
    type = type.substr(0, type.find(':')); // "INT:INT >= 1": the range is in the message already
    return fmt::format("a value{}: {}", type.empty() ? "" : " (" + type + ")", option.get_description());
}

} // namespace

std::optional<std::string> commandLineError(CLI::App& app, int argc, char** argv)
{
    const std::string program = app.get_name().empty() && argc > 0 ? std::string(argv[0]) : app.get_name();
    const std::string name = program.substr(program.find_last_of('/') + 1);
    const std::string help = fmt::format("see '{} -help' for the options and what they take", name);
    const std::vector<std::string> names = longNames(app);
    const std::vector<std::string> letters = shortNames(app);

    // An option CLI11 does not know reaches it as an "extra" argument; say which one it is and
    // the nearest known one before CLI11 reads anything.
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg.size() < 2 || arg[0] != '-' || isNumber(arg)) continue;
        const std::string word = arg.substr(arg.find_first_not_of('-'));
        const std::string key = word.substr(0, word.find('='));
        if (std::find(names.begin(), names.end(), key) != names.end()) continue;
        if (arg[1] != '-' && std::find(letters.begin(), letters.end(), key) != letters.end()) continue;
        return fmt::format("{}: unknown option '{}'\n    hint: did you mean '-{}'? the options are {}; {}", name, arg,
                           nearestWord(key, names), optionList(names), help);
    }

    auto arguments = openFoamStyleArguments(argc, argv, names);
    auto pointers = argumentPointers(arguments);
    try {
        app.parse(static_cast<int>(arguments.size()), pointers.data());
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) throw; // -help, -version: for the caller to print
        if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
            const std::string text = e.what();
            return fmt::format("{}: unexpected argument{} '{}': not an option, nor the value of one\n    hint: {}",
                               name, text.find("arguments were") != std::string::npos ? "s" : "",
                               text.substr(text.find(": ") + 2), help);
        }
        // The option the message is about: the longest "--name" it mentions.
        const CLI::Option* about = nullptr;
        std::size_t longest = 0;
        for (const CLI::Option* option : app.get_options())
            for (const auto& lname : option->get_lnames())
                if (std::string(e.what()).find("--" + lname) != std::string::npos && lname.size() > longest) {
                    about = option;
                    longest = lname.size();
                }
        std::string problem = replaceAll(e.what(), "--", "-");
        if (!about) return fmt::format("{}: {}\n    hint: {}", name, problem, help);
        const std::string option = "-" + about->get_lnames().front();
        // CLI11 starts its messages with the option's name, or names it inside.
        if (problem.rfind(option + ": ", 0) == 0) problem = problem.substr(option.size() + 2);
        const auto& letters = about->get_snames();
        const std::string spelled = letters.empty() ? option : fmt::format("{} (-{})", option, letters.front());
        return fmt::format("{}: option {}: {}\n    {} takes {}\n    hint: {}", name, spelled, problem, option,
                           expects(*about), help);
    }
    return std::nullopt;
}

std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv)
{
    try {
        const auto error = commandLineError(app, argc, argv);
        if (!error) return std::nullopt;
        std::cerr << "\n--> marea error: " << *error << "\n";
        return 1;
    } catch (const CLI::ParseError& e) {
        return app.exit(e); // -help, -version: printed, exit status 0
    }
}

CLI::Validator wholeNumberAtLeast(long long min)
{
    return CLI::Validator(
        [min](std::string& text) -> std::string {
            long long value = 0;
            const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
            if (error != std::errc() || end != text.data() + text.size() || value < min)
                return fmt::format("expected a whole number >= {}, got '{}'", min, text);
            return {};
        },
        fmt::format("INT >= {}", min));
}

CLI::Validator numberAtLeast(double min)
{
    return CLI::Validator(
        [min](std::string& text) -> std::string {
            double value = 0.0;
            const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
            if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value) || value < min)
                return fmt::format("expected a number >= {:g}, got '{}'", min, text);
            return {};
        },
        fmt::format("NUMBER >= {:g}", min));
}

} // namespace marea
