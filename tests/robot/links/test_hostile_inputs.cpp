// Hostile robot messages (issue 17): numbers out of double range, nesting,
// oversized messages and values. Each is refused as malformed with a reason,
// on every channel, and the process and the link keep working afterwards.
#include <string>

#include <gtest/gtest.h>

#include "broker.h"
#include "link_checks.h"
#include "robot/mqtt/fleet.h"
#include "robot/process/process_link.h"
#include "robot/wire/protocol.h"

namespace optio::robot::testing {
namespace {

using namespace std::chrono_literals;

const Diagnostic& first_error(const Result<wire::Message>& result) {
    return result.diagnostics().items().front();
}

// ------------------------------------------------------------ the decoder

TEST(HostileWire, ANumberOutOfDoubleRangeIsInvalidJsonAtItsColumnInEveryField) {
    const std::vector<std::string> messages{
        R"({"v":1,"type":"variable","name":"x","value":1e999})",
        R"({"v":1,"type":"variable","name":"x","value":1,"extra":-1e999})",
        R"({"v":1,"type":"variable","name":"x","value":1,"timestamp_ms":1e999})",
        R"({"v":1,"type":"status","robot":"r","state":"online","session":1e999})",
        R"({"v":1,"type":"command","id":"c","name":"move","args":["a"],"n":1e999})",
        R"({"v":1e999,"type":"stop"})",
    };
    for (const auto& text : messages) {
        SCOPED_TRACE(text);
        const auto result = wire::decode(text, "optio/r/vars");
        ASSERT_FALSE(result.ok());
        const Diagnostic& d = first_error(result);
        EXPECT_EQ(d.code, "robot.wire.invalid-json");
        EXPECT_EQ(d.span.file, "optio/r/vars");
        auto at = text.find("1e999");
        if (text[at - 1] == '-') --at;  // the number starts at its sign
        EXPECT_EQ(d.span.column, static_cast<std::uint32_t>(at + 1));
        EXPECT_NE(d.message.find("1e999 is out of range"), std::string::npos) << d.message;
    }
}

TEST(HostileWire, DeepNestingIsRefusedWithoutRecursion) {
    const std::string deep =
        R"({"v":1,"type":"stop","x":)" + std::string(100000, '[') + std::string(100000, ']') + "}";
    const auto result = wire::decode(deep, "t");
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(first_error(result).code, "robot.wire.invalid-json");
    const std::string nested =
        R"({"v":1,"type":"stop","x":)" + std::string(65, '[') + std::string(65, ']') + "}";
    const auto refused = wire::decode(nested, "t");
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(first_error(refused).code, "robot.wire.invalid-json");
    EXPECT_NE(first_error(refused).message.find("nested deeper than 64"), std::string::npos);
    const std::string fine =
        R"({"v":1,"type":"stop","x":)" + std::string(60, '[') + std::string(60, ']') + "}";
    EXPECT_TRUE(wire::decode(fine, "t").ok());
}

TEST(HostileWire, OversizedMessagesAndValuesAreRefused) {
    const std::string big_value(wire::MAX_VALUE_BYTES + 1, 'x');
    const auto value =
        wire::decode(R"({"v":1,"type":"variable","name":"map","value":")" + big_value + "\"}", "t");
    ASSERT_FALSE(value.ok());
    EXPECT_EQ(first_error(value).code, "robot.wire.value-too-large");
    EXPECT_EQ(first_error(value).element, "map");
    const std::string limit_value(wire::MAX_VALUE_BYTES, 'x');
    EXPECT_TRUE(
        wire::decode(R"({"v":1,"type":"variable","name":"map","value":")" + limit_value + "\"}", "t").ok());
    const std::string huge(wire::MAX_MESSAGE_BYTES + 1, ' ');
    const auto message = wire::decode(huge, "t");
    ASSERT_FALSE(message.ok());
    EXPECT_EQ(first_error(message).code, "robot.wire.too-large");
}

TEST(HostileWire, ARefusedMessageIsQuotedClippedOnACharacterBoundary) {
    std::string raw(wire::MAX_RAW_IN_REPORT - 1, 'a');
    raw += "\xC3\xA9";  // é across the cut
    raw += std::string(1000, 'b');
    const std::string clipped = wire::clip_raw(raw);
    EXPECT_EQ(clipped, std::string(wire::MAX_RAW_IN_REPORT - 1, 'a') + "... (" + std::to_string(raw.size()) +
                           " bytes)");
    EXPECT_EQ(wire::clip_raw("short"), "short");
}

// ------------------------------------------------------------ the links

struct HostileBroker : OverTheBroker {};

TEST_F(HostileBroker, TheControllerRefusesOutOfRangeNumbersOnVarsAndStatusAndKeepsWorking) {
    RawClient raw(broker, {});
    raw.publish("optio/clarc1/vars", R"({"v":1,"type":"variable","name":"battery_level","value":1e999})");
    raw.publish("optio/clarc1/vars",
                R"({"v":1,"type":"variable","name":"battery_level","value":5,"timestamp_ms":1e999})");
    raw.publish("optio/clarc1/status",
                R"({"v":1,"type":"status","robot":"clarc1","state":"online","session":1e999})");
    raw.publish("optio/clarc1/vars", R"({"v":1,"type":"variable","name":"map","value":")" +
                                         std::string(wire::MAX_VALUE_BYTES + 1, 'm') + "\"}");
    ASSERT_TRUE(events.wait_for_count<MalformedMessage>(4));
    const auto malformed = events.all<MalformedMessage>();
    for (std::size_t i = 0; i < 3; ++i)
        EXPECT_NE(malformed[i].reason.find("[robot.wire.invalid-json]"), std::string::npos)
            << malformed[i].reason;
    EXPECT_NE(malformed[3].reason.find("[robot.wire.value-too-large]"), std::string::npos);
    EXPECT_LT(malformed[3].raw.size(), 600u);  // reported clipped, not 64 KiB again
    link.send(LowCommand{"c1", "say", {}});
    EXPECT_TRUE(wait_until([&] { return events.finals().size() == 1; }));
}

TEST_F(HostileBroker, TheRobotSideRefusesAnOutOfRangeCommandAndKeepsWorking) {
    RawClient raw(broker, {});
    raw.publish("optio/clarc1/cmd",
                R"({"v":1,"type":"command","id":"c9","name":"move","args":["a"],"eta":1e999})");
    ASSERT_TRUE(endpoint_logged("robot.wire.invalid-json"));
    EXPECT_TRUE(endpoint.executed().empty());
    link.send(LowCommand{"c1", "say", {}});
    EXPECT_TRUE(wait_until([&] { return events.finals().size() == 1; }));
}

TEST(HostileFleet, ARetainedStatusOutOfRangeIsListedAsMalformed) {
    Broker broker{false};
    {
        RawClient raw(broker, {});
        raw.publish("optio/ghost/status",
                    R"({"v":1,"type":"status","robot":"ghost","state":"online","timestamp_ms":1e999})", true);
        RawClient check(broker, {"optio/+/status"});
        ASSERT_TRUE(wait_until([&] { return !check.received().empty(); }));
    }
    const auto fleet = mqtt::list_robots(settings_for(broker, "fleet"), 300ms, 5000ms);
    ASSERT_EQ(fleet.size(), 1u);
    EXPECT_EQ(fleet[0].status.robot, "ghost");
    EXPECT_EQ(fleet[0].status.state, RobotState::offline);
    EXPECT_NE(fleet[0].malformed.find("[robot.wire.invalid-json]"), std::string::npos) << fleet[0].malformed;
}

TEST(HostileBridge, OutOfRangeAndOverlongLinesAreRefusedAndTheBridgeIsStillHeard) {
    EventLog events;
    const std::string hello = R"({"v":1,"type":"status","robot":"t","state":"online"})";
    // 600 000 bytes without a newline, then a variable: the variable still arrives.
    process::ProcessLink link(
        shell("echo '" + hello +
              "'; echo '{\"v\":1,\"type\":\"variable\",\"name\":\"x\",\"value\":1e999}'; "
              "head -c 600000 /dev/zero | tr '\\0' 'x'; echo; "
              "echo '{\"v\":1,\"type\":\"variable\",\"name\":\"x\",\"value\":\"ok\"}'; exec sleep 30"));
    link.set_event_handler(events.handler());
    link.connect();
    ASSERT_TRUE(events.wait_for_count<VariableUpdate>(1));
    const auto malformed = events.all<MalformedMessage>();
    ASSERT_EQ(malformed.size(), 2u);
    EXPECT_NE(malformed[0].reason.find("[robot.wire.invalid-json]"), std::string::npos);
    EXPECT_NE(malformed[1].reason.find("[robot.wire.too-large]"), std::string::npos);
    EXPECT_LT(malformed[1].raw.size(), 600u);
    EXPECT_EQ(events.all<VariableUpdate>()[0].value, "ok");
}

}  // namespace
}  // namespace optio::robot::testing
