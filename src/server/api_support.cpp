#include "server/api_support.h"

#include <optional>

#include "server/json_yaml.h"

namespace optio::server {

using nlohmann::json;

namespace {

// The DOM parser of nlohmann, keeping where it stopped: json::parse drops the
// position of an error that is not a parse_error (out_of_range 406, a number
// such as 1e999 that overflows a double).
class LocatingParser : public nlohmann::detail::json_sax_dom_parser<json> {
public:
    explicit LocatingParser(json& result) : json_sax_dom_parser(result, true) {}
    template <class Exception>
    bool parse_error(std::size_t position, const std::string& token, const Exception& error) {
        position_ = position;
        return json_sax_dom_parser::parse_error(position, token, error);  // throws `error`
    }
    [[nodiscard]] std::size_t position() const { return position_; }

private:
    std::size_t position_ = 0;
};

// Where the body nests arrays and objects deeper than MAX_JSON_DEPTH, if it does
// (one pass over the text, outside strings).
std::optional<std::size_t> too_deep_at(const std::string& text) {
    int depth = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\') {
                ++i;
            } else if (c == '"') {
                in_string = false;
            }
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > MAX_JSON_DEPTH) return i;
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return std::nullopt;
}

ApiError bad_json(const std::string& text, std::size_t offset, std::string detail) {
    const auto [line, column] = line_column_of(text, offset);
    return ApiError{
        400,
        "studio.bad-json",
        "request body, line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + detail,
        {{"line", line}, {"column", column}}};
}

}  // namespace

HttpResponse json_response(int status, const json& body) {
    HttpResponse response;
    response.status = status;
    // Replace invalid UTF-8 (echoed from a request) instead of throwing.
    response.body = body.dump(-1, ' ', false, json::error_handler_t::replace);
    return response;
}

HttpResponse error_response(int status, const std::string& code, const std::string& message,
                            const json& extra) {
    json error = {{"code", code}, {"message", message}};
    for (const auto& [key, value] : extra.items()) error[key] = value;
    return json_response(status, {{"error", error}});
}

const char* type_name(const json& value) {
    return value.type_name();
}

json parse_body(const HttpRequest& request) {
    if (request.body.empty()) {
        throw ApiError{400, "studio.empty-body", "request body: expected a JSON object, got nothing"};
    }
    if (const auto deep = too_deep_at(request.body)) {
        throw bad_json(request.body, *deep,
                       "arrays and objects nested deeper than " + std::to_string(MAX_JSON_DEPTH) + " levels");
    }
    json body;
    LocatingParser parser(body);
    try {
        json::sax_parse(request.body, &parser);
    } catch (const json::exception& error) {
        // Keep nlohmann's explanation, drop its exception prefix and position (we give ours).
        std::string detail = error.what();
        if (auto bracket = detail.find("] ");
            detail.rfind("[json.exception.", 0) == 0 && bracket != std::string::npos) {
            detail = detail.substr(bracket + 2);
        }
        if (auto colon = detail.find(": ");
            detail.rfind("parse error", 0) == 0 && colon != std::string::npos) {
            detail = detail.substr(colon + 2);
        }
        const std::size_t position = parser.position();
        throw bad_json(request.body, position == 0 ? 0 : position - 1, detail);
    }
    if (!body.is_object()) {
        throw ApiError{400, "studio.bad-body",
                       std::string("request body: expected a JSON object, got ") + type_name(body)};
    }
    return body;
}

json diagnostic_json(const Diagnostic& d) {
    json out = {{"code", d.code},         {"severity", to_string(d.severity)},
                {"message", d.message},   {"element", d.element},
                {"file", d.span.file},    {"line", d.span.line},
                {"column", d.span.column}};
    out["notes"] = d.notes;
    return out;
}

std::string string_field(const json& body, const std::string& name, bool required) {
    auto it = body.find(name);
    if (it == body.end() || it->is_null()) {
        if (required) {
            throw ApiError{400,
                           "studio.missing-field",
                           "request body: field '" + name + "' is required",
                           {{"field", name}}};
        }
        return {};
    }
    if (!it->is_string()) {
        throw ApiError{400,
                       "studio.bad-field",
                       "request body: field '" + name + "' must be a string, got " + type_name(*it),
                       {{"field", name}}};
    }
    return it->get<std::string>();
}

}  // namespace optio::server
