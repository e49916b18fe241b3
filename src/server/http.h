// Socket-independent HTTP values. The studio's request handling is a plain
// function HttpRequest -> HttpResponse (see studio_api.h), so it can be tested
// and fuzzed without a socket; the cpp-httplib adapter in server.cpp only
// copies these values to and from the wire.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace optio::server {

struct HttpRequest {
    std::string method = "GET";                  // upper case
    std::string path = "/";                      // already percent-decoded
    std::map<std::string, std::string> query;    // decoded query parameters
    std::map<std::string, std::string> headers;  // keys in lower case
    std::string body;
    std::string remote_address;

    [[nodiscard]] std::string header(const std::string& lower_name) const {
        auto it = headers.find(lower_name);
        return it == headers.end() ? std::string() : it->second;
    }
    [[nodiscard]] std::string query_value(const std::string& name) const {
        auto it = query.find(name);
        return it == query.end() ? std::string() : it->second;
    }
};

// A streamed answer (the runs' server-sent events): the adapter sends each
// chunk next() gives as soon as it has it. next() waits up to `timeout`:
// "" when nothing came (the adapter may send a keep-alive comment), nullopt
// when the stream has ended.
class ChunkSource {
public:
    virtual ~ChunkSource() = default;
    [[nodiscard]] virtual std::optional<std::string> next(std::chrono::milliseconds timeout) = 0;
};

struct HttpResponse {
    int status = 200;
    // "; charset=utf-8" is part of every type on purpose: it also keeps
    // cpp-httplib from brotli-compressing bodies on each request.
    // Empty: no Content-Type (a 204 has no body).
    std::string content_type = "application/json; charset=utf-8";
    std::string body;
    std::vector<std::pair<std::string, std::string>> headers;
    // Set for /api/events: the adapter streams server-sent events instead of `body`,
    // and holds `stream_slot` (the client's share of the stream limits) while it does.
    bool event_stream = false;
    std::shared_ptr<void> stream_slot;
    // Set for a run's events: streamed from this source instead (holding `stream_slot` too).
    std::shared_ptr<ChunkSource> chunks;
};

// A route a program mounts beside the studio's own (`optio serve` mounts the
// robot service's API): it goes through the same route table and the same
// checks (host, token, origin, length, media type) before its handler runs.
// A route with a body gets it parsed as the studio parses its own (a JSON
// object, bad JSON answered 400 with its line and column); others get null.
struct MountedRoute {
    std::string method;
    std::vector<std::string> pattern;  // path segments; "{}" matches any one segment
    std::size_t body_limit = 0;        // 0: the route takes no body
    std::function<HttpResponse(const HttpRequest& request, const std::vector<std::string>& params,
                               const nlohmann::json& body)>
        handler;
};

}  // namespace optio::server
