#include "formats/TimeName.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <system_error>

namespace marea {

std::string timeName(double time, int precision)
{
    if (precision < 1 || precision > 17) {
        throw std::invalid_argument("timeName: precision must be between 1 and 17, got " + std::to_string(precision));
    }
    if (!std::isfinite(time)) throw std::invalid_argument("timeName: time is not finite");
    // -0 and 0 are the same directory.
    if (time == 0.0) return "0";
    char text[64];
    const int length = std::snprintf(text, sizeof text, "%.*g", precision, time);
    return std::string(text, static_cast<std::size_t>(length));
}

std::optional<double> parseTimeName(const std::string& name)
{
    if (name.empty()) return std::nullopt;
    double value = 0.0;
    const char* first = name.data();
    const char* last = name.data() + name.size();
    // from_chars refuses a leading '+', as OpenFOAM never writes one; it accepts "inf" and
    // "nan", which are not times.
    const auto [end, error] = std::from_chars(first, last, value);
    if (error != std::errc() || end != last || !std::isfinite(value)) return std::nullopt;
    return value;
}

std::vector<TimeDirectory> listTimeDirectories(const std::filesystem::path& caseDir)
{
    namespace fs = std::filesystem;
    std::vector<TimeDirectory> times;
    std::error_code error;
    fs::directory_iterator it(caseDir, error);
    if (error) return times;
    for (const fs::directory_entry& entry : it) {
        const std::string name = entry.path().filename().string();
        if (name.empty() || name.front() == '.' || name == "constant" || name == "system") {
            continue;
        }
        std::error_code typeError;
        if (!entry.is_directory(typeError)) continue;
        if (const auto value = parseTimeName(name)) times.emplace_back(*value, name);
    }
    std::sort(times.begin(), times.end());
    return times;
}

std::optional<TimeDirectory> latestTime(const std::filesystem::path& caseDir)
{
    auto times = listTimeDirectories(caseDir);
    if (times.empty()) return std::nullopt;
    return std::move(times.back());
}

} // namespace marea
