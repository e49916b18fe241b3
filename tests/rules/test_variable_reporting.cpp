// Event and level variables: the Variables catalogue's optional `report`
// column says whether every report of a variable is evaluated (event) or only
// a change of its value (level, the default).
#include <gtest/gtest.h>

#include "rules/reader.h"
#include "rules/runtime.h"
#include "usecase/robot_profile.h"

namespace optio::rules {
namespace {

usecase::ProfileTexts texts_with(std::string variables) {
    usecase::ProfileTexts texts;
    texts.folder = "mini";
    texts.robot_yaml = "name: mini\n";
    texts.low_actions = "name,parameters\nstop,\n";
    texts.variables = std::move(variables);
    return texts;
}

Catalogue catalogue_of(std::string variables) {
    auto profile = usecase::read_robot_profile(texts_with(std::move(variables)));
    if (!profile.ok()) throw std::runtime_error(format_diagnostics(profile.diagnostics()));
    return profile->catalogue;
}

RuleSet refusal_rules() {
    auto result = read_rules("If: $answer is false\n    increase(refusals, 1)\n", "inline.rules");
    if (!result.ok()) throw std::runtime_error(format_diagnostics(result.diagnostics()));
    return result.value();
}

// Observes `answer = false` twice in a row; returns how many times the rule fired.
int fired_for_two_refusals(const Catalogue& catalogue) {
    const RuleSet rules = refusal_rules();
    Environment environment;
    int fired = 0;
    for (int i = 0; i < 2; ++i) {
        const auto observation = observe(rules, {"answer", "false"}, catalogue, environment);
        if (!observation.ok()) throw std::runtime_error(format_diagnostics(observation.diagnostics()));
        fired += static_cast<int>(observation->fired.size());
        environment.variables["answer"] = "false";
    }
    return fired;
}

TEST(VariableReporting, ColumnReadsEventAndLevel) {
    const auto catalogue = catalogue_of(
        "name,type,description,report\n"
        "answer,bool,A yes/no answer,event\n"
        "battery,int,Charge,level\n"
        "door,bool,Door open,\n"
        "seen,bool,Detection,EVENT\n");
    EXPECT_EQ(catalogue.find_variable("answer")->reporting, Reporting::event);
    EXPECT_EQ(catalogue.find_variable("battery")->reporting, Reporting::level);
    EXPECT_EQ(catalogue.find_variable("door")->reporting, Reporting::level) << "an empty cell is the default";
    EXPECT_EQ(catalogue.find_variable("seen")->reporting, Reporting::event);
}

TEST(VariableReporting, CatalogueWithoutTheColumnReadsAsLevels) {
    const auto catalogue = catalogue_of("name,type,description\nanswer,bool,A yes/no answer\n");
    EXPECT_EQ(catalogue.find_variable("answer")->reporting, Reporting::level);
}

TEST(VariableReporting, UnknownReportIsAnErrorAtItsCellWithSuggestion) {
    const auto profile = usecase::read_robot_profile(
        texts_with("name,type,description,report\nanswer,bool,A yes/no answer,evnt\n"));
    ASSERT_FALSE(profile.ok());
    const auto& first = profile.diagnostics().items().front();
    EXPECT_EQ(first.code, "profile.bad-report");
    EXPECT_EQ(first.span.file, "mini/Variables.csv");
    EXPECT_EQ(first.span.line, 2u);
    EXPECT_EQ(first.message, "unknown report 'evnt' for variable 'answer'");
    ASSERT_EQ(first.notes.size(), 2u);
    EXPECT_EQ(first.notes.back(), "did you mean 'event'?");
}

TEST(VariableReporting, AnEventFiresOnEveryReportALevelOnlyOnChange) {
    EXPECT_EQ(fired_for_two_refusals(catalogue_of("name,type,report\nanswer,bool,event\n")), 2);
    EXPECT_EQ(fired_for_two_refusals(catalogue_of("name,type,report\nanswer,bool,level\n")), 1);
    EXPECT_EQ(fired_for_two_refusals(catalogue_of("name,type\nanswer,bool\n")), 1) << "level is the default";
}

TEST(VariableReporting, ClarcAnswersAndDetectionsAreEvents) {
    auto profile = usecase::read_robot_profile(std::string(OPTIO_SOURCE_DIR) + "/examples/robots/clarc");
    ASSERT_TRUE(profile.ok()) << format_diagnostics(profile.diagnostics());
    EXPECT_EQ(profile->catalogue.find_variable("med_confirmed")->reporting, Reporting::event);
    EXPECT_EQ(profile->catalogue.find_variable("person_detected")->reporting, Reporting::event);
    EXPECT_EQ(profile->catalogue.find_variable("call_cancelled")->reporting, Reporting::level);
}

}  // namespace
}  // namespace optio::rules
