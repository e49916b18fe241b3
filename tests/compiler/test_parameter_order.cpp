// An edge's `parameters:` sets the order of its action's parameters (the
// studio's reorder): the PDDL action, the plan and the manifest follow it.
#include <gtest/gtest.h>

#include "compiled.h"
#include "usecase/reader.h"
#include "usecase/writer.h"

namespace optio::compiler {
namespace {

const std::string kFixture =
    std::string(OPTIO_SOURCE_DIR) + "/tests/compiler/order/usecase_ok_destination_first.yaml";

TEST(ParameterOrder, TheListedObjectsComeFirstAndThePlanFollows) {
    auto result = compile_file(kFixture, testing::clarc());
    ASSERT_TRUE(result.ok()) << format_diagnostics(result.diagnostics());
    EXPECT_FALSE(result.diagnostics().has_errors()) << format_diagnostics(result.diagnostics());
    const auto* move = result.value().manifest.find_action("move");
    ASSERT_NE(move, nullptr);
    ASSERT_EQ(move->edges.size(), 2u);
    EXPECT_EQ(move->edges[0].arguments, (std::vector<std::string>{"hall_announce", "charging_base"}));
    EXPECT_EQ(move->edges[1].arguments, (std::vector<std::string>{"charging_base", "hall_announce"}));
    const auto task = testing::reread(result.value(), "lunch");
    EXPECT_EQ(
        testing::plan_lines(task),
        (std::vector<std::string>{"0: (MOVE HALL_ANNOUNCE CHARGING_BASE)", "1: (PLAY_SOUND HALL_ANNOUNCE)",
                                  "2: (SAY_MENU HALL_ANNOUNCE)", "3: (MOVE CHARGING_BASE HALL_ANNOUNCE)"}));
}

TEST(ParameterOrder, WithoutTheKeyTheOrderIsFirstAppearance) {
    auto result = compile_file(testing::example("announcer.yaml"), testing::clarc());
    ASSERT_TRUE(result.ok());
    EXPECT_EQ(result.value().manifest.find_action("move")->edges[0].arguments,
              (std::vector<std::string>{"charging_base", "hall_announce"}));
}

TEST(ParameterOrder, TheKeyIsWrittenBackAndAnUnknownObjectIsAnError) {
    auto read = usecase::read_use_case_file(kFixture);
    ASSERT_TRUE(read.ok());
    const std::string text = usecase::write_use_case(*read);
    EXPECT_NE(text.find("    parameters: [hall_announce, charging_base]\n"), std::string::npos) << text;
    std::string wrong = text;
    wrong.replace(wrong.find("[hall_announce, charging_base]"), 30, "[hall_anounce, charging_base]");
    auto bad = compile(*usecase::read_use_case(wrong, "wrong.yaml"), nullptr);
    EXPECT_FALSE(bad.ok());
    bool unknown = false;
    for (const auto& d : bad.diagnostics())
        unknown |= d.code == "usecase.unknown-object" && d.element == "go_to_hall";
    EXPECT_TRUE(unknown) << format_diagnostics(bad.diagnostics());
}

}  // namespace
}  // namespace optio::compiler
