// Robot profiles: the CLARC example and a minimal profile read from real
// folders; each bad-input case is a folder overlaying the minimal profile and
// gives its located diagnostic.
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include "usecase/robot_profile.h"

namespace optio::usecase {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

std::string profiles_dir() {
    return std::string(OPTIO_SOURCE_DIR) + "/tests/usecase/robot_profiles";
}

// A scratch copy of profile_ok_minimal with the files of `overlay` on top.
class ScratchProfile {
public:
    explicit ScratchProfile(const std::string& overlay = "") {
        std::random_device seed;
        path_ = fs::temp_directory_path() / ("optio_profile_" + std::to_string(seed()) + "_" + overlay);
        fs::create_directories(path_);
        fs::copy(profiles_dir() + "/profile_ok_minimal", path_,
                 fs::copy_options::overwrite_existing | fs::copy_options::recursive);
        if (!overlay.empty())
            fs::copy(profiles_dir() + "/" + overlay, path_,
                     fs::copy_options::overwrite_existing | fs::copy_options::recursive);
    }
    ~ScratchProfile() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    ScratchProfile(const ScratchProfile&) = delete;
    ScratchProfile& operator=(const ScratchProfile&) = delete;
    [[nodiscard]] std::string path() const { return path_.string(); }
    [[nodiscard]] std::string file(const std::string& name) const { return (path_ / name).string(); }

private:
    fs::path path_;
};

TEST(RobotProfile, ClarcExampleReads) {
    auto result = read_robot_profile(std::string(OPTIO_SOURCE_DIR) + "/examples/robots/clarc");
    ASSERT_TRUE(result.ok()) << format_diagnostics(result.diagnostics());
    const RobotProfile& clarc = result.value();
    EXPECT_EQ(clarc.name, "clarc");
    EXPECT_FALSE(clarc.description.empty());
    EXPECT_EQ(clarc.link.default_timeout, 30s);
    EXPECT_EQ(clarc.link.timeout_for("move"), 180s);
    EXPECT_EQ(clarc.link.timeout_for("playSound"), 30s);
    const auto& catalogue = clarc.catalogue;
    for (const char* action :
         {"move", "say", "playSound", "print", "show_subtitles", "show", "start_videocall",
          "finish_videocall", "detect_person", "identify_person", "play_animation", "stop"})
        EXPECT_NE(catalogue.find_low_action(action), nullptr) << action;
    ASSERT_NE(catalogue.find_low_action("say"), nullptr);
    EXPECT_EQ(catalogue.find_low_action("say")->parameters.at(0).kind, rules::ParameterKind::speech);
    EXPECT_EQ(catalogue.find_low_action("play_animation")->parameters.at(0).kind,
              rules::ParameterKind::animation);
    EXPECT_EQ(catalogue.find_low_action("move")->parameters.at(0).kind, rules::ParameterKind::text);
    EXPECT_TRUE(catalogue.find_low_action("stop")->parameters.empty());
    for (const char* variable : {"call_cancelled", "person_detected", "patient_identified", "call_finished",
                                 "battery_level", "person_left", "disinfected"})
        EXPECT_NE(catalogue.find_variable(variable), nullptr) << variable;
    EXPECT_EQ(catalogue.find_variable("battery_level")->type.kind, rules::ValueType::Kind::integer);
    EXPECT_EQ(rules::to_string(catalogue.find_variable("robot_state")->type),
              "enum(idle|moving|speaking|calling|charging)");
    for (const char* type : {"menu", "rest", "call_patient", "follow_me", "bye", "disinfection"})
        EXPECT_TRUE(catalogue.has_speech_type(type)) << type;
    EXPECT_NE(catalogue.find_animation("wave"), nullptr);
    EXPECT_NE(catalogue.find_animation("nod"), nullptr);
    EXPECT_EQ(catalogue.find_speech_id("menu_1")->text.find("Today's lunch"), 0u);
    EXPECT_TRUE(clarc.files.speech.ends_with("Speech.csv"));
}

TEST(RobotProfile, MinimalProfileDetails) {
    ScratchProfile scratch;
    auto result = read_robot_profile(scratch.path());
    ASSERT_TRUE(result.ok()) << format_diagnostics(result.diagnostics());
    const RobotProfile& mini = result.value();
    EXPECT_EQ(mini.link.default_timeout, 10s);
    EXPECT_EQ(mini.link.timeout_for("move"), 120s);
    EXPECT_EQ(mini.link.timeout_for("say"), 1500ms);
    EXPECT_EQ(mini.link.options.at("mqtt_topic"), "robots/mini");
    const auto* show = mini.catalogue.find_low_action("show");
    ASSERT_NE(show, nullptr);
    ASSERT_EQ(show->parameters.size(), 2u);
    EXPECT_EQ(show->parameters[1].name, "body");
    EXPECT_EQ(mini.catalogue.find_low_action("wave")->parameters.at(0).name, "name");
    EXPECT_EQ(mini.catalogue.find_low_action("wave")->parameters.at(0).kind, rules::ParameterKind::animation);
    EXPECT_EQ(mini.catalogue.find_variable("mode")->type.enumerators,
              (std::vector<std::string>{"idle", "busy"}));
    EXPECT_EQ(mini.catalogue.speech.size(), 2u);
    EXPECT_EQ(mini.catalogue.speech[1].text, "Hi, there");
    EXPECT_TRUE(mini.catalogue.animations.empty());  // optional file absent
    EXPECT_TRUE(mini.files.animations.empty());
    EXPECT_EQ(mini.catalogue.find_variable("battery_level")->span.to_string(),
              scratch.file("Variables.csv") + ":3:1");
}

TEST(RobotProfile, RetriesPerCommandWithADefaultAndABackOff) {
    ProfileTexts texts;
    texts.folder = "studio";
    texts.robot_yaml =
        "name: r\nlink:\n  default_retries: 1\n  retries:\n    move: 3\n  retry_backoff: 250ms\n";
    texts.low_actions = "name,parameters\nmove,point\nsay,speech\n";
    texts.variables = "name,type\nx,int\n";
    auto result = read_robot_profile(texts);
    ASSERT_TRUE(result.ok()) << format_diagnostics(result.diagnostics());
    EXPECT_EQ(result->link.retries_for("move"), 3);
    EXPECT_EQ(result->link.retries_for("say"), 1);
    EXPECT_EQ(result->link.retry_backoff, 250ms);
    texts.robot_yaml = "name: r\n";
    auto defaults = read_robot_profile(texts);
    ASSERT_TRUE(defaults.ok());
    EXPECT_EQ(defaults->link.retries_for("move"), 0);  // the documented default: no retry
    EXPECT_EQ(defaults->link.retry_backoff, 1s);
}

TEST(RobotProfile, FromTextsWithoutFolder) {
    ProfileTexts texts;
    texts.folder = "studio";
    texts.robot_yaml = "name: r\n";
    texts.low_actions = "name,parameters\nstop,\n";
    texts.variables = "name,type\nx,int\n";
    auto result = read_robot_profile(texts);
    ASSERT_TRUE(result.ok()) << format_diagnostics(result.diagnostics());
    EXPECT_EQ(result->link.default_timeout, 30s);  // the documented default
    texts.variables = "name,type\nx,integr\n";
    auto bad = read_robot_profile(texts);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.diagnostics().items()[0].span.to_string(), "studio/Variables.csv:2:3");
    EXPECT_EQ(bad.diagnostics().items()[0].notes.at(1), "did you mean 'integer'?");
}

TEST(RobotProfile, Durations) {
    EXPECT_EQ(parse_duration("30"), 30s);
    EXPECT_EQ(parse_duration("2.5"), 2500ms);
    EXPECT_EQ(parse_duration("250ms"), 250ms);
    EXPECT_EQ(parse_duration("30s"), 30s);
    EXPECT_EQ(parse_duration("2m"), 120s);
    EXPECT_EQ(parse_duration("1min"), 60s);
    EXPECT_EQ(parse_duration(" 3 s "), 3s);
    EXPECT_EQ(parse_duration("-1s"), std::nullopt);
    EXPECT_EQ(parse_duration("soon"), std::nullopt);
    EXPECT_EQ(parse_duration("ms"), std::nullopt);
    EXPECT_EQ(parse_duration("1e300"), std::nullopt);
}

TEST(RobotProfile, ValueTypes) {
    auto type = rules::parse_value_type("enum(a|b|c)");
    ASSERT_TRUE(type);
    EXPECT_TRUE(rules::value_fits(*type, "b"));
    EXPECT_FALSE(rules::value_fits(*type, "B"));
    EXPECT_FALSE(rules::parse_value_type("enum()"));
    EXPECT_FALSE(rules::parse_value_type("enum(a|a)"));
    EXPECT_FALSE(rules::parse_value_type("enum(a"));
    auto integer = rules::parse_value_type("int");
    EXPECT_TRUE(rules::value_fits(*integer, "-42"));
    EXPECT_FALSE(rules::value_fits(*integer, "4.2"));
    auto real = rules::parse_value_type("float");
    EXPECT_TRUE(rules::value_fits(*real, "4.25"));
    EXPECT_FALSE(rules::value_fits(*real, "nan"));
    auto boolean = rules::parse_value_type("Bool");
    EXPECT_TRUE(rules::value_fits(*boolean, "False"));
    EXPECT_FALSE(rules::value_fits(*boolean, "1"));
}

TEST(RobotProfile, MissingFolderAndMissingCatalogue) {
    auto none = read_robot_profile(profiles_dir() + "/no_such_profile");
    ASSERT_FALSE(none.ok());
    EXPECT_EQ(none.diagnostics().items()[0].code, "profile.missing-file");
    ScratchProfile scratch;
    fs::remove(scratch.file("LowActions.csv"));
    auto missing = read_robot_profile(scratch.path());
    ASSERT_FALSE(missing.ok());
    ASSERT_EQ(missing.diagnostics().size(), 1u);
    EXPECT_EQ(missing.diagnostics().items()[0].code, "profile.missing-file");
    EXPECT_EQ(missing.diagnostics().items()[0].span.file, scratch.file("LowActions.csv"));
}

struct BadProfile {
    const char* folder;
    const char* file;
    const char* code;
    std::uint32_t line;
    std::uint32_t column;
    const char* message_part;
};

class RobotProfileBadInput : public ::testing::TestWithParam<BadProfile> {};

TEST_P(RobotProfileBadInput, GivesLocatedDiagnostic) {
    const BadProfile& c = GetParam();
    ScratchProfile scratch(c.folder);
    auto result = read_robot_profile(scratch.path());
    ASSERT_FALSE(result.ok());
    ASSERT_EQ(result.diagnostics().error_count(), 1u) << format_diagnostics(result.diagnostics());
    const Diagnostic& d = result.diagnostics().items()[0];
    EXPECT_EQ(d.code, c.code) << format_diagnostic(d);
    EXPECT_EQ(d.span.to_string(),
              scratch.file(c.file) + ":" + std::to_string(c.line) + ":" + std::to_string(c.column))
        << format_diagnostic(d);
    EXPECT_NE(d.message.find(c.message_part), std::string::npos) << d.message;
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, RobotProfileBadInput,
    ::testing::Values(
        BadProfile{"profile_error_duplicate_key", "robot.yaml", "profile.duplicate-key", 5, 1,
                   "duplicate key 'description'"},
        BadProfile{"profile_error_duplicate_key_nested", "robot.yaml", "profile.duplicate-key", 5, 5,
                   "duplicate key 'move'"},
        BadProfile{"profile_error_unknown_key", "robot.yaml", "profile.unknown-key", 2, 1,
                   "unknown key 'descripton'"},
        BadProfile{"profile_error_yaml_syntax", "robot.yaml", "profile.yaml-syntax", 3, 1, "invalid YAML"},
        BadProfile{"profile_error_bad_duration", "robot.yaml", "profile.bad-duration", 3, 20,
                   "'soon' is not a duration"},
        BadProfile{"profile_error_unknown_command_timeout", "robot.yaml", "profile.unknown-command-timeout",
                   4, 5, "'moves', which is not in LowActions.csv"},
        BadProfile{"profile_error_unknown_command_retries", "robot.yaml", "profile.unknown-command-retries",
                   4, 5, "retries for 'moves', which is not in LowActions.csv"},
        BadProfile{"profile_error_bad_retries", "robot.yaml", "profile.bad-retries", 3, 20,
                   "'11' is not a retry count for 'default_retries': write a whole number from 0 to 10"},
        BadProfile{"profile_error_missing_name", "robot.yaml", "profile.missing-key", 1, 1, "no 'name:'"},
        BadProfile{"profile_error_empty_value", "robot.yaml", "profile.expected-scalar", 2, 1,
                   "'description' has no value"},
        BadProfile{"profile_error_link_not_mapping", "robot.yaml", "profile.expected-mapping", 2, 7,
                   "'link' must be a mapping"},
        BadProfile{"profile_error_empty_yaml", "robot.yaml", "profile.expected-mapping", 1, 1,
                   "robot.yaml must be a mapping"},
        BadProfile{"profile_error_unknown_type", "Variables.csv", "profile.unknown-type", 2, 16,
                   "unknown type 'bolean'"},
        BadProfile{"profile_error_bad_enum", "Variables.csv", "profile.unknown-type", 2, 6,
                   "unknown type 'enum(idle||busy)'"},
        BadProfile{"profile_error_duplicate_entry", "LowActions.csv", "profile.duplicate-entry", 4, 1,
                   "duplicate low-level action 'move'"},
        BadProfile{"profile_error_missing_column", "Variables.csv", "profile.missing-column", 1, 1,
                   "missing column 'type'"},
        BadProfile{"profile_error_bad_parameter_kind", "LowActions.csv", "profile.bad-parameter", 2, 6,
                   "unknown parameter kind 'place'"},
        BadProfile{"profile_error_bad_name", "LowActions.csv", "profile.bad-name", 2, 1,
                   "'2move' must be a name"},
        BadProfile{"profile_error_csv_column_count", "Speech.csv", "csv.column-count", 2, 21,
                   "row has 4 field(s)"},
        BadProfile{"profile_error_duplicate_speech_id", "Speech.csv", "profile.duplicate-entry", 3, 1,
                   "duplicate speech id 'hi_1'"},
        BadProfile{"profile_error_empty_speech_text", "Speech.csv", "profile.empty-name", 2, 15,
                   "empty text for speech 'hi_1'"}),
    [](const auto& case_info) {
        std::string name = case_info.param.folder;
        return name.substr(14);
    });

TEST(RobotProfile, DuplicateKeyNotesTheFirstDefinition) {
    ScratchProfile scratch("profile_error_duplicate_key");
    auto result = read_robot_profile(scratch.path());
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.diagnostics().items()[0].notes.at(0), "first defined at line 2");
    EXPECT_EQ(result.diagnostics().items()[0].source_line, "description: second");
}

TEST(RobotProfile, ErrorsOfSeveralFilesAreAllReported) {
    ScratchProfile scratch("profile_error_unknown_key");
    fs::copy(profiles_dir() + "/profile_error_unknown_type/Variables.csv", scratch.path(),
             fs::copy_options::overwrite_existing);
    auto result = read_robot_profile(scratch.path());
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.diagnostics().error_count(), 2u);
}

}  // namespace
}  // namespace optio::usecase
