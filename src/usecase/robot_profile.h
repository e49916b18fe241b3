// Robot profile: what one kind of robot can do, read from a folder
// (format: docs/robot-profile.md):
//   robot.yaml        name, description, link settings (timeouts per command)
//   LowActions.csv    name, parameters, description
//   Variables.csv     name, type, description, report (optional: level|event)
//   Speech.csv        id, type, text             (optional)
//   Animations.csv    name, description          (optional)
// The catalogues become a rules::Catalogue, which the rule checker and the
// rule runtime use. Duplicate YAML keys are an error (yaml-cpp would keep the
// last one silently, so mappings are walked here).
//
// Codes: profile.missing-file, profile.yaml-syntax, profile.duplicate-key,
// profile.unknown-key, profile.expected-mapping, profile.expected-scalar,
// profile.missing-key, profile.bad-duration, profile.unknown-command-timeout,
// profile.missing-column, profile.empty-name, profile.bad-name,
// profile.duplicate-entry, profile.unknown-type, profile.bad-parameter,
// profile.bad-report, profile.bad-mqtt-url, profile.bad-retries, and
// the csv.* codes of csv.h.
#pragma once

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "core/result.h"
#include "rules/ast.h"
#include "rules/catalogue.h"

namespace optio::usecase {

// Retries of one command at most: a retry loop is a policy, not a way to wait.
inline constexpr int MAX_RETRIES = 10;

struct LinkSettings {
    std::chrono::milliseconds default_timeout{30'000};
    std::map<std::string, std::chrono::milliseconds> command_timeouts;  // low action -> timeout
    // Failure policy: how often a failed or timed-out command is sent again
    // before its action counts as failed; retry k waits retry_backoff x 2^(k-1).
    int default_retries = 0;
    std::map<std::string, int> command_retries;  // low action -> retries
    std::chrono::milliseconds retry_backoff{1'000};
    // Other scalar keys under `link:`, kept as text for the robot links
    // (for example `mqtt_topic: clarc1`).
    std::map<std::string, std::string> options;

    [[nodiscard]] std::chrono::milliseconds timeout_for(std::string_view command) const;
    [[nodiscard]] int retries_for(std::string_view command) const;
};

// Paths of the files the profile was read from ("" for an absent optional one).
struct ProfileFiles {
    std::string robot_yaml;
    std::string low_actions;
    std::string variables;
    std::string speech;
    std::string animations;
};

struct RobotProfile {
    std::string name;
    std::string description;
    std::string folder;
    LinkSettings link;
    rules::Catalogue catalogue;
    ProfileFiles files;
};

// The texts of a profile, for reading without a folder (tests, fuzzing,
// the studio). An absent optional catalogue is nullopt. `folder` names the
// files in diagnostics: "<folder>/robot.yaml".
struct ProfileTexts {
    std::string folder = "<profile>";
    std::string robot_yaml;
    std::string low_actions;
    std::string variables;
    std::optional<std::string> speech;
    std::optional<std::string> animations;
};

[[nodiscard]] Result<RobotProfile> read_robot_profile(const std::string& folder);
[[nodiscard]] Result<RobotProfile> read_robot_profile(const ProfileTexts& texts);

// Duration in robot.yaml: a number of seconds (`30`, `2.5`) or text with a
// unit (`250ms`, `30s`, `2m`); nullopt if malformed or negative.
[[nodiscard]] std::optional<std::chrono::milliseconds> parse_duration(std::string_view text);

// The rule checker of rules/checker.h against this profile's catalogues.
[[nodiscard]] DiagnosticList check_rules(const rules::RuleSet& rules, const RobotProfile& profile);

}  // namespace optio::usecase
