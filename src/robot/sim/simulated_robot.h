// SimulatedRobot: a robot that runs low-level commands in (virtual or wall)
// time, prints what it does as the paper's Figure 11 `print` lines show,
// holds its variables, and follows a Scenario. Independent of any transport:
// the in-process SimLink (robot/sim_link.h) and `optio robot sim --mqtt` both
// drive it through execute()/stop() and receive its events through a sink.
#pragma once

#include <functional>
#include <map>
#include <mutex>
#include <ostream>
#include <string>
#include <vector>

#include "robot/clock.h"
#include "robot/robot_link.h"
#include "robot/sim/scenario.h"

namespace optio::robot::sim {

// One command as the robot saw it; the test oracle for "which commands ran".
struct ExecutedCommand {
    LowCommand command;
    Millis started{0};
    Millis finished{0};
    CommandOutcome outcome = CommandOutcome::accepted;  // accepted = still running or never answered
    std::string reason;
};

// A command running now (accepted, not yet answered).
struct RunningCommand {
    LowCommand command;
    Millis started{0};
    bool will_answer = true;        // false: it hangs (a fault, an injection, a stuck robot)
    std::size_t history_index = 0;  // its place in history()
};

// A low-level action of the robot's profile (LowActions.csv): its name and
// the names of its parameters, in order.
struct ActionSignature {
    std::string name;
    std::vector<std::string> parameters;
};

class SimulatedRobot {
public:
    using Sink = std::function<void(const RobotEvent&)>;

    // `out` receives one line per command ("print" commands show their text); may be null.
    SimulatedRobot(Clock& clock, Scenario scenario = {}, std::ostream* out = nullptr);
    SimulatedRobot(const SimulatedRobot&) = delete;
    SimulatedRobot& operator=(const SimulatedRobot&) = delete;
    ~SimulatedRobot();

    void set_sink(Sink sink);
    // The actions this robot can do. When set, a command is refused (a failed
    // result with the reason, nothing runs) unless its name is one of them,
    // it has as many arguments as the action has parameters, and each
    // argument for a parameter the scenario's `world` lists is one it knows.
    // Empty (the default): every command runs.
    void set_repertoire(std::vector<ActionSignature> actions);
    // Why this robot refuses `command`, or "" when it would run it.
    [[nodiscard]] std::string refusal(const LowCommand& command) const;
    // Publishes the scenario's initial variables and arms its timed events.
    void start();
    void execute(const LowCommand& command);
    // Stops every running command; each is reported failed with reason "stopped".
    void stop();
    // The commands running now, oldest first.
    [[nodiscard]] std::vector<RunningCommand> running() const;
    // Injection (the studio): every running command fails now with `reason`;
    // returns how many did. A stuck robot answers nothing: 0.
    std::size_t fail_running(const std::string& reason);
    // Injection: every running command never answers (the executor's timeout
    // applies; stop() still ends them); returns how many now hang.
    std::size_t hang_running();
    // Sets a variable and publishes the update (also used to inject values by hand).
    void set_variable(const std::string& name, const std::string& value);
    // Tells the world that a fact became true, for `when: {fact: ...}` triggers.
    void observe_fact(const std::string& fact);
    // Turns off every pending timer, so a destroyed sink is never called.
    void shutdown();

    [[nodiscard]] std::vector<ExecutedCommand> history() const;
    // Commands refused by the repertoire check, never run (outcome failed, with the reason).
    [[nodiscard]] std::vector<ExecutedCommand> refused() const;
    [[nodiscard]] std::map<std::string, std::string> variables() const;
    [[nodiscard]] bool stuck() const;
    [[nodiscard]] const Scenario& scenario() const { return scenario_; }

private:
    struct Running {
        std::size_t history_index = 0;
        TimerId timer = 0;
        bool answer = true;
    };
    using Pending = std::vector<RobotEvent>;
    void finish(const std::string& id);
    [[nodiscard]] std::string refusal_locked(const LowCommand& command) const;
    void run_locked(const LowCommand& command, Millis now, Pending& pending);
    void fire(const ScenarioEvent& event, Pending& out);
    void emit(Pending& events);
    void print_line(const std::string& text);
    [[nodiscard]] std::string stamp() const;

    Clock& clock_;
    Scenario scenario_;
    std::ostream* out_;
    mutable std::mutex mutex_;
    Sink sink_;
    bool stuck_ = false;
    bool shut_down_ = false;
    std::map<std::string, std::string> variables_;
    std::vector<ExecutedCommand> history_;
    std::vector<ExecutedCommand> refused_;
    std::vector<ActionSignature> repertoire_;
    std::map<std::string, Running> running_;     // by command id
    std::map<std::size_t, int> pattern_counts_;  // event index -> matching commands seen
    std::map<std::size_t, int> fault_counts_;    // fault index -> matching commands seen
    std::vector<bool> fired_;                    // one-shot events already fired
    std::vector<TimerId> timers_;                // every timer armed, for shutdown()
};

}  // namespace optio::robot::sim
