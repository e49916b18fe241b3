// Decision latency: wall time from a robot variable update reaching the
// executor to the next low-level command it sends, replanning included.
//
// A link that answers every command at once (so only the executor's own
// work is measured) sends a variable update while a command runs. Each run
// gets one exogenous update that invalidates the plan (call_cancelled: a
// divergence, then a replan with the embedded planner on the ground task
// built once) and ordinary updates on the other commands (rules evaluated,
// belief merged, the rest of the plan re-checked). Runs repeat until
// --updates updates are measured.
//
//   bench_executor_latency [--updates N] [--halls H] [--patients P]
// prints p50/p99 for: the paper's announcer and videocall (examples/), and a
// generated videocall with H halls and P patients (default 200 and 100).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "bench_stats.h"
#include "executor/executor.h"
#include "executor/mission_loader.h"
#include "executor/planner_source.h"
#include "generated_videocall.h"
#include "instant_link.h"
#include "pddl/reader.h"
#include "robot/clock.h"
#include "rules/reader.h"
#include "usecase/robot_profile.h"

using namespace optio;
using namespace optio::executor;
using namespace optio::bench;

namespace {

struct Figures {
    std::vector<double> all_us;
    std::vector<double> replan_us;
    int runs = 0;
    int replans = 0;
};

// Runs the mission repeatedly. `event_variable`: the update that invalidates the plan
// (sent on command `event_at` of each run), or "" for none.
Figures measure(const Mission& mission, PlanSource& planner, int updates, const std::string& event_variable,
                int event_at, const std::string& ordinary_variable, const std::string& ordinary_value) {
    Figures figures;
    int measured = 0;
    while (measured < updates) {
        robot::VirtualClock clock;
        InstantLink link;
        bool event_sent = false;
        link.updates_for = [&](const robot::LowCommand&, int index) {
            std::vector<robot::VariableUpdate> out;
            if (!event_variable.empty() && index == event_at && !event_sent) {
                event_sent = true;
                out.push_back({event_variable, "true", 0});
            } else {
                out.push_back({ordinary_variable, ordinary_value, 0});
            }
            return out;
        };
        Execution execution(mission, planner, link, clock);
        // Every command but the first follows an update, so latency k belongs to command k + 1.
        int commands = 0;
        bool replanned = false;
        std::vector<int> after_replan;
        execution.subscribe([&](const RunEvent& event) {
            if (std::getenv("OPTIO_BENCH_DEBUG") != nullptr)
                std::cerr << to_string(event.kind) << " " << event.message << "\n";
            if (event.kind == EventKind::replan) replanned = true;
            if (event.kind == EventKind::command_sent) {
                if (replanned) after_replan.push_back(commands);
                replanned = false;
                ++commands;
            }
        });
        const auto result = execution.run();
        if (result.status != RunStatus::goals_reached) {
            std::cerr << "bench run ended " << to_string(result.status) << ": " << result.reason << "\n";
            std::exit(1);
        }
        const auto& latencies = execution.decision_latencies();
        for (const auto latency : latencies) {
            figures.all_us.push_back(std::chrono::duration<double, std::micro>(latency).count());
            ++measured;
        }
        for (const int command : after_replan) {
            if (command >= 1 && static_cast<std::size_t>(command - 1) < latencies.size()) {
                figures.replan_us.push_back(std::chrono::duration<double, std::micro>(
                                                latencies[static_cast<std::size_t>(command - 1)])
                                                .count());
                ++figures.replans;
            }
        }
        ++figures.runs;
    }
    return figures;
}

void report(const std::string& name, const Figures& figures, double target_ms) {
    const double p50 = percentile(figures.all_us, 0.50);
    const double p99 = percentile(figures.all_us, 0.99);
    std::printf("%-38s updates %6zu  runs %5d  p50 %8.1f us  p99 %8.1f us  max %8.1f us", name.c_str(),
                figures.all_us.size(), figures.runs, p50, p99, max_of(figures.all_us));
    if (!figures.replan_us.empty()) {
        std::printf("  | with replan: p50 %8.1f us  p99 %8.1f us", percentile(figures.replan_us, 0.5),
                    percentile(figures.replan_us, 0.99));
    }
    std::printf("  target p99 < %.0f ms: %s\n", target_ms, p99 < target_ms * 1000.0 ? "met" : "MISSED");
}

}  // namespace

int main(int argc, char** argv) {
    int updates = 10000;
    int halls = 200;
    int patients = 100;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (std::strcmp(argv[i], "--updates") == 0) updates = std::atoi(argv[i + 1]);
        if (std::strcmp(argv[i], "--halls") == 0) halls = std::atoi(argv[i + 1]);
        if (std::strcmp(argv[i], "--patients") == 0) patients = std::atoi(argv[i + 1]);
    }
    const std::string examples = std::string(OPTIO_SOURCE_DIR) + "/examples/usecases/";
    std::printf("decision latency, variable update -> next command sent (%d updates per case)\n", updates);

    for (const auto& [name, event_at] :
         std::vector<std::pair<std::string, int>>{{"announcer", -1}, {"videocall", 9}}) {
        auto loaded = load_mission(examples + name + ".yaml");
        if (!loaded.ok()) {
            std::printf("%-38s skipped: %s\n", name.c_str(),
                        loaded.diagnostics().items().front().message.c_str());
            continue;
        }
        auto source = ReplannerSource::create(loaded->mission);
        if (!source.ok()) return 1;
        const auto figures = measure(loaded->mission, **source, updates, event_at < 0 ? "" : "call_cancelled",
                                     event_at, "battery_level", "80");
        report(name + " (paper)", figures, 2.0);
    }

    // The generated videocall: the call is cancelled during identification.
    Mission mission;
    mission.use_case = "videocall-generated";
    auto domain = pddl::read_domain(generated_domain(), "generated-domain.pddl");
    if (!domain.ok()) {
        std::cerr << format_diagnostics(domain.diagnostics());
        return 1;
    }
    auto shared_domain = std::make_shared<pddl::Domain>(std::move(domain).value());
    auto problem =
        pddl::read_problem(generated_problem(halls, patients), *shared_domain, "generated-problem.pddl");
    if (!problem.ok()) {
        std::cerr << format_diagnostics(problem.diagnostics());
        return 1;
    }
    mission.domain = shared_domain;
    mission.problem = std::make_shared<pddl::Problem>(std::move(problem).value());
    mission.problem_name = mission.problem->name;
    auto rules = rules::read_rules(GENERATED_RULES, "generated.rules");
    auto profile = usecase::read_robot_profile(std::string(OPTIO_SOURCE_DIR) + "/examples/robots/clarc");
    if (!rules.ok() || !profile.ok()) return 1;
    mission.rules = std::move(rules).value();
    mission.catalogue = profile->catalogue;
    mission.link = profile->link;
    const auto ground_start = std::chrono::steady_clock::now();
    auto source = ReplannerSource::create(mission);
    if (!source.ok()) {
        std::cerr << format_diagnostics(source.diagnostics());
        return 1;
    }
    std::printf(
        "generated videocall: %d halls, %d patients, %zu ground actions, grounded in %.1f ms (once)\n", halls,
        patients, (*source)->replanner().task().actions.size(),
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - ground_start).count());
    // Commands: print, move, say, print, move, detect, identify (index 6) ...
    const auto figures = measure(mission, **source, updates, "call_cancelled", 6, "battery_level", "80");
    report("videocall " + std::to_string(halls) + " halls/" + std::to_string(patients) + " patients", figures,
           20.0);
    return 0;
}
