#include "functionObjects/WindowChange.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace marea {

WindowChange::WindowChange(double window, double timeScale) : window_(window), timeScale_(timeScale) {}

void WindowChange::add(double time, double value)
{
    if (!samples_.empty() && time <= samples_.back().first) return;
    samples_.emplace_back(time, value);
    // Keep one sample at or before t - 2W, for the integral's first piece.
    const double start = time - 2.0 * window_;
    while (samples_.size() > 2 && samples_[1].first <= start) samples_.pop_front();
}

bool WindowChange::covers(double span) const
{
    // A relative tolerance: samples on multiples of a write interval land on the window's start
    // only to rounding.
    return samples_.size() >= 2 && samples_.front().first <= samples_.back().first - span * (1.0 - 1e-9);
}

double WindowChange::integral(double from, double to) const
{
    double sum = 0.0;
    for (std::size_t k = 1; k < samples_.size(); ++k) {
        const auto [t0, v0] = samples_[k - 1];
        const auto [t1, v1] = samples_[k];
        const double a = std::max(t0, from), b = std::min(t1, to);
        if (b <= a) continue;
        const auto at = [&](double t) { return v0 + (v1 - v0) * (t - t0) / (t1 - t0); };
        sum += 0.5 * (at(a) + at(b)) * (b - a);
    }
    return sum;
}

std::optional<double> WindowChange::lastMean() const
{
    if (!covers(window_)) return std::nullopt;
    const double t = samples_.back().first;
    return integral(t - window_, t) / window_;
}

std::optional<double> WindowChange::relativeChange() const
{
    if (!covers(2.0 * window_)) return std::nullopt;
    const double t = samples_.back().first;
    const double last = integral(t - window_, t) / window_;
    const double before = integral(t - 2.0 * window_, t - window_) / window_;
    if (last == 0.0) return before == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
    return (last - before) / std::abs(last) * timeScale_ / window_;
}

} // namespace marea
