// `optio studio`: the HTTP server of the web studio. It serves the built web
// app and the API of StudioApi (studio_api.h) over cpp-httplib, with a thread
// pool large enough for several tabs holding an event stream each.
//
// Security: it binds 127.0.0.1 by default. Bound to any other address it
// requires an access token (generated if none is given) on every /api/ call.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "core/result.h"

namespace optio::server {

struct ServerOptions {
    std::filesystem::path project_dir;
    std::filesystem::path web_dir;
    std::string host = "127.0.0.1";
    int port = 8080;    // 0: any free port
    std::string token;  // required when host is not loopback; generated if empty then
    int threads = 32;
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
    [[nodiscard]] std::string url() const;  // http://host:port/ (with ?token= when needed)

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace optio::server
