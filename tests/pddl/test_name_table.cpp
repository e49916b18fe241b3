// The reader's flat name index (pddl/reading/name_table.h): case-insensitive
// lookups, short (inline) and long (arena) keys, growth, duplicates.
#include <string>

#include <gtest/gtest.h>

#include "pddl/reading/name_table.h"

using optio::pddl::reading::NameTable;

TEST(NameTable, FindsWhatWasStoredIgnoringAsciiCase) {
    NameTable table;
    EXPECT_FALSE(table.find("robot").has_value());  // empty table
    EXPECT_TRUE(table.emplace("robot-at", 7).second);
    EXPECT_EQ(table.find("robot-at"), 7u);
    EXPECT_EQ(table.find("ROBOT-AT"), 7u);
    EXPECT_EQ(table.find("Robot-At"), 7u);
    EXPECT_FALSE(table.find("robot-a").has_value());
    EXPECT_FALSE(table.find("robot-att").has_value());
    EXPECT_FALSE(table.find("robot_at").has_value());
    // '@' and '[' sit just outside 'A'..'Z': they must not fold onto '`' and '{'.
    EXPECT_TRUE(table.emplace("`x{", 1).second);
    EXPECT_FALSE(table.find("@x[").has_value());
    EXPECT_EQ(table.find("`X{"), 1u);
}

TEST(NameTable, DuplicateKeepsTheFirstId) {
    NameTable table;
    EXPECT_TRUE(table.emplace("loc-x1-y2", 3).second);
    const auto [id, inserted] = table.emplace("LOC-X1-Y2", 9);
    EXPECT_FALSE(inserted);
    EXPECT_EQ(id, 3u);
    EXPECT_EQ(table.size(), 1u);
}

TEST(NameTable, LongKeysDifferingOnlyAfterTheInlineBytes) {
    NameTable table;
    const std::string stem = "a-rather-long-name-of-an-object-";  // 32 bytes: kept in the arena
    EXPECT_TRUE(table.emplace(stem + "one", 1).second);
    EXPECT_TRUE(table.emplace(stem + "two", 2).second);
    EXPECT_TRUE(table.emplace("sixteen-bytes-ab", 3).second);   // exactly inline
    EXPECT_TRUE(table.emplace("seventeen-bytes-a", 4).second);  // first arena size
    EXPECT_EQ(table.find(stem + "ONE"), 1u);
    EXPECT_EQ(table.find(stem + "two"), 2u);
    EXPECT_FALSE(table.find(stem + "six").has_value());
    EXPECT_EQ(table.find("SIXTEEN-BYTES-AB"), 3u);
    EXPECT_EQ(table.find("seventeen-bytes-A"), 4u);
    EXPECT_FALSE(table.find("seventeen-bytes-b").has_value());
    EXPECT_FALSE(table.find("sixteen-bytes-a").has_value());
}

TEST(NameTable, EmptyAndNonAsciiNames) {
    NameTable table;
    EXPECT_TRUE(table.emplace("", 5).second);
    EXPECT_EQ(table.find(""), 5u);
    EXPECT_TRUE(table.emplace("\xc3\x89t\xc3\xa9", 6).second);  // UTF-8 is compared byte for byte
    EXPECT_EQ(table.find("\xc3\x89t\xc3\xa9"), 6u);
    EXPECT_FALSE(table.find("\xc3\xa9t\xc3\xa9").has_value());
    EXPECT_FALSE(table.find("\xe3\x89t\xc3\xa9").has_value());
}

TEST(NameTable, GrowsPastManyThousandNamesAndKeepsEveryId) {
    NameTable table;
    constexpr std::uint32_t COUNT = 50'000;
    for (std::uint32_t i = 0; i < COUNT; ++i) {
        const std::string name = (i % 3 == 0 ? "a-fairly-long-object-name-" : "obj") + std::to_string(i);
        ASSERT_TRUE(table.emplace(name, i).second) << name;
    }
    EXPECT_EQ(table.size(), COUNT);
    for (std::uint32_t i = 0; i < COUNT; ++i) {
        const std::string name = (i % 3 == 0 ? "A-FAIRLY-LONG-OBJECT-NAME-" : "OBJ") + std::to_string(i);
        ASSERT_EQ(table.find(name), i) << name;
    }
    EXPECT_FALSE(table.find("obj50000").has_value());
    table.clear();
    EXPECT_EQ(table.size(), 0u);
    EXPECT_FALSE(table.find("obj1").has_value());
    table.reserve(1000);
    EXPECT_TRUE(table.emplace("obj1", 1).second);
    EXPECT_EQ(table.find("obj1"), 1u);
}
