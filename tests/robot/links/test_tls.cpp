// TLS against a mosquitto with a TLS listener: a certificate for 127.0.0.1
// made by the openssl command for this test. The profile's mqtt_tls_cafile
// (relative to the profile folder) gives an encrypted link that carries
// commands; a broker whose certificate the CA file does not vouch for, and a
// plain mqtt:// client on the TLS port, are clear errors.
#include <gtest/gtest.h>

#include "link_checks.h"
#include "robot/mqtt/mqtt_settings.h"

namespace optio::robot::testing {
namespace {

using namespace std::chrono_literals;

// A self-signed certificate naming 127.0.0.1 (name.crt, name.key in `dir`).
bool make_certificate(const fs::path& dir, const std::string& name) {
    return run_program({"openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout",
                        (dir / (name + ".key")).string(), "-out", (dir / (name + ".crt")).string(), "-days",
                        "2", "-subj", "/CN=127.0.0.1", "-addext", "subjectAltName=IP:127.0.0.1"}) == 0;
}

struct Tls : ::testing::Test {
    fs::path dir = make_temp_dir("optio-tls");
    std::unique_ptr<Broker> broker;

    void SetUp() override {
        if (!make_certificate(dir, "broker") || !make_certificate(dir, "stranger"))
            GTEST_SKIP() << "the openssl command cannot make test certificates";
        broker =
            std::make_unique<Broker>(false, std::vector<BrokerUser>{},
                                     BrokerTls{dir / "broker.crt", dir / "broker.key", dir / "broker.crt"});
    }
    void TearDown() override {
        broker.reset();
        fs::remove_all(dir);
    }
    std::string broker_name() const { return "MQTT broker 127.0.0.1:" + std::to_string(broker->port()); }
    mqtt::MqttSettings profile_settings(const std::string& cafile) {
        std::ofstream(dir / "robot.yaml")
            << "name: clarc1\n"
               "link:\n"
               "  mqtt_url: mqtts://127.0.0.1:"
            << broker->port() << "\n  mqtt_tls_cafile: " << cafile << "\n  mqtt_connect_timeout_ms: 2000\n";
        auto settings = mqtt::load_mqtt_settings(dir.string(), "");
        if (!settings.ok()) throw std::runtime_error(format_diagnostics(settings.diagnostics()));
        return settings.value();
    }
};

TEST_F(Tls, TheProfilesCaFileGivesAnEncryptedLinkThatCarriesCommands) {
    const auto settings = profile_settings("broker.crt");  // relative: resolved in the profile folder
    EXPECT_TRUE(settings.tls.enabled);
    EXPECT_EQ(settings.tls.cafile, (dir / "broker.crt").string());
    expect_round_trip(settings, settings);
}

TEST_F(Tls, AnUntrustedBrokerCertificateIsAClearError) {
    const auto started = std::chrono::steady_clock::now();
    const std::string message = connect_error(profile_settings("stranger.crt"));
    EXPECT_NE(message.find(broker_name()), std::string::npos) << message;
    EXPECT_LT(std::chrono::steady_clock::now() - started, 10s);
}

TEST_F(Tls, APlainClientOnTheTlsPortIsAClearError) {
    auto settings =
        mqtt::parse_mqtt_url("mqtt://127.0.0.1:" + std::to_string(broker->port()) + "/clarc1").value();
    settings.connect_timeout = 2000ms;
    const std::string message = connect_error(settings);
    EXPECT_NE(message.find(broker_name()), std::string::npos) << message;
}

}  // namespace
}  // namespace optio::robot::testing
