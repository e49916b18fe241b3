// A route of the studio API and one request on its way to its handler
// (StudioApi::Call, StudioApi::Route), shared by the files that hold the
// handlers (studio_api.cpp, runs_api.cpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/json_text.h"
#include "server/events.h"
#include "server/http.h"
#include "server/studio_api.h"

namespace optio::server {

// One request on its way to a route's handler.
struct StudioApi::Call {
    const HttpRequest& request;
    const Route& route;
    std::vector<std::string> params;  // the {} segments of the route's pattern, in order
    std::string client;               // X-Optio-Client: which tab, echoed in events

    void publish(EventHub& events, const std::string& type, nlohmann::json data) const {
        data["client"] = client;
        events.publish(type, dump_json_text(data));
    }
};

struct StudioApi::Route {
    std::string method;
    std::vector<std::string> pattern;  // path segments; "{}" matches any one segment
    std::size_t body_limit;            // 0: the route takes no body (one sent is ignored)
    HttpResponse (StudioApi::*handler)(const Call&);
    const MountedRoute* mounted = nullptr;  // set instead of handler for a mounted route

    [[nodiscard]] bool matches(const std::vector<std::string>& segments,
                               std::vector<std::string>& params) const {
        if (segments.size() != pattern.size()) return false;
        params.clear();
        for (std::size_t i = 0; i < pattern.size(); ++i) {
            if (pattern[i] == "{}") {
                params.push_back(segments[i]);
            } else if (pattern[i] != segments[i]) {
                return false;
            }
        }
        return true;
    }
};

}  // namespace optio::server
