#include "formats/PvdCollection.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& name)
{
    const fs::path dir = fs::temp_directory_path() / ("marea-test-pvd-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string readText(const fs::path& file)
{
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string dataSet(const std::string& time, int part, const std::string& file)
{
    return "<DataSet timestep=\"" + time + "\" group=\"\" part=\"" + std::to_string(part) + "\" file=\"" + file +
           "\"/>";
}

} // namespace

TEST(PvdCollection, ListsWhatWasAddedInTimeOrder)
{
    const fs::path dir = freshDir("order");
    marea::PvdCollection pvd(dir / "dam.pvd");
    pvd.add(0.1, "0.1", {"fluid.vtp", "walls.vtp"});
    pvd.add(0.05, "0.05", {"fluid.vtp", "walls.vtp"});
    pvd.add(0.15, "0.15", {"fluid.vtp", "walls.vtp"});
    pvd.write();

    ASSERT_EQ(pvd.entries().size(), 3u);
    EXPECT_EQ(pvd.entries()[0].timeName, "0.05");
    EXPECT_EQ(pvd.entries()[2].timeName, "0.15");

    const std::string text = readText(dir / "dam.pvd");
    EXPECT_NE(text.find("<VTKFile type=\"Collection\""), std::string::npos);
    const auto a = text.find(dataSet("0.05", 0, "0.05/fluid.vtp"));
    const auto b = text.find(dataSet("0.05", 1, "0.05/walls.vtp"));
    const auto c = text.find(dataSet("0.1", 0, "0.1/fluid.vtp"));
    const auto d = text.find(dataSet("0.15", 1, "0.15/walls.vtp"));
    ASSERT_NE(a, std::string::npos) << text;
    ASSERT_NE(b, std::string::npos) << text;
    ASSERT_NE(c, std::string::npos) << text;
    ASSERT_NE(d, std::string::npos) << text;
    EXPECT_LT(a, b);
    EXPECT_LT(b, c);
    EXPECT_LT(c, d);
    EXPECT_FALSE(fs::exists(dir / ".dam.pvd.tmp"));
    fs::remove_all(dir);
}

TEST(PvdCollection, SurvivesRemoveAndReplace)
{
    const fs::path dir = freshDir("remove");
    marea::PvdCollection pvd(dir / "dam.pvd");
    pvd.add(0.05, "0.05", {"fluid.vtp", "walls.vtp"});
    pvd.add(0.1, "0.1", {"fluid.vtp", "walls.vtp"});
    pvd.add(0.15, "0.15", {"fluid.vtp", "walls.vtp"});
    pvd.remove("0.05");
    pvd.remove("no such time");
    pvd.add(0.1, "0.1", {"fluid.vtp", "walls.vtp"}); // written again: one entry, not two
    pvd.write();

    ASSERT_EQ(pvd.entries().size(), 2u);
    const std::string text = readText(dir / "dam.pvd");
    EXPECT_EQ(text.find("0.05/"), std::string::npos);
    const auto first = text.find(dataSet("0.1", 0, "0.1/fluid.vtp"));
    ASSERT_NE(first, std::string::npos);
    EXPECT_EQ(text.find(dataSet("0.1", 0, "0.1/fluid.vtp"), first + 1), std::string::npos);
    EXPECT_NE(text.find(dataSet("0.15", 0, "0.15/fluid.vtp")), std::string::npos);
    fs::remove_all(dir);
}

TEST(PvdCollection, ScanRebuildsFromTimeDirectories)
{
    const fs::path dir = freshDir("scan");
    auto touch = [&dir](const std::string& time, const std::string& file) {
        fs::create_directories(dir / time);
        if (!file.empty()) std::ofstream(dir / time / file) << "x";
    };
    touch("0", "U"); // initial fields only: not a write time
    touch("0.1", "fluid.vtp");
    touch("0.1", "walls.vtp");
    touch("0.05", "fluid.vtp");
    touch("0.05", "walls.vtp");
    touch("0.2", "walls.vtp"); // only one part
    touch("constant", "fluid.vtp");
    touch(".0.25.writing", "fluid.vtp");

    const auto pvd = marea::PvdCollection::scan(dir, "dam", {"fluid.vtp", "walls.vtp"});
    EXPECT_EQ(pvd.file(), dir / "dam.pvd");
    ASSERT_EQ(pvd.entries().size(), 3u);
    EXPECT_EQ(pvd.entries()[0].timeName, "0.05");
    EXPECT_EQ(pvd.entries()[1].timeName, "0.1");
    EXPECT_EQ(pvd.entries()[2].timeName, "0.2");
    EXPECT_EQ(pvd.entries()[2].files[0], "");
    EXPECT_EQ(pvd.entries()[2].files[1], "walls.vtp");

    pvd.write();
    const std::string text = readText(dir / "dam.pvd");
    EXPECT_EQ(text.find("0.2/fluid.vtp"), std::string::npos);
    EXPECT_NE(text.find(dataSet("0.2", 1, "0.2/walls.vtp")), std::string::npos);

    // 0 counts once it holds the parts (a run that writes its initial state).
    touch("0", "fluid.vtp");
    touch("0", "walls.vtp");
    const auto again = marea::PvdCollection::scan(dir, "dam", {"fluid.vtp", "walls.vtp"});
    ASSERT_EQ(again.entries().size(), 4u);
    EXPECT_EQ(again.entries()[0].timeName, "0");
    fs::remove_all(dir);
}

TEST(PvdCollection, UnwritableFolderThrowsWithThePath)
{
    const fs::path dir = freshDir("unwritable");
    std::ofstream(dir / "notAFolder") << "x";
    marea::PvdCollection pvd(dir / "notAFolder" / "dam.pvd");
    pvd.add(0.05, "0.05", {"fluid.vtp"});
    try {
        pvd.write();
        FAIL() << "expected std::runtime_error";
    } catch (const std::runtime_error& error) {
        EXPECT_NE(std::string(error.what()).find("notAFolder"), std::string::npos);
    }
    fs::remove_all(dir);
}
