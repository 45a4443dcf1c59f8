// listTimes: the time directories of a case, one per line, sorted by time (foamListTimes).
// With -rm it removes them, and rewrites <case>.pvd so that ParaView is not pointed at
// directories that are gone. Exit status: 0 done, 1 bad input or a directory not removed.
#include "case/CommandLine.hpp"
#include "formats/PvdCollection.hpp"
#include "formats/TimeName.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <system_error>

namespace fs = std::filesystem;

int main(int argc, char** argv)
{
    fs::path caseDir = ".";
    bool latestOnly = false, remove = false, withZero = false;
    CLI::App app{"listTimes: lists the time directories of a case, sorted by time; -rm removes them "
                 "(never 0/) and rewrites the case's .pvd collection."};
    app.add_option("--case", caseDir, "case directory (default: the current one)");
    app.add_flag("--latestTime", latestOnly, "only the newest time");
    app.add_flag("--rm", remove, "remove the listed time directories (0/ is never removed)");
    app.add_flag("--withZero", withZero, "include the 0/ directory in the list");
    app.set_version_flag("--version", MAREA_VERSION);
    if (const auto status = marea::parseCommandLine(app, argc, argv)) return *status;

    if (!fs::is_directory(caseDir / "system")) {
        std::cerr << "\n--> marea error: " << caseDir.string() << " is not a case: it has no system/ folder\n"
                  << "    give the case with -case DIR, or run listTimes inside the case\n";
        return 1;
    }
    std::vector<marea::TimeDirectory> times;
    for (const auto& entry : marea::listTimeDirectories(caseDir)) {
        // 0/ holds the initial fields the user wrote: it is listed on request, never removed.
        const bool zero = entry.first == 0.0;
        if (zero && (!withZero || remove)) continue;
        times.push_back(entry);
    }
    if (latestOnly && times.size() > 1) times.erase(times.begin(), times.end() - 1);

    int status = 0;
    for (const auto& [time, name] : times) {
        std::cout << name << "\n";
        if (!remove) continue;
        std::error_code error;
        fs::remove_all(caseDir / name, error);
        if (error) {
            std::cerr << "--> marea error: cannot remove " << (caseDir / name).string() << ": " << error.message()
                      << "\n";
            status = 1;
        }
    }
    if (remove && !times.empty()) {
        const std::string caseName = fs::weakly_canonical(fs::absolute(caseDir)).filename().string();
        try {
            marea::PvdCollection::scan(caseDir, caseName, {"fluid.vtp", "walls.vtp"}).write();
        } catch (const std::exception& e) {
            std::cerr << "--> marea error: " << e.what() << "\n";
            status = 1;
        }
    }
    return status;
}
