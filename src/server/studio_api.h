// The studio's request handling, independent of sockets: StudioApi::handle
// maps one HttpRequest to one HttpResponse. Routes (see docs/api.md), one
// row each in the route table of studio_api.cpp (method, path pattern, body
// limit, handler):
//
//   GET  /api/info                       version, project, what is available
//   GET  /api/usecases                   list      POST /api/usecases  create
//   GET  /api/usecases/{id}              read      PUT  .../{id}       save (with revision)
//   DELETE /api/usecases/{id}            delete    POST .../{id}/rename
//   GET  /api/usecases/{id}/bundle       the compiled bundle as a .zip
//   POST /api/check | /api/compile | /api/plan | /api/refresh   on a model in the body, or a saved id
//   GET  /api/robots, /api/robots/{name}; POST /api/robots; DELETE; POST .../rename;
//   PUT|DELETE /api/robots/{name}/files/{file}
//   GET|PUT /api/robots/{name}/catalogues/{catalogue}; POST .../check   (robots_api.cpp)
//   GET  /api/events                     server-sent events (streamed by the adapter)
//   GET|POST /api/runs; GET /api/runs/{id}, .../events (SSE), .../trace.jsonl;
//   POST /api/runs/{id}/control | inject | scenario; GET /api/scenarios;
//   GET  /api/robots/status              (runs_api.cpp)
//   GET  anything else                   the built web app (index.html for app routes)
//
// Every request passes the same checks, once, before its route's handler
// (screen()): a Host header (and a local one when no token is set), the
// route and method (404, 405 with Allow; OPTIONS answered with 204 and, for
// configured origins only, CORS headers), the token, the origin of every
// state-changing request (Origin and Sec-Fetch-Site: same origin or
// --allow-origin), a declared length and the route's body limit (411, 413),
// and the exact media type application/json (415).
//
// Errors are JSON: {"error": {"code", "message", ...}} with a 4xx status for
// bad requests (bad JSON names its line and column) and 409 for conflicts.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "server/client_quota.h"
#include "server/events.h"
#include "server/http.h"
#include "server/project.h"
#include "server/use_case_service.h"

namespace optio::server {

class RunRegistry;
class SimulationSession;

struct ApiOptions {
    std::filesystem::path project_dir;
    std::filesystem::path web_dir;  // the built web app (web/dist); may be missing
    std::string token;              // empty: no token required
    bool check_host = true;         // loopback without token: refuse foreign Host headers (DNS rebinding)
    // Origins besides the studio's own that may send writes and get CORS
    // answers ("http://localhost:5173"), as normalise_origin() returns them.
    std::vector<std::string> allowed_origins;
    std::size_t max_streams_per_client = 16;  // open /api/events per remote address (429 beyond)
    std::size_t max_streams = 64;             // open /api/events in all (503 beyond)
    std::vector<MountedRoute> mounted;        // routes of the program that embeds the studio (http.h)
};

// "HTTP://LocalHost:5173/" -> "http://localhost:5173"; nullopt unless the
// text is scheme://host[:port] with scheme http or https and no path.
[[nodiscard]] std::optional<std::string> normalise_origin(const std::string& text);

class StudioApi {
public:
    explicit StudioApi(ApiOptions options);
    ~StudioApi();
    StudioApi(const StudioApi&) = delete;
    StudioApi& operator=(const StudioApi&) = delete;

    [[nodiscard]] HttpResponse handle(const HttpRequest& request);
    // The checks that need only the request line and headers (the body is not
    // read yet): a response when the request is refused or fully answered
    // (OPTIONS), nullopt when its route may run. handle() runs them too.
    [[nodiscard]] std::optional<HttpResponse> screen(const HttpRequest& head) const;
    [[nodiscard]] EventHub& events() { return events_; }
    [[nodiscard]] Project& project() { return project_; }
    [[nodiscard]] const ClientQuota& streams() const { return streams_; }

    struct Call;
    struct Route;

private:
    static const std::vector<Route>& routes();
    std::vector<Route> table_;  // routes() then the mounted routes
    HttpResponse dispatch(const HttpRequest& request);
    HttpResponse serve_static(const HttpRequest& request) const;
    [[nodiscard]] bool origin_allowed(const std::string& origin) const;
    void add_cors_headers(const HttpRequest& request, HttpResponse& response) const;

    // Route handlers.
    HttpResponse info(const Call& call);
    HttpResponse open_events(const Call& call);
    HttpResponse list_use_cases(const Call& call);
    HttpResponse create_use_case(const Call& call);
    HttpResponse read_use_case(const Call& call);
    HttpResponse save_use_case(const Call& call);
    HttpResponse delete_use_case(const Call& call);
    HttpResponse rename_use_case(const Call& call);
    HttpResponse bundle_use_case(const Call& call);
    HttpResponse run_service(const Call& call);
    HttpResponse rules_service(const Call& call);
    HttpResponse list_robots(const Call& call);
    HttpResponse create_robot(const Call& call);
    HttpResponse read_robot(const Call& call);
    HttpResponse delete_robot(const Call& call);
    HttpResponse rename_robot(const Call& call);
    HttpResponse write_robot_file(const Call& call);
    HttpResponse delete_robot_file(const Call& call);
    // Catalogues as tables, checked by the profile reader (robots_api.cpp).
    HttpResponse read_catalogue(const Call& call);
    HttpResponse save_catalogue(const Call& call);
    HttpResponse check_catalogue(const Call& call);
    // Runs (runs_api.cpp).
    HttpResponse list_runs(const Call& call);
    HttpResponse start_run(const Call& call);
    HttpResponse read_run(const Call& call);
    HttpResponse run_events(const Call& call);
    HttpResponse control_run(const Call& call);
    HttpResponse inject_run(const Call& call);
    HttpResponse run_trace(const Call& call);
    HttpResponse record_scenario(const Call& call);
    HttpResponse list_scenarios(const Call& call);
    HttpResponse robots_status(const Call& call);
    // The simulation of this studio with that id; 404 unknown run, 409 not
    // live (when must_be_live) or not this studio's.
    std::shared_ptr<SimulationSession> own_session(std::int64_t id, bool must_be_live);

    ApiOptions options_;
    Project project_;
    UseCaseService service_;
    EventHub events_;
    ClientQuota streams_;                // open event streams
    std::filesystem::path web_root_;     // canonical, or empty when absent
    std::shared_ptr<RunRegistry> runs_;  // shared with the run event streams
};

}  // namespace optio::server
