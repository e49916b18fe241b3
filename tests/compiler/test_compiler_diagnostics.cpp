// The compiler's part of the bad-input corpus: each usecases/usecase_error_*.yaml
// starts with "# expect: <code> <line>:<column> <element>" and compiling it
// against the CLARC robot must report that located diagnostic.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "compiled.h"
#include "usecase/reader.h"

namespace optio::compiler {
namespace {

TEST(CompilerCorpus, EachCaseGivesItsLocatedDiagnostic) {
    const std::filesystem::path dir = std::filesystem::path(OPTIO_SOURCE_DIR) / "tests/compiler/usecases";
    std::size_t cases = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        const std::string file = entry.path().string();
        SCOPED_TRACE(file);
        std::ifstream in(file);
        std::string hash, expect, code, position, element;
        in >> hash >> expect >> code >> position >> element;
        const auto line = static_cast<std::uint32_t>(std::stoul(position.substr(0, position.find(':'))));
        const auto column = static_cast<std::uint32_t>(std::stoul(position.substr(position.find(':') + 1)));
        auto result = compile_file(file, testing::clarc());
        bool found = false;
        for (const auto& d : result.diagnostics()) {
            if (d.code == code && d.span.line == line && d.span.column == column && d.element == element)
                found = true;
        }
        EXPECT_TRUE(found) << "expected " << code << " at " << position << " (" << element << "), got:\n"
                           << format_diagnostics(result.diagnostics());
        ++cases;
    }
    EXPECT_GE(cases, 7u);
}

TEST(CompilerCorpus, ConflictingSchemasNameBothEdges) {
    auto result = compile_file(
        std::string(OPTIO_SOURCE_DIR) + "/tests/compiler/usecases/usecase_error_conflicting_schema.yaml",
        testing::clarc());
    ASSERT_FALSE(result.ok());
    const Diagnostic* conflict = nullptr;
    for (const auto& d : result.diagnostics()) {
        if (d.code == "compiler.conflicting-schema") conflict = &d;
    }
    ASSERT_NE(conflict, nullptr);
    EXPECT_NE(conflict->message.find("'go'"), std::string::npos) << conflict->message;
    EXPECT_NE(conflict->message.find("'leave'"), std::string::npos) << conflict->message;
    bool names_difference = false;
    for (const auto& note : conflict->notes) {
        if (note.find("only 'leave' requires (greeted ?patient1)") != std::string::npos)
            names_difference = true;
    }
    EXPECT_TRUE(names_difference) << format_diagnostic(*conflict);
}

TEST(CompilerCorpus, UnreachableGoalNamesTheFirstFactNoActionAdds) {
    auto result = compile_file(
        std::string(OPTIO_SOURCE_DIR) + "/tests/compiler/usecases/usecase_error_unreachable_goal.yaml",
        testing::clarc());
    ASSERT_FALSE(result.ok());
    const Diagnostic* d = nullptr;
    for (const auto& item : result.diagnostics()) {
        if (item.code == "compiler.unreachable-goal") d = &item;
    }
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->message,
              "goal (call_cancelled anna) cannot be reached: no action can add (call_cancelled anna)");
}

TEST(CompilerCorpus, UnreachableGoalFollowsTheChainBack) {
    // greet now also needs (call_cancelled anna), which nothing adds.
    auto read = usecase::read_use_case_file(std::string(OPTIO_SOURCE_DIR) +
                                            "/tests/compiler/usecases/usecase_error_missing_rule.yaml");
    ASSERT_TRUE(read.ok());
    usecase::UseCase u = read.value();
    usecase::PartialState& in_hall = u.states[1];
    ASSERT_EQ(in_hall.id.str(), "in_hall");
    in_hall.facts.push_back(usecase::parse_fact("(call_cancelled anna)").value());
    usecase::Edge& go = u.edges[0];  // keep the move a move: explicit changes
    go.changes_given = true;
    go.add = {usecase::parse_fact("(robot_at hall)").value()};
    go.del = {usecase::parse_fact("(robot_at base)").value()};
    auto result = compile(u, nullptr);
    ASSERT_FALSE(result.ok());
    const Diagnostic* d = nullptr;
    for (const auto& item : result.diagnostics()) {
        if (item.code == "compiler.unreachable-goal") d = &item;
    }
    ASSERT_NE(d, nullptr) << format_diagnostics(result.diagnostics());
    EXPECT_EQ(d->message, "goal (greeted anna) cannot be reached: no action can add (call_cancelled anna)");
    ASSERT_EQ(d->notes.size(), 2u);
    EXPECT_EQ(d->notes[0], "(greeted anna) is added by greet, which needs (call_cancelled anna)");
    EXPECT_EQ(d->notes[1], "no action adds (call_cancelled anna)");
}

TEST(CompilerCorpus, MissingRobotStillReportsTheUseCaseErrors) {
    // Regression: a missing robot folder used to hide every other diagnostic.
    auto result = compile_file(
        std::string(OPTIO_SOURCE_DIR) + "/tests/usecase/usecases/usecase_error_unknown_object.yaml",
        "/nonexistent/robot");
    ASSERT_FALSE(result.ok());
    std::vector<std::string> codes;
    for (const auto& d : result.diagnostics()) codes.push_back(d.code);
    EXPECT_NE(std::find(codes.begin(), codes.end(), "compiler.robot-unavailable"), codes.end());
    EXPECT_NE(std::find(codes.begin(), codes.end(), "usecase.unknown-object"), codes.end());
}

}  // namespace
}  // namespace optio::compiler
