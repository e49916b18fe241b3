#include "robot/wire/protocol.h"

#include <chrono>

#include <nlohmann/json.hpp>

#include "core/json_text.h"

namespace optio::robot::wire {
namespace {

using nlohmann::json;

// Thrown while reading one message; turned into a Result at decode().
struct WireError {
    std::string code;
    std::string message;
    std::string element;
};

[[noreturn]] void fail(std::string code, std::string message, std::string element = {}) {
    throw WireError{std::move(code), std::move(message), std::move(element)};
}

const char* json_kind(const json& value) {
    switch (value.type()) {
        case json::value_t::null: return "null";
        case json::value_t::boolean: return "boolean";
        case json::value_t::number_integer:
        case json::value_t::number_unsigned: return "integer";
        case json::value_t::number_float: return "number";
        case json::value_t::string: return "string";
        case json::value_t::array: return "array";
        case json::value_t::object: return "object";
        default: return "value";
    }
}

// Reads fields of one object, naming the message type and id in errors.
class Reader {
public:
    Reader(const json& object, std::string context) : object_(object), context_(std::move(context)) {}

    [[nodiscard]] const json* find(const char* key) const {
        const auto it = object_.find(key);
        return it == object_.end() ? nullptr : &*it;
    }
    std::string string(const char* key, bool non_empty = true) const {
        const json* value = find(key);
        if (!value) fail("robot.wire.missing-field", context_ + ": missing field '" + key + "'", element_);
        return as_string(*value, key, non_empty);
    }
    std::string optional_string(const char* key) const {
        const json* value = find(key);
        return value && !value->is_null() ? as_string(*value, key, false) : std::string();
    }
    std::int64_t integer(const char* key) const {
        if (!find(key))
            fail("robot.wire.missing-field", context_ + ": missing field '" + key + "'", element_);
        return optional_integer(key);
    }
    bool optional_bool(const char* key, bool otherwise) const {
        const json* value = find(key);
        if (!value || value->is_null()) return otherwise;
        if (!value->is_boolean())
            fail("robot.wire.wrong-type",
                 context_ + ": field '" + key + "' must be true or false, got " + json_kind(*value),
                 element_);
        return value->get<bool>();
    }
    std::int64_t optional_integer(const char* key) const {
        const json* value = find(key);
        if (!value || value->is_null()) return 0;
        if (!value->is_number_integer())
            fail("robot.wire.wrong-type",
                 context_ + ": field '" + key + "' must be an integer, got " + json_kind(*value), element_);
        return value->get<std::int64_t>();
    }
    std::vector<std::string> string_array(const char* key) const {
        std::vector<std::string> out;
        const json* value = find(key);
        if (!value || value->is_null()) return out;
        if (!value->is_array())
            fail("robot.wire.wrong-type",
                 context_ + ": field '" + key + "' must be an array of strings, got " + json_kind(*value),
                 element_);
        for (std::size_t i = 0; i < value->size(); ++i) {
            const json& item = (*value)[i];
            if (!item.is_string())
                fail("robot.wire.wrong-type",
                     context_ + ": " + key + "[" + std::to_string(i) + "] must be a string, got " +
                         json_kind(item),
                     element_);
            out.push_back(item.get<std::string>());
        }
        return out;
    }
    void set_element(std::string element) { element_ = std::move(element); }
    [[nodiscard]] const std::string& context() const { return context_; }
    [[nodiscard]] const std::string& element() const { return element_; }

private:
    std::string as_string(const json& value, const char* key, bool non_empty) const {
        if (!value.is_string())
            fail("robot.wire.wrong-type",
                 context_ + ": field '" + key + "' must be a string, got " + json_kind(value), element_);
        std::string text = value.get<std::string>();
        if (non_empty && text.empty())
            fail("robot.wire.bad-value", context_ + ": field '" + key + "' must not be empty", element_);
        return text;
    }
    const json& object_;
    std::string context_;
    std::string element_;
};

// Variables arrive as JSON strings, numbers or booleans; the link carries text.
std::string value_text(const json& value, const Reader& reader) {
    if (value.is_string()) {
        if (value.get_ref<const std::string&>().size() > MAX_VALUE_BYTES)
            fail("robot.wire.value-too-large",
                 reader.context() + ": value of " +
                     std::to_string(value.get_ref<const std::string&>().size()) +
                     " bytes is over the limit of " + std::to_string(MAX_VALUE_BYTES) + " bytes",
                 reader.element());
        return value.get<std::string>();
    }
    if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
    if (value.is_number()) return value.dump();
    fail("robot.wire.wrong-type",
         reader.context() + ": field 'value' must be a string, number or boolean, got " + json_kind(value),
         reader.element());
}

LowCommand read_command(Reader& reader) {
    LowCommand command;
    command.id = reader.string("id");
    reader.set_element(command.id);
    command.name = reader.string("name");
    command.args = reader.string_array("args");
    return command;
}

CommandOutcome read_outcome(const Reader& reader) {
    const std::string text = reader.string("outcome");
    if (text == "accepted") return CommandOutcome::accepted;
    if (text == "done") return CommandOutcome::done;
    if (text == "failed") return CommandOutcome::failed;
    fail("robot.wire.bad-value",
         reader.context() + ": outcome '" + text + "' is not one of accepted, done, failed",
         reader.element());
}

RobotState read_state(const Reader& reader) {
    const std::string text = reader.string("state");
    if (text == "online") return RobotState::online;
    if (text == "offline") return RobotState::offline;
    if (text == "stuck") return RobotState::stuck;
    fail("robot.wire.bad-value",
         reader.context() + ": state '" + text + "' is not one of online, offline, stuck", reader.element());
}

Message read_message(const json& object) {
    if (!object.is_object())
        fail("robot.wire.not-an-object",
             std::string("a message must be a JSON object, got ") + json_kind(object));
    Reader envelope(object, "message");
    const json* version = envelope.find("v");
    if (!version) fail("robot.wire.missing-field", "message: missing protocol version field 'v'");
    if (!version->is_number_integer())
        fail("robot.wire.wrong-type",
             std::string("message: field 'v' must be an integer, got ") + json_kind(*version));
    if (version->get<std::int64_t>() != PROTOCOL_VERSION)
        fail("robot.wire.unsupported-version", "message: protocol version " + version->dump() +
                                                   " is not supported (this Optio speaks version " +
                                                   std::to_string(PROTOCOL_VERSION) + ")");
    const std::string type = envelope.string("type");
    Reader reader(object, type);
    if (const json* id = reader.find("id"); id && id->is_string()) reader.set_element(id->get<std::string>());

    if (type == "command") return read_command(reader);
    if (type == "stop") return StopRequest{reader.optional_string("id")};
    if (type == "sync") return SyncRequest{};
    if (type == "result") {
        CommandResult result;
        result.id = reader.string("id");
        result.outcome = read_outcome(reader);
        result.reason = reader.optional_string("reason");
        if (result.outcome == CommandOutcome::failed && result.reason.empty())
            fail("robot.wire.missing-field", "result: a failed result needs a 'reason'", result.id);
        return result;
    }
    if (type == "variable") {
        VariableUpdate update;
        update.name = reader.string("name");
        reader.set_element(update.name);
        const json* value = reader.find("value");
        if (!value) fail("robot.wire.missing-field", "variable: missing field 'value'", update.name);
        update.value = value_text(*value, reader);
        update.timestamp_ms = reader.optional_integer("timestamp_ms");
        return update;
    }
    if (type == "status") {
        StatusMessage status;
        status.robot = reader.string("robot");
        reader.set_element(status.robot);
        status.state = read_state(reader);
        status.detail = reader.optional_string("detail");
        status.session = reader.optional_integer("session");
        status.timestamp_ms = reader.optional_integer("timestamp_ms");
        if (const json* current = reader.find("current"); current && !current->is_null()) {
            if (!current->is_object())
                fail("robot.wire.wrong-type",
                     std::string("status: field 'current' must be a command object or null, got ") +
                         json_kind(*current),
                     status.robot);
            Reader inner(*current, "status.current");
            status.current = read_command(inner);
        }
        return status;
    }
    if (type == "clock") {
        ClockRequest request;
        request.seq = reader.integer("seq");
        request.to_ms = reader.integer("to_ms");
        if (request.to_ms < 0) fail("robot.wire.bad-value", "clock: 'to_ms' must not be negative");
        return request;
    }
    if (type == "clock_reply") {
        ClockReply reply;
        reply.seq = reader.integer("seq");
        reply.follows = reader.optional_bool("follows", true);
        reply.now_ms = reader.optional_integer("now_ms");
        if (const json* next = reader.find("next_ms"); next && !next->is_null())
            reply.next_ms = reader.integer("next_ms");
        reply.published = reader.optional_integer("published");
        return reply;
    }
    fail("robot.wire.unknown-type",
         "unknown message type '" + type +
             "' (expected command, stop, sync, result, variable, status, clock or clock_reply)",
         reader.element());
}

json command_json(const LowCommand& command) {
    return json{{"id", command.id}, {"name", command.name}, {"args", command.args}};
}

}  // namespace

const char* to_string(CommandOutcome outcome) {
    switch (outcome) {
        case CommandOutcome::accepted: return "accepted";
        case CommandOutcome::done: return "done";
        case CommandOutcome::failed: return "failed";
    }
    return "done";
}

const char* to_string(RobotState state) {
    switch (state) {
        case RobotState::online: return "online";
        case RobotState::offline: return "offline";
        case RobotState::stuck: return "stuck";
    }
    return "online";
}

std::string message_type(const Message& message) {
    static const char* const NAMES[] = {"command",  "stop",   "sync",  "result",
                                        "variable", "status", "clock", "clock_reply"};
    return NAMES[message.index()];
}

std::int64_t now_ms() {
    using namespace std::chrono;
    return duration_cast<milliseconds>(system_clock::now().time_since_epoch()).count();
}

std::string encode_alert(const RunAlert& alert) {
    json out{{"v", PROTOCOL_VERSION}, {"type", "alert"}, {"run", alert.run}, {"message", alert.message}};
    if (!alert.action.empty()) out["action"] = alert.action;
    if (!alert.reason.empty()) out["reason"] = alert.reason;
    out["timestamp_ms"] = now_ms();
    return out.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string encode(const Message& message) {
    json out{{"v", PROTOCOL_VERSION}, {"type", message_type(message)}};
    std::visit(
        [&out](const auto& m) {
            using T = std::decay_t<decltype(m)>;
            if constexpr (std::is_same_v<T, LowCommand>) {
                out.update(command_json(m));
            } else if constexpr (std::is_same_v<T, StopRequest>) {
                if (!m.id.empty()) out["id"] = m.id;
            } else if constexpr (std::is_same_v<T, SyncRequest>) {
            } else if constexpr (std::is_same_v<T, CommandResult>) {
                out["id"] = m.id;
                out["outcome"] = to_string(m.outcome);
                if (!m.reason.empty()) out["reason"] = m.reason;
            } else if constexpr (std::is_same_v<T, VariableUpdate>) {
                out["name"] = m.name;
                out["value"] = m.value;
                out["timestamp_ms"] = m.timestamp_ms;
            } else if constexpr (std::is_same_v<T, ClockRequest>) {
                out["seq"] = m.seq;
                out["to_ms"] = m.to_ms;
            } else if constexpr (std::is_same_v<T, ClockReply>) {
                out["seq"] = m.seq;
                out["follows"] = m.follows;
                out["now_ms"] = m.now_ms;
                out["next_ms"] = m.next_ms ? json(*m.next_ms) : json(nullptr);
                out["published"] = m.published;
            } else {
                static_assert(std::is_same_v<T, StatusMessage>);
                out["robot"] = m.robot;
                out["state"] = to_string(m.state);
                if (!m.detail.empty()) out["detail"] = m.detail;
                out["current"] = m.current ? command_json(*m.current) : json(nullptr);
                out["session"] = m.session;
                out["timestamp_ms"] = m.timestamp_ms;
            }
        },
        message);
    return out.dump(-1, ' ', false, json::error_handler_t::replace);
}

Result<Message> decode(std::string_view text, std::string_view where) {
    const std::string file(where);
    if (text.size() > MAX_MESSAGE_BYTES) {
        Diagnostic diagnostic;
        diagnostic.code = "robot.wire.too-large";
        diagnostic.span = SourceSpan{file, 1, 1};
        diagnostic.message = "message of " + std::to_string(text.size()) + " bytes is over the limit of " +
                             std::to_string(MAX_MESSAGE_BYTES) + " bytes";
        return diagnostic;
    }
    auto parsed = parse_json_text(text, file, "robot.wire.invalid-json");
    if (!parsed.ok()) return parsed.diagnostics();
    Diagnostic diagnostic;
    diagnostic.span = SourceSpan{file, 1, 1};
    try {
        return read_message(parsed.value());
    } catch (const WireError& error) {
        diagnostic.code = error.code;
        diagnostic.message = error.message;
        diagnostic.element = error.element;
    } catch (const nlohmann::json::exception& error) {
        // read_message checks every type before reading it; this is the last net.
        diagnostic.code = "robot.wire.bad-value";
        diagnostic.message = std::string("message: unreadable value (") + error.what() + ")";
    }
    diagnostic.source_line = std::string(text.substr(0, 200));
    return diagnostic;
}

std::string clip_raw(std::string_view raw) {
    if (raw.size() <= MAX_RAW_IN_REPORT) return std::string(raw);
    std::size_t cut = MAX_RAW_IN_REPORT;
    // Never cut a UTF-8 sequence in two.
    while (cut > 0 && (static_cast<unsigned char>(raw[cut]) & 0xC0) == 0x80) --cut;
    return std::string(raw.substr(0, cut)) + "... (" + std::to_string(raw.size()) + " bytes)";
}

std::string describe_error(const DiagnosticList& diagnostics) {
    if (diagnostics.empty()) return "unknown error";
    const Diagnostic& first = diagnostics.items().front();
    return first.message + " [" + first.code + "]";
}

}  // namespace optio::robot::wire
