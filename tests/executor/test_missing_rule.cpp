// An action with no high-to-low rule would be "done" with nothing sent while
// its effects are believed: such a run does not start, unless the use case
// marks the action as bookkeeping.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "executor/executor.h"
#include "executor/mission_loader.h"
#include "executor/planner_source.h"
#include "robot/sim/simulated_robot.h"
#include "robot/sim_link.h"
#include "support.h"

using namespace optio;
using namespace optio::executor;
namespace fs = std::filesystem;

namespace {

const fs::path EXAMPLES = fs::path(OPTIO_SOURCE_DIR) / "examples";

std::string read_text(const fs::path& path) {
    std::ifstream in(path);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error("fixture text not found: " + from);
    return text.replace(at, from.size(), to);
}

// The announcer in a project of its own, without the rule for play_sound.
class AnnouncerWithoutPlaySoundRule : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = fs::temp_directory_path() / ("optio-missing-rule-" + std::to_string(::getpid()));
        fs::remove_all(root_);
        fs::create_directories(root_ / "usecases");
        fs::copy(EXAMPLES / "robots", root_ / "robots", fs::copy_options::recursive);
        text_ = replaced(
            read_text(EXAMPLES / "usecases" / "announcer.yaml"),
            "    High: play_sound(point1)\n    Lows: print(\"PLAY_SOUND\")\n            playSound()\n", "");
    }
    void TearDown() override { fs::remove_all(root_); }

    Mission load(const std::string& text) {
        std::ofstream(path()) << text;
        auto loaded = load_mission(path().string());
        if (!loaded.ok()) throw std::runtime_error(format_diagnostics(loaded.diagnostics()));
        return std::move(loaded->mission);
    }
    [[nodiscard]] fs::path path() const { return root_ / "usecases" / "announcer.yaml"; }

    // Runs the mission on the simulated robot; returns the commands it received.
    std::vector<std::string> run(const Mission& mission, RunResult& result) {
        robot::VirtualClock clock;
        std::ostringstream robot_out;
        robot::sim::SimulatedRobot robot(clock, {}, &robot_out);
        robot::SimLink link(robot);
        auto source = ReplannerSource::create(mission);
        if (!source.ok()) throw std::runtime_error(format_diagnostics(source.diagnostics()));
        Execution execution(mission, **source, link, clock);
        std::vector<RunEvent> events;
        execution.subscribe([&](const RunEvent& event) { events.push_back(event); });
        result = execution.run();
        return optio::executor::testing::command_lines(events);
    }

    fs::path root_;
    std::string text_;
};

TEST_F(AnnouncerWithoutPlaySoundRule, CheckNamesTheActionAndTheRuleFile) {
    const auto refused = check_mission(load(text_));
    ASSERT_EQ(refused.error_count(), 1u) << format_diagnostics(refused);
    const Diagnostic& d = refused.items().front();
    EXPECT_EQ(d.code, "executor.missing-rule");
    EXPECT_EQ(d.element, "play_sound");
    EXPECT_NE(d.message.find(path().string() + " (rules.high_to_low)"), std::string::npos) << d.message;
}

TEST_F(AnnouncerWithoutPlaySoundRule, TheRunDoesNotStartAndSendsNothing) {
    RunResult result;
    const auto commands = run(load(text_), result);
    EXPECT_EQ(result.status, RunStatus::failed);
    EXPECT_NE(result.reason.find("'play_sound' has no high-to-low rule"), std::string::npos) << result.reason;
    EXPECT_TRUE(commands.empty());
}

TEST_F(AnnouncerWithoutPlaySoundRule, MarkedAsBookkeepingItRunsAndSendsNothingForIt) {
    const std::string marked =
        replaced(text_, "    name: play_sound\n    source: in_hall\n    target: arrival_announced\n",
                 "    name: play_sound\n    source: in_hall\n    target: arrival_announced\n"
                 "    bookkeeping: true\n");
    const Mission mission = load(marked);
    EXPECT_TRUE(check_mission(mission).empty());
    RunResult result;
    const auto commands = run(mission, result);
    EXPECT_EQ(result.status, RunStatus::goals_reached) << result.reason;
    EXPECT_EQ(result.actions_done, 4);
    for (const auto& command : commands) EXPECT_EQ(command.find("playSound"), std::string::npos) << command;
    EXPECT_FALSE(commands.empty());
}

}  // namespace
