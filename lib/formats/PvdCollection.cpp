#include "formats/PvdCollection.hpp"

#include "formats/TimeName.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace marea {

namespace {

std::string xmlEscaped(const std::string& text)
{
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        default: out += c; break;
        }
    }
    return out;
}

} // namespace

PvdCollection::PvdCollection(std::filesystem::path file) : file_(std::move(file)) {}

PvdCollection PvdCollection::scan(const std::filesystem::path& caseDir, const std::string& caseName,
                                  const std::vector<std::string>& partNames)
{
    PvdCollection collection(caseDir / (caseName + ".pvd"));
    // The part files a folder holds; all empty when none.
    auto partsIn = [&](const std::filesystem::path& folder) {
        std::vector<std::string> files(partNames.size());
        bool any = false;
        for (std::size_t i = 0; i < partNames.size(); ++i) {
            std::error_code error;
            if (std::filesystem::is_regular_file(folder / partNames[i], error)) {
                files[i] = partNames[i];
                any = true;
            }
        }
        if (!any) files.clear();
        return files;
    };
    bool hasZero = false;
    for (const auto& [time, name] : listTimeDirectories(caseDir)) {
        const auto files = partsIn(caseDir / name);
        if (files.empty()) continue;
        collection.add(time, name, files);
        hasZero = hasZero || time == 0.0;
    }
    if (!hasZero) {
        const auto files = partsIn(caseDir / initialDirectory);
        if (!files.empty()) collection.add(0.0, "0", files, initialDirectory);
    }
    return collection;
}

void PvdCollection::add(double time, const std::string& timeName, const std::vector<std::string>& files,
                        const std::string& directory)
{
    remove(timeName);
    Entry entry{time, timeName, files, directory};
    const auto at =
        std::upper_bound(entries_.begin(), entries_.end(), time, [](double t, const Entry& e) { return t < e.time; });
    entries_.insert(at, std::move(entry));
}

void PvdCollection::remove(const std::string& timeName)
{
    std::erase_if(entries_, [&timeName](const Entry& e) { return e.timeName == timeName; });
}

void PvdCollection::write() const
{
    std::ostringstream text;
    text << "<?xml version=\"1.0\"?>\n"
            "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
            "  <Collection>\n";
    for (const Entry& entry : entries_) {
        // The timestep is the directory name, so a collection rebuilt by scan() on restart
        // is the same file as the one kept during the run.
        const std::string timestep = xmlEscaped(entry.timeName);
        for (std::size_t part = 0; part < entry.files.size(); ++part) {
            if (entry.files[part].empty()) continue;
            // Forward slashes: the path is relative to the .pvd and read by ParaView
            // on any system.
            text << "    <DataSet timestep=\"" << timestep << "\" group=\"\" part=\"" << part << "\" file=\""
                 << xmlEscaped((entry.directory.empty() ? entry.timeName : entry.directory) + "/" + entry.files[part])
                 << "\"/>\n";
        }
    }
    text << "  </Collection>\n</VTKFile>\n";

    // Hidden, so listings and scans of the case pass over it. Built by appending: GCC 12
    // warns falsely (-Wrestrict) on "." + std::string.
    std::string hidden(".");
    hidden += file_.filename().string();
    hidden += ".tmp";
    std::filesystem::path temporary = file_;
    temporary.replace_filename(hidden);
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) {
            throw std::runtime_error("cannot write " + temporary.string() + ": " + std::strerror(errno));
        }
        const std::string content = text.str();
        out.write(content.data(), static_cast<std::streamsize>(content.size()));
        out.close();
        if (!out) {
            const int reason = errno;
            std::error_code ignored;
            std::filesystem::remove(temporary, ignored);
            throw std::runtime_error("cannot write " + temporary.string() + ": " + std::strerror(reason));
        }
    }
    std::error_code error;
    std::filesystem::rename(temporary, file_, error);
    if (error) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw std::runtime_error("cannot write " + file_.string() + ": " + error.message());
    }
}

} // namespace marea
