// The protocol's JSON encoding: every message round-trips, and every kind of
// malformed message is rejected with its stable code and a reason naming it.
#include <gtest/gtest.h>

#include "robot/wire/protocol.h"

namespace optio::robot::wire {
namespace {

std::string code_of(std::string_view text) {
    auto result = decode(text, "test");
    if (result.ok()) return "ok";
    return result.diagnostics().items().front().code;
}

std::string reason_of(std::string_view text) {
    auto result = decode(text, "test");
    return result.ok() ? "ok" : describe_error(result.diagnostics());
}

TEST(Wire, CommandRoundTrips) {
    const LowCommand command{"c-17", "move", {"hall01", "with space", "\"quoted\""}};
    const std::string text = encode(command);
    EXPECT_EQ(
        text,
        R"({"args":["hall01","with space","\"quoted\""],"id":"c-17","name":"move","type":"command","v":1})");
    auto decoded = decode(text, "test");
    ASSERT_TRUE(decoded.ok());
    const auto& back = std::get<LowCommand>(decoded.value());
    EXPECT_EQ(back.id, "c-17");
    EXPECT_EQ(back.name, "move");
    EXPECT_EQ(back.args, command.args);
}

TEST(Wire, EveryMessageTypeRoundTrips) {
    const std::vector<Message> messages{
        StopRequest{"s1"},
        SyncRequest{},
        CommandResult{"c1", CommandOutcome::accepted, ""},
        CommandResult{"c2", CommandOutcome::failed, "obstacle"},
        VariableUpdate{"battery_level", "42", 1700000000000},
        StatusMessage{"clarc1", RobotState::stuck, "wheel blocked", LowCommand{"c3", "say", {"hi"}}, 5, 6},
    };
    for (const Message& message : messages) {
        const std::string text = encode(message);
        auto decoded = decode(text, "test");
        ASSERT_TRUE(decoded.ok()) << text << ": " << describe_error(decoded.diagnostics());
        EXPECT_EQ(decoded.value().index(), message.index());
        EXPECT_EQ(encode(decoded.value()), text);  // print, parse, print: the same text
    }
}

TEST(Wire, StatusCarriesTheCurrentCommand) {
    auto decoded = decode(
        R"({"v":1,"type":"status","robot":"r","state":"online","current":{"id":"c9","name":"say","args":["x"]}})",
        "t");
    ASSERT_TRUE(decoded.ok());
    const auto& status = std::get<StatusMessage>(decoded.value());
    ASSERT_TRUE(status.current.has_value());
    EXPECT_EQ(status.current->name, "say");
    EXPECT_EQ(status.session, 0);
}

TEST(Wire, VariableValuesMayBeNumbersOrBooleans) {
    auto number = decode(R"({"v":1,"type":"variable","name":"battery_level","value":42})", "t");
    ASSERT_TRUE(number.ok());
    EXPECT_EQ(std::get<VariableUpdate>(number.value()).value, "42");
    auto real = decode(R"({"v":1,"type":"variable","name":"x","value":0.5})", "t");
    EXPECT_EQ(std::get<VariableUpdate>(real.value()).value, "0.5");
    auto flag = decode(R"({"v":1,"type":"variable","name":"call_cancelled","value":true})", "t");
    EXPECT_EQ(std::get<VariableUpdate>(flag.value()).value, "true");
}

TEST(Wire, ArgsMayBeOmitted) {
    auto decoded = decode(R"({"v":1,"type":"command","id":"c1","name":"play_sound"})", "t");
    ASSERT_TRUE(decoded.ok());
    EXPECT_TRUE(std::get<LowCommand>(decoded.value()).args.empty());
}

TEST(Wire, MalformedMessagesAreRejectedWithAStableCode) {
    EXPECT_EQ(code_of("{not json"), "robot.wire.invalid-json");
    EXPECT_EQ(code_of(""), "robot.wire.invalid-json");
    EXPECT_EQ(code_of("[1,2]"), "robot.wire.not-an-object");
    EXPECT_EQ(code_of(R"({"type":"command","id":"c","name":"n"})"), "robot.wire.missing-field");
    EXPECT_EQ(code_of(R"({"v":"1","type":"command","id":"c","name":"n"})"), "robot.wire.wrong-type");
    EXPECT_EQ(code_of(R"({"v":2,"type":"command","id":"c","name":"n"})"), "robot.wire.unsupported-version");
    EXPECT_EQ(code_of(R"({"v":1,"type":"dance"})"), "robot.wire.unknown-type");
    EXPECT_EQ(code_of(R"({"v":1,"type":"command","name":"n"})"), "robot.wire.missing-field");
    EXPECT_EQ(code_of(R"({"v":1,"type":"command","id":"","name":"n"})"), "robot.wire.bad-value");
    EXPECT_EQ(code_of(R"({"v":1,"type":"command","id":"c","name":"n","args":"x"})"), "robot.wire.wrong-type");
    EXPECT_EQ(code_of(R"({"v":1,"type":"command","id":"c","name":"n","args":[1]})"), "robot.wire.wrong-type");
    EXPECT_EQ(code_of(R"({"v":1,"type":"result","id":"c","outcome":"maybe"})"), "robot.wire.bad-value");
    EXPECT_EQ(code_of(R"({"v":1,"type":"result","id":"c","outcome":"failed"})"), "robot.wire.missing-field");
    EXPECT_EQ(code_of(R"({"v":1,"type":"variable","name":"x","value":[1]})"), "robot.wire.wrong-type");
    EXPECT_EQ(code_of(R"({"v":1,"type":"variable","name":"x"})"), "robot.wire.missing-field");
    EXPECT_EQ(code_of(R"({"v":1,"type":"status","robot":"r","state":"asleep"})"), "robot.wire.bad-value");
    EXPECT_EQ(code_of(R"({"v":1,"type":"status","robot":"r","state":"online","current":7})"),
              "robot.wire.wrong-type");
    EXPECT_EQ(code_of(R"({"v":1,"type":"variable","name":"x","value":1,"timestamp_ms":"now"})"),
              "robot.wire.wrong-type");
}

TEST(Wire, ReasonsNameTheProblem) {
    EXPECT_EQ(
        reason_of(R"({"v":1,"type":"dance"})"),
        "unknown message type 'dance' (expected command, stop, sync, result, variable, status, clock or "
        "clock_reply) "
        "[robot.wire.unknown-type]");
    EXPECT_EQ(reason_of(R"({"v":1,"type":"command","id":"c1","name":"move","args":["a",2]})"),
              "command: args[1] must be a string, got integer [robot.wire.wrong-type]");
    EXPECT_EQ(reason_of(R"({"v":3,"type":"command"})"),
              "message: protocol version 3 is not supported (this Optio speaks version 1) "
              "[robot.wire.unsupported-version]");
    EXPECT_EQ(reason_of(R"({"v":1,"type":"result","id":"c4","outcome":"failed"})"),
              "result: a failed result needs a 'reason' [robot.wire.missing-field]");
}

TEST(Wire, DiagnosticsLocateTheChannelAndTheElement) {
    auto result = decode(R"({"v":1,"type":"command","id":"c5","name":7})", "optio/clarc1/cmd");
    ASSERT_FALSE(result.ok());
    const Diagnostic& diagnostic = result.diagnostics().items().front();
    EXPECT_EQ(diagnostic.span.file, "optio/clarc1/cmd");
    EXPECT_EQ(diagnostic.element, "c5");
    auto broken = decode(R"({"v":1,)", "bridge stdout");
    EXPECT_EQ(broken.diagnostics().items().front().span.column, 8u);
}

TEST(Wire, UnknownExtraFieldsAreIgnoredForForwardCompatibility) {
    auto decoded = decode(R"({"v":1,"type":"result","id":"c","outcome":"done","eta_ms":5})", "t");
    EXPECT_TRUE(decoded.ok());
}

}  // namespace
}  // namespace optio::robot::wire
