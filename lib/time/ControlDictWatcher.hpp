#pragma once
// runTimeModifiable: system/controlDict is read again when it changes during a run, so a
// user can move endTime, change the writing or stop the run (stopAt writeNow / noWriteNow)
// without restarting. Checked at most once a second; a dictionary with an error is
// reported and ignored, and the run goes on with the settings it had.
#include "case/ControlDict.hpp"

#include <filesystem>
#include <iosfwd>
#include <optional>

namespace marea {

class ControlDictWatcher {
public:
    ControlDictWatcher(std::filesystem::path caseDir, std::vector<Override> overrides);

    // The new settings when the file changed and reads well; nullopt otherwise.
    std::optional<ControlSettings> poll(double clockSeconds, std::ostream& log);

private:
    std::filesystem::path file_, caseDir_;
    std::vector<Override> overrides_;
    std::filesystem::file_time_type stamp_{};
    double lastCheck_ = 0.0;
};

} // namespace marea
