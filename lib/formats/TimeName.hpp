#pragma once
// Time-directory names as OpenFOAM writes them, and the time directories of a case.
// The name is the only link between a directory and its time on restart, so the same
// time must always give the same name: it is printf's %g at timePrecision digits.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace marea {

// A time and the name of its directory, e.g. {0.05, "0.05"}.
using TimeDirectory = std::pair<double, std::string>;

// "0", "0.05", "6.2", "1e-05", "100": general format at `precision` significant digits,
// trailing zeros dropped (OpenFOAM's timePrecision). Throws std::invalid_argument for a
// precision outside [1, 17] or a time that is not finite.
std::string timeName(double time, int precision);

// The directories of caseDir whose whole name reads as a finite number, sorted by that
// number (then by name). `constant`, `system`, hidden directories (".0.05.writing" left by
// a killed write) and anything else that is not a number are not times. An absent caseDir
// has no times.
std::vector<TimeDirectory> listTimeDirectories(const std::filesystem::path& caseDir);

// The last of listTimeDirectories, if any.
std::optional<TimeDirectory> latestTime(const std::filesystem::path& caseDir);

// The number a directory name stands for, when the whole name is one finite number.
std::optional<double> parseTimeName(const std::string& name);

} // namespace marea
