// Rules checked against the CLARC robot profile: the paper's figures pass,
// and each bad case gives its located diagnostic.
#include <algorithm>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "rules/checker.h"
#include "rules/reader.h"
#include "usecase/robot_profile.h"

namespace optio::rules {
namespace {

using testing::fixture;

const usecase::RobotProfile& clarc() {
    static const usecase::RobotProfile profile = [] {
        auto result = usecase::read_robot_profile(testing::clarc_folder());
        if (!result.ok()) throw std::runtime_error(format_diagnostics(result.diagnostics()));
        return result.value();
    }();
    return profile;
}

DiagnosticList check_file(const std::string& name) {
    auto rules = read_rules_file(fixture(name));
    if (!rules.ok()) throw std::runtime_error(format_diagnostics(rules.diagnostics()));
    return usecase::check_rules(rules.value(), clarc());
}

std::vector<std::string> codes(const DiagnosticList& list, Severity severity) {
    std::vector<std::string> out;
    for (const auto& d : list)
        if (d.severity == severity) out.push_back(d.code);
    return out;
}

TEST(RulesChecker, PaperFiguresFitClarc) {
    for (const char* name :
         {"figure11_paper.rules", "figure7_paper.rules", "figure8_paper.rules", "rules_ok_superset.rules"}) {
        DiagnosticList list = check_file(name);
        EXPECT_FALSE(list.has_errors()) << name << "\n" << format_diagnostics(list);
        EXPECT_FALSE(list.has_warnings()) << name << "\n" << format_diagnostics(list);
    }
}

TEST(RulesChecker, UnusedCatalogueEntriesAreInfosAtTheirRow) {
    DiagnosticList list = check_file("figure11_paper.rules");
    auto find = [&](const std::string& code, const std::string& element) -> const Diagnostic* {
        auto it = std::find_if(list.begin(), list.end(),
                               [&](const Diagnostic& d) { return d.code == code && d.element == element; });
        return it == list.end() ? nullptr : &*it;
    };
    const Diagnostic* videocall = find("profile.unused-low-action", "start_videocall");
    ASSERT_NE(videocall, nullptr);
    EXPECT_EQ(videocall->severity, Severity::info);
    EXPECT_EQ(videocall->span.to_string(), testing::clarc_folder() + "/LowActions.csv:10:1");
    EXPECT_EQ(find("profile.unused-low-action", "move"), nullptr);
    EXPECT_EQ(find("profile.unused-low-action", "playSound"), nullptr);
    ASSERT_NE(find("profile.unused-speech-type", "bye"), nullptr);
    EXPECT_EQ(find("profile.unused-speech-type", "rest"), nullptr);
    EXPECT_NE(find("profile.unused-variable", "battery_level"), nullptr);
    EXPECT_NE(find("profile.unused-animation", "wave"), nullptr);
}

TEST(RulesChecker, DynamicSpeechArgumentsSilenceUnusedSpeechInfos) {
    DiagnosticList list = check_file("figure7_paper.rules");  // say(?speech)
    std::vector<std::string> infos = codes(list, Severity::info);
    EXPECT_EQ(std::count(infos.begin(), infos.end(), "profile.unused-speech-type"), 0);
    EXPECT_EQ(std::count(infos.begin(), infos.end(), "profile.unused-low-action"), 14);
}

TEST(RulesChecker, ShadowedVariantIsAWarning) {
    auto rules = read_rules(
        "High: move(a, b), $b is base\nLows: move($b)\nHigh: move(x, y), $b is base\nLows: stop()\n",
        "s.rules");
    // The second variant names $b, which is not its parameter: the reader refuses it.
    ASSERT_FALSE(rules.ok());
    auto same = read_rules(
        "High: move(a, b), $b is base\nLows: move($b)\nHigh: MOVE(a, b), $b is base\nLows: stop()\n",
        "s.rules");
    ASSERT_TRUE(same.ok());
    DiagnosticList list = usecase::check_rules(same.value(), clarc());
    EXPECT_EQ(codes(list, Severity::warning), (std::vector<std::string>{"rules.shadowed-variant"}));
    EXPECT_FALSE(list.has_errors());
}

TEST(RulesChecker, PlanContextBindingsWhenKnown) {
    auto rules = read_rules_file(fixture("figure8_paper.rules"));
    ASSERT_TRUE(rules.ok());
    CheckOptions unknown;  // no bindings given: $patient is left to run time
    EXPECT_FALSE(check_rules(rules.value(), clarc().catalogue, unknown).has_errors());
    CheckOptions known;
    known.bindings = std::vector<std::string>{"patient", "point"};
    EXPECT_FALSE(check_rules(rules.value(), clarc().catalogue, known).has_errors());
    known.bindings = std::vector<std::string>{"patients", "point"};
    DiagnosticList list = check_rules(rules.value(), clarc().catalogue, known);
    ASSERT_EQ(list.error_count(), 1u) << format_diagnostics(list);
    const Diagnostic& d = list.items()[0];
    EXPECT_EQ(d.code, "rules.unbound-parameter");
    EXPECT_EQ(d.span.to_string(), fixture("figure8_paper.rules") + ":2:21");
    EXPECT_EQ(d.notes.at(0), "did you mean 'patients'?");
}

using testing::BadCase;

class RulesCheckerBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(RulesCheckerBadInput, GivesLocatedDiagnostic) {
    const BadCase& c = GetParam();
    DiagnosticList list = check_file(c.file);
    std::vector<Diagnostic> errors;
    for (const auto& d : list)
        if (d.severity == Severity::error) errors.push_back(d);
    ASSERT_EQ(errors.size(), 1u) << format_diagnostics(list);
    testing::expect_located(errors[0], c);
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, RulesCheckerBadInput,
    ::testing::Values(
        BadCase{"rules_error_unknown_low_action.rules", "rules.unknown-low-action", 2, 7,
                "no low-level action 'mov'", "did you mean 'move'?"},
        BadCase{"rules_error_low_action_arity.rules", "rules.low-action-arity", 3, 9,
                "'move' takes 1 argument(s), given 2", ""},
        BadCase{"rules_error_unknown_speech_type.rules", "rules.unknown-speech-type", 2, 11, "'menus'",
                "did you mean 'menu'?"},
        BadCase{"rules_error_unknown_animation.rules", "rules.unknown-animation", 2, 22, "'dance'", ""},
        BadCase{"rules_error_unknown_variable.rules", "rules.unknown-variable", 1, 5, "'call_canceled'",
                "did you mean 'call_cancelled'?"},
        BadCase{"rules_error_value_type_bool.rules", "rules.value-type-mismatch", 1, 24,
                "'yes' is not a value of 'call_cancelled' (bool)", ""},
        BadCase{"rules_error_value_type_enum.rules", "rules.value-type-mismatch", 1, 21,
                "'sleeping' is not a value of 'robot_state'", ""},
        BadCase{"rules_error_value_type_int.rules", "rules.value-type-mismatch", 1, 22, "'low'", ""},
        BadCase{"rules_error_ordering_on_bool.rules", "rules.bad-comparison", 1, 5, "'<' needs a number", ""},
        BadCase{"rules_error_numeric_effect_from_string.rules", "rules.value-type-mismatch", 2, 26,
                "'set' needs a number, but 'current_location' is string", ""}),
    [](const auto& case_info) { return testing::case_name(case_info.param); });

}  // namespace
}  // namespace optio::rules
