// The rule runtime: variant selection, string building, speech rotation and
// low-to-high evaluation, on the paper's rules and the CLARC robot profile.
#include <gtest/gtest.h>

#include "fixtures.h"
#include "rules/reader.h"
#include "rules/runtime.h"
#include "usecase/robot_profile.h"

namespace optio::rules {
namespace {

using testing::fixture;

const Catalogue& clarc() {
    static const Catalogue catalogue = [] {
        auto profile = usecase::read_robot_profile(testing::clarc_folder());
        if (!profile.ok()) throw std::runtime_error(format_diagnostics(profile.diagnostics()));
        return profile->catalogue;
    }();
    return catalogue;
}

RuleSet rules_from(const std::string& file) {
    auto result = read_rules_file(fixture(file));
    if (!result.ok()) throw std::runtime_error(format_diagnostics(result.diagnostics()));
    return result.value();
}

RuleSet rules_text(std::string_view text) {
    auto result = read_rules(text, "inline.rules");
    if (!result.ok()) throw std::runtime_error(format_diagnostics(result.diagnostics()));
    return result.value();
}

std::vector<std::string> commands(const Expansion& expansion) {
    std::vector<std::string> out;
    for (const auto& command : expansion.commands) out.push_back(to_string(command));
    return out;
}

std::string speech_text(const std::string& id) {
    const SpeechEntry* entry = clarc().find_speech_id(id);
    if (!entry) throw std::runtime_error("no speech " + id);
    return entry->text;
}

TEST(RulesRuntime, Figure11MoveToChargingBaseSaysRest) {
    RuleSet rules = rules_from("figure11_paper.rules");
    SpeechRotation rotation;
    auto away = expand(rules, {"move", {"charging_base", "hall_announce"}}, clarc(), rotation);
    ASSERT_TRUE(away.ok()) << format_diagnostics(away.diagnostics());
    EXPECT_EQ(away->rule, 0u);
    EXPECT_EQ(commands(*away),
              (std::vector<std::string>{"print(\"MOVE TO hall_announce\")", "move(\"hall_announce\")"}));

    auto home = expand(rules, {"move", {"hall_announce", "charging_base"}}, clarc(), rotation);
    ASSERT_TRUE(home.ok());
    EXPECT_EQ(home->rule, 1u);
    ASSERT_EQ(home->commands.size(), 3u);
    EXPECT_EQ(home->commands[0], (Command{"print", {"MOVE TO charging_base"}}));
    EXPECT_EQ(home->commands[1], (Command{"say", {speech_text("rest_1")}}));
    EXPECT_EQ(home->commands[2], (Command{"move", {"charging_base"}}));
}

TEST(RulesRuntime, Figure10PlanExpandsToFigure11Commands) {
    RuleSet rules = rules_from("figure11_paper.rules");
    SpeechRotation rotation;
    // The plan of Figure 10, as the planner prints it (upper case).
    std::vector<GroundAction> plan = {{"MOVE", {"CHARGING_BASE", "HALL_ANNOUNCE"}},
                                      {"PLAY_SOUND", {"HALL_ANNOUNCE"}},
                                      {"SAY_MENU", {"HALL_ANNOUNCE"}},
                                      {"MOVE", {"HALL_ANNOUNCE", "CHARGING_BASE"}}};
    std::vector<Command> sent;
    for (const auto& step : plan) {
        auto expansion = expand(rules, step, clarc(), rotation);
        ASSERT_TRUE(expansion.ok()) << format_diagnostics(expansion.diagnostics());
        sent.insert(sent.end(), expansion->commands.begin(), expansion->commands.end());
    }
    std::vector<Command> expected = {{"print", {"MOVE TO HALL_ANNOUNCE"}},
                                     {"move", {"HALL_ANNOUNCE"}},
                                     {"print", {"PLAY_SOUND"}},
                                     {"playSound", {}},
                                     {"print", {"SAY_MENU HALL_ANNOUNCE"}},
                                     {"say", {speech_text("menu_1")}},
                                     {"print", {"MOVE TO CHARGING_BASE"}},
                                     {"say", {speech_text("rest_1")}},
                                     {"move", {"CHARGING_BASE"}}};
    EXPECT_EQ(sent, expected);
}

TEST(RulesRuntime, SpeechRotatesDeterministicallyPerType) {
    RuleSet rules = rules_from("figure11_paper.rules");
    SpeechRotation rotation;
    std::vector<std::string> rest, menu;
    for (int i = 0; i < 3; ++i) {
        auto home = expand(rules, {"move", {"hall_announce", "charging_base"}}, clarc(), rotation);
        ASSERT_TRUE(home.ok());
        rest.push_back(home->commands[1].args[0]);
        auto said = expand(rules, {"say_menu", {"hall_announce"}}, clarc(), rotation);
        ASSERT_TRUE(said.ok());
        menu.push_back(said->commands[1].args[0]);
    }
    EXPECT_EQ(rest, (std::vector<std::string>{speech_text("rest_1"), speech_text("rest_2"),
                                              speech_text("rest_1")}));
    EXPECT_EQ(menu, (std::vector<std::string>{speech_text("menu_1"), speech_text("menu_2"),
                                              speech_text("menu_1")}));
    // A fresh rotation starts again at the first text: runs are reproducible.
    SpeechRotation fresh;
    EXPECT_EQ(fresh.next(clarc(), "rest"), speech_text("rest_1"));
    EXPECT_EQ(fresh.next(clarc(), "no_such_type"), std::nullopt);
}

TEST(RulesRuntime, SpeechIdsAndFreeTextPassThrough) {
    RuleSet rules = rules_text("High: talk()\nLows: say(rest_2) say(\"Hello there\") print(\"rest\")\n");
    SpeechRotation rotation;
    auto result = expand(rules, {"talk", {}}, clarc(), rotation);
    ASSERT_TRUE(result.ok());
    EXPECT_EQ(result->commands[0].args[0], speech_text("rest_2"));  // an id gives its text
    EXPECT_EQ(result->commands[1].args[0], "Hello there");  // neither type nor id: the utterance itself
    EXPECT_EQ(result->commands[2].args[0], "rest");         // print takes text: no resolution
    EXPECT_EQ(rotation.next(clarc(), "rest"), speech_text("rest_1"));  // ids do not advance the rotation
}

TEST(RulesRuntime, Figure7SubtitlesShowWhatIsSaid) {
    RuleSet rules = rules_from("figure7_paper.rules");
    SpeechRotation rotation;
    auto first = expand(rules, {"say", {"follow_me"}}, clarc(), rotation);
    ASSERT_TRUE(first.ok()) << format_diagnostics(first.diagnostics());
    EXPECT_EQ(commands(*first),
              (std::vector<std::string>{"play_sound()", "show_subtitles(\"Please follow me.\")",
                                        "say(\"Please follow me.\")"}));
    auto second = expand(rules, {"say", {"follow_me"}}, clarc(), rotation);
    ASSERT_TRUE(second.ok());
    EXPECT_EQ(second->commands[1].args[0], speech_text("follow_me_2"));
    EXPECT_EQ(second->commands[2].args[0], speech_text("follow_me_2"));
}

TEST(RulesRuntime, MostSpecificVariantWinsTiesGoToFileOrder) {
    RuleSet rules = rules_text(
        "High: go(a, b)\nLows: print(\"plain\")\n"
        "High: go(a, b), $b is base\nLows: print(\"to base\")\n"
        "High: go(a, b), $a is hall\nLows: print(\"from hall\")\n"
        "High: go(a, b), $a is hall, $b is base\nLows: print(\"hall to base\")\n"
        "High: go(a, b), $b is not base\nLows: print(\"not to base\")\n"
        "High: go(a)\nLows: print(\"one argument\")\n");
    auto pick = [&](std::vector<std::string> args) -> std::string {
        auto index = select_variant(rules, {"go", std::move(args)});
        if (!index) return "none";
        return rules.high_to_low[*index].lows[0].args[0].terms[0].literal.text;
    };
    EXPECT_EQ(pick({"hall", "base"}), "hall to base");
    EXPECT_EQ(pick({"room", "base"}), "to base");
    EXPECT_EQ(pick({"hall", "room"}), "from hall");  // tie with "not to base": written first wins
    EXPECT_EQ(pick({"room", "room"}), "not to base");
    EXPECT_EQ(pick({"HALL", "BASE"}), "hall to base");  // PDDL names are case-insensitive
    EXPECT_EQ(pick({"x"}), "one argument");
    EXPECT_EQ(pick({"x", "y", "z"}), "none");
}

TEST(RulesRuntime, NoRuleIsAnError) {
    RuleSet rules = rules_from("figure11_paper.rules");
    SpeechRotation rotation;
    auto result = expand(rules, {"move", {"a"}}, clarc(), rotation);
    ASSERT_FALSE(result.ok());
    const Diagnostic& d = result.diagnostics().items()[0];
    EXPECT_EQ(d.code, "rules.no-rule-for-action");
    EXPECT_EQ(d.element, "move");
    EXPECT_EQ(d.message, "no high-to-low rule applies to 'move(a)'");
    ASSERT_EQ(d.notes.size(), 1u);
    auto unknown = expand(rules, {"dance", {}}, clarc(), rotation);
    ASSERT_FALSE(unknown.ok());
    EXPECT_TRUE(unknown.diagnostics().items()[0].notes.empty());
}

// ------------------------------------------------------------------ low to high

TEST(RulesRuntime, Figure8CallCancelledAddsFactForBoundPatient) {
    RuleSet rules = rules_from("figure8_paper.rules");
    Environment environment;
    environment.bindings["patient"] = "patient01";
    auto result = observe(rules, {"call_cancelled", "true"}, clarc(), environment);
    ASSERT_TRUE(result.ok()) << format_diagnostics(result.diagnostics());
    ASSERT_EQ(result->facts.size(), 1u);
    EXPECT_EQ(result->facts[0], (FactChange{true, "call_cancelled", {"patient01"}, Target::state}));
    EXPECT_EQ(result->fired, (std::vector<std::size_t>{0}));
    EXPECT_TRUE(result->functions.empty());

    auto no = observe(rules, {"call_cancelled", "false"}, clarc(), environment);
    ASSERT_TRUE(no.ok());
    EXPECT_TRUE(no->facts.empty());
    // Booleans are case-insensitive, as robots send True/true/TRUE.
    auto upper = observe(rules, {"call_cancelled", "TRUE"}, clarc(), environment);
    ASSERT_TRUE(upper.ok());
    EXPECT_EQ(upper->facts.size(), 1u);
}

TEST(RulesRuntime, RepeatedValueFiresNothingUnlessAsked) {
    RuleSet rules = rules_from("figure8_paper.rules");
    Environment environment;
    environment.bindings["patient"] = "patient01";
    environment.variables["call_cancelled"] = "true";
    auto repeated = observe(rules, {"call_cancelled", "true"}, clarc(), environment);
    ASSERT_TRUE(repeated.ok());
    EXPECT_TRUE(repeated->facts.empty());
    EXPECT_TRUE(repeated->fired.empty());
    environment.only_on_change = false;
    auto level = observe(rules, {"call_cancelled", "true"}, clarc(), environment);
    ASSERT_TRUE(level.ok());
    EXPECT_EQ(level->facts.size(), 1u);
}

TEST(RulesRuntime, NumericConditionsAndFunctionChanges) {
    RuleSet rules = rules_from("rules_ok_superset.rules");
    Environment environment;
    environment.bindings["patient"] = "patient01";
    auto low = observe(rules, {"battery_level", "15"}, clarc(), environment);
    ASSERT_TRUE(low.ok()) << format_diagnostics(low.diagnostics());
    EXPECT_EQ(low->fired, (std::vector<std::size_t>{0}));
    EXPECT_EQ(low->facts, (std::vector<FactChange>{{true, "low_battery", {}, Target::state}}));
    ASSERT_EQ(low->functions.size(), 1u);
    EXPECT_EQ(low->functions[0], (FunctionChange{EffectKind::set, "battery", {}, 15.0, Target::state}));

    environment.variables["battery_level"] = "15";
    auto high = observe(rules, {"battery_level", "20"}, clarc(), environment);
    ASSERT_TRUE(high.ok());
    EXPECT_EQ(high->fired, (std::vector<std::size_t>{1}));
    EXPECT_EQ(high->facts, (std::vector<FactChange>{{false, "low_battery", {}, Target::state}}));

    auto finished = observe(rules, {"call_finished", "true"}, clarc(), environment);
    ASSERT_TRUE(finished.ok());
    EXPECT_EQ(finished->functions,
              (std::vector<FunctionChange>{{EffectKind::decrease, "pending_calls", {}, 1.0, Target::state}}));
    EXPECT_EQ(finished->facts, (std::vector<FactChange>{{false, "calling", {"patient01"}, Target::state},
                                                        {true, "call_done", {"patient01"}, Target::goal}}));
}

TEST(RulesRuntime, ConditionsOnSeveralVariables) {
    RuleSet rules = rules_from("rules_ok_superset.rules");
    Environment environment;
    environment.bindings["patient"] = "patient02";
    // robot_state unknown: the rule on person_detected and robot_state does not fire.
    auto unknown = observe(rules, {"person_detected", "true"}, clarc(), environment);
    ASSERT_TRUE(unknown.ok());
    EXPECT_TRUE(unknown->fired.empty());
    environment.variables["robot_state"] = "idle";
    auto known = observe(rules, {"person_detected", "true"}, clarc(), environment);
    ASSERT_TRUE(known.ok());
    EXPECT_EQ(known->fired, (std::vector<std::size_t>{2}));
    EXPECT_EQ(known->facts,
              (std::vector<FactChange>{{true, "person_detected", {"patient02"}, Target::state}}));
    EXPECT_EQ(known->functions,
              (std::vector<FunctionChange>{{EffectKind::increase, "detections", {}, 1.0, Target::state}}));
    // The update of robot_state itself also triggers it (it mentions robot_state).
    environment.variables["person_detected"] = "true";
    environment.variables["robot_state"] = "moving";
    auto other = observe(rules, {"robot_state", "idle"}, clarc(), environment);
    ASSERT_TRUE(other.ok());
    EXPECT_EQ(other->fired, (std::vector<std::size_t>{2, 4}));
}

TEST(RulesRuntime, BadUpdatesAreDiagnosedNotApplied) {
    RuleSet rules = rules_from("figure8_paper.rules");
    Environment environment;
    auto unknown = observe(rules, {"call_canceled", "true"}, clarc(), environment);
    ASSERT_FALSE(unknown.ok());
    EXPECT_EQ(unknown.diagnostics().items()[0].code, "rules.unknown-variable");
    EXPECT_EQ(unknown.diagnostics().items()[0].notes.at(0), "did you mean 'call_cancelled'?");

    auto mismatch = observe(rules, {"call_cancelled", "yes"}, clarc(), environment);
    ASSERT_FALSE(mismatch.ok());
    EXPECT_EQ(mismatch.diagnostics().items()[0].code, "rules.value-type-mismatch");
    EXPECT_EQ(mismatch.diagnostics().items()[0].message, "value 'yes' of 'call_cancelled' is not a bool");

    auto number = observe(rules, {"battery_level", "12.5"}, clarc(), environment);  // int variable
    ASSERT_FALSE(number.ok());
    EXPECT_EQ(number.diagnostics().items()[0].code, "rules.value-type-mismatch");

    auto unbound = observe(rules, {"call_cancelled", "true"}, clarc(), environment);  // no $patient binding
    ASSERT_FALSE(unbound.ok());
    const Diagnostic& d = unbound.diagnostics().items()[0];
    EXPECT_EQ(d.code, "rules.unbound-parameter");
    EXPECT_EQ(d.element, "patient");
    EXPECT_EQ(d.span.line, 2u);
    EXPECT_EQ(d.span.column, 21u);
}

TEST(RulesRuntime, NumericEffectFromVariableMustBeANumber) {
    RuleSet rules = rules_text("If: $person_detected is true\n set(seen, $current_location)\n");
    Environment environment;
    environment.variables["current_location"] = "hall01";
    auto result = observe(rules, {"person_detected", "true"}, clarc(), environment);
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.diagnostics().items()[0].code, "rules.not-a-number");
}

TEST(RulesRuntime, VariableValuesBindBeforePlanContext) {
    RuleSet rules = rules_text("If: $current_location is hall01\n add(robot_at $current_location)\n");
    Environment environment;
    environment.bindings["current_location"] = "ignored";
    auto result = observe(rules, {"current_location", "hall01"}, clarc(), environment);
    ASSERT_TRUE(result.ok());
    EXPECT_EQ(result->facts, (std::vector<FactChange>{{true, "robot_at", {"hall01"}, Target::state}}));
}

}  // namespace
}  // namespace optio::rules
