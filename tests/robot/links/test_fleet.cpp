// A fleet on one broker, as real processes: two `optio robot sim` robots,
// `optio robots` listing both with their status and current action; the
// broker killed and restarted in the middle of an `optio run` (the run
// completes, the robot's own log shows every command exactly once); and
// `optio run` / `optio robots` against a broker nobody runs.
#include <map>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "link_checks.h"

namespace optio::robot::testing {
namespace {

using namespace std::chrono_literals;

const std::string ANNOUNCER = std::string(OPTIO_SOURCE_DIR) + "/examples/usecases/announcer.yaml";

struct Fleet : ::testing::Test {
    Broker broker{true};  // persistence: the retained statuses survive the restart
    fs::path dir = make_temp_dir("optio-fleet");

    void SetUp() override {
        ASSERT_TRUE(fs::exists(OPTIO))
            << "optio not built at " << OPTIO << " (a build dependency of this test)";
    }
    void TearDown() override { fs::remove_all(dir); }
    std::string broker_url() const { return "mqtt://127.0.0.1:" + std::to_string(broker.port()); }
    fs::path write(const std::string& name, const std::string& text) {
        std::ofstream(dir / name) << text;
        return dir / name;
    }
    static std::vector<std::string> lines_of(const fs::path& file) {
        std::vector<std::string> lines;
        std::ifstream in(file);
        for (std::string line; std::getline(in, line);) lines.push_back(line);
        return lines;
    }
    // `optio robots --json` as parsed JSON, by robot name.
    std::map<std::string, nlohmann::json> robots(int& code) {
        Child child({OPTIO, "robots", "--mqtt", broker_url(), "--json"}, dir / "robots.out");
        code = child.wait();
        std::map<std::string, nlohmann::json> out;
        const auto parsed = nlohmann::json::parse(child.output(), nullptr, false);
        if (!parsed.is_array()) return out;
        for (const auto& item : parsed) out[item.at("robot").get<std::string>()] = item;
        return out;
    }
};

TEST_F(Fleet, TwoRobotsOnOneBrokerAreListedWithStatusAndCurrentAction) {
    // clarc_a works on a move that never ends; clarc_b is idle.
    const auto busy = write("busy.yaml",
                            "faults:\n"
                            "  - command: move\n"
                            "    never_answer: true\n");
    Child a({OPTIO, "robot", "sim", "--mqtt", broker_url() + "/clarc_a", "--robot-profile", CLARC,
             "--scenario", busy.string(), "--quiet"},
            dir / "a.out");
    Child b({OPTIO, "robot", "sim", "--mqtt", broker_url() + "/clarc_b", "--robot-profile", CLARC, "--quiet"},
            dir / "b.out");
    EventLog events;
    mqtt::MqttLink link(mqtt::parse_mqtt_url(broker.url("clarc_a")).value());
    link.set_event_handler(events.handler());
    link.connect();
    ASSERT_TRUE(robot_reaches(events, RobotState::online)) << a.output();
    link.send(LowCommand{"m1", "move", {"hall01"}});
    ASSERT_TRUE(wait_until([&] { return !events.all<CommandResult>().empty(); })) << a.output();  // accepted

    int code = 0;
    std::map<std::string, nlohmann::json> listed;
    ASSERT_TRUE(wait_until([&] {
        listed = robots(code);
        return listed.count("clarc_a") && listed.count("clarc_b") && listed["clarc_a"]["current"].is_string();
    })) << a.output()
        << b.output();
    EXPECT_EQ(code, 0);
    EXPECT_EQ(listed.size(), 2u);
    EXPECT_EQ(listed["clarc_a"]["state"], "online");
    EXPECT_EQ(listed["clarc_a"]["current"], "move(hall01)");
    EXPECT_EQ(listed["clarc_b"]["state"], "online");
    EXPECT_TRUE(listed["clarc_b"]["current"].is_null());

    // The table says the same for a person.
    Child table({OPTIO, "robots", "--mqtt", broker_url()}, dir / "table.out");
    EXPECT_EQ(table.wait(), 0);
    const std::string text = table.output();
    EXPECT_NE(text.find("2 of 2 robots online on 127.0.0.1:" + std::to_string(broker.port())),
              std::string::npos)
        << text;
    std::istringstream rows(text);
    std::map<std::string, std::string> row_of;
    for (std::string row; std::getline(rows, row);) row_of[row.substr(0, row.find(' '))] = row;
    EXPECT_NE(row_of["clarc_a"].find("online"), std::string::npos) << text;
    EXPECT_NE(row_of["clarc_a"].find("move(hall01)"), std::string::npos) << text;
    EXPECT_NE(row_of["clarc_b"].find("online"), std::string::npos) << text;

    // One robot leaves: the list shows it offline, the other still online.
    b.signal(SIGTERM);
    EXPECT_EQ(b.wait(), 0) << b.output();
    listed = robots(code);
    EXPECT_EQ(listed["clarc_b"]["state"], "offline");
    EXPECT_EQ(listed["clarc_a"]["state"], "online");
    link.disconnect();
}

TEST_F(Fleet, TheBrokerRestartsDuringARunAndEveryCommandRunsExactlyOnce) {
    // Commands last long enough for the restart to land in the middle of the run.
    const auto slow = write("slow.yaml",
                            "durations:\n"
                            "  default: 300ms\n"
                            "  move: 600ms\n");
    const fs::path log = dir / "executed.jsonl";
    Child sim({OPTIO, "robot", "sim", "--mqtt", broker.url("clarc"), "--robot-profile", CLARC, "--scenario",
               slow.string(), "--log", log.string()},
              dir / "sim.out");
    ASSERT_TRUE(wait_until([&] {
        int code = 0;
        return robots(code).count("clarc") > 0;
    })) << sim.output();
    Child run({OPTIO, "run", ANNOUNCER, "--robot", broker.url("clarc"), "--no-history"}, dir / "run.out");
    // Kill the broker (SIGKILL: no goodbye, no will) once the robot is on its second command.
    ASSERT_TRUE(wait_until([&] { return lines_of(log).size() >= 2; }, 20s)) << sim.output();
    broker.restart();
    EXPECT_EQ(run.wait(), 0) << run.output() << sim.output();
    EXPECT_NE(run.output().find("goals reached"), std::string::npos) << run.output();
    sim.signal(SIGTERM);
    EXPECT_EQ(sim.wait(), 0) << sim.output();

    // The robot's own log: each command once, as many as the announcer sends on the simulator.
    Child local({OPTIO, "run", ANNOUNCER, "--robot", "sim", "--no-history", "--virtual-time"},
                dir / "local.out");
    ASSERT_EQ(local.wait(), 0) << local.output();
    std::size_t expected = 0;
    std::istringstream local_lines(local.output());
    for (std::string line; std::getline(local_lines, line);)
        expected += line.find("] robot: ") != std::string::npos;
    std::map<std::string, int> ids;
    for (const auto& line : lines_of(log)) ++ids[nlohmann::json::parse(line).at("id").get<std::string>()];
    EXPECT_EQ(lines_of(log).size(), expected) << sim.output();
    EXPECT_EQ(ids.size(), expected);
    for (const auto& [id, count] : ids) EXPECT_EQ(count, 1) << id;
    // The robot did lose the broker in the middle of the run.
    EXPECT_NE(sim.output().find("reconnected to MQTT broker 127.0.0.1:" + std::to_string(broker.port())),
              std::string::npos)
        << sim.output();
}

TEST_F(Fleet, AnUnreachableBrokerIsAClearErrorForRunAndRobots) {
    const int closed = free_port();
    const std::string url = "mqtt://127.0.0.1:" + std::to_string(closed);
    Child run({OPTIO, "run", ANNOUNCER, "--robot", url + "/clarc", "--no-history"}, dir / "run.out");
    EXPECT_EQ(run.wait(), 31) << run.output();
    EXPECT_NE(run.output().find("cannot reach MQTT broker 127.0.0.1:" + std::to_string(closed) +
                                ": Connection refused"),
              std::string::npos)
        << run.output();
    Child robots({OPTIO, "robots", "--mqtt", url}, dir / "robots.out");
    EXPECT_EQ(robots.wait(), 31) << robots.output();
    EXPECT_NE(robots.output().find("optio: error: cannot reach MQTT broker 127.0.0.1:" +
                                   std::to_string(closed) + ": Connection refused"),
              std::string::npos)
        << robots.output();
}

}  // namespace
}  // namespace optio::robot::testing
