#include "core/CoreLoad.hpp"

#include "core/ProcessCpuTime.hpp"

#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

namespace marea {

std::optional<CoreTicks> coreTicksOf(const std::string& procStat, const std::vector<int>& cpus)
{
    std::map<int, CoreTicks> perCpu;
    std::istringstream lines(procStat);
    std::string line;
    while (std::getline(lines, line)) {
        // "cpu" alone is the sum over all CPUs; "cpuN" one of them.
        if (line.rfind("cpu", 0) != 0 || line.size() < 4 || line[3] < '0' || line[3] > '9') continue;
        std::istringstream fields(line.substr(3));
        int cpu = -1;
        double user = 0, nice = 0, system = 0, idle = 0, iowait = 0, irq = 0, softirq = 0, steal = 0;
        fields >> cpu >> user >> nice >> system >> idle >> iowait >> irq >> softirq;
        if (!fields) continue;
        fields >> steal; // absent on old kernels
        const double busy = user + nice + system + irq + softirq + (fields ? steal : 0.0);
        perCpu[cpu] = {busy, busy + idle + iowait};
    }
    CoreTicks sum;
    for (const int cpu : cpus) {
        const auto it = perCpu.find(cpu);
        if (it == perCpu.end()) return std::nullopt;
        sum.busy += it->second.busy;
        sum.all += it->second.all;
    }
    return sum;
}

namespace {

std::vector<int> affinityCpus()
{
    cpu_set_t set;
    CPU_ZERO(&set);
    std::vector<int> cpus;
    if (sched_getaffinity(0, sizeof set, &set) != 0) return cpus;
    for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu)
        if (CPU_ISSET(cpu, &set)) cpus.push_back(cpu);
    return cpus;
}

} // namespace

CoreLoad::CoreLoad() : cpus_(affinityCpus())
{
    const long tick = sysconf(_SC_CLK_TCK);
    if (tick > 0) ticksPerSecond_ = static_cast<double>(tick);
    if (const auto first = read()) {
        last_ = *first;
        usable_ = !cpus_.empty();
    }
}

std::optional<double> othersBusyBetween(const CoreReading& before, const CoreReading& after, double ticksPerSecond,
                                        int cores)
{
    const double allTicks = after.ticks.all - before.ticks.all;
    // allTicks / cores is the clock time in ticks.
    const double clockTicks = allTicks / static_cast<double>(cores);
    if (clockTicks < 20.0) return std::nullopt;
    const double busyTicks = after.ticks.busy - before.ticks.busy;
    const double ownTicks = (after.ownCpuSeconds - before.ownCpuSeconds) * ticksPerSecond;
    // The counters' ticks and the process's nanoseconds round apart, hence the clamp.
    return std::clamp((busyTicks - ownTicks) / clockTicks, 0.0, static_cast<double>(cores));
}

std::optional<CoreReading> CoreLoad::read() const
{
    std::ifstream file("/proc/stat");
    if (!file) return std::nullopt;
    std::stringstream text;
    text << file.rdbuf();
    const auto ticks = coreTicksOf(text.str(), cpus_);
    if (!ticks) return std::nullopt;
    return CoreReading{*ticks, processCpuSeconds()};
}

std::optional<double> CoreLoad::othersBusySinceLastReading()
{
    if (!usable_) return std::nullopt;
    const auto now = read();
    if (!now) return std::nullopt;
    const std::optional<double> others = othersBusyBetween(last_, *now, ticksPerSecond_, cores());
    if (others) last_ = *now; // else the next reading measures over the longer time
    return others;
}

} // namespace marea
