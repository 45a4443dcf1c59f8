#include "formats/TimeName.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& name)
{
    const fs::path dir = fs::temp_directory_path() / ("marea-test-timeName-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

} // namespace

TEST(TimeName, OpenFoamNames)
{
    EXPECT_EQ(marea::timeName(0.0, 6), "0");
    EXPECT_EQ(marea::timeName(-0.0, 6), "0");
    EXPECT_EQ(marea::timeName(0.05, 6), "0.05");
    EXPECT_EQ(marea::timeName(0.1, 6), "0.1");
    EXPECT_EQ(marea::timeName(0.1 + 0.2, 6), "0.3");
    EXPECT_EQ(marea::timeName(6.2, 6), "6.2");
    EXPECT_EQ(marea::timeName(1e-5, 6), "1e-05");
    EXPECT_EQ(marea::timeName(100.0, 6), "100");
    EXPECT_EQ(marea::timeName(1.5, 6), "1.5");
    EXPECT_EQ(marea::timeName(0.123456789, 6), "0.123457");
    EXPECT_EQ(marea::timeName(1234567.0, 6), "1.23457e+06");
}

TEST(TimeName, PrecisionDecidesWhatDiffers)
{
    // At 3 digits two nearby times share a name; at 6 they do not.
    EXPECT_EQ(marea::timeName(0.1001, 3), "0.1");
    EXPECT_EQ(marea::timeName(0.1001, 6), "0.1001");
    EXPECT_EQ(marea::timeName(0.1 + 0.2, 17), "0.30000000000000004");
}

TEST(TimeName, RejectsBadInput)
{
    EXPECT_THROW(marea::timeName(1.0, 0), std::invalid_argument);
    EXPECT_THROW(marea::timeName(1.0, 18), std::invalid_argument);
    EXPECT_THROW(marea::timeName(std::numeric_limits<double>::quiet_NaN(), 6), std::invalid_argument);
}

TEST(TimeName, ParseTimeName)
{
    EXPECT_EQ(marea::parseTimeName("0.05"), 0.05);
    EXPECT_EQ(marea::parseTimeName("1e-05"), 1e-5);
    EXPECT_EQ(marea::parseTimeName("0"), 0.0);
    EXPECT_FALSE(marea::parseTimeName(""));
    EXPECT_FALSE(marea::parseTimeName("0.05x"));
    EXPECT_FALSE(marea::parseTimeName("+1"));
    EXPECT_FALSE(marea::parseTimeName(" 1"));
    EXPECT_FALSE(marea::parseTimeName("inf"));
    EXPECT_FALSE(marea::parseTimeName("nan"));
    EXPECT_FALSE(marea::parseTimeName("constant"));
}

TEST(TimeName, ListTimeDirectoriesIgnoresWhatIsNotATime)
{
    const fs::path dir = freshDir("list");
    for (const char* name : {"0", "0.1", "0.05", "1e-05", "6.2", "constant", "system", ".0.15.writing", "0.2.orig",
                             "postProcessing", "inf", "nan"}) {
        fs::create_directory(dir / name);
    }
    std::ofstream(dir / "0.3") << "a file, not a directory\n";

    const auto times = marea::listTimeDirectories(dir);
    ASSERT_EQ(times.size(), 5u);
    EXPECT_EQ(times[0].second, "0");
    EXPECT_EQ(times[1].second, "1e-05");
    EXPECT_EQ(times[2].second, "0.05");
    EXPECT_EQ(times[3].second, "0.1");
    EXPECT_EQ(times[4].second, "6.2");
    EXPECT_EQ(times[3].first, 0.1);

    const auto latest = marea::latestTime(dir);
    ASSERT_TRUE(latest);
    EXPECT_EQ(latest->second, "6.2");
    EXPECT_EQ(latest->first, 6.2);
    fs::remove_all(dir);
}

TEST(TimeName, EmptyOrMissingCaseHasNoTimes)
{
    const fs::path dir = freshDir("empty");
    EXPECT_TRUE(marea::listTimeDirectories(dir).empty());
    EXPECT_FALSE(marea::latestTime(dir));
    EXPECT_TRUE(marea::listTimeDirectories(dir / "missing").empty());
    fs::remove_all(dir);
}
