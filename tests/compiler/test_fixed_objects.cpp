// A fixed object (a PDDL constant) on some arrows of an action and a
// parameter on others still gives one action schema: the compiler lifts the
// fixed object for that action instead of reporting conflicting schemas.
#include <gtest/gtest.h>

#include "compiled.h"

namespace optio::compiler {
namespace {

TEST(FixedObjects, ArrowsThatDifferOnlyByAFixedObjectShareOneSchema) {
    auto result = compile_file(
        std::string(OPTIO_SOURCE_DIR) + "/tests/compiler/fixed/usecase_ok_fixed_base_on_some_arrows.yaml",
        testing::clarc());
    ASSERT_TRUE(result.ok()) << format_diagnostics(result.diagnostics());
    EXPECT_FALSE(result.diagnostics().has_errors()) << format_diagnostics(result.diagnostics());
    const auto& domain = result.value().domain;
    ASSERT_EQ(domain.actions.size(), 1u);
    EXPECT_EQ(domain.actions[0].name, "move");
    EXPECT_EQ(domain.actions[0].parameter_count, 2u);
    // charging_base stays a constant of the domain: other actions may still name it.
    bool constant = false;
    for (const auto& c : domain.constants) constant = constant || c.name == "charging_base";
    EXPECT_TRUE(constant);
    const auto task = testing::reread(result.value(), "both_halls");
    // One schema for both arrows: from the base straight to hall2 is a move too.
    EXPECT_EQ(testing::plan_lines(task), (std::vector<std::string>{"0: (MOVE CHARGING_BASE HALL2)"}));
}

}  // namespace
}  // namespace optio::compiler
