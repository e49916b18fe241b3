// The schedule_reader and service_config fuzz targets' properties
// (fuzz/service_yaml_properties.h) on every seed and saved crash input, and on
// the inputs that broke them.
#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "fuzz_inputs.h"
#include "service/config.h"
#include "service/schedule.h"
#include "service_yaml_properties.h"

namespace {

using optio::testing::FUZZ_DIR;
using Property = std::string (*)(std::string_view);

// Every seed of fuzz/corpus/<target>/ (at least `seeds` of them) and every input of
// fuzz/regressions/<target>/ keeps the target's properties.
void expect_properties_hold(const char* target, Property property, std::size_t seeds) {
    EXPECT_GE(optio::testing::fuzz_inputs(FUZZ_DIR / "corpus" / target).size(), seeds);
    for (const char* folder : {"corpus", "regressions"})
        for (const auto& input : optio::testing::fuzz_inputs(FUZZ_DIR / folder / target))
            EXPECT_EQ(property(optio::testing::fuzz_input_bytes(input)), "") << input;
}

TEST(FuzzScheduleReader, SeedsAndSavedCrashInputsKeepEveryProperty) {
    expect_properties_hold("schedule_reader", optio::service::fuzzing::schedule_problem, 30);
}

TEST(FuzzServiceConfig, SeedsAndSavedCrashInputsKeepEveryProperty) {
    expect_properties_hold("service_config", optio::service::fuzzing::service_config_problem, 20);
}

// Caught by the service_config property: the condition's error held "FILE:LINE:COL" as its
// file name, with no line, so the studio and the API could not place it.
TEST(FuzzServiceConfig, AnIdleConditionThatDoesNotReadIsRefusedAtItsPlace) {
    const std::string text = "idle:\n  usecase: charge\n  when: battery_level ~ 20\n";
    EXPECT_EQ(optio::service::fuzzing::service_config_problem(text), "");
    const auto read = optio::service::parse_service_config(text, "home/service.yaml");
    ASSERT_FALSE(read.ok());
    const auto& refusal = read.diagnostics().items().front();
    EXPECT_EQ(refusal.code, "service.bad-condition");
    EXPECT_EQ(refusal.span.file, "home/service.yaml");
    EXPECT_EQ(refusal.span.line, 3u);
    EXPECT_EQ(refusal.span.column, 9u);
    EXPECT_EQ(refusal.span.to_string(), "home/service.yaml:3:9");
}

// Caught by the schedule_reader property: a text field that is not UTF-8 (a label saved in
// Latin-1) read, but the writer escaped it, so the schedule changed when the API rewrote it.
TEST(FuzzScheduleReader, ATextThatIsNotUtf8IsRefusedAtItsPlace) {
    const std::string text =
        "entries:\n  - {id: far, usecase: announcer, label: \"medicaci\xf3n\", at: \"12:30\"}\n";
    EXPECT_EQ(optio::service::fuzzing::schedule_problem(text), "");
    const auto read = optio::service::parse_schedule(text, "home/schedule.yaml");
    ASSERT_FALSE(read.ok());
    const auto& refusal = read.diagnostics().items().front();
    EXPECT_EQ(refusal.code, "schedule.bad-text");
    EXPECT_EQ(refusal.span.to_string(), "home/schedule.yaml:2:42");
    // The same label in UTF-8 reads.
    EXPECT_TRUE(
        optio::service::parse_schedule(
            "entries:\n  - {id: far, usecase: announcer, label: \"medicaci\xc3\xb3n\", at: \"12:30\"}\n",
            "home/schedule.yaml")
            .ok());
}

// A service.yaml label that is not UTF-8 reached JSON answers, MQTT and the store, whose
// writers threw on it: it is refused where it is written.
TEST(FuzzServiceConfig, ALabelThatIsNotUtf8IsRefusedAtItsPlace) {
    const std::string text = "usecases:\n  reminder: {priority: 2, label: \"medicaci\xf3n\"}\n";
    EXPECT_EQ(optio::service::fuzzing::service_config_problem(text), "");
    const auto read = optio::service::parse_service_config(text, "home/service.yaml");
    ASSERT_FALSE(read.ok());
    const auto& refusal = read.diagnostics().items().front();
    EXPECT_EQ(refusal.code, "service.config-shape");
    EXPECT_EQ(refusal.span.file, "home/service.yaml");
    EXPECT_EQ(refusal.span.line, 2u);
    EXPECT_NE(refusal.message.find("not UTF-8"), std::string::npos) << refusal.message;
    EXPECT_TRUE(
        optio::service::parse_service_config(
            "usecases:\n  reminder: {priority: 2, label: \"medicaci\xc3\xb3n\"}\n", "home/service.yaml")
            .ok());
}

}  // namespace
