#include "case/TimeSelection.hpp"
#include "core/InputError.hpp"

#include <gtest/gtest.h>

using marea::TimeSelection;

TEST(TimeSelection, TimesRangesAndLists)
{
    EXPECT_TRUE(TimeSelection().contains(123.0));
    const auto s = TimeSelection::parse("0,0.1:0.3,0.5:");
    EXPECT_TRUE(s.contains(0.0));
    EXPECT_TRUE(s.contains(0.1));
    EXPECT_TRUE(s.contains(0.2));
    EXPECT_TRUE(s.contains(0.30000000000000004));
    EXPECT_FALSE(s.contains(0.05));
    EXPECT_FALSE(s.contains(0.4));
    EXPECT_TRUE(s.contains(7.0));
    EXPECT_TRUE(TimeSelection::parse(":0.2").contains(0.0));
    EXPECT_FALSE(TimeSelection::parse(":0.2").contains(0.25));
}

TEST(TimeSelection, BadItemsAreInputErrors)
{
    for (const char* bad : {"", "x", "0.3:0.1", ":", "0.1:y", "1,,2"})
        EXPECT_THROW(TimeSelection::parse(bad), marea::InputError) << bad;
}
