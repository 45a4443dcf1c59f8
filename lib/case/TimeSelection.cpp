#include "case/TimeSelection.hpp"

#include "core/InputError.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

namespace marea {

namespace {

std::optional<double> number(const std::string& text)
{
    double value = 0.0;
    const char* end = text.data() + text.size();
    const auto [at, error] = std::from_chars(text.data(), end, value);
    if (error != std::errc() || at != end || !std::isfinite(value)) return std::nullopt;
    return value;
}

} // namespace

TimeSelection TimeSelection::parse(const std::string& text)
{
    constexpr double infinity = std::numeric_limits<double>::infinity();
    const auto bad = [&](const std::string& item) {
        throw InputError("", 0, "-time", fmt::format("'{}' is not a time or a range of times", item),
                         "write a time (0.1), a range (0.1:0.3, :0.3, 0.1:) or a list of them (0,0.2:0.4)");
    };
    TimeSelection selection;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        const auto colon = item.find(':');
        if (colon == std::string::npos) {
            const auto t = number(item);
            if (!t) bad(item);
            selection.intervals_.push_back({*t, *t});
            continue;
        }
        const std::string a = item.substr(0, colon), b = item.substr(colon + 1);
        const auto from = a.empty() ? std::optional<double>(-infinity) : number(a);
        const auto to = b.empty() ? std::optional<double>(infinity) : number(b);
        if (!from || !to || (a.empty() && b.empty()) || *from > *to) bad(item);
        selection.intervals_.push_back({*from, *to});
    }
    if (selection.intervals_.empty()) bad(text);
    return selection;
}

bool TimeSelection::contains(double time) const
{
    if (intervals_.empty()) return true;
    const double tolerance = 1e-9 * std::max(1.0, std::fabs(time));
    for (const auto& [from, to] : intervals_)
        if (time >= from - tolerance && time <= to + tolerance) return true;
    return false;
}

} // namespace marea
