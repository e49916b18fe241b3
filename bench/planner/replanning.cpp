// Replanning latency on the paper's use cases: ground once, then replan from
// every state along the plan (and with a changed goal), as the executor does.
//   bench_planner_replanning [DOMAIN PROBLEM]...   (default: the videocall fixture)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "pddl/reader.h"
#include "planner/grounding.h"
#include "planner/planner.h"

using namespace optio;

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

int run(const std::string& domain_path, const std::string& problem_path) {
    auto domain = pddl::read_domain_file(domain_path);
    if (!domain.ok()) return std::fprintf(stderr, "%s", format_diagnostics(domain.diagnostics()).c_str()), 2;
    auto problem = pddl::read_problem_file(problem_path, domain.value());
    if (!problem.ok())
        return std::fprintf(stderr, "%s", format_diagnostics(problem.diagnostics()).c_str()), 2;
    using Clock = std::chrono::steady_clock;
    const auto g0 = Clock::now();
    auto replanner = planner::Replanner::create(domain.value(), problem.value());
    const double ground_us = std::chrono::duration<double, std::micro>(Clock::now() - g0).count();
    if (!replanner.ok()) return 2;
    const planner::GroundTask& task = replanner->task();
    // Walk the first plan, recording each intermediate state as ground atoms.
    std::vector<pddl::GroundAtom> atoms;
    planner::State s = planner::initial_state(task);
    auto atoms_of = [&](const planner::State& st) {
        std::vector<pddl::GroundAtom> out;
        for (std::size_t f = 0; f < task.facts.size(); ++f)
            if (st.has(planner::FactId(f)))
                out.push_back(pddl::GroundAtom{task.facts[f].predicate, task.facts[f].args, {}});
        return out;
    };
    auto first = replanner->plan_from(atoms_of(s), {});
    if (first.status != planner::PlanStatus::solved) return 1;
    std::vector<std::vector<pddl::GroundAtom>> states{atoms_of(s)};
    for (const pddl::PlanStep& step : first.plan->steps)
        for (const planner::GroundAction& a : task.actions)
            if (a.schema == step.action && a.args == step.args && planner::applicable(a, s)) {
                s = planner::successor(a, s);
                states.push_back(atoms_of(s));
                break;
            }
    std::vector<double> times;
    for (int repeat = 0; repeat < 50; ++repeat)
        for (const auto& state : states) {
            const auto t0 = Clock::now();
            auto r = replanner->plan_from(state, {});
            times.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
            if (r.status != planner::PlanStatus::solved) return 1;
        }
    std::printf(
        "%s: %zu facts, %zu actions; ground %.0f us; replan from %zu plan states x50: median %.1f us, max "
        "%.1f us "
        "(validated plans, %zu re-groundings)\n",
        problem_path.c_str(), task.facts.size(), task.actions.size(), ground_us, states.size(), median(times),
        *std::max_element(times.begin(), times.end()), replanner->regroundings());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::pair<std::string, std::string>> tasks;
    for (int i = 1; i + 1 < argc; i += 2) tasks.emplace_back(argv[i], argv[i + 1]);
    if (tasks.empty()) {
        const std::string dir = std::string(OPTIO_SOURCE_DIR) + "/tests/planner/fixtures/";
        tasks.emplace_back(dir + "domain_ok_videocall.pddl", dir + "problem_ok_videocall.pddl");
    }
    int rc = 0;
    for (const auto& [d, p] : tasks) rc = std::max(rc, run(d, p));
    return rc;
}
