// SimulationSession: one simulation run of the studio. The saved use case's
// mission runs in an executor::BackgroundRun against the simulated robot, on
// a PacedClock (virtual time at a speed, pausable), recorded event by event
// in the project's run history, with the controls of the studio: pause,
// resume, step one command, speed, stop, and injections into the simulated
// world (set a variable, make the running command fail or hang). What was
// injected can be written back as a scenario that replays it
// (recorded_scenario()).
//
// Threads: the run has its own thread (events are recorded and kept here as
// they happen); every public function may be called from any thread.
// wait_events() lets any number of readers follow the run by seq.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/result.h"
#include "executor/executor.h"
#include "executor/mission_loader.h"
#include "executor/run_history.h"
#include "robot/sim/simulated_robot.h"
#include "robot/sim_link.h"
#include "server/paced_clock.h"

namespace optio::server {

struct SimulationSpec {
    std::string use_case_path;  // PROJECT/usecases/<id>.yaml
    std::string problem;        // "": the first
    std::string scenario_path;  // "": an empty scenario
    std::string scenario_name;
    std::string history_path;  // PROJECT/.optio/runs.sqlite
    int speed = 1;             // 0: as fast as possible
    bool paused = false;
};

// One value or fault put into the simulated world by hand, and where in the
// run it happened (for recorded_scenario()).
struct Injection {
    enum class Kind { set, fail, hang };
    Kind kind = Kind::set;
    std::string variable;
    std::string value;
    std::string reason;         // fail
    std::int64_t at_ms = 0;     // run clock
    std::string command;        // the command running then, as a scenario pattern: move("hall_call")
    int occurrence = 0;         // it was the n-th command matching that pattern (0: none ran)
    std::int64_t delay_ms = 0;  // since that command started
};

// The most injections one simulation records (a scenario longer than this is no longer a test).
inline constexpr std::size_t MAX_INJECTIONS = 10'000;

class SimulationSession {
public:
    // Loads, checks and starts the run. Errors: the mission's diagnostics
    // (load_mission, check_mission, planner), the scenario's, executor.history-open.
    [[nodiscard]] static Result<std::unique_ptr<SimulationSession>> start(const SimulationSpec& spec);
    ~SimulationSession();  // stops the run and waits for it
    SimulationSession(const SimulationSession&) = delete;
    SimulationSession& operator=(const SimulationSession&) = delete;

    [[nodiscard]] std::int64_t id() const { return id_; }
    [[nodiscard]] const executor::Mission& mission() const { return loaded_.mission; }
    [[nodiscard]] const SimulationSpec& spec() const { return spec_; }

    struct Control {
        bool paused = false;
        int speed = 1;
        std::int64_t t_ms = 0;         // the virtual clock
        std::uint64_t generation = 0;  // changes with each pause, resume, speed change
    };
    [[nodiscard]] Control control() const;
    void pause();
    void resume();
    // Runs until the next command has finished (done, failed, timed out, cancelled), then pauses.
    void step();
    void set_speed(int speed);
    void stop(const std::string& reason);

    // False (nothing happens) when the run has finished. Both throw nothing;
    // callers check injection_room() first.
    [[nodiscard]] bool injection_room() const;
    // False (nothing happens) when the run has finished.
    bool inject_variable(const std::string& name, const std::string& value, Injection& done);
    // How many running commands failed / now hang (0: none ran, nothing recorded).
    std::size_t inject_command(Injection::Kind kind, const std::string& reason, Injection& done);
    [[nodiscard]] std::vector<Injection> injections() const;

    struct Feed {
        std::vector<std::pair<std::int64_t, std::string>> events;  // seq, trace JSON
        bool finished = false;  // the run ended and every event is in `events` or before `after`
        Control control;
    };
    // Events with seq > `after`, waiting up to `timeout` for one, for the end,
    // or for a control change (generation != `seen_generation`).
    [[nodiscard]] Feed wait_events(std::int64_t after, std::uint64_t seen_generation,
                                   std::chrono::milliseconds timeout) const;
    [[nodiscard]] bool finished() const;
    // The problem of writing the run's history, if one occurred (the run goes on).
    [[nodiscard]] std::string history_error() const;

    // The scenario the run followed plus every injection, as a scenario document
    // (docs/scenario-format.md) in JSON form.
    [[nodiscard]] nlohmann::json recorded_scenario(const std::string& name) const;

private:
    SimulationSession() = default;
    void on_event(const executor::RunEvent& event);
    void locate(Injection& injection) const;
    void bump_control();

    SimulationSpec spec_;
    executor::LoadedMission loaded_;
    std::unique_ptr<executor::PlanSource> planner_;
    std::unique_ptr<PacedClock> clock_;
    std::unique_ptr<robot::sim::SimulatedRobot> sim_;
    std::unique_ptr<robot::SimLink> link_;
    std::unique_ptr<executor::RunHistory> history_;
    std::unique_ptr<executor::BackgroundRun> run_;
    std::unique_ptr<executor::StopRequestWatcher> stop_requests_;
    std::thread finisher_;
    std::int64_t id_ = 0;

    mutable std::mutex mutex_;
    mutable std::condition_variable changed_;
    std::vector<std::pair<std::int64_t, std::string>> events_;
    std::vector<Injection> injections_;
    std::uint64_t control_generation_ = 0;
    bool stepping_ = false;
    bool finished_ = false;
    std::string history_error_;
};

}  // namespace optio::server
