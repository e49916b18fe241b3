// The service as deployed, for the tests that run `optio serve` as a child
// process: the binary, and its HTTP API with JSON in and out.
#pragma once

#include <chrono>
#include <string>

#include <httplib.h>
#include <nlohmann/json.hpp>

namespace optio::service::testing {

inline const std::string OPTIO = std::string(OPTIO_BINARY_DIR) + "/src/cli/optio";

// `optio serve`'s HTTP API on 127.0.0.1:port.
class ServeApi {
public:
    explicit ServeApi(int port) : client_("127.0.0.1", port) {
        client_.set_read_timeout(std::chrono::seconds(300));  // POST /api/service/clock answers when done
    }
    // The answer's JSON; null when there is none (the service is down) or it is not JSON.
    nlohmann::json get(const std::string& path) {
        const auto response = client_.Get(path);
        if (!response) return nlohmann::json();
        return nlohmann::json::parse(response->body, nullptr, false);
    }
    httplib::Result post(const std::string& path, const std::string& body) {
        return client_.Post(path, body, "application/json");
    }
    httplib::Result post(const std::string& path, const nlohmann::json& body) {
        return post(path, body.dump());
    }

private:
    httplib::Client client_;
};

}  // namespace optio::service::testing
