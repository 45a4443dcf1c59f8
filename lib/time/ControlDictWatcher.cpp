#include "time/ControlDictWatcher.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <ostream>
#include <system_error>

namespace marea {

ControlDictWatcher::ControlDictWatcher(std::filesystem::path caseDir, std::vector<Override> overrides)
    : file_(caseDir / "system" / "controlDict"), caseDir_(std::move(caseDir)), overrides_(std::move(overrides))
{
    std::error_code error;
    stamp_ = std::filesystem::last_write_time(file_, error);
}

std::optional<ControlSettings> ControlDictWatcher::poll(double clockSeconds, std::ostream& log)
{
    if (clockSeconds - lastCheck_ < 1.0) return std::nullopt;
    lastCheck_ = clockSeconds;
    std::error_code error;
    const auto stamp = std::filesystem::last_write_time(file_, error);
    if (error || stamp == stamp_) return std::nullopt;
    stamp_ = stamp;
    try {
        ControlSettings settings = readControlDict(caseDir_, overrides_);
        fmt::print(log, "    system/controlDict changed: read again (endTime {}, writeInterval {}, stopAt {})\n",
                   settings.endTime, settings.writeInterval,
                   settings.stopAt == StopAt::endTime    ? "endTime"
                   : settings.stopAt == StopAt::writeNow ? "writeNow"
                                                         : "noWriteNow");
        return settings;
    } catch (const InputError& e) {
        fmt::print(log,
                   "    system/controlDict changed but has an error; the run goes on with the settings it had:\n"
                   "    {}\n",
                   e.what());
        return std::nullopt;
    }
}

} // namespace marea
