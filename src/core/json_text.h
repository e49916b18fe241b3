// parse_json_text: the one way Optio reads JSON from outside (robot messages,
// bundle manifests); dump_json_text the one way it writes JSON. Never throws: every failure of nlohmann's parser
// (syntax, a number out of double range such as 1e999, nesting deeper than
// the limit) becomes one diagnostic at file:line:col, with a message that
// says what was expected instead of nlohmann's exception text.
//
// Header-only, so core needs no JSON library: include it only from a module
// that links nlohmann_json (robot, compiler, executor, cli).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/result.h"

namespace optio {

// Objects and arrays nested deeper than this are refused (no message or manifest needs more).
inline constexpr std::size_t JSON_MAX_DEPTH = 64;

namespace json_text_detail {

// nlohmann's DOM builder, which also notes where and why parsing stopped.
class LocatingSax : public nlohmann::detail::json_sax_dom_parser<nlohmann::json> {
public:
    using Base = nlohmann::detail::json_sax_dom_parser<nlohmann::json>;
    explicit LocatingSax(nlohmann::json& root) : Base(root, false) {}

    bool start_object(std::size_t elements) { return enter() && Base::start_object(elements); }
    bool end_object() { return leave() && Base::end_object(); }
    bool start_array(std::size_t elements) { return enter() && Base::start_array(elements); }
    bool end_array() { return leave() && Base::end_array(); }

    // Called for syntax errors and for numbers out of range, with the byte offset reached.
    bool parse_error(std::size_t position, const std::string& token,
                     const nlohmann::detail::exception& error) {
        position_ = position;
        if (error.id == 406) {
            // Reported after the number's last digit: point at its first.
            position_ = position >= token.size() ? position - token.size() + 1 : 1;
            message_ =
                "number " + token + " is out of range (a JSON number must fit a double, about ±1.8e308)";
        } else {
            std::string what = error.what();
            // "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error ..."
            const auto colon = what.find(": ");
            message_ = colon == std::string::npos ? what : what.substr(colon + 2);
        }
        return false;
    }

    std::size_t position_ = 0;
    std::string message_;

private:
    bool enter() {
        if (++depth_ <= JSON_MAX_DEPTH) return true;
        message_ = "objects and arrays nested deeper than " + std::to_string(JSON_MAX_DEPTH) + " levels";
        too_deep_ = true;
        return false;
    }
    bool leave() {
        --depth_;
        return true;
    }
    std::size_t depth_ = 0;

public:
    bool too_deep_ = false;
};

}  // namespace json_text_detail

// Line and column (1-based) of byte `offset` of `text`.
inline SourceSpan json_position(std::string_view text, std::size_t offset, const std::string& file) {
    SourceSpan span{file, 1, 1};
    const std::size_t end = offset < text.size() ? offset : text.size();
    for (std::size_t i = 0; i < end; ++i) {
        if (text[i] == '\n') {
            ++span.line;
            span.column = 1;
        } else {
            ++span.column;
        }
    }
    return span;
}

// `code` names the diagnostic ("robot.wire.invalid-json", "executor.bundle-manifest").
inline Result<nlohmann::json> parse_json_text(std::string_view text, const std::string& file,
                                              const std::string& code) {
    nlohmann::json root;
    json_text_detail::LocatingSax sax(root);
    std::size_t offset = 0;
    std::string message;
    try {
        if (nlohmann::json::sax_parse(text.begin(), text.end(), &sax)) return root;
        // nlohmann reports the offset one past the offending byte; a nesting
        // error has none, so it points at the start.
        offset = sax.too_deep_ || sax.position_ == 0 ? 0 : sax.position_ - 1;
        message = sax.message_.empty() ? "not valid JSON" : sax.message_;
    } catch (const nlohmann::json::exception& error) {
        message = std::string("not valid JSON (") + error.what() + ")";
    }
    Diagnostic diagnostic;
    diagnostic.code = code;
    diagnostic.span = json_position(text, offset, file);
    diagnostic.message = "not valid JSON: " + message;
    // The offending line, clipped, for the caret display.
    std::size_t line_start = offset < text.size() ? offset : text.size();
    while (line_start > 0 && text[line_start - 1] != '\n') --line_start;
    const std::size_t line_end = text.find('\n', line_start);
    diagnostic.source_line = std::string(text.substr(
        line_start, std::min<std::size_t>(
                        200, (line_end == std::string_view::npos ? text.size() : line_end) - line_start)));
    return diagnostic;
}

// The one way Optio writes JSON: never throws. Text that is not valid UTF-8
// (a file name or a value read from a robot, say) is written with U+FFFD in
// place of each bad byte, where nlohmann's dump() would throw type_error 316.
template <typename Json>
std::string dump_json_text(const Json& value, int indent = -1) {
    return value.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace optio
