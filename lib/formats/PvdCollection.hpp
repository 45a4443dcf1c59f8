#pragma once
// <case>/<caseName>.pvd: the ParaView collection of every write time, one part per particle
// set (part 0 fluid.vtp, part 1 walls.vtp), so `paraview myDam.pvd` opens the whole run.
// It is rewritten after every write (to a temporary file, then renamed), so ParaView can
// open it while the run goes and never sees half a file.
#include <filesystem>
#include <string>
#include <vector>

namespace marea {

class PvdCollection {
public:
    struct Entry {
        double time = 0;
        std::string timeName;
        // Part i is files[i], a file name inside the time directory; an empty name is a
        // part this time does not have.
        std::vector<std::string> files;
        // The folder of the files when it is not the time directory (the initial state).
        std::string directory;
    };

    // The folder a fresh run writes its start state into, listed as time 0: apart from the
    // inputs of 0/, which a case keeps under version control and Allclean keeps.
    static constexpr const char* initialDirectory = "initialState";

    explicit PvdCollection(std::filesystem::path file);

    // Rebuilds the list from the time directories of caseDir that hold at least one of the
    // part files (a restart continues the collection of the run it restarts). The initial
    // `0` directory of a case only counts when it holds part files; else initialState/ is
    // time 0 when it holds them.
    static PvdCollection scan(const std::filesystem::path& caseDir, const std::string& caseName,
                              const std::vector<std::string>& partNames);

    // Adds a write time, or replaces the one of the same name (a time written again).
    void add(double time, const std::string& timeName, const std::vector<std::string>& files,
             const std::string& directory = {});
    // Drops a time (purgeWrite deleted its directory); an unknown name is ignored.
    void remove(const std::string& timeName);
    // Throws std::runtime_error naming the file when it cannot be written.
    void write() const;

    const std::filesystem::path& file() const { return file_; }
    const std::vector<Entry>& entries() const { return entries_; }

private:
    std::filesystem::path file_;
    std::vector<Entry> entries_; // sorted by time
};

} // namespace marea
