// The examples of docs/rules.md and docs/robot-profile.md are real: every rule
// block reads and checks against CLARC, every CSV block reads, and the
// robot.yaml example reads as a profile.
#include <gtest/gtest.h>

#include "fixtures.h"
#include "rules/checker.h"
#include "rules/reader.h"
#include "usecase/csv.h"
#include "usecase/robot_profile.h"

namespace optio::rules {
namespace {

struct Block {
    std::string language;
    std::string text;
    std::uint32_t line;  // of the opening fence
};

std::vector<Block> blocks(const std::string& markdown) {
    std::vector<Block> out;
    std::istringstream in(markdown);
    std::string line;
    std::uint32_t number = 0;
    Block* open = nullptr;
    while (std::getline(in, line)) {
        ++number;
        if (line.rfind("```", 0) == 0) {
            if (open) {
                open = nullptr;
            } else {
                out.push_back({line.substr(3), "", number});
                open = &out.back();
            }
            continue;
        }
        if (open) open->text += line + "\n";
    }
    return out;
}

bool is_rules(const Block& block) {
    if (!block.language.empty()) return false;
    std::istringstream in(block.text);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        return line.rfind("High:", 0) == 0 || line.rfind("If:", 0) == 0;
    }
    return false;
}

const usecase::RobotProfile& clarc() {
    static const usecase::RobotProfile profile = usecase::read_robot_profile(testing::clarc_folder()).value();
    return profile;
}

TEST(Docs, RuleExamplesReadAndFitClarc) {
    std::string path = std::string(OPTIO_SOURCE_DIR) + "/docs/rules.md";
    int count = 0;
    for (const Block& block : blocks(testing::slurp(path))) {
        if (!is_rules(block)) continue;
        ++count;
        auto rules = read_rules(block.text, path + " block at line " + std::to_string(block.line));
        ASSERT_TRUE(rules.ok()) << format_diagnostics(rules.diagnostics());
        DiagnosticList list = usecase::check_rules(rules.value(), clarc());
        EXPECT_FALSE(list.has_errors()) << format_diagnostics(list);
    }
    EXPECT_GE(count, 3);
}

TEST(Docs, RobotProfileExamplesRead) {
    std::string path = std::string(OPTIO_SOURCE_DIR) + "/docs/robot-profile.md";
    int csv = 0;
    std::vector<std::string> yamls;
    for (const Block& block : blocks(testing::slurp(path))) {
        if (block.language == "csv") {
            ++csv;
            auto table = usecase::read_csv(block.text, path);
            EXPECT_TRUE(table.ok()) << format_diagnostics(table.diagnostics());
        } else if (block.language == "yaml") {
            yamls.push_back(block.text);
        }
    }
    EXPECT_GE(csv, 4);
    // Every robot.yaml example of the page reads as a profile; the first is the
    // annotated reference, the last the MQTT deployment example.
    ASSERT_GE(yamls.size(), 2U);
    std::vector<usecase::RobotProfile> profiles;
    for (const std::string& yaml : yamls) {
        usecase::ProfileTexts texts;
        texts.folder = "docs";
        texts.robot_yaml = yaml;
        texts.low_actions = "name,parameters\nmove,point\nsay,speech\n";
        texts.variables = "name,type\n";
        auto profile = usecase::read_robot_profile(texts);
        ASSERT_TRUE(profile.ok()) << yaml << "\n" << format_diagnostics(profile.diagnostics());
        profiles.push_back(std::move(profile).value());
    }
    EXPECT_EQ(profiles.front().link.options.at("mqtt_url"), "mqtt://broker.residence.local:1883");
    EXPECT_EQ(profiles.back().link.options.at("mqtt_username"), "optio");
}

}  // namespace
}  // namespace optio::rules
