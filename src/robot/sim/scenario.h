// Scenario: a script of how the simulated world behaves during a run, read
// from YAML (format in docs/scenario-format.md). It can set variables after a
// command, while a command runs, at a time, or when a fact becomes true; make
// a command fail N times; never answer a command; get the robot stuck; send
// messages the executor cannot understand; and give commands durations.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/diagnostic.h"
#include "core/result.h"
#include "robot/clock.h"
#include "robot/robot_link.h"

namespace optio::robot::sim {

// "move" matches every move command; "move(hall_call)" only that argument list.
struct CommandPattern {
    std::string name;
    std::optional<std::vector<std::string>> args;

    [[nodiscard]] bool matches(const LowCommand& command) const;
    [[nodiscard]] std::string to_string() const;
    // Accepts `name`, `name()`, `name(a, "b c")`; returns nullopt on bad syntax.
    [[nodiscard]] static std::optional<CommandPattern> parse(std::string_view text);
};

enum class TriggerKind {
    start,           // when the robot connects
    at_time,         // `at: 3s` after the robot connects
    after_command,   // when the n-th matching command has finished
    during_command,  // while the n-th matching command runs (`delay` after it started)
    fact_true,       // when the executor reports the fact true (in-process simulator only)
};

struct Trigger {
    TriggerKind kind = TriggerKind::start;
    CommandPattern command;  // after_command, during_command
    int occurrence = 1;      // 1 = the first matching command
    Millis at{0};            // at_time
    Millis delay{0};         // during_command: time after the command started
    std::string fact;        // fact_true: "(call_cancelled patient01)", lower case, single spaces
};

struct ScenarioEvent {
    Trigger when;
    std::vector<std::pair<std::string, std::string>> set;  // variable, value (in file order)
    std::optional<bool> stuck;                             // true: robot stuck; false: free again
    std::vector<std::string> malformed;                    // raw messages to report as not understood
    SourceSpan span;
};

struct CommandFault {
    CommandPattern command;
    int fail_times = 0;         // fail the first N matching commands
    bool never_answer = false;  // accept, then never report done or failed
    // 0: from the first matching command (fail the first N; never answer any).
    // n: from the n-th on (fail the n-th to the (n+N-1)-th; never answer the n-th only).
    int nth = 0;
    std::string reason = "simulated failure";
    SourceSpan span;
};

struct Scenario {
    std::string name;
    std::string description;
    Millis default_duration{100};
    std::map<std::string, Millis> durations;                     // per low-level command name
    std::vector<std::pair<std::string, std::string>> variables;  // published on connect
    // What the simulated world knows, by low-level action parameter name
    // ("point" -> {charging_base, hall01}); a command argument for a listed
    // parameter must be one of these. Parameters not listed take anything.
    std::map<std::string, std::set<std::string>> world;
    std::vector<ScenarioEvent> events;
    std::vector<CommandFault> faults;

    [[nodiscard]] Millis duration_of(const std::string& command) const;
};

// The longest duration a scenario may give (7 days).
inline constexpr Millis MAX_DURATION{7LL * 24 * 3600 * 1000};

// Durations: "250ms", "2s", "1.5s", "1m" or a bare number of milliseconds;
// nullopt when malformed or longer than MAX_DURATION.
[[nodiscard]] std::optional<Millis> parse_duration(std::string_view text);

// "( Call_Cancelled  patient01 )" -> "(call_cancelled patient01)", so facts compare as text.
[[nodiscard]] std::string normalise_fact(std::string_view text);

// An empty text is an empty scenario (nothing happens); an empty or
// comment-only *file* is an error (scenario.empty at file:1:1), since a
// scenario file given on purpose that says nothing is most likely a mistake.
[[nodiscard]] Result<Scenario> read_scenario(std::string_view text, const std::string& file = "<scenario>");
[[nodiscard]] Result<Scenario> read_scenario_file(const std::string& path);

}  // namespace optio::robot::sim
