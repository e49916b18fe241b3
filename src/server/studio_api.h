// The studio's request handling, independent of sockets: StudioApi::handle
// maps one HttpRequest to one HttpResponse. Routes (see docs/api.md):
//
//   GET  /api/info                       version, project, what is available
//   GET  /api/usecases                   list      POST /api/usecases  create
//   GET  /api/usecases/{id}              read      PUT  .../{id}       save (with revision)
//   DELETE /api/usecases/{id}            delete    POST .../{id}/rename
//   GET  /api/usecases/{id}/bundle       the compiled bundle as a .zip
//   POST /api/check | /api/compile | /api/plan | /api/refresh   on a model in the body, or a saved id
//   GET  /api/robots, /api/robots/{name}; POST /api/robots; DELETE; POST .../rename;
//   PUT|DELETE /api/robots/{name}/files/{file}
//   GET  /api/events                     server-sent events (streamed by the adapter)
//   GET  anything else                   the built web app (index.html for app routes)
//
// Errors are JSON: {"error": {"code", "message", ...}} with a 4xx status for
// bad requests (bad JSON names its line and column) and 409 for conflicts.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "server/events.h"
#include "server/http.h"
#include "server/project.h"
#include "server/use_case_service.h"

namespace optio::server {

struct ApiOptions {
    std::filesystem::path project_dir;
    std::filesystem::path web_dir;  // the built web app (web/dist); may be missing
    std::string token;              // empty: no token required
    bool check_host = true;         // loopback without token: refuse foreign Host headers (DNS rebinding)
};

class StudioApi {
public:
    explicit StudioApi(ApiOptions options);

    [[nodiscard]] HttpResponse handle(const HttpRequest& request);
    [[nodiscard]] EventHub& events() { return events_; }
    [[nodiscard]] Project& project() { return project_; }

private:
    HttpResponse route(const HttpRequest& request);
    HttpResponse serve_static(const HttpRequest& request) const;

    ApiOptions options_;
    Project project_;
    UseCaseService service_;
    EventHub events_;
    std::filesystem::path web_root_;  // canonical, or empty when absent
};

}  // namespace optio::server
