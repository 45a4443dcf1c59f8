// mareaDictionary: reads and changes one entry of a case dictionary, as OpenFOAM's
// foamDictionary does, keeping the file's comments and layout:
//   mareaDictionary -entry endTime system/controlDict             prints 0.5
//   mareaDictionary -entry endTime -set 0.1 system/controlDict    changes it
//   mareaDictionary -entry functions/front -keywords system/controlDict
// Nested entries are named a/b/c. Exit status: 0 done, 1 bad input (a missing file or
// entry, a value that is not valid YAML); the file is unchanged then.
#include "case/CommandLine.hpp"
#include "case/DictionaryEditor.hpp"
#include "core/InputError.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

namespace fs = std::filesystem;

int main(int argc, char** argv)
{
    fs::path file;
    fs::path caseDir;
    std::string entry;
    std::optional<std::string> value;
    bool keywords = false;
    CLI::App app{"mareaDictionary: prints (-entry), changes (-set) or lists the keys (-keywords) of a YAML "
                 "dictionary of a case, keeping its comments and layout."};
    app.add_option("FILE", file, "the dictionary, e.g. system/controlDict")->required();
    app.add_option("--case", caseDir, "the case directory FILE is relative to (default: the current one)");
    app.add_option("--entry", entry, "the entry, nested keys as a/b (default: the whole file)");
    app.add_option("--set", value, "replace the entry's value with this one (YAML, one line)");
    app.add_flag("--keywords", keywords, "list the keys of the entry (a sub-dictionary) or of the file");
    app.set_version_flag("--version", MAREA_VERSION);
    if (const auto status = marea::parseCommandLine(app, argc, argv)) return *status;

    const fs::path path = caseDir.empty() || file.is_absolute() ? file : caseDir / file;
    try {
        if (value && keywords)
            throw marea::InputError("", 0, "", "-set and -keywords do not go together", "give one of them");
        auto editor = marea::DictionaryEditor::fromFile(path, file.string());
        if (keywords) {
            for (const auto& key : editor.keywords(entry)) std::cout << key << "\n";
        } else if (value) {
            editor.set(entry, *value);
            editor.write(path);
        } else {
            std::cout << editor.entry(entry) << "\n";
        }
    } catch (const std::exception& e) {
        std::cerr << "\n--> marea error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
