// The executor's alerts for staff reach optio/<robot>/alert over a real broker.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "broker.h"
#include "link_checks.h"

namespace optio::robot::testing {
namespace {

TEST_F(OverTheBroker, AnAlertIsPublishedOnTheRobotsAlertTopic) {
    RawClient staff(broker, {"optio/+/alert"});
    link.report_alert(
        RunAlert{"run7", "gave up on (move a b) for the rest of this run", "(move a b)", "door closed"});
    ASSERT_TRUE(wait_until([&] { return staff.received().size() == 1; }));
    const auto [topic, payload] = staff.received().front();
    EXPECT_EQ(topic, "optio/clarc1/alert");
    const auto alert = nlohmann::json::parse(payload);
    EXPECT_EQ(alert["type"], "alert");
    EXPECT_EQ(alert["v"], 1);
    EXPECT_EQ(alert["run"], "run7");
    EXPECT_EQ(alert["message"], "gave up on (move a b) for the rest of this run");
    EXPECT_EQ(alert["action"], "(move a b)");
    EXPECT_EQ(alert["reason"], "door closed");
    EXPECT_GT(alert["timestamp_ms"].get<std::int64_t>(), 0);
    // The robot side does not take it for a command.
    EXPECT_TRUE(endpoint.executed().empty());
}

}  // namespace
}  // namespace optio::robot::testing
