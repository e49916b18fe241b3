// Credentials against a mosquitto that refuses anonymous clients (a password
// file made by mosquitto_passwd): from the URL, from the robot profile (also
// with the password in an environment variable), and on the command line of
// `optio robot sim` and `optio robots`; a refused login is a clear error.
#include <cstdlib>

#include <gtest/gtest.h>

#include "link_checks.h"
#include "robot/mqtt/mqtt_settings.h"

namespace optio::robot::testing {
namespace {

using namespace std::chrono_literals;

struct Credentials : ::testing::Test {
    Broker broker{false, {{"optio", "s3cret"}, {"robot", "r0b0t"}}};
    fs::path dir = make_temp_dir("optio-credentials");

    void TearDown() override { fs::remove_all(dir); }
    std::string url(const std::string& user_info, const std::string& robot = "clarc1") const {
        return "mqtt://" + user_info + "127.0.0.1:" + std::to_string(broker.port()) + "/" + robot;
    }
    std::string refused() const {
        return "MQTT broker 127.0.0.1:" + std::to_string(broker.port()) + " refused the connection: ";
    }
};

TEST_F(Credentials, TheRightUserAndPasswordInTheUrlCarryCommands) {
    expect_round_trip(mqtt::parse_mqtt_url(url("optio:s3cret@")).value(),
                      mqtt::parse_mqtt_url(url("robot:r0b0t@")).value());
}

TEST_F(Credentials, AWrongPasswordOrNoneIsRefusedWithAClearError) {
    for (const std::string user_info : {"optio:wrong@", "", "nobody:s3cret@"}) {
        const std::string message = connect_error(mqtt::parse_mqtt_url(url(user_info)).value());
        EXPECT_EQ(message.rfind(refused(), 0), 0u) << user_info << ": " << message;
        EXPECT_NE(message.find("not authorised"), std::string::npos) << message;
    }
}

TEST_F(Credentials, TheProfileGivesUserAndPasswordAlsoFromTheEnvironment) {
    std::ofstream(dir / "robot.yaml") << "name: clarc1\n"
                                         "link:\n"
                                         "  mqtt_url: mqtt://127.0.0.1:"
                                      << broker.port()
                                      << "\n"
                                         "  mqtt_username: optio\n"
                                         "  mqtt_password_env: OPTIO_TEST_MQTT_PASSWORD\n";
    ::unsetenv("OPTIO_TEST_MQTT_PASSWORD");
    auto unset = mqtt::load_mqtt_settings(dir.string(), "");
    ASSERT_FALSE(unset.ok());
    EXPECT_EQ(unset.diagnostics().items()[0].code, "robot.mqtt.missing-env");
    EXPECT_EQ(unset.diagnostics().items()[0].span.to_string(), (dir / "robot.yaml").string() + ":5:22");

    ::setenv("OPTIO_TEST_MQTT_PASSWORD", "s3cret", 1);
    auto settings = mqtt::load_mqtt_settings(dir.string(), "");
    ::unsetenv("OPTIO_TEST_MQTT_PASSWORD");
    ASSERT_TRUE(settings.ok()) << format_diagnostics(settings.diagnostics());
    EXPECT_EQ(settings->username, "optio");
    EXPECT_EQ(settings->password, "s3cret");
    EXPECT_EQ(settings->describe().find("s3cret"), std::string::npos);  // never printed
    expect_round_trip(settings.value(), mqtt::parse_mqtt_url(url("robot:r0b0t@")).value());

    // The command line's credentials win over the profile's.
    auto overridden = mqtt::load_mqtt_settings(dir.string(), url("optio:wrong@"));
    ASSERT_FALSE(overridden.ok());  // the profile still names an unset variable
    ::setenv("OPTIO_TEST_MQTT_PASSWORD", "s3cret", 1);
    overridden = mqtt::load_mqtt_settings(dir.string(), url("optio:wrong@"));
    ::unsetenv("OPTIO_TEST_MQTT_PASSWORD");
    ASSERT_TRUE(overridden.ok());
    EXPECT_EQ(overridden->password, "wrong");
    EXPECT_EQ(connect_error(overridden.value()).rfind(refused(), 0), 0u);
}

TEST_F(Credentials, RobotSimAndRobotsLogInWithTheUrlsCredentials) {
    ASSERT_TRUE(fs::exists(OPTIO)) << "optio not built at " << OPTIO << " (a build dependency of this test)";
    {
        Child refused_sim({OPTIO, "robot", "sim", "--mqtt", url("robot:wrong@"), "--robot-profile", CLARC},
                          dir / "refused.out");
        EXPECT_EQ(refused_sim.wait(), 31) << refused_sim.output();
        EXPECT_NE(refused_sim.output().find("optio: error: " + refused()), std::string::npos)
            << refused_sim.output();
    }
    Child sim({OPTIO, "robot", "sim", "--mqtt", url("robot:r0b0t@"), "--robot-profile", CLARC, "--quiet"},
              dir / "sim.out");
    EventLog events;
    mqtt::MqttLink link(mqtt::parse_mqtt_url(url("optio:s3cret@")).value());
    link.set_event_handler(events.handler());
    link.connect();
    ASSERT_TRUE(robot_reaches(events, RobotState::online)) << sim.output();
    link.disconnect();

    const std::string broker_only = "127.0.0.1:" + std::to_string(broker.port());
    {
        Child robots({OPTIO, "robots", "--mqtt", "mqtt://optio:s3cret@" + broker_only, "--json"},
                     dir / "robots.out");
        EXPECT_EQ(robots.wait(), 0) << robots.output();
        EXPECT_NE(robots.output().find("\"robot\": \"clarc1\""), std::string::npos) << robots.output();
        EXPECT_EQ(robots.output().find("s3cret"), std::string::npos) << robots.output();
    }
    {
        Child robots({OPTIO, "robots", "--mqtt", "mqtt://" + broker_only}, dir / "anonymous.out");
        EXPECT_EQ(robots.wait(), 31) << robots.output();
        EXPECT_NE(robots.output().find("optio: error: " + refused()), std::string::npos) << robots.output();
    }
    sim.signal(SIGTERM);
    EXPECT_EQ(sim.wait(), 0) << sim.output();
}

}  // namespace
}  // namespace optio::robot::testing
