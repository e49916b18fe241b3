// Scenario inputs that used to be accepted but wrong (issue 17): a duration
// too long for the clock overflowed to 0 ms, and an empty file read as an
// empty scenario. Both are located errors now.
#include <gtest/gtest.h>

#include "robot/sim/scenario.h"

using namespace optio;
using namespace optio::robot;
using namespace optio::robot::sim;

namespace {
const std::string DIR = std::string(OPTIO_SOURCE_DIR) + "/tests/robot/scenarios/";

const Diagnostic& first(const Result<Scenario>& result) {
    return result.diagnostics().items().front();
}
}  // namespace

TEST(ScenarioLimits, ADurationBeyondSevenDaysIsALocatedError) {
    const auto scenario = read_scenario_file(DIR + "scenario_error_duration_overflow.yaml");
    ASSERT_FALSE(scenario.ok());
    EXPECT_EQ(first(scenario).code, "scenario.duration");
    EXPECT_EQ(first(scenario).span.to_string(), DIR + "scenario_error_duration_overflow.yaml:3:9");
    EXPECT_NE(first(scenario).message.find("99999999999999999999s"), std::string::npos);
}

TEST(ScenarioLimits, DurationsAreBoundedNotWrapped) {
    EXPECT_EQ(parse_duration("10080m"), std::optional<Millis>(MAX_DURATION));
    EXPECT_EQ(parse_duration("10081m"), std::nullopt);
    EXPECT_EQ(parse_duration("99999999999999999999s"), std::nullopt);
    EXPECT_EQ(parse_duration("1" + std::string(400, '0')), std::nullopt);  // beyond double range
    EXPECT_EQ(parse_duration("1.5s"), std::optional<Millis>(Millis{1500}));
}

TEST(ScenarioLimits, AnEmptyScenarioFileIsAnError) {
    const auto scenario = read_scenario_file(DIR + "scenario_error_empty.yaml");
    ASSERT_FALSE(scenario.ok());
    EXPECT_EQ(first(scenario).code, "scenario.empty");
    EXPECT_EQ(first(scenario).span.to_string(), DIR + "scenario_error_empty.yaml:1:1");
    // No text at all, in memory, is still "no scenario": the simulator with nothing scripted.
    EXPECT_TRUE(read_scenario("").ok());
}

TEST(ScenarioLimits, TheWorldListsTheValuesOfParameters) {
    const auto scenario = read_scenario_file(DIR + "scenario_ok_world.yaml");
    ASSERT_TRUE(scenario.ok()) << format_diagnostics(scenario.diagnostics());
    EXPECT_EQ(scenario->world.at("point"), (std::set<std::string>{"charging_base", "hall_announce"}));
    EXPECT_EQ(scenario->world.at("patient").size(), 1u);
    const auto bad = read_scenario("world:\n  point: charging_base\n", "w.yaml");
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(first(bad).code, "scenario.world");
    EXPECT_EQ(first(bad).span.to_string(), "w.yaml:2:10");
}
