// A real studio server on a free loopback port over a fresh temporary project.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <netinet/in.h>
#include <nlohmann/json.hpp>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "server/events.h"
#include "server/project.h"
#include "server/server.h"
#include "server/studio_api.h"

namespace optio::server::testing {

inline std::filesystem::path make_temp_dir(const std::string& prefix) {
    std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
    char* made = ::mkdtemp(pattern.data());
    if (made == nullptr) throw std::runtime_error("mkdtemp failed");
    return made;
}

inline void write_text(const std::filesystem::path& path, const std::string& text) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

inline std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// StudioApi without a socket, over a temporary project holding usecases/a.yaml.
class HandlerTest : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = make_temp_dir("optio-studio-handler");
        write_text(root_ / "usecases" / "a.yaml", "x: 1\n");
        make_api({});
    }
    void TearDown() override {
        api_.reset();
        std::filesystem::remove_all(root_);
    }

    StudioApi& make_api(ApiOptions options) {
        options.project_dir = root_;
        if (options.web_dir.empty()) options.web_dir = root_ / "none";
        api_ = std::make_unique<StudioApi>(options);
        return *api_;
    }

    // As the adapter passes it: Host, and Content-Type and Content-Length for a body.
    static HttpRequest request(std::string method, std::string path, std::string body = "",
                               std::string type = "application/json") {
        HttpRequest r;
        r.method = std::move(method);
        r.path = std::move(path);
        r.body = std::move(body);
        r.headers["host"] = "127.0.0.1:8080";
        if (!type.empty()) r.headers["content-type"] = std::move(type);
        if (!r.body.empty()) r.headers["content-length"] = std::to_string(r.body.size());
        return r;
    }

    static std::string header(const HttpResponse& response, const std::string& name) {
        for (const auto& [key, value] : response.headers) {
            if (key == name) return value;
        }
        return {};
    }

    std::filesystem::path root_;
    std::unique_ptr<StudioApi> api_;
};

// A plain TCP connection to the studio from a chosen loopback address
// (127.0.0.0/8 is all loopback), for requests httplib::Client will not send
// and for many clients at once.
class RawConnection {
public:
    RawConnection(int port, const std::string& from = "127.0.0.1") {
        fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in local{};
        local.sin_family = AF_INET;
        ::inet_pton(AF_INET, from.c_str(), &local.sin_addr);
        ::bind(fd_, reinterpret_cast<sockaddr*>(&local), sizeof local);
        sockaddr_in server{};
        server.sin_family = AF_INET;
        server.sin_port = htons(static_cast<uint16_t>(port));
        ::inet_pton(AF_INET, "127.0.0.1", &server.sin_addr);
        connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&server), sizeof server) == 0;
    }
    ~RawConnection() {
        if (fd_ >= 0) ::close(fd_);
    }
    RawConnection(const RawConnection&) = delete;
    RawConnection& operator=(const RawConnection&) = delete;

    [[nodiscard]] bool connected() const { return connected_; }
    bool send(const std::string& text) {
        return ::send(fd_, text.data(), text.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(text.size());
    }
    // What arrives until `until` is in it, the peer closes, or `timeout_ms` pass.
    std::string receive(const std::string& until = "", int timeout_ms = 5000) {
        std::string got;
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
        while (std::chrono::steady_clock::now() < deadline) {
            if (!until.empty() && got.find(until) != std::string::npos) break;
            pollfd fd{fd_, POLLIN, 0};
            if (::poll(&fd, 1, 50) <= 0) continue;
            char buffer[4096];
            const ssize_t n = ::recv(fd_, buffer, sizeof buffer, 0);
            if (n <= 0) break;
            got.append(buffer, static_cast<std::size_t>(n));
        }
        return got;
    }

private:
    int fd_ = -1;
    bool connected_ = false;
};

class StudioServerTest : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = make_temp_dir("optio-studio-test");
        project_ = root_ / "project";
        web_ = root_ / "web";
        write_text(web_ / "index.html", "<!doctype html><title>Optio Studio</title><div id=root></div>");
        write_text(web_ / "assets" / "app-1234.js", std::string(20000, 'x'));
        write_text(project_ / "usecases" / "announcer.yaml", "name: announcer\nrobot: clarc\n");
        write_text(project_ / "robots" / "clarc" / "low_actions.csv", "name,parameters\nmove,point\n");
        start_server();
    }

    void TearDown() override {
        server_.reset();
        std::error_code error;
        std::filesystem::remove_all(root_, error);
    }

    virtual ServerOptions options() {
        ServerOptions o;
        o.project_dir = project_;
        o.web_dir = web_;
        o.port = 0;
        o.threads = 8;
        return o;
    }

    void start_server() {
        server_ = std::make_unique<StudioServer>(options());
        auto bound = server_->bind();
        ASSERT_TRUE(bound.ok());
        port_ = *bound;
        server_->start();
    }

    httplib::Client client() {
        httplib::Client c("127.0.0.1", port_);
        c.set_read_timeout(10, 0);
        c.set_decompress(false);
        return c;
    }

    static nlohmann::json body_of(const httplib::Result& result) {
        if (!result) return nullptr;
        return nlohmann::json::parse(result->body, nullptr, false);
    }

    httplib::Result post_json(const std::string& path, const nlohmann::json& body) {
        return client().Post(path, body.dump(), "application/json");
    }
    httplib::Result put_json(const std::string& path, const nlohmann::json& body) {
        return client().Put(path, body.dump(), "application/json");
    }

    std::filesystem::path root_;
    std::filesystem::path project_;
    std::filesystem::path web_;
    std::unique_ptr<StudioServer> server_;
    int port_ = 0;
};

}  // namespace optio::server::testing
