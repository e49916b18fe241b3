// JSON for missions and service events, at the edges (the store, the HTTP
// API, MQTT). A request's JSON is checked field by field: a wrong type, an
// unknown key or an overlong text is a service.bad-request diagnostic naming
// the field ("$.priority: expected an integer").
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "core/result.h"
#include "service/mission.h"

namespace optio::service {

// Limits on what a request may carry.
inline constexpr std::size_t MAX_REQUEST_TEXT = 4096;  // any one string
inline constexpr std::size_t MAX_REQUEST_ITEMS = 64;   // objects, init, goals each

// The first error of a refusal (warnings may come first in the list); the first item if none is an error.
[[nodiscard]] const Diagnostic& first_error(const DiagnosticList& diagnostics);

[[nodiscard]] Result<MissionRequest> request_from_json(const nlohmann::json& json);
[[nodiscard]] nlohmann::json to_json(const MissionRequest& request);
[[nodiscard]] nlohmann::json to_json(const MissionRecord& mission);
[[nodiscard]] Result<MissionRecord> record_from_json(const nlohmann::json& json);
[[nodiscard]] nlohmann::json to_json(const ServiceEvent& event);

}  // namespace optio::service
