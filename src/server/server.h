// `optio studio`: the HTTP server of the web studio. It serves the built web
// app and the API of StudioApi (studio_api.h) over cpp-httplib.
//
// Security (docs/api.md): it binds 127.0.0.1 by default. Bound to any other
// address it requires an access token (generated if none is given) on every
// /api/ call. Writes are refused from pages of other origins unless listed in
// allowed_origins.
//
// Starvation: every connection gets its own thread (started on demand, up to
// max_connections), so open event streams and slow clients never hold up
// another client; each remote address may hold max_connections_per_client
// connections (429 beyond) and the server max_connections (503 beyond); a
// request's headers must arrive within header_timeout_seconds and its body
// within body_timeout_seconds after them.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/result.h"
#include "server/http.h"

namespace optio::server {

struct ServerOptions {
    std::filesystem::path project_dir;
    std::filesystem::path web_dir;
    std::string host = "127.0.0.1";
    int port = 8080;                           // 0: any free port
    std::string token;                         // required when host is not loopback; generated if empty then
    int threads = 32;                          // connection threads started up front; more start on demand
    std::vector<std::string> allowed_origins;  // --allow-origin, e.g. "http://localhost:5173"
    int max_connections_per_client = 64;
    int max_connections = 512;
    int max_streams_per_client = 16;  // open /api/events per remote address
    int max_streams = 64;
    int header_timeout_seconds = 10;
    int body_timeout_seconds = 30;
    int keep_alive_timeout_seconds = 5;
    std::vector<MountedRoute> mounted;  // routes beside the studio's (`optio serve`: the robot service)
};

[[nodiscard]] bool is_loopback_host(const std::string& host);
// A random URL-safe token (32 hex characters from std::random_device).
[[nodiscard]] std::string generate_token();

class StudioServer {
public:
    explicit StudioServer(ServerOptions options);
    ~StudioServer();
    StudioServer(const StudioServer&) = delete;
    StudioServer& operator=(const StudioServer&) = delete;

    // Binds the socket; returns the port, or a diagnostic (port in use, bad host, bad project).
    [[nodiscard]] Result<int> bind();
    // Serves until stop() (from another thread or a signal handler thread).
    void run();
    // bind() must have succeeded; serves on a background thread.
    void start();
    void stop();

    [[nodiscard]] int port() const;
    [[nodiscard]] const std::string& token() const;
    [[nodiscard]] std::string url() const;
    // After bind(): an event on /api/events, to every open stream (`event: <type>`, `data: <data>`).
    void publish(const std::string& type, const std::string& data);
    [[nodiscard]] std::size_t open_streams()
        const;  // /api/events streams open now  // http://host:port/ (with ?token= when needed)

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace optio::server
