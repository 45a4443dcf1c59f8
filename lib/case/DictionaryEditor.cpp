#include "case/DictionaryEditor.hpp"

#include "case/Dictionary.hpp"
#include "core/InputError.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>
#include <system_error>

namespace marea {

namespace {

std::vector<std::string> splitPath(const std::string& keyPath)
{
    std::vector<std::string> parts;
    std::stringstream in(keyPath);
    std::string part;
    while (std::getline(in, part, '/'))
        if (!part.empty()) parts.push_back(part);
    return parts;
}

std::string joinKeys(const YAML::Node& map)
{
    std::string out;
    for (const auto& entry : map) out += (out.empty() ? "" : ", ") + entry.first.as<std::string>("?");
    return out;
}

struct Found {
    YAML::Node key; // invalid for the whole file
    YAML::Node value;
};

// The entry at keyPath; an InputError naming the keys of the last dictionary reached.
Found find(const YAML::Node& root, const std::string& keyPath, const std::string& file)
{
    Found at{YAML::Node(), root};
    std::string walked;
    for (const auto& part : splitPath(keyPath)) {
        if (!at.value.IsMap())
            throw InputError(file, at.value.Mark().line + 1, walked,
                             fmt::format("'{}' is not a sub-dictionary, so it has no entry '{}'", walked, part),
                             "give the path of an entry, e.g. " + walked);
        bool found = false;
        for (const auto& entry : at.value) {
            if (entry.first.IsScalar() && entry.first.Scalar() == part) {
                at = {entry.first, entry.second};
                found = true;
                break;
            }
        }
        const std::string here = walked.empty() ? part : walked + "/" + part;
        if (!found) {
            std::vector<std::string> keys;
            for (const auto& entry : at.value) keys.push_back(entry.first.as<std::string>("?"));
            throw InputError(file, 0, here, "no such entry" + (walked.empty() ? "" : " in " + walked),
                             keys.empty() ? std::string("the dictionary is empty")
                                          : fmt::format("did you mean '{}'? entries{}: {}", nearestWord(part, keys),
                                                        walked.empty() ? "" : " of " + walked, joinKeys(at.value)));
        }
        walked = here;
    }
    return at;
}

std::vector<std::string> lines(const std::string& text)
{
    std::vector<std::string> out;
    std::stringstream in(text);
    std::string line;
    while (std::getline(in, line)) out.push_back(line);
    return out;
}

// Where the value written at `column` of `line` ends: past the closing quote or bracket, or
// before a comment; npos when it goes on past the line.
std::size_t valueEnd(const std::string& line, std::size_t column)
{
    const char first = line[column];
    if (first == '"' || first == '\'') {
        for (std::size_t i = column + 1; i < line.size(); ++i) {
            if (first == '"' && line[i] == '\\') {
                ++i;
                continue;
            }
            if (line[i] != first) continue;
            if (first == '\'' && i + 1 < line.size() && line[i + 1] == '\'') {
                ++i;
                continue;
            }
            return i + 1;
        }
        return std::string::npos;
    }
    if (first == '[' || first == '{') {
        int depth = 0;
        char quote = 0;
        for (std::size_t i = column; i < line.size(); ++i) {
            const char c = line[i];
            if (quote) {
                if (c == quote) quote = 0;
                continue;
            }
            if (c == '"' || c == '\'') quote = c;
            if (c == '[' || c == '{') ++depth;
            if ((c == ']' || c == '}') && --depth == 0) return i + 1;
        }
        return std::string::npos;
    }
    // A plain scalar: up to " #" (a comment) or the end of the line, trailing blanks off.
    std::size_t end = line.size();
    for (std::size_t i = column; i < line.size(); ++i)
        if (line[i] == '#' && i > column && (line[i - 1] == ' ' || line[i - 1] == '\t')) {
            end = i;
            break;
        }
    while (end > column && (line[end - 1] == ' ' || line[end - 1] == '\t' || line[end - 1] == '\r')) --end;
    return end;
}

std::string emit(const YAML::Node& node)
{
    if (node.IsScalar()) return node.Scalar();
    YAML::Emitter out;
    out << node;
    return out.c_str();
}

} // namespace

DictionaryEditor::DictionaryEditor(std::string text, std::string displayName)
    : text_(std::move(text)), file_(std::move(displayName))
{
    Dictionary::fromString(text_, file_); // the same checks (and messages) as every reader
}

DictionaryEditor DictionaryEditor::fromString(std::string text, const std::string& displayName)
{
    return DictionaryEditor(std::move(text), displayName);
}

DictionaryEditor DictionaryEditor::fromFile(const std::filesystem::path& path, const std::string& displayName)
{
    std::ifstream in(path);
    if (!in || std::filesystem::is_directory(path))
        throw InputError(displayName, 0, "", "cannot open " + path.string(),
                         "give the dictionary's path, e.g. system/controlDict, from the case directory");
    std::stringstream text;
    text << in.rdbuf();
    return DictionaryEditor(text.str(), displayName);
}

bool DictionaryEditor::has(const std::string& keyPath) const
{
    try {
        find(YAML::Load(text_), keyPath, file_);
        return true;
    } catch (const InputError&) {
        return false;
    }
}

std::string DictionaryEditor::entry(const std::string& keyPath) const
{
    return emit(find(YAML::Load(text_), keyPath, file_).value);
}

std::vector<std::string> DictionaryEditor::keywords(const std::string& keyPath) const
{
    const Found at = find(YAML::Load(text_), keyPath, file_);
    if (!at.value.IsMap())
        throw InputError(file_, at.value.Mark().line + 1, keyPath, "is not a sub-dictionary: it has no keywords",
                         "print its value with -entry " + keyPath);
    std::vector<std::string> keys;
    for (const auto& entry : at.value) keys.push_back(entry.first.as<std::string>("?"));
    return keys;
}

void DictionaryEditor::set(const std::string& keyPath, const std::string& value)
{
    if (splitPath(keyPath).empty())
        throw InputError(file_, 0, "", "-set needs an entry", "give it with -entry, e.g. -entry endTime -set 0.5");
    YAML::Node parsed;
    try {
        parsed = YAML::Load(value);
    } catch (const YAML::Exception& e) {
        throw InputError(file_, 0, keyPath, fmt::format("the new value '{}' is not valid YAML: {}", value, e.msg),
                         "quote it, e.g. -set '\"a: b\"'");
    }
    if (value.find('\n') != std::string::npos)
        throw InputError(file_, 0, keyPath, "the new value has several lines", "give a one-line value");

    const Found at = find(YAML::Load(text_), keyPath, file_);
    std::vector<std::string> all = lines(text_);
    const auto keyMark = at.key.Mark();
    std::size_t line = 0, begin = 0, end = 0;
    std::string replacement = value;
    if (at.value.IsNull()) {
        // "key:" with nothing (or ~, null) after it: yaml-cpp marks an empty value where the
        // next token is, so the value is looked for after the key's colon on the key's line.
        line = static_cast<std::size_t>(keyMark.line);
        const std::string& text = all[line];
        const std::size_t colon = text.find(':', static_cast<std::size_t>(keyMark.column) + at.key.Scalar().size());
        if (colon == std::string::npos) throw InputError(file_, keyMark.line + 1, keyPath, "cannot find its ':'");
        begin = text.find_first_not_of(" \t", colon + 1);
        if (begin == std::string::npos || text[begin] == '#') {
            begin = end = colon + 1;
            replacement = " " + value + (end < text.size() ? " " : "");
        } else {
            end = valueEnd(text, begin);
        }
    } else {
        if (at.value.IsMap() || (at.value.IsSequence() && at.value.Mark().line != keyMark.line))
            throw InputError(file_, keyMark.line + 1, keyPath,
                             at.value.IsMap() ? "is a sub-dictionary: -set changes one entry"
                                              : "is a list written over several lines: -set changes one-line values",
                             at.value.IsMap() ? fmt::format("set an entry inside it, e.g. -entry {}/{}", keyPath,
                                                            (*at.value.begin()).first.as<std::string>("key"))
                                              : "write the list on one line, e.g. [a, b], then -set it");
        line = static_cast<std::size_t>(at.value.Mark().line);
        begin = static_cast<std::size_t>(at.value.Mark().column);
        if (line >= all.size() || begin >= all[line].size())
            throw InputError(file_, keyMark.line + 1, keyPath, "cannot find where its value is written");
        end = valueEnd(all[line], begin);
        // A plain value that goes on to the next lines does not read back as the text of its line.
        if (end == std::string::npos || (at.value.IsScalar() && all[line][begin] != '"' && all[line][begin] != '\'' &&
                                         all[line].substr(begin, end - begin) != at.value.Scalar()))
            throw InputError(file_, keyMark.line + 1, keyPath, "its value goes on over several lines",
                             "edit it in the file, or write it on one line first");
    }
    all[line].replace(begin, end - begin, replacement);
    std::string edited;
    for (const auto& l : all) edited += l + "\n";
    if (!text_.empty() && text_.back() != '\n') edited.pop_back();

    // The edit must read back as the value, in a file that is still a dictionary.
    YAML::Node back;
    try {
        const DictionaryEditor check(edited, file_);
        back = find(YAML::Load(edited), keyPath, file_).value;
    } catch (const InputError& e) {
        throw InputError(file_, keyMark.line + 1, keyPath,
                         fmt::format("'{}' there would break the file: {}", value, e.problem()),
                         "quote the value, e.g. -set '\"" + value + "\"'");
    }
    if (emit(back) != emit(parsed))
        throw InputError(file_, keyMark.line + 1, keyPath,
                         fmt::format("'{}' would read back as '{}' there", value, emit(back)),
                         "quote the value, or edit the file by hand");
    text_ = std::move(edited);
}

void DictionaryEditor::write(const std::filesystem::path& path) const
{
    const std::filesystem::path scratch = path.parent_path() / fmt::format(".{}.editing", path.filename().string());
    {
        std::ofstream out(scratch, std::ios::binary | std::ios::trunc);
        out << text_;
        if (!out.flush())
            throw std::runtime_error(fmt::format("cannot write {}: disk full or no permission", scratch.string()));
    }
    std::error_code error;
    std::filesystem::permissions(scratch, std::filesystem::status(path).permissions(), error); // keep the mode
    std::filesystem::rename(scratch, path, error);
    if (error) {
        std::filesystem::remove(scratch, error);
        throw std::runtime_error(fmt::format("cannot replace {}: {}", path.string(), error.message()));
    }
}

} // namespace marea
