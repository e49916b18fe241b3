// A real studio server on a free loopback port over a fresh temporary project.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include "server/events.h"
#include "server/project.h"
#include "server/server.h"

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
