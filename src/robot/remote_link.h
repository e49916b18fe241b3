// make_remote_link: builds the RobotLink that a `--robot` value names, for the
// links that leave the process (the simulator is built by the executor):
//   mqtt://[user[:password]@]host[:port][/robot]   MQTT through a broker
//   mqtts://...                                     the same over TLS
//   process:COMMAND [ARGS...]                       a bridge as a child process
//   ice:HOST:PORT | ice:PROXY                       a RoboComp-style Ice agent
// Settings missing from the URL (robot name, credentials, TLS files, backoff)
// come from the robot profile's robot.yaml `link:` section when a profile
// folder is given. Diagnostics use codes robot.link.*, robot.mqtt.* and robot.ice.*.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "core/result.h"
#include "robot/robot_link.h"

namespace optio::robot {

[[nodiscard]] bool is_remote_link(std::string_view spec);

[[nodiscard]] Result<std::unique_ptr<RobotLink>> make_remote_link(std::string_view spec,
                                                                  const std::string& profile_dir = {});

}  // namespace optio::robot
