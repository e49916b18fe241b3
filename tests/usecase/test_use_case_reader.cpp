// Reading and writing use cases: the examples read cleanly, the writer's
// output reads back to the same use case (write(read(write(x))) == write(x)),
// facts keep their argument spans, and rule diagnostics are shifted to their
// place in the YAML file.
#include <filesystem>

#include <gtest/gtest.h>

#include "usecase/reader.h"
#include "usecase/validation.h"
#include "usecase/writer.h"

namespace optio::usecase {
namespace {

std::vector<std::string> examples() {
    std::vector<std::string> out;
    for (const auto& e :
         std::filesystem::directory_iterator(std::string(OPTIO_SOURCE_DIR) + "/examples/usecases")) {
        if (e.path().extension() == ".yaml") out.push_back(e.path().string());
    }
    std::sort(out.begin(), out.end());
    return out;
}

TEST(UseCaseReader, ExamplesReadAndValidateWithoutDiagnostics) {
    ASSERT_GE(examples().size(), 4u);
    for (const auto& file : examples()) {
        auto result = read_use_case_file(file);
        ASSERT_TRUE(result.ok()) << format_diagnostics(result.diagnostics());
        EXPECT_TRUE(result.diagnostics().empty()) << format_diagnostics(result.diagnostics());
        const DiagnosticList validation = validate(result.value());
        EXPECT_TRUE(validation.empty()) << file << "\n" << format_diagnostics(validation);
    }
}

TEST(UseCaseReader, WriterRoundTripsEveryExample) {
    for (const auto& file : examples()) {
        SCOPED_TRACE(file);
        auto first = read_use_case_file(file);
        ASSERT_TRUE(first.ok());
        const std::string written = write_use_case(first.value());
        auto second = read_use_case(written, "written.yaml");
        ASSERT_TRUE(second.ok()) << format_diagnostics(second.diagnostics()) << written;
        EXPECT_EQ(write_use_case(second.value()), written);
        const UseCase& a = first.value();
        const UseCase& b = second.value();
        EXPECT_EQ(a.states.size(), b.states.size());
        EXPECT_EQ(a.edges.size(), b.edges.size());
        EXPECT_EQ(a.rules.high_to_low, b.rules.high_to_low);
        EXPECT_EQ(a.rules.low_to_high, b.rules.low_to_high);
        for (std::size_t i = 0; i < a.edges.size() && i < b.edges.size(); ++i) {
            EXPECT_EQ(a.edges[i].changes_given, b.edges[i].changes_given) << a.edges[i].id.str();
            EXPECT_EQ(a.edges[i].add.size(), b.edges[i].add.size());
        }
    }
}

TEST(UseCaseReader, WriterPutsOneFactPerLineInAStableOrder) {
    auto result = read_use_case_file(std::string(OPTIO_SOURCE_DIR) + "/examples/usecases/announcer.yaml");
    ASSERT_TRUE(result.ok());
    const std::string text = write_use_case(result.value());
    EXPECT_EQ(text.rfind("name: announcer\nrobot: clarc\n", 0), 0u);
    EXPECT_NE(
        text.find("    facts:\n      - (robot_at hall_announce)\n      - (sound_played hall_announce)\n"),
        std::string::npos)
        << text;
    EXPECT_LT(text.find("\ntypes:"), text.find("\nobjects:"));
    EXPECT_LT(text.find("\nstates:"), text.find("\nactions:"));
    EXPECT_LT(text.find("\nproblems:"), text.find("\nrules:"));
}

TEST(UseCaseReader, FactsKeepArgumentSpans) {
    const std::string text =
        "name: t\nrobot: r\nstates:\n  - id: s\n    facts:\n      - (in_hall patient01 hall_call)\n"
        "      - \"(robot_at hall_call)\"\n";
    auto result = read_use_case(text, "t.yaml");
    ASSERT_TRUE(result.ok()) << format_diagnostics(result.diagnostics());
    const auto& facts = result->states.at(0).facts;
    ASSERT_EQ(facts.size(), 2u);
    EXPECT_EQ(facts[0].span.line, 6u);
    EXPECT_EQ(facts[0].span.column, 9u);
    ASSERT_EQ(facts[0].arg_spans.size(), 2u);
    EXPECT_EQ(facts[0].arg_spans[1].column, 28u);  // "hall_call"
    // Quoted: the span starts after the quote.
    EXPECT_EQ(facts[1].span.column, 10u);
    EXPECT_EQ(facts[1].arg_spans[0].column, 20u);
}

TEST(UseCaseReader, BareAndNegatedFactSyntax) {
    auto bare = parse_fact("robot_at Hall1");
    ASSERT_TRUE(bare.ok());
    EXPECT_EQ(bare->text(), "(robot_at hall1)");
    auto negated = parse_fact("(not (call_cancelled patient01))");
    ASSERT_TRUE(negated.ok());
    EXPECT_TRUE(negated->negated);
    EXPECT_EQ(negated->text(), "(not (call_cancelled patient01))");
    auto broken = parse_fact("(robot_at (x))");
    ASSERT_FALSE(broken.ok());
    EXPECT_EQ(broken.diagnostics().items().front().code, "usecase.bad-fact");
}

TEST(UseCaseReader, RuleDiagnosticsPointIntoTheYamlFile) {
    const std::string text =
        "name: t\nrobot: r\nrules:\n  high_to_low: |\n    High: move(point1, point2)\n"
        "    Lows: move($point9)\n";
    auto result = read_use_case(text, "t.yaml");
    ASSERT_FALSE(result.ok());
    const Diagnostic& d = result.diagnostics().items().front();
    EXPECT_EQ(d.code, "rules.unknown-parameter");
    EXPECT_EQ(d.span.file, "t.yaml");
    EXPECT_EQ(d.span.line, 6u);
    EXPECT_EQ(d.span.column, 16u);  // the '$' of $point9
    EXPECT_EQ(d.source_line, "    Lows: move($point9)");
}

TEST(UseCaseReader, RuleSpansAreShiftedToo) {
    auto result = read_use_case_file(std::string(OPTIO_SOURCE_DIR) + "/examples/usecases/announcer.yaml");
    ASSERT_TRUE(result.ok());
    const auto& rules = result->rules.high_to_low.high_to_low;
    ASSERT_EQ(rules.size(), 4u);
    // "    High: move(point1, point2)" is the line after "  high_to_low: |".
    EXPECT_GT(rules[0].span.line, result->rules.high_to_low_span.line);
    EXPECT_EQ(rules[0].span.column, 5u);
    EXPECT_EQ(rules[0].span.file, result->file);
}

TEST(UseCaseReader, DefaultChangesComeFromTheStates) {
    auto result = read_use_case_file(std::string(OPTIO_SOURCE_DIR) + "/examples/usecases/announcer.yaml");
    ASSERT_TRUE(result.ok());
    const UseCase& u = result.value();
    const Changes go = effective_changes(u, *u.find_edge(EdgeId("go_to_hall")));
    ASSERT_EQ(go.add.size(), 1u);
    EXPECT_EQ(go.add[0].text(), "(robot_at hall_announce)");
    ASSERT_EQ(go.del.size(), 1u);  // the location is replaced
    EXPECT_EQ(go.del[0].text(), "(robot_at charging_base)");
    const Changes sound = effective_changes(u, *u.find_edge(EdgeId("notify_arrival")));
    ASSERT_EQ(sound.add.size(), 1u);
    EXPECT_EQ(sound.add[0].text(), "(sound_played hall_announce)");
    EXPECT_TRUE(sound.del.empty());
}

TEST(UseCaseReader, MissingFileIsADiagnostic) {
    auto result = read_use_case_file("/nonexistent/use-case.yaml");
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.diagnostics().items().front().code, "usecase.missing-file");
}

}  // namespace
}  // namespace optio::usecase
