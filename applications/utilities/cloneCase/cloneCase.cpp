// cloneCase SOURCE TARGET: a new case with the inputs of SOURCE (system/, constant/ with the
// generated particles, 0/, Allrun, Allclean and its *.py scripts), runnable as it is; with
// -latestTime also the newest time directory, so the clone restarts where SOURCE stopped.
// Exit status: 0 cloned, 1 bad input or a copy that failed (nothing is left behind then).
#include "case/CommandLine.hpp"
#include "formats/PvdCollection.hpp"
#include "formats/TimeName.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct CloneError : std::runtime_error {
    CloneError(const std::string& problem, const std::string& hint)
        : std::runtime_error(problem + (hint.empty() ? "" : "\n    " + hint))
    {
    }
};

// Without a trailing separator, so that filename() is the case's name even for "dir/".
fs::path absolutePath(const fs::path& p)
{
    fs::path out = fs::weakly_canonical(fs::absolute(p));
    return out.has_filename() ? out : out.parent_path();
}

bool isInside(const fs::path& inner, const fs::path& outer)
{
    const auto [o, i] = std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end());
    return o == outer.end();
}

// What a clone needs to run: inputs and the generated particles, never results or logs.
std::vector<fs::path> caseEntries(const fs::path& source, bool latestTime)
{
    std::vector<fs::path> entries;
    for (const char* dir : {"system", "constant", "0"})
        if (fs::exists(source / dir)) entries.emplace_back(dir);
    for (const auto& entry : fs::directory_iterator(source)) {
        const std::string name = entry.path().filename().string();
        if (!entry.is_regular_file()) continue;
        if (name == "Allrun" || name == "Allclean" || entry.path().extension() == ".py") entries.emplace_back(name);
    }
    if (latestTime) {
        const auto latest = marea::latestTime(source);
        if (latest && latest->second != "0") entries.emplace_back(latest->second);
    }
    std::sort(entries.begin(), entries.end());
    return entries;
}

void clone(const fs::path& source, const fs::path& target, bool latestTime, bool force)
{
    if (!fs::is_regular_file(source / "system" / "controlDict"))
        throw CloneError(source.string() + " is not a case: it has no system/controlDict",
                         "give the directory that holds system/, constant/ and 0/");
    const fs::path src = absolutePath(source);
    const fs::path dst = absolutePath(target);
    // A target inside the source is fine (only the inputs listed by caseEntries are copied, never
    // the target itself: a tutorial keeps its variants in sub-folders); a source inside the target
    // is not, since -force would remove the source.
    if (isInside(src, dst))
        throw CloneError(fmt::format("the source {} lies inside the target {}", src.string(), dst.string()),
                         "clone to a directory beside the source, e.g. ../" + src.filename().string() + "Clone");
    if (fs::exists(dst) && !force)
        throw CloneError(dst.string() + " exists", "choose another TARGET, or add -force to replace it");
    if (!fs::is_directory(dst.parent_path()))
        throw CloneError("the folder " + dst.parent_path().string() + " of the target does not exist",
                         "create it first (mkdir -p)");

    // Into a hidden sibling first, renamed at the end: a clone that fails half way (disk
    // full) leaves nothing that looks like a case, and -force replaces TARGET only then.
    const fs::path scratch = dst.parent_path() / ("." + dst.filename().string() + ".cloning");
    fs::remove_all(scratch);
    try {
        fs::create_directory(scratch);
        for (const auto& entry : caseEntries(src, latestTime)) {
            fs::copy(src / entry, scratch / entry, fs::copy_options::recursive | fs::copy_options::copy_symlinks);
            std::cout << "    " << entry.string() << (fs::is_directory(src / entry) ? "/" : "") << "\n";
        }
        if (latestTime)
            marea::PvdCollection::scan(scratch, dst.filename().string(), {"fluid.vtp", "walls.vtp"}).write();
        if (fs::exists(dst)) fs::remove_all(dst);
        fs::rename(scratch, dst);
    } catch (const std::exception& e) {
        std::error_code ignored;
        fs::remove_all(scratch, ignored);
        throw CloneError(fmt::format("cannot clone into {}: {}", dst.string(), e.what()),
                         "check the free space and the permissions of the target's folder");
    }
}

} // namespace

int main(int argc, char** argv)
{
    fs::path caseDir;
    std::vector<fs::path> positional;
    bool latestTime = false, force = false;
    CLI::App app{"cloneCase: copies the inputs of a case (system/, constant/ with the particles, 0/, "
                 "Allrun, Allclean, *.py) to a new case that runs as it is."};
    app.add_option("SOURCE TARGET", positional,
                   "the case to clone and the new case (which must not exist, "
                   "unless -force); with -case only TARGET")
        ->required()
        ->expected(1, 2);
    app.add_option("--case", caseDir, "the case to clone, instead of SOURCE");
    app.add_flag("--latestTime", latestTime, "also copy the newest time directory, so the clone restarts from it");
    app.add_flag("--force", force, "replace TARGET when it exists");
    app.set_version_flag("--version", MAREA_VERSION);
    if (const auto status = marea::parseCommandLine(app, argc, argv)) return *status;
    if (positional.size() != (caseDir.empty() ? 2u : 1u)) {
        std::cerr << "\n--> marea error: give SOURCE and TARGET, or -case SOURCE and TARGET\n"
                  << "    for example: cloneCase damBreak damBreakFine\n";
        return 1;
    }
    const fs::path source = caseDir.empty() ? positional[0] : caseDir;
    const fs::path target = positional.back();
    try {
        std::cout << "Cloning " << source.string() << " to " << target.string() << "\n";
        clone(source, target, latestTime, force);
        std::cout << "End\n";
    } catch (const std::exception& e) {
        std::cerr << "\n--> marea error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
