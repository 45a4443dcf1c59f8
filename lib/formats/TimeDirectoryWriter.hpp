#pragma once
// Writes one time directory <case>/<timeName>/ (fluid.vtp, walls.vtp, state.h5) so that a
// run killed at any moment leaves only complete time directories: the files are written into
// <case>/.<timeName>.writing/ and that is renamed into place; a leftover .*.writing from a
// killed run is removed at the next write. Then the case's .pvd collection is updated.
#include "formats/PvdCollection.hpp"
#include "formats/StateFile.hpp"
#include "formats/VtpWriter.hpp"

#include <filesystem>
#include <string>

namespace marea {

// Views of what to write (see VtpView, StateFileView): the caller owns the arrays. The three
// files are written one after the other and nothing is copied but what VTK must have.
struct TimeDirectoryContent {
    VtpView fluid;
    VtpView walls; // written even when empty, so part 1 of the collection is always walls
    StateFileView state;
};

// The same, owning its arrays (tests, benchmarks); view() is what write() takes.
struct TimeDirectoryData {
    VtpContent fluid, walls;
    StateFileData state;

    TimeDirectoryContent view() const { return {marea::view(fluid), marea::view(walls), marea::view(state)}; }
};

class TimeDirectoryWriter {
public:
    static constexpr const char* fluidFile = "fluid.vtp";
    static constexpr const char* wallsFile = "walls.vtp";
    static constexpr const char* stateFile = "state.h5";

    // Picks up the write times already in the case (a restart), so the collection lists
    // them too. The collection is <caseDir>/<caseName>.pvd.
    TimeDirectoryWriter(std::filesystem::path caseDir, const std::string& caseName, VtpOptions vtpOptions = {});

    // Returns the directory written. Throws std::runtime_error naming the path and the reason
    // when it cannot be written; the case is then as it was, but for the collection.
    std::filesystem::path write(double time, const std::string& timeName, const TimeDirectoryContent& content);

    // The start state of a fresh run, for ParaView: fluid.vtp and walls.vtp in initialState/
    // (each replaced by one rename), listed in the collection as time 0.
    void writeInitial(const VtpView& fluid, const VtpView& walls);

    // purgeWrite: removes the files this class writes from <timeName>/, the directory itself
    // once empty, and the time from the collection. Other files (the initial fields a user
    // keeps in 0/) stay.
    void remove(const std::string& timeName);

    const PvdCollection& collection() const { return collection_; }
    const std::filesystem::path& caseDir() const { return caseDir_; }

private:
    void removeLeftovers() const;

    std::filesystem::path caseDir_;
    VtpOptions vtpOptions_;
    PvdCollection collection_;
};

} // namespace marea
