// Where a replan's time goes on the generated videocall (the large case of
// bench_executor_latency): Replanner::plan_from from the state in which the
// call was cancelled during identification, and the setup steps every search
// repeats on the ground task (successor generator, FF heuristic) timed alone.
//
//   bench_replan_parts [--repeat N] [--halls H] [--patients P]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "bench_stats.h"
#include "generated_videocall.h"
#include "pddl/reader.h"
#include "planner/heuristic.h"
#include "planner/landmarks.h"
#include "planner/mutexes.h"
#include "planner/planner.h"
#include "planner/task.h"

using namespace optio;
using namespace optio::bench;
using Clock = std::chrono::steady_clock;

namespace {

double ms_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

template <class F>
void time_step(const char* name, int repeat, F&& f) {
    std::vector<double> ms;
    std::vector<double> cpu;
    for (int i = 0; i < repeat; ++i) {
        const auto start = Clock::now();
        const double cpu_start = thread_cpu_ms();
        f();
        cpu.push_back(thread_cpu_ms() - cpu_start);
        ms.push_back(ms_since(start));
    }
    std::printf("%-40s wall p50 %8.3f ms  p99 %8.3f ms | cpu p50 %8.3f ms  p99 %8.3f ms\n", name,
                percentile(ms, 0.5), percentile(ms, 0.99), percentile(cpu, 0.5), percentile(cpu, 0.99));
}

pddl::GroundAtom atom(const pddl::Domain& d, const pddl::Problem& p, const std::string& predicate,
                      const std::vector<std::string>& args) {
    pddl::GroundAtom a{*d.find_predicate(predicate), {}, {}};
    for (const auto& arg : args) a.args.push_back(*p.find_object(arg));
    return a;
}

}  // namespace

int main(int argc, char** argv) {
    int repeat = 200;
    int halls = 200;
    int patients = 100;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (std::strcmp(argv[i], "--repeat") == 0) repeat = std::max(1, std::atoi(argv[i + 1]));
        if (std::strcmp(argv[i], "--halls") == 0) halls = std::atoi(argv[i + 1]);
        if (std::strcmp(argv[i], "--patients") == 0) patients = std::atoi(argv[i + 1]);
    }
    auto domain = pddl::read_domain(generated_domain(), "generated-domain.pddl");
    if (!domain.ok()) return 1;
    auto problem = pddl::read_problem(generated_problem(halls, patients), *domain, "generated-problem.pddl");
    if (!problem.ok()) return 1;
    const pddl::Domain& d = *domain;
    const pddl::Problem& p = *problem;

    auto start = Clock::now();
    auto replanner = planner::Replanner::create(d, p);
    if (!replanner.ok()) return 1;
    std::printf("generated videocall: %d halls, %d patients: grounded in %.1f ms, %zu actions\n", halls,
                patients, ms_since(start), replanner->task().actions.size());

    // The belief when the call is cancelled during identification.
    const std::string patient = "patient" + std::to_string(patients / 2);
    std::vector<pddl::GroundAtom> state;
    for (const auto& a : p.init) {
        if (d.predicate(a.predicate).name != "robot_at") state.push_back(a);
    }
    state.push_back(atom(d, p, "robot_at", {"hall_call"}));
    state.push_back(atom(d, p, "called", {patient}));
    state.push_back(atom(d, p, "detected", {patient}));
    state.push_back(atom(d, p, "call_cancelled", {patient}));

    start = Clock::now();
    auto first = replanner->plan_from(state, {});
    std::printf(
        "first replan (re-grounds: call_cancelled was outside the universe): %.1f ms, %zu actions, %s\n",
        ms_since(start), replanner->task().actions.size(), planner::to_string(first.status));
    if (!first.plan) return 1;
    std::printf("plan:");
    for (const auto& step : first.plan->steps)
        std::printf(" (%s)", d.actions[step.action.index()].name.c_str());
    std::printf("\n");

    time_step("Replanner::plan_from (whole replan)", repeat, [&] {
        auto r = replanner->plan_from(state, {});
        if (r.plan->steps.size() != first.plan->steps.size()) std::exit(1);
    });
    // What plan_from did per replan before the hashed tables and the scratch problem.
    time_step("  (before) copy of the pddl::Problem", repeat, [&] {
        pddl::Problem copy = p;
        if (copy.objects.empty()) std::exit(1);
    });
    time_step("  (before) string keys of the state's atoms", repeat, [&] {
        std::size_t bytes = 0;
        for (const auto& a : state) bytes += planner::symbol_key(a.predicate.value(), a.args).size();
        if (bytes == 0) std::exit(1);
    });
    const planner::GroundTask& task = replanner->task();
    time_step("  SuccessorGenerator construction", repeat, [&] { planner::SuccessorGenerator g(task); });
    time_step("  FF heuristic construction", repeat,
              [&] { auto h = planner::make_heuristic(planner::HeuristicKind::ff, task, task.goal, false); });
    auto h = planner::make_heuristic(planner::HeuristicKind::ff, task, task.goal, false);
    const planner::State s = planner::initial_state(task);
    time_step("  landmark graph (with h^2 mutexes)", repeat, [&] {
        if (planner::find_landmarks(task, s, task.goal).unsolvable) std::exit(1);
    });
    time_step("  h^2 mutexes alone", repeat, [&] { (void)planner::find_mutexes(task, s); });
    time_step("  one FF evaluation", repeat, [&] { (void)h->evaluate(s, nullptr); });
    return 0;
}
