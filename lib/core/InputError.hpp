#pragma once
// The one error type for bad input. It names the file, the line (0 when there is none),
// the key, what was wrong and what to do, so every application can print it as it is.
#include <stdexcept>
#include <string>

namespace marea {

class InputError : public std::runtime_error {
public:
    InputError(std::string file, int line, std::string key, std::string problem, std::string hint = {});

    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& key() const { return key_; }
    const std::string& problem() const { return problem_; }
    const std::string& hint() const { return hint_; }

private:
    std::string file_;
    int line_;
    std::string key_;
    std::string problem_;
    std::string hint_;
};

} // namespace marea
