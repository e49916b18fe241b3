#include <gtest/gtest.h>

#include "core/text.h"

namespace optio {
namespace {

TEST(Text, EditDistance) {
    EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
    EXPECT_EQ(edit_distance("", "abc"), 3u);
    EXPECT_EQ(edit_distance("same", "same"), 0u);
    EXPECT_GT(edit_distance("short", "a-much-longer-name", 2), 2u);
}

TEST(Text, ClosestMatchSuggestsNearMissesOnly) {
    const std::vector<std::string> names{"robot-location", "in-hall", "current-patient"};
    EXPECT_EQ(closest_match("robot-locaton", names), "robot-location");
    EXPECT_EQ(closest_match("in-hal", names), "in-hall");
    EXPECT_EQ(closest_match("battery", names), "");
}

TEST(Text, CaseFolding) {
    EXPECT_EQ(to_lower("MOVE Hall_01"), "move hall_01");
    EXPECT_EQ(to_upper("move hall_01"), "MOVE HALL_01");
}

}  // namespace
}  // namespace optio
