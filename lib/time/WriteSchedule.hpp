#pragma once
// When to write a time directory, for OpenFOAM's writeControl choices. With
// adjustableRunTime the step is shortened so the run lands exactly on each write time.
#include "case/ControlDict.hpp"

#include <cmath>

namespace marea {

class WriteSchedule {
public:
    WriteSchedule(const ControlSettings& control, double startTime, double clockStart)
        : control_(control), lastClock_(clockStart)
    {
        index_ = static_cast<long long>(std::floor(startTime / control.writeInterval * (1 + 1e-12)));
    }

    // Time of the next write for the run-time controls.
    double nextWriteTime() const { return static_cast<double>(index_ + 1) * control_.writeInterval; }

    // Shortens dt so that t + dt does not pass the next write time or the end time, spreading
    // the remaining interval evenly instead of leaving a sliver of a step.
    double limit(double t, double dt) const
    {
        double target = control_.endTime;
        if (control_.writeControl == WriteControl::adjustableRunTime) target = std::min(target, nextWriteTime());
        const double remaining = target - t;
        if (remaining <= 0.0) return dt;
        const double steps = std::ceil(remaining / dt * (1.0 - 1e-10));
        return remaining / std::max(steps, 1.0);
    }

    // True when the state just reached (time t, step number, wall clock) must be written;
    // advances the schedule.
    bool due(double t, long long step, double clock)
    {
        switch (control_.writeControl) {
        case WriteControl::timeStep: return step % static_cast<long long>(control_.writeInterval) == 0;
        case WriteControl::clockTime:
            if (clock - lastClock_ >= control_.writeInterval) {
                lastClock_ = clock;
                return true;
            }
            return false;
        case WriteControl::runTime:
        case WriteControl::adjustableRunTime: {
            const double tolerance = 1e-9 * control_.writeInterval;
            if (t + tolerance < nextWriteTime()) return false;
            index_ = static_cast<long long>(std::floor((t + tolerance) / control_.writeInterval));
            return true;
        }
        }
        return false;
    }

private:
    const ControlSettings& control_;
    long long index_ = 0;
    double lastClock_ = 0.0;
};

} // namespace marea
