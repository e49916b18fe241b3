// IceLink: the planner side of the Ice robot link, for robots whose software
// is a set of RoboComp/Ice components (the paper's CLARC). It calls the
// agent's RoboCompOptio::LowLevelAgent (src/robot/ice/optio_robot.ice) and
// serves a PlannerCallback through which results, variable updates and
// status come back. The callback rides on the link's own connection
// (bidirectional Ice), so the planner opens no port. When the connection
// closes (agent killed, host gone) the link reports the robot offline and
// fails every pending command with the reason, as the process link does.
//
// `--robot` forms (parse_ice_spec):
//   ice:HOST:PORT        the agent at lowlevelagent:tcp -h HOST -p PORT
//   ice:PROXY-STRING     any Ice proxy, e.g. "ice:clarc:tcp -h 10.0.0.5 -p 10000"
// Wire types stay in the .cpp: this header needs no Ice headers, and it builds
// (reporting "built without Ice") when ZeroC Ice is not installed.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "core/result.h"
#include "robot/clock.h"
#include "robot/robot_link.h"

namespace optio::robot::ice {

// The agent's servant identity in RoboComp's style (interface name, lower case).
inline constexpr const char* AGENT_IDENTITY = "lowlevelagent";

struct IceSettings {
    std::string proxy;  // "lowlevelagent:tcp -h 127.0.0.1 -p 10000"
    Millis connect_timeout{5000};
    Millis invocation_timeout{5000};  // for each call to the agent (not the command's duration)
    [[nodiscard]] std::string describe() const { return "ice:" + proxy; }
};

// True when this Optio was built with ZeroC Ice (the ice: link works).
[[nodiscard]] bool ice_available();

// Parses the text after "ice:". Codes: robot.ice.bad-spec, robot.ice.unavailable.
[[nodiscard]] Result<IceSettings> parse_ice_spec(std::string_view spec);

class IceLink final : public RobotLink {
public:
    explicit IceLink(IceSettings settings);
    ~IceLink() override;
    IceLink(const IceLink&) = delete;
    IceLink& operator=(const IceLink&) = delete;

    void set_event_handler(std::function<void(const RobotEvent&)> handler) override;
    // Reaches the agent and subscribes; throws std::runtime_error naming the
    // proxy and the cause (connection refused, timed out, no such object).
    void connect() override;
    void send(const LowCommand& command) override;
    void stop() override;
    void disconnect() override;
    [[nodiscard]] std::string describe() const override { return settings_.describe(); }

    [[nodiscard]] std::size_t pending() const;  // commands without done/failed yet
    [[nodiscard]] bool connected() const;

    class Impl;

private:
    IceSettings settings_;
    std::shared_ptr<Impl> impl_;
};

}  // namespace optio::robot::ice
