// What every route handler of the studio API shares (studio_api.cpp,
// runs_api.cpp): the error thrown while handling a request, JSON answers, and
// reading a JSON body with its checks (size of nesting, numbers, the position
// of a syntax error) and its fields.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/diagnostic.h"
#include "server/http.h"

namespace optio::server {

// Thrown while handling one request; StudioApi::handle() turns it into the response.
struct ApiError {
    int status;
    std::string code;
    std::string message;
    nlohmann::json extra = nlohmann::json::object();
};

constexpr int MAX_JSON_DEPTH = 256;

[[nodiscard]] HttpResponse json_response(int status, const nlohmann::json& body);
[[nodiscard]] HttpResponse error_response(int status, const std::string& code, const std::string& message,
                                          const nlohmann::json& extra = nlohmann::json::object());
[[nodiscard]] const char* type_name(const nlohmann::json& value);
// {"code", "severity", "message", "element", "file", "line", "column", "notes"}.
[[nodiscard]] nlohmann::json diagnostic_json(const Diagnostic& diagnostic);
// The request's body as a JSON object; throws ApiError (studio.empty-body,
// studio.bad-json with line and column, studio.bad-body).
[[nodiscard]] nlohmann::json parse_body(const HttpRequest& request);
// A string field; "" when absent or null and not required; throws ApiError
// studio.missing-field / studio.bad-field (with `field`).
[[nodiscard]] std::string string_field(const nlohmann::json& body, const std::string& name, bool required);

}  // namespace optio::server
