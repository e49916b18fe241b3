// `optio robot sim` over MQTT refuses what the robot's profile does not offer
// (issue 17: it ran nonexistent_action and move("no_such_place")), and keeps
// running what it does offer.
#include <fstream>

#include <gtest/gtest.h>

#include "link_checks.h"

namespace optio::robot::testing {
namespace {

TEST(SimRefusalsCli, TheServedSimulatorRefusesUnknownActionsAndPlaces) {
    if (!fs::exists(OPTIO)) GTEST_SKIP() << "optio not built at " << OPTIO;
    Broker broker{false};
    const fs::path dir = make_temp_dir("optio-refusals");
    std::ofstream(dir / "world.yaml") << "name: two places\nworld:\n  point: [charging_base, hall01]\n";
    EventLog events;
    {
        Child sim({OPTIO, "robot", "sim", "--mqtt", broker.url("clarc1"), "--robot-profile", CLARC,
                   "--scenario", (dir / "world.yaml").string()},
                  dir / "sim.out");
        mqtt::MqttLink link(settings_for(broker, "clarc1"));
        link.set_event_handler(events.handler());
        link.connect();
        ASSERT_TRUE(wait_until([&] { return !events.all<RobotStatus>().empty(); })) << sim.output();
        link.send(LowCommand{"c1", "nonexistent_action", {}});
        link.send(LowCommand{"c2", "move", {"no_such_place"}});
        link.send(LowCommand{"c3", "move", {"hall01"}});
        ASSERT_TRUE(wait_until([&] { return events.finals().size() == 3; })) << sim.output();
        const auto finals = events.finals();
        EXPECT_EQ(finals[0].outcome, CommandOutcome::failed);
        EXPECT_EQ(finals[0].reason, "this robot has no low-level action nonexistent_action/0");
        EXPECT_EQ(finals[1].outcome, CommandOutcome::failed);
        EXPECT_EQ(finals[1].reason,
                  "move: point 'no_such_place' is not known to this simulated world (known: charging_base, "
                  "hall01)");
        EXPECT_EQ(finals[2].outcome, CommandOutcome::done);
        link.disconnect();
        sim.signal(SIGTERM);
        EXPECT_EQ(sim.wait(), 0) << sim.output();
        EXPECT_NE(sim.output().find("robot: refused move(\"no_such_place\")"), std::string::npos)
            << sim.output();
    }
    fs::remove_all(dir);
}

}  // namespace
}  // namespace optio::robot::testing
