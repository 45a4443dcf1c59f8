#pragma once
// Which written times a utility works on, as OpenFOAM's -time option gives them:
// "0.1", "0.1:0.3" (both ends included), ":0.3", "0.1:", and lists of them "0,0.1:0.3".
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace marea {

class TimeSelection {
public:
    // Every time.
    TimeSelection() = default;
    // Throws InputError naming -time and the item that is not a time or a range.
    static TimeSelection parse(const std::string& text);

    // A time matches a single time or a range end to 1e-9 of it (time names are rounded).
    bool contains(double time) const;

private:
    struct Interval {
        double from, to;
    };
    std::vector<Interval> intervals_; // empty: all
};

} // namespace marea
