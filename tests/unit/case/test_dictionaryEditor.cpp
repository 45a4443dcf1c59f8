// mareaDictionary's editing: an entry read, changed in place with the file's comments and
// layout kept, and clear errors for what is not there or cannot be set.
#include "InputErrorTesting.hpp"
#include "case/DictionaryEditor.hpp"
#include "core/InputError.hpp"

#include <gtest/gtest.h>

#include <functional>

using namespace marea;

namespace {

const std::string controlDict = "# the run\n"
                                "application: wcsph   # the solver\n"
                                "endTime:     0.5     # s\n"
                                "deltaT: 1e-4\n"
                                "title: 'dam break'\n"
                                "gravity: [0, -9.81]\n"
                                "empty:\n"
                                "functions:\n"
                                "  # the front of the surge\n"
                                "  front:\n"
                                "    type: surgeFront   # x of the foremost particle\n"
                                "    writeInterval: 0.01\n";

DictionaryEditor editor()
{
    return DictionaryEditor::fromString(controlDict, "system/controlDict");
}

} // namespace

TEST(DictionaryEditor, PrintsEntriesNestedAndWhole)
{
    const auto e = editor();
    EXPECT_EQ(e.entry("endTime"), "0.5");
    EXPECT_EQ(e.entry("title"), "dam break");
    EXPECT_EQ(e.entry("functions/front/type"), "surgeFront");
    EXPECT_NE(e.entry("functions/front").find("writeInterval: 0.01"), std::string::npos);
    EXPECT_EQ(e.keywords(""),
              (std::vector<std::string>{"application", "endTime", "deltaT", "title", "gravity", "empty", "functions"}));
    EXPECT_EQ(e.keywords("functions/front"), (std::vector<std::string>{"type", "writeInterval"}));
}

TEST(DictionaryEditor, SetChangesOnlyTheValue)
{
    auto e = editor();
    e.set("endTime", "0.1");
    e.set("functions/front/writeInterval", "0.02");
    e.set("title", "'dam break, finer'");
    e.set("gravity", "[0, -1.62]");
    e.set("empty", "3");
    std::string expected = controlDict;
    const auto replace = [&](const std::string& from, const std::string& to) {
        const auto at = expected.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        expected.replace(at, from.size(), to);
    };
    replace("endTime:     0.5     # s", "endTime:     0.1     # s");
    replace("writeInterval: 0.01", "writeInterval: 0.02");
    replace("'dam break'", "'dam break, finer'");
    replace("[0, -9.81]", "[0, -1.62]");
    replace("empty:\n", "empty: 3\n");
    EXPECT_EQ(e.text(), expected);
    EXPECT_EQ(e.entry("endTime"), "0.1");
    EXPECT_EQ(e.entry("functions/front/writeInterval"), "0.02");
}

TEST(DictionaryEditor, MissingEntriesNameWhatIsThere)
{
    const auto e = editor();
    auto error = errorOf([&] { e.entry("endTmie"); });
    EXPECT_EQ(error.key(), "endTmie");
    EXPECT_NE(error.hint().find("did you mean 'endTime'"), std::string::npos) << error.what();
    error = errorOf([&] { e.entry("functions/front/tpye"); });
    EXPECT_EQ(error.key(), "functions/front/tpye");
    EXPECT_NE(error.hint().find("type, writeInterval"), std::string::npos) << error.what();
    error = errorOf([&] { e.entry("endTime/x"); });
    EXPECT_NE(error.problem().find("not a sub-dictionary"), std::string::npos) << error.what();
    EXPECT_THROW(DictionaryEditor::fromFile("/nonexistent/controlDict", "system/controlDict"), InputError);
}

TEST(DictionaryEditor, RefusesWhatItCannotSetAndKeepsTheText)
{
    auto e = editor();
    auto error = errorOf([&] { e.set("functions/front", "1"); });
    EXPECT_NE(error.problem().find("sub-dictionary"), std::string::npos) << error.what();
    error = errorOf([&] { e.set("endTime", "[1, 2"); });
    EXPECT_NE(error.problem().find("not valid YAML"), std::string::npos) << error.what();
    // A value that would read back as something else there (": " starts a mapping).
    error = errorOf([&] { e.set("deltaT", "a: b"); });
    EXPECT_EQ(error.key(), "deltaT");
    EXPECT_EQ(e.text(), controlDict);
}
