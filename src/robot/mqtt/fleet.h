// Fleet view: the robots that announce themselves on one broker. Each robot
// endpoint keeps a retained status on optio/<robot>/status (online with its
// current command and a heartbeat, or offline through its last will), so a
// fresh subscriber learns the whole fleet at once.
#pragma once

#include <string>
#include <vector>

#include "robot/mqtt/mqtt_settings.h"
#include "robot/wire/protocol.h"

namespace optio::robot::mqtt {

struct FleetEntry {
    wire::StatusMessage status;
    std::string malformed;  // reason, when the retained status could not be read
    std::string topic;
};

// Collects retained statuses until none arrived for `quiet` (after connecting)
// or `max_wait` passed; sorted by robot name. Throws std::runtime_error when
// the broker is unreachable.
[[nodiscard]] std::vector<FleetEntry> list_robots(const MqttSettings& settings, Millis quiet = Millis(300),
                                                  Millis max_wait = Millis(3000));

}  // namespace optio::robot::mqtt
