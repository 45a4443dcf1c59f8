#pragma once
// How much a quantity sampled in time still changes: the means of its last two windows of
// length W, [t - 2W, t - W] and [t - W, t], and their difference per time scale T relative to the
// last one,
//   r = (mean_last - mean_before) / |mean_last| * T / W,
// the change "per T, averaged over W". Means over a window, not two samples, so that the
// particles' noise and oscillations shorter than W average out. The means are time integrals
// of the samples joined by straight lines, cut at the windows' ends, so that unequal sample
// intervals (every time step of an adjustable step) weigh by the time they cover.
#include <deque>
#include <optional>
#include <utility>

namespace marea {

class WindowChange {
public:
    // window W > 0, timeScale T > 0 (s).
    WindowChange(double window, double timeScale);

    // A sample; times increase (an earlier or equal one is ignored).
    void add(double time, double value);

    // The mean over the last window, once the samples cover it.
    std::optional<double> lastMean() const;
    // r, once the samples cover both windows: 0 when both means are 0, infinite when only the
    // last one is.
    std::optional<double> relativeChange() const;

private:
    // The integral of the samples over [from, to], which they cover.
    double integral(double from, double to) const;
    bool covers(double span) const;

    double window_, timeScale_;
    std::deque<std::pair<double, double>> samples_; // (time, value), those of the last 2W and the one before
};

} // namespace marea
