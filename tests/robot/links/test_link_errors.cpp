// Clear errors: an unreachable broker, a bad URL, a profile's link section.
#include <gtest/gtest.h>

#include "broker.h"
#include "robot/mqtt/mqtt_link.h"
#include "robot/mqtt/mqtt_settings.h"
#include "robot/remote_link.h"

namespace optio::robot::testing {
namespace {

TEST(LinkErrors, AnUnreachableBrokerGivesAClearError) {
    const int port = free_port();  // nobody listens here
    mqtt::MqttLink link(mqtt::parse_mqtt_url("mqtt://127.0.0.1:" + std::to_string(port) + "/clarc1").value());
    try {
        link.connect();
        FAIL() << "connect() to a closed port succeeded";
    } catch (const std::runtime_error& error) {
        EXPECT_EQ(std::string(error.what()),
                  "cannot reach MQTT broker 127.0.0.1:" + std::to_string(port) + ": Connection refused");
    }
}

TEST(LinkErrors, UrlsAreParsedWithCredentialsPortAndRobot) {
    auto settings = mqtt::parse_mqtt_url("mqtts://optio:s3cret@broker.local:9999/clarc1");
    ASSERT_TRUE(settings.ok());
    EXPECT_EQ(settings->host, "broker.local");
    EXPECT_EQ(settings->port, 9999);
    EXPECT_EQ(settings->robot, "clarc1");
    EXPECT_EQ(settings->username, "optio");
    EXPECT_EQ(settings->password, "s3cret");
    EXPECT_TRUE(settings->tls.enabled);
    EXPECT_EQ(settings->describe(), "mqtts://broker.local:9999 robot clarc1");
    EXPECT_EQ(mqtt::parse_mqtt_url("mqtt://h").value().port, 1883);
    EXPECT_EQ(mqtt::parse_mqtt_url("mqtts://h").value().port, 8883);
}

TEST(LinkErrors, BadUrlsSayWhatIsWrong) {
    auto check = [](const char* url, const std::string& expected) {
        auto settings = mqtt::parse_mqtt_url(url);
        ASSERT_FALSE(settings.ok()) << url;
        EXPECT_EQ(settings.diagnostics().items()[0].code, "robot.mqtt.bad-url");
        EXPECT_EQ(settings.diagnostics().items()[0].message,
                  "bad MQTT URL '" + std::string(url) + "': " + expected);
    };
    check("http://h:1/r", "unknown scheme 'http'");
    check("mqtt://h:99999/r", "port '99999' is not a number between 1 and 65535");
    check("mqtt://h:x/r", "port 'x' is not a number between 1 and 65535");
    check("mqtt://:1883/r", "missing host");
    check("broker:1883", "missing scheme");
    check("mqtt://h/a/b", "robot name 'a/b' must not contain '/', '+' or '#'");
}

struct ProfileDir {
    fs::path dir = make_temp_dir("optio-profile");
    explicit ProfileDir(const std::string& yaml) { std::ofstream(dir / "robot.yaml") << yaml; }
    ~ProfileDir() { fs::remove_all(dir); }
};

TEST(LinkErrors, TheProfileLinkSectionGivesTheDefaultsAndTheCommandLineWins) {
    ProfileDir profile(
        "name: clarc\n"
        "link:\n"
        "  default_timeout: 30s\n"
        "  timeouts:\n"
        "    move: 2m\n"
        "  mqtt_url: mqtt://broker.home:1884\n"
        "  mqtt_username: optio\n"
        "  mqtt_password: pw\n"
        "  mqtt_reconnect_min_ms: 50\n"
        "  mqtt_tls_cafile: certs/ca.pem\n");
    auto from_profile = mqtt::load_mqtt_settings(profile.dir.string(), "");
    ASSERT_TRUE(from_profile.ok()) << format_diagnostics(from_profile.diagnostics());
    EXPECT_EQ(from_profile->host, "broker.home");
    EXPECT_EQ(from_profile->port, 1884);
    EXPECT_EQ(from_profile->robot, "clarc");
    EXPECT_EQ(from_profile->username, "optio");
    EXPECT_EQ(from_profile->reconnect_min.count(), 50);
    EXPECT_TRUE(from_profile->tls.enabled);
    EXPECT_EQ(from_profile->tls.cafile, (profile.dir / "certs/ca.pem").string());

    auto overridden = mqtt::load_mqtt_settings(profile.dir.string(), "mqtt://127.0.0.1:2000/other");
    ASSERT_TRUE(overridden.ok());
    EXPECT_EQ(overridden->host, "127.0.0.1");
    EXPECT_EQ(overridden->port, 2000);
    EXPECT_EQ(overridden->robot, "other");
    EXPECT_EQ(overridden->username, "optio");  // not in the URL: kept from the profile
}

TEST(LinkErrors, AProfileLinkSectionErrorNamesFileLineAndColumn) {
    ProfileDir profile(
        "name: clarc\n"
        "link:\n"
        "  default_timeout: 30s\n"
        "  mqtt_keepalive_s: often\n"
        "  mqtt_passwrd: x\n");
    auto settings = mqtt::load_mqtt_settings(profile.dir.string(), "");
    ASSERT_FALSE(settings.ok());
    const auto& items = settings.diagnostics().items();
    ASSERT_EQ(items.size(), 2u);
    EXPECT_EQ(items[0].code, "robot.mqtt.unknown-key");
    EXPECT_EQ(items[0].span.to_string(), (profile.dir / "robot.yaml").string() + ":5:3");
    EXPECT_EQ(items[1].code, "robot.mqtt.wrong-type");
    EXPECT_EQ(items[1].span.line, 4u);
    EXPECT_EQ(items[1].message, "link.mqtt_keepalive_s must be a number between 5 and 3600");
}

TEST(LinkErrors, TheLinkFactoryExplainsWhatItNeeds) {
    auto unknown = make_remote_link("carrier-pigeon://x");
    ASSERT_FALSE(unknown.ok());
    EXPECT_EQ(unknown.diagnostics().items()[0].code, "robot.link.unknown");
    auto nameless = make_remote_link("mqtt://127.0.0.1:1883");
    ASSERT_FALSE(nameless.ok());
    EXPECT_EQ(nameless.diagnostics().items()[0].code, "robot.link.no-robot-name");
    auto made = make_remote_link("mqtt://127.0.0.1:1883/clarc1");
    ASSERT_TRUE(made.ok());
    EXPECT_EQ(made.value()->describe(), "mqtt://127.0.0.1:1883 robot clarc1");
    auto process = make_remote_link("process:python3 'my bridge.py' --fast");
    ASSERT_TRUE(process.ok());
    EXPECT_EQ(process.value()->describe(), "process: python3 my bridge.py --fast");
}

}  // namespace
}  // namespace optio::robot::testing
