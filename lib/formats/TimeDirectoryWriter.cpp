#include "formats/TimeDirectoryWriter.hpp"

#include <stdexcept>
#include <system_error>
#include <utility>

namespace marea {

namespace fs = std::filesystem;

namespace {

const char* writingSuffix = ".writing";

bool isLeftover(const std::string& name)
{
    const std::string suffix = writingSuffix;
    return name.size() > suffix.size() + 1 && name.front() == '.' &&
           name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

[[noreturn]] void fail(const fs::path& path, const std::error_code& error)
{
    throw std::runtime_error("cannot write " + path.string() + ": " + error.message());
}

} // namespace

TimeDirectoryWriter::TimeDirectoryWriter(fs::path caseDir, const std::string& caseName, VtpOptions vtpOptions)
    : caseDir_(std::move(caseDir)), vtpOptions_(vtpOptions),
      collection_(PvdCollection::scan(caseDir_, caseName, {fluidFile, wallsFile}))
{
}

void TimeDirectoryWriter::removeLeftovers() const
{
    std::error_code error;
    fs::directory_iterator it(caseDir_, error);
    if (error) return;
    for (const fs::directory_entry& entry : it) {
        std::error_code ignored;
        if (isLeftover(entry.path().filename().string()) && entry.is_directory(ignored)) {
            fs::remove_all(entry.path(), ignored);
        }
    }
}

fs::path TimeDirectoryWriter::write(double time, const std::string& timeName, const TimeDirectoryContent& content)
{
    if (timeName.empty() || timeName.front() == '.' || timeName.find('/') != std::string::npos) {
        throw std::invalid_argument("TimeDirectoryWriter: '" + timeName + "' is not a time-directory name");
    }
    removeLeftovers();
    const fs::path staging = caseDir_ / ("." + timeName + writingSuffix);
    const fs::path target = caseDir_ / timeName;
    std::error_code error;
    fs::create_directory(staging, error);
    if (error) fail(staging, error);

    try {
        writeVtp(staging / fluidFile, content.fluid, vtpOptions_);
        writeVtp(staging / wallsFile, content.walls, vtpOptions_);
        writeStateFile(staging / stateFile, content.state);

        if (!fs::exists(target, error)) {
            fs::rename(staging, target, error);
            if (error) fail(target, error);
        } else {
            // An existing directory may hold what we did not write, above all the initial
            // fields of 0/: replace our files in it, each by one atomic rename, and keep
            // the rest.
            for (const char* name : {fluidFile, wallsFile, stateFile}) {
                fs::rename(staging / name, target / name, error);
                if (error) fail(target / name, error);
            }
            fs::remove_all(staging, error);
        }
    } catch (...) {
        std::error_code ignored;
        fs::remove_all(staging, ignored);
        throw;
    }

    collection_.add(time, timeName, {fluidFile, wallsFile});
    collection_.write();
    return target;
}

void TimeDirectoryWriter::writeInitial(const VtpView& fluid, const VtpView& walls)
{
    const fs::path directory = caseDir_ / PvdCollection::initialDirectory;
    std::error_code error;
    fs::create_directories(directory, error);
    if (error) fail(directory, error);
    for (const auto& [name, view] : {std::pair{fluidFile, &fluid}, std::pair{wallsFile, &walls}}) {
        const fs::path temporary = directory / (std::string(".") + name + ".tmp");
        try {
            writeVtp(temporary, *view, vtpOptions_);
        } catch (...) {
            fs::remove(temporary, error);
            throw;
        }
        fs::rename(temporary, directory / name, error);
        if (error) fail(directory / name, error);
    }
    // A 0/ that holds part files of its own is time 0 already.
    for (const auto& e : collection_.entries())
        if (e.time == 0.0 && e.directory.empty()) return;
    collection_.add(0.0, "0", {fluidFile, wallsFile}, PvdCollection::initialDirectory);
    collection_.write();
}

void TimeDirectoryWriter::remove(const std::string& timeName)
{
    const fs::path directory = caseDir_ / timeName;
    std::error_code error;
    for (const char* name : {fluidFile, wallsFile, stateFile}) {
        fs::remove(directory / name, error);
        if (error) {
            throw std::runtime_error("cannot remove " + (directory / name).string() + ": " + error.message());
        }
    }
    if (fs::is_directory(directory, error) && fs::is_empty(directory, error)) {
        fs::remove(directory, error);
    }
    collection_.remove(timeName);
    collection_.write();
}

} // namespace marea
