#pragma once
// One postProcessing .dat file: text lines, each flushed as it is written, so that a run
// killed at any moment keeps every line it wrote.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string_view>

namespace marea {

class DatFile {
public:
    DatFile() = default;
    // Creates the parent folders and the file, replacing one that is there (a rerun from the
    // same start time). Throws std::runtime_error naming the path and the reason.
    explicit DatFile(std::filesystem::path path);

    bool isOpen() const { return file_ != nullptr; }
    const std::filesystem::path& path() const { return path_; }

    // Writes text and a newline, then flushes.
    void writeLine(std::string_view text);
    void close();

private:
    struct Closer {
        void operator()(std::FILE* file) const { std::fclose(file); }
    };
    std::filesystem::path path_;
    std::unique_ptr<std::FILE, Closer> file_;
};

} // namespace marea
