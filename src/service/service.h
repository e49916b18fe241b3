// The robot service: missions on request and on schedule for one or more
// robots, arbitrated per robot by priority and by each use case's policy,
// kept in SQLite so a restart loses nothing (docs/service.md).
//
//   Service::open(options, clock)    the project folder, its service.yaml, the store
//   add_robot({name, link, profile}) each robot: a link (sim, MQTT, process, Ice)
//   request(MissionRequest)          checked against the use case, then queued
//   cancel / pause / resume / reprioritise
//   run_until(t)   virtual clock: drives every robot on the caller's thread, deterministic
//   start()/stop() wall clock: one thread per robot
//
// One robot runs one mission at a time (an executor::Execution). Between
// actions (the safe points) the service checks the queue: a ready mission of
// higher priority preempts or abandons the running one when that use case's
// policy says so (service/config.h), else it waits, and the event stream says
// why ("videocall for ana waits: announcer has priority until 12:55"). A
// preempted or paused mission is resumed by replanning from its last belief,
// with the robot's world facts as they are now (service/world.h). Deadlines
// that cannot be met are reported before they pass; a mission whose deadline
// passes before it starts is missed. When nothing is ready the idle use case
// runs (or earlier, when its numeric condition holds).
//
// Threads: every public function may be called from any thread. Subscribers
// are called in event order, without the service's lock held, so they may
// call the service.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "core/result.h"
#include "robot/clock.h"
#include "robot/robot_link.h"
#include "service/config.h"
#include "service/mission.h"
#include "service/schedule.h"

namespace optio::executor {
class Execution;
class RunHistory;
struct LoadedMission;
}  // namespace optio::executor

namespace optio::service {

class MissionStore;

struct ServiceOptions {
    std::filesystem::path project;  // PROJECT/usecases/, PROJECT/robots/, PROJECT/service.yaml
    Time epoch = 0;                 // the UTC time at the clock's 0
    std::string store_path;         // default PROJECT/.optio/service.sqlite
    std::string history_path;       // default PROJECT/.optio/runs.sqlite; "-": no run history
    double planner_time_limit = 10.0;
};

struct RobotSpec {
    std::string name;
    robot::RobotLink* link = nullptr;  // owned by the caller, outlives the service
    std::string profile_dir;           // its LowActions decide what it can do; "" = anything
};

struct RobotView {
    std::string name;
    std::string link;
    bool online = true;
    std::int64_t running = 0;  // mission id, 0 when idle
    std::vector<std::int64_t> queue;
    std::map<std::string, std::string> variables;  // as the robot last reported them
};

// One occurrence of a schedule entry, as GET /api/service/schedule lists it.
struct ScheduledOccurrence {
    std::string entry;
    Time at = 0;
    std::string use_case;
    std::string label;
    std::string robot;         // the entry's or the mission's robot, "" for any
    std::int64_t mission = 0;  // the mission it created, 0 if none
    std::string state;         // upcoming, created, skipped, excepted
};

struct ScheduleView {
    std::string timezone;
    std::vector<ScheduleEntry> entries;
    std::vector<ScheduledOccurrence> occurrences;
};

class Service {
public:
    [[nodiscard]] static Result<std::unique_ptr<Service>> open(ServiceOptions options, robot::Clock& clock);
    ~Service();
    Service(const Service&) = delete;
    Service& operator=(const Service&) = delete;

    // Before run_until/start. Errors: service.robot-profile, service.duplicate-robot.
    [[nodiscard]] Result<bool> add_robot(RobotSpec spec);

    // Checked against the use case (service.unknown-use-case, usecase.* for the
    // parameters, service.unknown-robot, service.no-capable-robot,
    // service.impossible-deadline), stored, then queued.
    [[nodiscard]] Result<MissionRecord> request(MissionRequest request);
    // Errors: service.unknown-mission, service.mission-final (already over).
    [[nodiscard]] Result<MissionRecord> cancel(std::int64_t id, const std::string& by = "a user");
    [[nodiscard]] Result<MissionRecord> pause(std::int64_t id);
    [[nodiscard]] Result<MissionRecord> resume(std::int64_t id);
    [[nodiscard]] Result<MissionRecord> reprioritise(std::int64_t id, int priority);

    [[nodiscard]] std::vector<MissionRecord> missions() const;
    [[nodiscard]] std::optional<MissionRecord> mission(std::int64_t id) const;
    [[nodiscard]] std::vector<RobotView> robots() const;
    // Events after `after` (a sequence number); waits up to `timeout` for one.
    [[nodiscard]] std::vector<ServiceEvent> events_since(std::uint64_t after,
                                                         std::chrono::milliseconds timeout);
    void subscribe(std::function<void(const ServiceEvent&)> subscriber);

    // PROJECT/schedule.yaml (service/schedule.h). The window defaults to today,
    // 00:00 to 24:00 in the schedule's zone. An occurrence before the entry
    // existed (or before the service first ran) is not listed.
    [[nodiscard]] ScheduleView schedule(std::optional<Time> from = std::nullopt,
                                        std::optional<Time> to = std::nullopt) const;
    // Checked like a mission request, written to schedule.yaml, in force at once.
    // Errors: the request's (service.unknown-use-case, usecase.*, ...), schedule.duplicate-id,
    // schedule.unknown-entry, schedule.bad-id, schedule.bad-zone, schedule.write-failed.
    [[nodiscard]] Result<ScheduleEntry> add_schedule_entry(ScheduleEntry entry);
    [[nodiscard]] Result<ScheduleEntry> replace_schedule_entry(const std::string& id, ScheduleEntry entry);
    [[nodiscard]] Result<std::string> remove_schedule_entry(const std::string& id);

    [[nodiscard]] Time now() const;
    [[nodiscard]] const ServiceConfig& config() const { return config_; }

    // Virtual clock: runs every robot until the service's time reaches `until`.
    void run_until(Time until);
    // Wall clock: one thread per robot, until stop(). stop() ends running
    // missions at once; they are suspended and resumed after a restart.
    void start();
    void stop();

private:
    struct Slot;
    enum class Intent { none, preempt, abandon, pause, cancel, shutdown };

    Service(ServiceOptions options, robot::Clock& clock, ServiceConfig config,
            std::unique_ptr<MissionStore> store);
    void restore();
    [[nodiscard]] Result<std::shared_ptr<const executor::LoadedMission>> load(const MissionRequest& request,
                                                                              const std::string& profile_dir);
    [[nodiscard]] Result<MissionRecord> check(MissionRequest request);
    [[nodiscard]] std::string label_of_locked(const MissionRequest& request) const;
    [[nodiscard]] bool serves_locked(const std::string& robot) const;

    // Schedules (service_schedule.cpp).
    void open_schedule_locked();
    [[nodiscard]] Result<ScheduleEntry> checked_entry(ScheduleEntry entry);
    [[nodiscard]] Result<ScheduleEntry> save_schedule_locked(Schedule schedule, const ScheduleEntry& changed,
                                                             const std::string& verb);
    // Replaces the entry `id` (or removes it, with no replacement) and saves the schedule.
    [[nodiscard]] Result<ScheduleEntry> edit_entry_locked(const std::string& id,
                                                          const ScheduleEntry* replacement);
    // Creates the missions of the occurrences come due since the last review; after downtime, by each
    // entry's after_downtime policy.
    // force_horizon: store the horizon even when nothing came due (before an edit).
    void review_schedule_locked(Time now, bool force_horizon = false);
    void create_scheduled_locked(const ScheduleEntry& entry, Time at, const std::string& note);
    void skip_scheduled_locked(const ScheduleEntry& entry, Time at, const std::string& why);
    void arm_schedule_timer_locked();
    [[nodiscard]] std::string when_text_locked(const ScheduleEntry& entry, Time at) const;
    [[nodiscard]] bool capable(const Slot& slot, const std::string& use_case) const;
    [[nodiscard]] std::int64_t estimate_of(const std::string& use_case) const;
    // Finds the mission, applies `change` under the lock (a diagnostic refuses it), then tells everyone.
    using MissionChange = std::function<std::optional<Diagnostic>(MissionRecord&)>;
    [[nodiscard]] Result<MissionRecord> change_mission(std::int64_t id, const MissionChange& change);

    // Everything named *_locked runs with mutex_ held.
    void emit_locked(const std::string& kind, std::int64_t mission, const std::string& robot,
                     std::string message);
    void save_locked(const MissionRecord& mission);
    void arm_timers_locked(const MissionRecord& mission);
    void review_locked();  // deadlines, waits, preemption decisions
    void review_deadlines_locked(Time now);
    void review_running_locked(Slot& slot, Time now);
    [[nodiscard]] Time projected_start_locked(const MissionRecord& mission, Time now) const;
    [[nodiscard]] std::vector<const MissionRecord*> waiting_locked() const;
    MissionRecord* next_for_locked(Slot& slot, Time now);
    void robot_event(Slot& slot, const robot::RobotEvent& event);
    void give_back_locked(Slot& slot);
    void deliver();

    // Starts the next mission on the slot and runs it to its end; false when nothing is to be done.
    bool step(Slot& slot);
    void run_mission(Slot& slot, std::int64_t id);
    void at_safe_point(Slot& slot, executor::Execution& execution, std::int64_t id);
    [[nodiscard]] Time next_wake_locked(Time horizon) const;
    void worker(Slot& slot);

    ServiceOptions options_;
    robot::Clock& clock_;
    ServiceConfig config_;
    std::unique_ptr<MissionStore> store_;
    std::unique_ptr<executor::RunHistory> history_;

    mutable std::mutex mutex_;
    std::condition_variable changed_;
    std::map<std::int64_t, MissionRecord> missions_;
    std::vector<std::unique_ptr<Slot>> slots_;
    std::map<std::string, std::int64_t> estimates_;       // learned: the last uninterrupted run's duration
    std::map<std::string, std::set<std::string>> needs_;  // use case -> low commands its rules send
    std::map<std::string, std::shared_ptr<const executor::LoadedMission>> loaded_;
    std::int64_t next_id_ = 1;
    std::uint64_t sequence_ = 0;
    std::vector<ServiceEvent> events_;  // the most recent, for events_since
    std::vector<ServiceEvent> outbox_;  // not yet given to subscribers
    std::vector<robot::TimerId> timers_;
    Schedule schedule_;
    std::string schedule_path_;
    std::map<std::pair<std::string, Time>, std::pair<std::string, std::int64_t>> handled_;  // state, mission
    Time schedule_horizon_ = 0;     // occurrences up to here were handled
    Time up_since_ = 0;             // when this service opened: occurrences before it were due while down
    Time schedule_timer_at_ = 0;    // the latest timer armed for an occurrence
    std::optional<Time> next_due_;  // the next occurrence not excepted
    bool stopping_ = false;
    bool started_ = false;

    std::mutex delivery_;
    std::vector<std::function<void(const ServiceEvent&)>> subscribers_;
};

}  // namespace optio::service
