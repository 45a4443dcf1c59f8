#pragma once
// When to write a time directory, for OpenFOAM's writeControl choices. With
// adjustableRunTime the step is shortened so the run lands exactly on each write time.
//
// Run-time write times are index * writeInterval, computed the same way every time, so that
// a restart from a write lands on the same doubles as the run that wrote it (47 * 0.01 is
// not the double 0.47). The index is kept in state.h5.
#include "case/ControlDict.hpp"

#include <cmath>

namespace marea {

class WriteSchedule {
public:
    // storedIndex: the index of the state the run starts from (-1: none kept); used when it
    // agrees with startTime and writeInterval, else the index is worked out from startTime.
    WriteSchedule(const ControlSettings& control, double startTime, double clockStart, long long storedIndex = -1)
        : control_(control), lastClock_(clockStart)
    {
        index_ = static_cast<long long>(std::floor(startTime / control.writeInterval * (1 + 1e-12)));
        const double tolerance = 1e-9 * control.writeInterval;
        if (storedIndex >= 0 && static_cast<double>(storedIndex) * control.writeInterval <= startTime + tolerance &&
            static_cast<double>(storedIndex + 1) * control.writeInterval > startTime + tolerance)
            index_ = storedIndex;
    }

    // The index of the last run-time write reached (for state.h5).
    long long index() const { return index_; }

    // Time of the next write for the run-time controls.
    double nextWriteTime() const { return static_cast<double>(index_ + 1) * control_.writeInterval; }

    // endTime, or the write time it names when it is one (to 1e-9 of writeInterval): a run to
    // endTime 0.47 then ends where a longer run writes 0.47, on 47 * 0.01.
    double stopTime() const
    {
        const double end = control_.endTime;
        if (control_.writeControl != WriteControl::runTime && control_.writeControl != WriteControl::adjustableRunTime)
            return end;
        const double k = std::round(end / control_.writeInterval);
        const double onSchedule = k * control_.writeInterval;
        return std::fabs(onSchedule - end) <= 1e-9 * control_.writeInterval ? onSchedule : end;
    }

    // Shortens dt so that t + dt does not pass the next write time or the end time, spreading
    // the remaining interval evenly instead of leaving a sliver of a step.
    double limit(double t, double dt) const
    {
        double target = stopTime();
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
