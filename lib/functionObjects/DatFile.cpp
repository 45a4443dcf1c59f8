#include "functionObjects/DatFile.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace marea {

DatFile::DatFile(std::filesystem::path path) : path_(std::move(path))
{
    std::error_code error;
    std::filesystem::create_directories(path_.parent_path(), error);
    if (error)
        throw std::runtime_error(
            fmt::format("cannot create the folder {}: {}", path_.parent_path().string(), error.message()));
    file_.reset(std::fopen(path_.c_str(), "w"));
    if (!file_) throw std::runtime_error(fmt::format("cannot write {}: {}", path_.string(), std::strerror(errno)));
}

void DatFile::writeLine(std::string_view text)
{
    if (!file_) throw std::logic_error("DatFile::writeLine on a closed file");
    const bool ok = std::fwrite(text.data(), 1, text.size(), file_.get()) == text.size() &&
                    std::fputc('\n', file_.get()) != EOF && std::fflush(file_.get()) == 0;
    if (!ok) throw std::runtime_error(fmt::format("cannot write {}: {}", path_.string(), std::strerror(errno)));
}

void DatFile::close()
{
    if (!file_) return;
    const bool ok = std::fclose(file_.release()) == 0;
    if (!ok)
        throw std::runtime_error(fmt::format("cannot finish writing {}: {}", path_.string(), std::strerror(errno)));
}

} // namespace marea
