// The writer's choice between a plain and a quoted YAML scalar: pinned per
// case so that replacing its matcher keeps the written bytes, and linear on
// long text (a 30,000-character description overflowed std::regex's stack).
#include <string>

#include <gtest/gtest.h>

#include "usecase/reader.h"
#include "usecase/writer.h"

namespace optio::usecase {
namespace {

// The "name: ..." line the writer prints for a use case with this name.
std::string written_name(const std::string& name) {
    UseCase use_case;
    use_case.name = name;
    use_case.robot = "clarc";
    const std::string text = write_use_case(use_case);
    const auto begin = text.find("name: ");
    return text.substr(begin + 6, text.find('\n', begin) - begin - 6);
}

TEST(UseCaseWriterScalars, PlainWhereYamlReadsItBack) {
    EXPECT_EQ(written_name("Announcer"), "Announcer");
    EXPECT_EQ(written_name("robot_at"), "robot_at");
    EXPECT_EQ(written_name("(robot_at charging_base)"), "(robot_at charging_base)");
    EXPECT_EQ(written_name("battery < 10.5 + x*2/3 - y >= z"), "battery < 10.5 + x*2/3 - y >= z");
    EXPECT_EQ(written_name("_x"), "_x");
    EXPECT_EQ(written_name("9am round"), "9am round");
    EXPECT_EQ(written_name("offline"), "offline");  // longer than a reserved word
}

TEST(UseCaseWriterScalars, QuotedWhereYamlWouldReadSomethingElse) {
    EXPECT_EQ(written_name(""), "\"\"");
    EXPECT_EQ(written_name("Yes"), "\"Yes\"");
    EXPECT_EQ(written_name("OFF"), "\"OFF\"");
    EXPECT_EQ(written_name("n"), "\"n\"");
    EXPECT_EQ(written_name("trailing "), "\"trailing \"");
    EXPECT_EQ(written_name("a: b"), "\"a: b\"");
    EXPECT_EQ(written_name("#hash"), "\"#hash\"");
    EXPECT_EQ(written_name("-dash"), "\"-dash\"");
    EXPECT_EQ(written_name(".dot"), "\".dot\"");
    EXPECT_EQ(written_name("say \"hi\""), "\"say \\\"hi\\\"\"");
    EXPECT_EQ(written_name("ünïcode"), "\"ünïcode\"");
    EXPECT_EQ(written_name("tab\there"), "\"tab\\there\"");
}

TEST(UseCaseWriterScalars, LongPlainTextIsWrittenAndReadBack) {
    std::string description;
    while (description.size() < 30000) description += "the robot waits in the hall ";
    description += "end";
    UseCase use_case;
    use_case.name = "long";
    use_case.robot = "clarc";
    use_case.description = description;
    const std::string text = write_use_case(use_case);
    EXPECT_NE(text.find(description + "\n"), std::string::npos);
    EXPECT_EQ(text.find('"'), std::string::npos);  // plain, as before the linear scan
    auto read = read_use_case(text, "long.yaml");
    ASSERT_TRUE(read.ok()) << format_diagnostics(read.diagnostics());
    EXPECT_EQ(read.value().description, description);
    EXPECT_EQ(write_use_case(read.value()), text);
}

}  // namespace
}  // namespace optio::usecase
