#include "core/InputError.hpp"

#include <fmt/format.h>

namespace marea {

namespace {
std::string compose(const std::string& file, int line, const std::string& key, const std::string& problem,
                    const std::string& hint)
{
    std::string where = file;
    if (line > 0) where += fmt::format(":{}", line);
    std::string text = fmt::format("{}: ", where.empty() ? std::string("input") : where);
    if (!key.empty()) text += fmt::format("key '{}': ", key);
    text += problem;
    if (!hint.empty()) text += fmt::format("\n    hint: {}", hint);
    return text;
}
} // namespace

InputError::InputError(std::string file, int line, std::string key, std::string problem, std::string hint)
    : std::runtime_error(compose(file, line, key, problem, hint)), file_(std::move(file)), line_(line),
      key_(std::move(key)), problem_(std::move(problem)), hint_(std::move(hint))
{
}

} // namespace marea
