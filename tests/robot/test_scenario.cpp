#include <gtest/gtest.h>

#include "robot/sim/scenario.h"

using namespace optio;
using namespace optio::robot;
using namespace optio::robot::sim;

namespace {
const std::string DIR = std::string(OPTIO_SOURCE_DIR) + "/tests/robot/scenarios/";
}

TEST(Scenario, ReadsEveryTriggerAndFault) {
    const auto scenario = read_scenario_file(DIR + "scenario_ok_everything.yaml");
    ASSERT_TRUE(scenario.ok()) << format_diagnostics(scenario.diagnostics());
    EXPECT_EQ(scenario->name, "everything the format offers");
    EXPECT_EQ(scenario->default_duration, Millis{50});
    EXPECT_EQ(scenario->duration_of("move"), Millis{2000});
    EXPECT_EQ(scenario->duration_of("say"), Millis{50});
    ASSERT_EQ(scenario->variables.size(), 2u);
    EXPECT_EQ(scenario->variables[0], (std::pair<std::string, std::string>{"battery_level", "90"}));
    ASSERT_EQ(scenario->events.size(), 6u);
    EXPECT_EQ(scenario->events[0].when.kind, TriggerKind::start);
    EXPECT_EQ(scenario->events[1].when.kind, TriggerKind::at_time);
    EXPECT_EQ(scenario->events[1].when.at, Millis{1500});
    EXPECT_EQ(scenario->events[2].when.kind, TriggerKind::after_command);
    EXPECT_EQ(scenario->events[2].when.command.to_string(), "move(hall_call)");
    EXPECT_EQ(scenario->events[2].when.occurrence, 2);
    EXPECT_EQ(scenario->events[3].when.kind, TriggerKind::during_command);
    EXPECT_EQ(scenario->events[3].when.delay, Millis{10});
    EXPECT_EQ(scenario->events[4].when.fact, "(robot_at hall_call)");
    EXPECT_EQ(scenario->events[4].stuck, std::optional<bool>(true));
    EXPECT_EQ(scenario->events[5].malformed, std::vector<std::string>{"{not json"});
    ASSERT_EQ(scenario->faults.size(), 2u);
    EXPECT_EQ(scenario->faults[0].fail_times, 2);
    EXPECT_EQ(scenario->faults[0].reason, "door closed");
    EXPECT_TRUE(scenario->faults[1].never_answer);
}

TEST(Scenario, UnknownKeyIsLocatedWithSuggestion) {
    const auto scenario = read_scenario_file(DIR + "scenario_error_unknown_key.yaml");
    ASSERT_FALSE(scenario.ok());
    const auto& first = scenario.diagnostics().items().front();
    EXPECT_EQ(first.code, "scenario.unknown-key");
    EXPECT_EQ(first.span.line, 4u);
    EXPECT_EQ(first.span.column, 5u);
    ASSERT_FALSE(first.notes.empty());
    EXPECT_EQ(first.notes.front(), "did you mean 'fail'?");
}

TEST(Scenario, MalformedYamlAndBadValuesAreDiagnosed) {
    const auto broken = read_scenario("events: [", "broken.yaml");
    ASSERT_FALSE(broken.ok());
    EXPECT_EQ(broken.diagnostics().items().front().code, "scenario.yaml-syntax");
    EXPECT_EQ(broken.diagnostics().items().front().span.file, "broken.yaml");

    const auto duration = read_scenario("durations: {move: fast}\n", "d.yaml");
    ASSERT_FALSE(duration.ok());
    EXPECT_EQ(duration.diagnostics().items().front().code, "scenario.duration");
    EXPECT_EQ(duration.diagnostics().items().front().span.line, 1u);

    const auto two_triggers = read_scenario("events:\n  - when: {at: 1s, after: move}\n    set: {a: 1}\n");
    ASSERT_FALSE(two_triggers.ok());
    EXPECT_EQ(two_triggers.diagnostics().items().front().code, "scenario.when");

    const auto pattern = read_scenario("faults:\n  - command: \"move(a\"\n    fail: 1\n");
    ASSERT_FALSE(pattern.ok());
    EXPECT_EQ(pattern.diagnostics().items().front().code, "scenario.command-pattern");

    EXPECT_FALSE(read_scenario_file(DIR + "does_not_exist.yaml").ok());
}

TEST(Scenario, CommandPatternsAndDurations) {
    const auto any_move = CommandPattern::parse("move");
    ASSERT_TRUE(any_move);
    EXPECT_TRUE(any_move->matches(LowCommand{"1", "move", {"hall_call"}}));
    EXPECT_FALSE(any_move->matches(LowCommand{"1", "say", {"rest"}}));
    const auto quoted = CommandPattern::parse(R"(print("MOVE TO, now", x))");
    ASSERT_TRUE(quoted);
    ASSERT_TRUE(quoted->args);
    EXPECT_EQ(*quoted->args, (std::vector<std::string>{"MOVE TO, now", "x"}));
    EXPECT_FALSE(CommandPattern::parse("move(a"));
    EXPECT_FALSE(CommandPattern::parse(""));
    EXPECT_EQ(parse_duration("250ms"), Millis{250});
    EXPECT_EQ(parse_duration("1.5s"), Millis{1500});
    EXPECT_EQ(parse_duration("2m"), Millis{120000});
    EXPECT_EQ(parse_duration("40"), Millis{40});
    EXPECT_FALSE(parse_duration("soon"));
    EXPECT_FALSE(parse_duration("5 hours"));
}
