// An action with no high-to-low rule would be "done" with nothing sent while
// its effects are believed: such a run does not start, unless the use case
// marks the action as bookkeeping.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "executor/executor.h"
#include "executor/mission_loader.h"
#include "sim_run.h"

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
    const auto run = executor::testing::run_on_sim(load(text_));
    EXPECT_EQ(run.result.status, RunStatus::failed);
    EXPECT_NE(run.result.reason.find("'play_sound' has no high-to-low rule"), std::string::npos)
        << run.result.reason;
    EXPECT_TRUE(run.commands.empty());
}

TEST_F(AnnouncerWithoutPlaySoundRule, MarkedAsBookkeepingItRunsAndSendsNothingForIt) {
    const std::string marked =
        replaced(text_, "    name: play_sound\n    source: in_hall\n    target: arrival_announced\n",
                 "    name: play_sound\n    source: in_hall\n    target: arrival_announced\n"
                 "    bookkeeping: true\n");
    const Mission mission = load(marked);
    EXPECT_TRUE(check_mission(mission).empty());
    const auto run = executor::testing::run_on_sim(mission);
    EXPECT_EQ(run.result.status, RunStatus::goals_reached) << run.result.reason;
    EXPECT_EQ(run.result.actions_done, 4);
    for (const auto& command : run.commands)
        EXPECT_EQ(command.find("playSound"), std::string::npos) << command;
    EXPECT_FALSE(run.commands.empty());
}

}  // namespace
