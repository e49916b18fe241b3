// The service's HTTP API (docs/api.md, "Service"), as routes the studio's
// server mounts beside its own (server/http.h MountedRoute), so every call
// passes the studio's checks: host, token, origin, length, media type, and
// its JSON body parser.
//
//   GET  /api/service/status                  robots, what runs, the queue
//   GET  /api/service/missions                every mission
//   POST /api/service/missions                request one (201, or 400 with the located error)
//   GET  /api/service/missions/{id}
//   POST /api/service/missions/{id}/cancel | pause | resume
//   POST /api/service/missions/{id}/priority  {"priority": N}
//   GET  /api/service/events?after=SEQ&wait=S events after SEQ (waits up to S seconds, at most 10, for one)
//   GET    /api/service/schedule?from=ISO&to=ISO   entries and their occurrences (default: today)
//   POST   /api/service/schedule/entries           add one (201)
//   PUT    /api/service/schedule/entries/{id}      replace one
//   DELETE /api/service/schedule/entries/{id}
// Service events also go to the studio's /api/events stream as `event: service`.
#pragma once

#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "server/http.h"
#include "service/service.h"

namespace optio::service {

[[nodiscard]] std::vector<server::MountedRoute> http_routes(Service& service);
// `optio serve --virtual-clock` only: GET /api/service/clock (the service's
// time) and POST /api/service/clock {"until": ISO 8601} (runs every robot in
// virtual time until then; answers when the time is reached). Errors:
// service.bad-request (400), service.clock-past (400), service.clock-busy (409).
[[nodiscard]] std::vector<server::MountedRoute> virtual_clock_routes(Service& service);
// GET /api/service/status: robots, what runs, mission counts by state.
[[nodiscard]] nlohmann::json status_json(Service& service);
// The error body of a refused request: {"error": {"code", "message", "where", "notes"}}.
[[nodiscard]] server::HttpResponse error_response(int status, const DiagnosticList& diagnostics);

}  // namespace optio::service
