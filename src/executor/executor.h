// Executor: runs a Mission on a robot, in the manner of the paper's
// MLARAS/PELEA architecture.
//
//   plan from the belief -> for each action: check its precondition, expand
//   it into low-level commands (rules runtime), send them one by one (unique
//   ids, done/failed, per-command timeout), apply its effects on success;
//   merge observed facts (low-to-high rules) whenever a level variable changes
//   or an event variable is reported (rules::Reporting).
//
// Monitoring: at each safe point (between actions) the rest of the plan is
// simulated on the belief; when a precondition or a goal no longer holds, a
// command failed or timed out, or the goals changed, the executor replans from
// the belief (the plan source keeps its ground task while it agrees with the
// belief). Values the robot reports during an action overrule that action's
// predicted effects on the same atoms. A new plan that fails at once for the
// reason the last one failed, with nothing done or observed in between, is a
// replan loop: the run fails at once, naming the atom. When no plan exists the
// run pursues the use case's fallback; when that fails too, the run fails.
// stop() (SIGINT, the studio) tells the robot to stop and ends the run. A run
// that fails, or aborts on an exception, tells the robot to stop too.
//
// Threads: run() blocks on the caller's thread and calls subscribers there;
// inject() and request_stop() may be called from any thread. With a virtual
// clock the run is deterministic and takes no wall time. BackgroundRun runs
// it on its own thread and buffers events for the studio.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "executor/belief.h"
#include "executor/events.h"
#include "executor/mission.h"
#include "executor/plan_source.h"
#include "robot/clock.h"
#include "robot/robot_link.h"
#include "rules/runtime.h"

namespace optio::executor {

enum class RunStatus { running, goals_reached, fallback_reached, failed, stopped };

[[nodiscard]] const char* to_string(RunStatus status);

struct RunOptions {
    std::string run_id = "run";           // prefix of command ids: "run-1", "run-2", ...
    int max_replans = 25;                 // per goal set: then the fallback (25 more), then failure
    robot::Millis stuck_timeout{60'000};  // how long to wait for a stuck robot
    // Pursue the use case's fallback from the start (the service abandons a
    // mission through its fallback). Without a fallback the run fails at once.
    bool start_on_fallback = false;
};

struct RunResult {
    RunStatus status = RunStatus::running;
    std::string reason;
    int actions_done = 0;
    int commands_sent = 0;
    int replans = 0;  // every replan of the run, also those towards the fallback
};

class Execution {
public:
    Execution(const Mission& mission, PlanSource& planner, robot::RobotLink& link, robot::Clock& clock,
              RunOptions options = {});
    Execution(const Execution&) = delete;
    Execution& operator=(const Execution&) = delete;

    // Subscribers see every event, in order, on the run's thread. Add them before run().
    void subscribe(std::function<void(const RunEvent&)> subscriber);
    RunResult run();
    // Thread-safe. A value as if the robot had sent it.
    void inject(robot::VariableUpdate update);
    // Thread-safe. The robot is told to stop; the run ends at once.
    void request_stop(std::string reason);

    [[nodiscard]] const Belief& belief() const { return belief_; }
    // Wall time from each variable update's arrival to the next command sent (benchmarks).
    [[nodiscard]] const std::vector<std::chrono::nanoseconds>& decision_latencies() const {
        return latencies_;
    }

private:
    struct StopRequest {
        std::string reason;
    };
    struct Input {
        std::variant<robot::RobotEvent, StopRequest> what;
        std::chrono::steady_clock::time_point arrived;
    };
    enum class ActionOutcome { done, failed, stopped, cancelled };

    void push(Input input);
    std::optional<Input> wait_next(robot::Millis deadline);
    void drain();
    void process(const Input& input);
    void observe(const robot::VariableUpdate& update, std::chrono::steady_clock::time_point arrived);
    bool make_plan();
    std::string check_rest_of_plan();
    void report_divergence(const std::string& divergence);
    std::string check_plan_after_running_step();
    std::string check_plan_from(std::size_t first, bool first_is_running);
    [[nodiscard]] bool replan_loop(const std::string& divergence) const;
    ActionOutcome execute(const pddl::PlanStep& step, std::string& reason);
    ActionOutcome send_command(const rules::Command& command, const std::string& command_string,
                               const std::string& text, std::string& reason);
    bool pause(robot::Millis span);
    // An `alert` event, also reported on the robot link for staff.
    void alert(const std::string& message, const std::string& action = {}, const std::string& reason = {});
    bool wait_while_stuck();
    RunResult finish(RunStatus status, std::string reason);
    // The facts_changed event of a completed action.
    void report_effects(const std::string& action, const BeliefChanges& changes);
    RunResult run_loop();
    RunResult abort_run(std::string reason);
    RunEvent& event(EventKind kind, std::string message);
    void emit();
    void bind(const pddl::PlanStep& step);
    [[nodiscard]] std::vector<std::string> plan_text() const;

    const Mission& mission_;
    PlanSource& planner_;
    robot::RobotLink& link_;
    robot::Clock& clock_;
    RunOptions options_;
    Belief belief_;
    GoalSet goals_;
    bool on_fallback_ = false;
    int replans_for_goals_ = 0;  // replans towards the current goal set (RunOptions::max_replans)
    pddl::Plan plan_;
    std::size_t cursor_ = 0;
    bool planned_once_ = false;
    bool goals_changed_ = false;
    rules::SpeechRotation rotation_;
    std::map<std::string, std::string> variables_;
    std::map<std::string, std::string> base_bindings_;
    std::map<std::string, std::string> plan_bindings_;  // a type whose parameters name one object in the plan
    std::map<std::string, std::string> bindings_;
    BeliefChanges observed_since_plan_;  // what the robot's values changed since the last plan
    // Atoms and functions the robot's values set during the running action
    // (from its first command on): they overrule its predicted effects.
    Sensed sensed_;
    bool acting_ = false;
    // Replan loops: a plan not yet acted on, and the reason of the last divergence.
    bool fresh_plan_ = false;
    std::string last_divergence_;
    std::vector<std::function<void(const RunEvent&)>> subscribers_;
    RunEvent pending_;
    std::uint64_t sequence_ = 0;
    std::uint64_t command_counter_ = 0;
    RunResult result_;
    bool stop_ = false;
    std::string stop_reason_;
    bool stuck_ = false;
    // The command being awaited and what came back for it.
    std::string awaited_id_;
    std::optional<robot::CommandResult> awaited_result_;
    std::optional<std::chrono::steady_clock::time_point> update_arrived_;
    std::vector<std::chrono::nanoseconds> latencies_;

    std::mutex mutex_;
    std::condition_variable arrived_;
    std::deque<Input> queue_;
};

// A run on its own thread, with its events kept for readers that poll (the studio).
class BackgroundRun {
public:
    BackgroundRun(const Mission& mission, PlanSource& planner, robot::RobotLink& link, robot::Clock& clock,
                  RunOptions options = {});
    ~BackgroundRun();  // stops the run and joins
    BackgroundRun(const BackgroundRun&) = delete;
    BackgroundRun& operator=(const BackgroundRun&) = delete;

    void subscribe(std::function<void(const RunEvent&)> subscriber);  // before start()
    void start();
    void inject(robot::VariableUpdate update) { execution_.inject(std::move(update)); }
    void stop(std::string reason = "stopped by the user") { execution_.request_stop(std::move(reason)); }
    // Events from index `from` on; waits up to `timeout` for at least one. Thread-safe.
    [[nodiscard]] std::vector<RunEvent> events_since(std::size_t from, std::chrono::milliseconds timeout);
    [[nodiscard]] bool finished() const;
    // Blocks until the run ends.
    RunResult wait();

private:
    Execution execution_;
    std::thread thread_;
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    std::vector<RunEvent> events_;
    bool finished_ = false;
    RunResult result_;
};

}  // namespace optio::executor
