// Helpers shared by the compiler tests: compile an example (or fixture) use
// case, check the PDDL text it writes with the PDDL reader, and plan it with
// the embedded planner.
#pragma once

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "compiler/compiler.h"
#include "pddl/plan.h"
#include "pddl/reader.h"
#include "pddl/validator.h"
#include "pddl/writer.h"
#include "planner/planner.h"

namespace optio::compiler::testing {

inline std::string example(const std::string& name) {
    return std::string(OPTIO_SOURCE_DIR) + "/examples/usecases/" + name;
}
inline std::string clarc() {
    return std::string(OPTIO_SOURCE_DIR) + "/examples/robots/clarc";
}

// The domain and one problem as read back from the written PDDL text.
struct Reread {
    pddl::Domain domain;
    pddl::Problem problem;
    std::string domain_text;
    std::string problem_text;
};

inline Reread reread(const Bundle& bundle, const std::string& problem_name) {
    Reread out;
    out.domain_text = pddl::write_domain(bundle.domain);
    auto domain = pddl::read_domain(out.domain_text, "domain.pddl");
    EXPECT_TRUE(domain.ok()) << format_diagnostics(domain.diagnostics()) << out.domain_text;
    EXPECT_FALSE(domain.diagnostics().has_errors());
    if (!domain.ok()) return out;
    out.domain = domain.value();
    const CompiledProblem* compiled = bundle.find_problem(problem_name);
    EXPECT_NE(compiled, nullptr) << problem_name;
    if (compiled == nullptr) return out;
    out.problem_text = pddl::write_problem(compiled->problem, bundle.domain);
    auto problem = pddl::read_problem(out.problem_text, out.domain, compiled->file);
    EXPECT_TRUE(problem.ok()) << format_diagnostics(problem.diagnostics()) << out.problem_text;
    if (problem.ok()) out.problem = problem.value();
    return out;
}

// The plan of the embedded planner, in the numbered format of the paper's figures.
// The use cases are designed so that their shortest plan is unique: an optimal
// search (A*, the default here) must return exactly the paper's plan.
inline std::vector<std::string> plan_lines(
    const Reread& task, planner::SearchAlgorithm algorithm = planner::SearchAlgorithm::astar) {
    planner::EmbeddedPlanner planner;
    planner::PlanOptions options;
    options.algorithm = algorithm;
    options.time_limit_seconds = 20.0;
    auto result = planner.plan(task.domain, task.problem, options);
    EXPECT_EQ(result.status, planner::PlanStatus::solved) << format_diagnostics(result.diagnostics);
    std::vector<std::string> lines;
    if (!result.plan) return lines;
    std::string text = pddl::write_plan(*result.plan, task.domain, task.problem, pddl::PlanFormat::numbered);
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(start, end - start);
        if (!line.empty() && line[0] != ';') lines.push_back(line);
        start = end + 1;
    }
    return lines;
}

// The plan must also be valid on its own (independent of any planner).
inline void expect_valid(const Reread& task, const std::vector<std::string>& lines) {
    std::string text;
    for (const auto& line : lines) text += line + "\n";
    auto plan = pddl::read_plan(text, task.domain, task.problem, "expected");
    ASSERT_TRUE(plan.ok()) << format_diagnostics(plan.diagnostics());
    auto report = pddl::validate_plan(task.domain, task.problem, plan.value());
    EXPECT_TRUE(report.valid) << report.reason;
}

}  // namespace optio::compiler::testing
