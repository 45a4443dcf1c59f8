#pragma once
// Writes one time directory <case>/<timeName>/ (fluid.vtp, walls.vtp, state.h5) so that a
// run killed at any moment leaves only complete time directories: the files are written into
// <case>/.<timeName>.writing/ and that is renamed into place; a leftover .*.writing from a
// killed run is removed at the next write. Then the case's .pvd collection is updated.
#include "io/PvdCollection.hpp"
#include "io/StateFile.hpp"
#include "io/VtpWriter.hpp"

#include <filesystem>
#include <string>

namespace marea {

struct TimeDirectoryContent {
    VtpContent fluid;
    VtpContent walls; // written even when empty, so part 1 of the collection is always walls
    StateFileData state;
};

class TimeDirectoryWriter {
public:
    static constexpr const char *fluidFile = "fluid.vtp";
    static constexpr const char *wallsFile = "walls.vtp";
    static constexpr const char *stateFile = "state.h5";

    // Picks up the write times already in the case (a restart), so the collection lists
    // them too. The collection is <caseDir>/<caseName>.pvd.
    TimeDirectoryWriter(std::filesystem::path caseDir, const std::string &caseName,
                        VtpOptions vtpOptions = {});

    // Returns the directory written. Throws std::runtime_error naming the path and the reason
    // when it cannot be written; the case is then as it was, but for the collection.
    std::filesystem::path write(double time, const std::string &timeName,
                                const TimeDirectoryContent &content);

    // purgeWrite: removes the files this class writes from <timeName>/, the directory itself
    // once empty, and the time from the collection. Other files (the initial fields a user
    // keeps in 0/) stay.
    void remove(const std::string &timeName);

    const PvdCollection &collection() const { return collection_; }
    const std::filesystem::path &caseDir() const { return caseDir_; }

private:
    void removeLeftovers() const;

    std::filesystem::path caseDir_;
    VtpOptions vtpOptions_;
    PvdCollection collection_;
};

} // namespace marea
