// IceAgent: the robot side of the Ice link. It serves any RobotLink
// (typically the in-process SimLink onto a SimulatedRobot, or a driver for a
// real robot) as a RoboCompOptio::LowLevelAgent (src/robot/ice/optio_robot.ice)
// on an Ice endpoint. Each command id runs at most once (a duplicate of a
// finished command gets its final result again, one still running is
// ignored); a command the robot cannot run is answered failed with a reason;
// results, variable updates and status go to every subscribed
// PlannerCallback, and the status again every heartbeat. It keeps its own log
// of executed commands: the oracle for "exactly once". This is what
// `optio robot sim --ice` runs, and the model for a RoboComp component.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "robot/clock.h"
#include "robot/robot_link.h"

namespace optio::robot::ice {

struct AgentOptions {
    std::string endpoints;  // Ice endpoints, e.g. "tcp -h 127.0.0.1 -p 10000" (parse_ice_endpoint)
    std::string robot;      // the robot's name in its status
    Millis heartbeat{5000};
    std::size_t remembered_ids = 100000;  // command ids kept for duplicate detection
    std::string log_file;                 // optional JSON lines log of executed commands
    // Returns why the robot cannot run a command ("" when it can); e.g. a check
    // against the profile's LowActions catalogue. Unset: everything is run.
    std::function<std::string(const LowCommand&)> check;
};

// "HOST:PORT" becomes "tcp -h HOST -p PORT"; text with a space is taken as Ice
// endpoints as is ("tcp -h 0.0.0.0 -p 10000", "default -p 10000").
// Code: robot.ice.bad-endpoint.
[[nodiscard]] Result<std::string> parse_ice_endpoint(std::string_view text);

class IceAgent {
public:
    using LogSink = std::function<void(const std::string& line)>;

    IceAgent(AgentOptions options, RobotLink& robot);
    ~IceAgent();
    IceAgent(const IceAgent&) = delete;
    IceAgent& operator=(const IceAgent&) = delete;

    void set_log(LogSink sink);
    // Opens the endpoint (throws std::runtime_error when it cannot, e.g. port in
    // use) and connects the robot.
    void start();
    // Tells subscribers the robot is offline ("stopped"), disconnects both sides.
    void stop();

    // The proxy a planner uses: "lowlevelagent:tcp -h 127.0.0.1 -p 10000".
    [[nodiscard]] std::string proxy() const;
    [[nodiscard]] std::vector<LowCommand> executed() const;  // each command once, in arrival order
    [[nodiscard]] std::size_t duplicates() const;
    [[nodiscard]] std::size_t subscribers() const;

    class Impl;

private:
    std::shared_ptr<Impl> impl_;
};

}  // namespace optio::robot::ice
