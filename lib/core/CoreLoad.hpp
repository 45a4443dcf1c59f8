#pragma once
// How busy other processes keep the cores this process may run on: the kernel's busy time of those
// cores (/proc/stat, the CPUs of the process's affinity mask) less the process's own CPU time, over
// the clock time between two readings. Time a hypervisor gave to other guests (steal) counts as
// busy: a thread on such a core waits as it does behind another process. CPU quotas of a control
// group (docker --cpus) are not seen; the affinity mask (taskset, cpusets) is.
#include <optional>
#include <string>
#include <vector>

namespace marea {

// The busy and all ticks of the CPUs in `cpus`, from the text of /proc/stat (its "cpuN" lines):
// busy = user + nice + system + irq + softirq + steal, all = busy + idle + iowait. None when a
// CPU of the list has no line.
struct CoreTicks {
    double busy = 0.0;
    double all = 0.0;
};
std::optional<CoreTicks> coreTicksOf(const std::string& procStat, const std::vector<int>& cpus);

// The cores' ticks and this process's CPU seconds at one moment.
struct CoreReading {
    CoreTicks ticks;
    double ownCpuSeconds = 0.0;
};

// The cores other processes kept busy between two readings of `cores` cores: (busy ticks less the
// process's own) over the clock ticks, clamped to [0, cores]. None under 20 clock ticks (0.2 s at
// the usual 100 per second), too few to tell.
std::optional<double> othersBusyBetween(const CoreReading& before, const CoreReading& after, double ticksPerSecond,
                                        int cores);

class CoreLoad {
public:
    // The first reading; usable() is false where /proc/stat or the affinity mask cannot be read.
    CoreLoad();

    bool usable() const { return usable_; }
    int cores() const { return static_cast<int>(cpus_.size()); }

    // The cores other processes kept busy since the last reading (0 to cores()); none when the
    // counters cannot be read or too little time passed to tell (under 20 clock ticks, 0.2 s).
    std::optional<double> othersBusySinceLastReading();

private:
    std::optional<CoreReading> read() const;

    std::vector<int> cpus_;
    double ticksPerSecond_ = 100.0;
    bool usable_ = false;
    CoreReading last_;
};

} // namespace marea
