// Shared by the planner tests: load fixtures and check plans.
#pragma once

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "benchmark_sets.h"
#include "pddl/reader.h"
#include "planner/grounding.h"
#include "planner/planner.h"
#if OPTIO_HAVE_PDDL_VALIDATOR
#include "pddl/validator.h"
#endif

namespace optio::planner::testing {

inline std::string fixture(const std::string& name) {
    return std::string(OPTIO_SOURCE_DIR) + "/tests/planner/fixtures/" + name;
}
// A file of the benchmark corpus (tests/corpus): benchmark("depots", "instance-7.pddl").
inline std::string benchmark(const std::string& domain, const std::string& file) {
    return test_corpus::corpus_file(domain + "/" + file);
}

struct Loaded {
    pddl::Domain domain;
    pddl::Problem problem;
};

inline Loaded load(const std::string& domain_path, const std::string& problem_path) {
    Result<pddl::Domain> d = pddl::read_domain_file(domain_path);
    if (!d.ok())
        throw std::runtime_error("cannot read " + domain_path + ": " + format_diagnostics(d.diagnostics()));
    Loaded out{std::move(d).value(), {}};
    Result<pddl::Problem> p = pddl::read_problem_file(problem_path, out.domain);
    if (!p.ok())
        throw std::runtime_error("cannot read " + problem_path + ": " + format_diagnostics(p.diagnostics()));
    out.problem = std::move(p).value();
    return out;
}

inline Loaded load_fixture(const std::string& stem, const std::string& problem = "") {
    return load(fixture("domain_ok_" + stem + ".pddl"),
                fixture(problem.empty() ? "problem_ok_" + stem + ".pddl" : problem));
}

// A loaded task and its grounding, for tests that search or evaluate heuristics directly.
struct GroundedTask {
    Loaded loaded;
    GroundTask ground;
};

inline GroundedTask ground_task(Loaded t) {
    Result<GroundTask> g = planner::ground(t.domain, t.problem);
    if (!g.ok()) throw std::runtime_error(format_diagnostics(g.diagnostics()));
    GroundTask task = std::move(g).value();
    return {std::move(t), std::move(task)};
}

// Independent check where the validator exists; otherwise replay on a fresh grounding.
inline ::testing::AssertionResult plan_is_valid(const Loaded& task, const pddl::Plan& plan) {
#if OPTIO_HAVE_PDDL_VALIDATOR
    const pddl::ValidationReport report = pddl::validate_plan(task.domain, task.problem, plan);
    if (report.valid) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "validator: " << report.reason;
#else
    Result<GroundTask> grounded = ground(task.domain, task.problem);
    if (!grounded.ok()) return ::testing::AssertionFailure() << "grounding failed";
    const GroundTask& g = grounded.value();
    State s = initial_state(g);
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
        bool done = false;
        for (const GroundAction& a : g.actions)
            if (a.schema == plan.steps[i].action && a.args == plan.steps[i].args && applicable(a, s)) {
                s = successor(g, a, s);
                done = true;
                break;
            }
        if (!done) return ::testing::AssertionFailure() << "step " << i << " not applicable";
    }
    if (!is_goal(g, s)) return ::testing::AssertionFailure() << "goal not reached";
    return ::testing::AssertionSuccess();
#endif
}

// A ground atom of the task's domain and problem, by names.
inline pddl::GroundAtom atom(const Loaded& t, const std::string& predicate,
                             const std::vector<std::string>& args) {
    pddl::GroundAtom a;
    a.predicate = *t.domain.find_predicate(predicate);
    for (const std::string& name : args) a.args.push_back(*t.problem.find_object(name));
    return a;
}

}  // namespace optio::planner::testing
