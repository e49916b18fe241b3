// Decision latency on the search over halls (examples/usecases/search.yaml,
// and generated_search.h at any size): wall time from a robot variable update
// reaching the executor to the next low-level command it sends, replanning
// and re-grounding included.
//
// Each run looks for one person, who is found only in the last of their
// candidate halls the robot visits: the link answers person_detected = false
// after every detect_person() but the last, then true. Every false answer
// deletes a static maybe_in atom (low-to-high rule), so the rest of the plan
// diverges and the embedded planner re-grounds from the belief and replans.
// Every other command gets an ordinary update (battery_level), which only
// merges into the belief. Runs cycle over the sought persons until --updates
// updates are measured.
//
// The same runs are made, interleaved, with a baseline source that plans the
// same belief from scratch on every call (planner::EmbeddedPlanner on
// executor::problem_from(belief): grounding, then search), which is what a
// peer planner process (ExternalSource) would at least have to do, minus the
// process and the files.
//
//   bench_search_latency [--updates N] [--baseline-updates N] [--sought S]
//                        [--case HxP:TARGET_MS ...] [--no-shorten] [--replay]
//                        [--print-pddl HxP]
// --no-shorten: both sources plan without PlanOptions::shorten_small_tasks;
// --replay: each plan call is repeated on the same belief, and the second
// call's CPU time printed (the cost of a replan whose ground task already
// agrees with the belief; the decision latencies then count both calls).
// Default cases: the paper's search.yaml (3 halls), 30x20 (target p99 < 5 ms)
// and 200x100 (target p99 < 20 ms).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "bench_stats.h"
#include "compiler/compiler.h"
#include "executor/executor.h"
#include "executor/mission_loader.h"
#include "executor/planner_source.h"
#include "generated_search.h"
#include "instant_link.h"
#include "pddl/writer.h"
#include "robot/clock.h"
#include "usecase/reader.h"
#include "usecase/robot_profile.h"

using namespace optio;
using namespace optio::executor;
using namespace optio::bench;
using SteadyClock = std::chrono::steady_clock;

namespace {

double ms_since(SteadyClock::time_point start) {
    return std::chrono::duration<double, std::milli>(SteadyClock::now() - start).count();
}

struct Settings {
    planner::PlanOptions options;  // for both sources (--no-shorten clears shorten_small_tasks)
    // --replay: every plan call is made twice with the same belief and the
    // second one's CPU time is kept: a replan on a ground task that already
    // agrees with the belief. The decision latencies then count both calls.
    bool replay = false;
};

// The baseline: every call grounds and searches the belief from scratch.
class FreshPlanningSource final : public PlanSource {
public:
    FreshPlanningSource(const Mission& mission, planner::PlanOptions options)
        : mission_(mission), options_(options) {}
    PlanAttempt plan(const Belief& belief, const GoalSet& goals) override {
        const auto start = SteadyClock::now();
        const pddl::Problem problem = problem_from(belief, goals);
        auto result = planner_.plan(*mission_.domain, problem, options_);
        PlanAttempt attempt;
        attempt.status = from_planner(result.status);
        if (result.plan) attempt.plan = *result.plan;
        if (attempt.status == PlanStatus::found && !result.plan) attempt.status = PlanStatus::error;
        if (!result.diagnostics.empty()) attempt.message = result.diagnostics.items().front().message;
        attempt.seconds = ms_since(start) / 1e3;
        return attempt;
    }
    [[nodiscard]] std::string describe() const override { return "fresh embedded planning per call"; }

private:
    const Mission& mission_;
    planner::PlanOptions options_;
    planner::EmbeddedPlanner planner_;
};

// Records what each plan call took and whether the replanner re-grounded in it.
class TimedSource final : public PlanSource {
public:
    struct Call {
        double ms = 0.0;           // measured around the call
        double cpu_ms = 0.0;       // this thread's CPU time in the call
        double reported_ms = 0.0;  // PlanAttempt::seconds, as the source reports it
        bool regrounded = false;
        double replay_cpu_ms = 0.0;  // --replay: the same call again
    };
    TimedSource(PlanSource& inner, const ReplannerSource* replanner, bool replay)
        : inner_(inner), replanner_(replanner), replay_(replay) {}
    PlanAttempt plan(const Belief& belief, const GoalSet& goals) override {
        const std::size_t before = regroundings();
        const auto start = SteadyClock::now();
        const double cpu_start = thread_cpu_ms();
        auto attempt = inner_.plan(belief, goals);
        calls.push_back(
            {ms_since(start), thread_cpu_ms() - cpu_start, attempt.seconds * 1e3, regroundings() != before});
        if (replay_) {
            const double replay_start = thread_cpu_ms();
            attempt = inner_.plan(belief, goals);
            calls.back().replay_cpu_ms = thread_cpu_ms() - replay_start;
        }
        return attempt;
    }
    [[nodiscard]] std::string describe() const override { return inner_.describe(); }
    bool exclude(const pddl::PlanStep& step) override { return inner_.exclude(step); }
    [[nodiscard]] std::size_t regroundings() const {
        return replanner_ == nullptr ? 0 : replanner_->replanner().regroundings();
    }
    std::vector<Call> calls;

private:
    PlanSource& inner_;
    const ReplannerSource* replanner_;
    bool replay_ = false;
};

struct SoughtMission {
    std::unique_ptr<Mission> mission;
    std::unique_ptr<ReplannerSource> replanner;
    std::unique_ptr<FreshPlanningSource> fresh;
    std::size_t candidates = 0;  // halls the sought person may be in
};

struct Figures {
    std::vector<double> all_us;
    std::vector<double> replan_us;       // updates whose next command followed a replan
    std::vector<double> reground_us;     // ... a replan that re-grounded the task
    std::vector<double> replan_plan_ms;  // planner time inside those replans
    std::vector<double> replan_plan_cpu_ms;
    std::vector<double> replan_reported_ms;    // what the source said it took (PlanAttempt::seconds)
    std::vector<double> replan_replay_cpu_ms;  // --replay
    int runs = 0;
    int replans = 0;
    int regroundings = 0;  // in replans (the first plan of a run re-grounds too, not counted)
    double cpu_ms = 0.0;
    double wall_ms = 0.0;
};

// A run's latencies into the figures; `after_replan` pairs a command that
// followed a replan with that replan's plan call.
void record(const std::vector<std::chrono::nanoseconds>& latencies,
            const std::vector<std::pair<int, std::size_t>>& after_replan,
            const std::vector<TimedSource::Call>& calls, bool replay, Figures& figures) {
    for (const auto latency : latencies) figures.all_us.push_back(micros(latency));
    for (const auto& [command, index] : after_replan) {
        const double us = micros(latencies[static_cast<std::size_t>(command - 1)]);
        const auto& call = calls[index];
        figures.replan_us.push_back(us);
        figures.replan_plan_ms.push_back(call.ms);
        figures.replan_reported_ms.push_back(call.reported_ms);
        figures.replan_plan_cpu_ms.push_back(call.cpu_ms);
        if (replay) figures.replan_replay_cpu_ms.push_back(call.replay_cpu_ms);
        if (call.regrounded) {
            figures.reground_us.push_back(us);
            ++figures.regroundings;
        }
        ++figures.replans;
    }
    ++figures.runs;
}

// One run of `sought`: the person is found in the last candidate hall visited.
void run_once(SoughtMission& sought, PlanSource& inner, const ReplannerSource* replanner, bool replay,
              Figures& figures) {
    robot::VirtualClock clock;
    InstantLink link;
    std::size_t detections = 0;
    link.updates_for = [&](const robot::LowCommand& command, int) {
        if (command.name == "detect_person") {
            ++detections;
            return std::vector<robot::VariableUpdate>{
                {"person_detected", detections < sought.candidates ? "false" : "true", 0}};
        }
        return std::vector<robot::VariableUpdate>{{"battery_level", "80", 0}};
    };
    TimedSource source(inner, replanner, replay);
    Execution execution(*sought.mission, source, link, clock);
    // Every command but the first follows one update: latency k belongs to command k + 1.
    int commands = 0;
    bool replanned = false;
    std::vector<std::pair<int, std::size_t>> after_replan;  // (command, plan call)
    execution.subscribe([&](const RunEvent& event) {
        if (event.kind == EventKind::replan) replanned = true;
        if (event.kind == EventKind::command_sent) {
            if (replanned) after_replan.emplace_back(commands, source.calls.size() - 1);
            replanned = false;
            ++commands;
        }
    });
    const auto wall_start = SteadyClock::now();
    const double cpu_start = thread_cpu_ms();
    const auto result = execution.run();
    figures.cpu_ms += thread_cpu_ms() - cpu_start;
    figures.wall_ms += ms_since(wall_start);
    if (result.status != RunStatus::goals_reached || detections != sought.candidates ||
        result.replans != static_cast<int>(sought.candidates) - 1) {
        std::cerr << "bench run ended " << to_string(result.status) << " after " << detections << " of "
                  << sought.candidates << " detections and " << result.replans
                  << " replans: " << result.reason << "\n";
        std::exit(1);
    }
    const auto& latencies = execution.decision_latencies();
    if (latencies.size() + 1 != static_cast<std::size_t>(commands)) {
        std::cerr << "expected one latency per command after the first: " << latencies.size() << " for "
                  << commands << " commands\n";
        std::exit(1);
    }
    record(latencies, after_replan, source.calls, replay, figures);
}

std::vector<double> to_us(const std::vector<double>& ms) {
    std::vector<double> us;
    for (const double m : ms) us.push_back(m * 1e3);
    return us;
}

void print_distribution(const char* name, const std::vector<double>& us) {
    std::printf("    %-30s n %6zu  p50 %9.1f us  p99 %9.1f us  max %9.1f us\n", name, us.size(),
                percentile(us, 0.50), percentile(us, 0.99), max_of(us));
}

void report(const std::string& name, const Figures& figures, double target_ms) {
    std::printf("  %s: %d runs, %d replans, %d re-groundings in replans, cpu/wall %.2f\n", name.c_str(),
                figures.runs, figures.replans, figures.regroundings,
                figures.wall_ms > 0 ? figures.cpu_ms / figures.wall_ms : 0.0);
    print_distribution("all updates", figures.all_us);
    print_distribution("updates -> replan", figures.replan_us);
    print_distribution("updates -> replan + re-ground", figures.reground_us);
    print_distribution("  planner call in those replans", to_us(figures.replan_plan_ms));
    print_distribution("  its CPU time", to_us(figures.replan_plan_cpu_ms));
    print_distribution("  as PlanAttempt::seconds says", to_us(figures.replan_reported_ms));
    if (!figures.replan_replay_cpu_ms.empty())
        print_distribution("  CPU, same belief again", to_us(figures.replan_replay_cpu_ms));
    if (target_ms > 0) {
        const double p99 = percentile(figures.all_us, 0.99);
        std::printf("    target p99 < %.0f ms (all updates): %s\n", target_ms,
                    p99 < target_ms * 1000.0 ? "met" : "MISSED");
    }
}

struct Case {
    std::string label;
    std::vector<SoughtMission> missions;
    double target_ms = 0.0;
};

Result<usecase::RobotProfile> clarc() {
    return usecase::read_robot_profile(std::string(OPTIO_SOURCE_DIR) + "/examples/robots/clarc");
}

bool add_sources(SoughtMission& sought, const Settings& settings) {
    auto source = ReplannerSource::create(*sought.mission, settings.options);
    if (!source.ok()) {
        std::cerr << format_diagnostics(source.diagnostics());
        return false;
    }
    sought.replanner = std::move(source).value();
    sought.fresh = std::make_unique<FreshPlanningSource>(*sought.mission, settings.options);
    return true;
}

// The paper's search.yaml: resident07 may be in three halls.
std::optional<Case> paper_case(const Settings& settings) {
    auto loaded = load_mission(std::string(OPTIO_SOURCE_DIR) + "/examples/usecases/search.yaml");
    if (!loaded.ok()) {
        std::cerr << format_diagnostics(loaded.diagnostics());
        return std::nullopt;
    }
    Case c;
    c.label = "search.yaml (paper): 3 halls, 1 person";
    SoughtMission sought;
    sought.mission = std::make_unique<Mission>(std::move(loaded->mission));
    sought.candidates = 3;
    if (!add_sources(sought, settings)) return std::nullopt;
    std::printf("%s: %zu ground actions\n", c.label.c_str(),
                sought.replanner->replanner().task().actions.size());
    c.missions.push_back(std::move(sought));
    return c;
}

Result<compiler::Bundle> compile_generated(const SearchCase& generated, const usecase::RobotProfile& robot) {
    auto use_case = usecase::read_use_case(generated.yaml, "search-generated.yaml");
    if (!use_case.ok()) return use_case.diagnostics();
    compiler::Options options;
    options.unused_catalogue = false;
    return compiler::compile(*use_case, &robot, options);
}

std::optional<Case> generated_case(int halls, int patients, int sought_count, double target_ms,
                                   const Settings& settings) {
    auto robot = clarc();
    if (!robot.ok()) {
        std::cerr << format_diagnostics(robot.diagnostics());
        return std::nullopt;
    }
    const auto generated = generated_search(halls, patients, std::min(sought_count, patients));
    auto start = SteadyClock::now();
    auto bundle = compile_generated(generated, *robot);
    if (!bundle.ok()) {
        std::cerr << format_diagnostics(bundle.diagnostics());
        return std::nullopt;
    }
    const double compile_ms = ms_since(start);
    Case c;
    c.label = "generated: " + std::to_string(halls) + " halls, " + std::to_string(patients) + " persons";
    c.target_ms = target_ms;
    start = SteadyClock::now();
    for (std::size_t s = 0; s < generated.problems.size(); ++s) {
        auto mission = mission_from_bundle(*bundle, *robot, generated.problems[s]);
        if (!mission.ok()) {
            std::cerr << format_diagnostics(mission.diagnostics());
            return std::nullopt;
        }
        SoughtMission sought;
        sought.mission = std::make_unique<Mission>(std::move(mission).value());
        sought.candidates = generated.candidates[s].size();
        if (!add_sources(sought, settings)) return std::nullopt;
        c.missions.push_back(std::move(sought));
    }
    std::printf(
        "%s: compiled in %.1f ms (%zu problems), %zu ground actions, grounded in %.1f ms per problem\n",
        c.label.c_str(), compile_ms, generated.problems.size(),
        c.missions.front().replanner->replanner().task().actions.size(),
        ms_since(start) / static_cast<double>(c.missions.size()));
    return c;
}

// Replanner and baseline runs interleaved, cycling over the sought persons.
void measure(Case& c, int updates, int baseline_updates, const Settings& settings) {
    Figures replanner;
    Figures baseline;
    for (std::size_t run = 0; replanner.all_us.size() < static_cast<std::size_t>(updates); ++run) {
        auto& sought = c.missions[run % c.missions.size()];
        run_once(sought, *sought.replanner, sought.replanner.get(), settings.replay, replanner);
        if (baseline.all_us.size() < static_cast<std::size_t>(baseline_updates))
            run_once(sought, *sought.fresh, nullptr, settings.replay, baseline);
    }
    std::printf("%s\n", c.label.c_str());
    report("embedded replanner (ReplannerSource)", replanner, c.target_ms);
    if (!baseline.all_us.empty())
        report("baseline: fresh planning of the belief per call (EmbeddedPlanner)", baseline, 0.0);
}

bool parse_size(const char* text, int& halls, int& patients, double* target_ms) {
    char* end = nullptr;
    halls = static_cast<int>(std::strtol(text, &end, 10));
    if (end == nullptr || *end != 'x') return false;
    patients = static_cast<int>(std::strtol(end + 1, &end, 10));
    if (target_ms != nullptr && *end == ':') *target_ms = std::strtod(end + 1, &end);
    return *end == '\0' && halls >= 5 && halls <= 5000 && patients >= 1 && patients <= 5000;
}

}  // namespace

int main(int argc, char** argv) {
    int updates = 5000;
    int baseline_updates = 1000;
    int sought = 10;
    Settings settings;
    std::vector<std::pair<std::pair<int, int>, double>> sizes;
    for (int i = 1; i < argc; ++i) {
        const std::string flag = argv[i];
        if (flag == "--no-shorten") {
            settings.options.shorten_small_tasks = false;
            continue;
        }
        if (flag == "--replay") {
            settings.replay = true;
            continue;
        }
        if (i + 1 >= argc) {
            std::cerr << flag << " wants a value\n";
            return 2;
        }
        if (flag == "--updates") {
            updates = std::max(1, std::atoi(argv[i + 1]));
        } else if (flag == "--baseline-updates") {
            baseline_updates = std::max(0, std::atoi(argv[i + 1]));
        } else if (flag == "--sought") {
            sought = std::max(1, std::atoi(argv[i + 1]));
        } else if (flag == "--case") {
            int halls = 0;
            int patients = 0;
            double target = 0.0;
            if (!parse_size(argv[i + 1], halls, patients, &target)) {
                std::cerr << "--case wants HALLSxPERSONS[:TARGET_MS], e.g. 30x20:5\n";
                return 2;
            }
            sizes.push_back({{halls, patients}, target});
        } else if (flag == "--print-pddl") {
            int halls = 0;
            int patients = 0;
            auto robot = clarc();
            if (!parse_size(argv[i + 1], halls, patients, nullptr) || !robot.ok()) return 2;
            auto bundle = compile_generated(generated_search(halls, patients, 1), *robot);
            if (!bundle.ok()) {
                std::cerr << format_diagnostics(bundle.diagnostics());
                return 1;
            }
            std::cout << pddl::write_domain(bundle->domain) << "\n"
                      << pddl::write_problem(bundle->problems.front().problem, bundle->domain);
            return 0;
        } else {
            std::cerr << "unknown option " << flag << "\n";
            return 2;
        }
        ++i;  // the value
    }
    if (sizes.empty()) sizes = {{{30, 20}, 5.0}, {{200, 100}, 20.0}};
    std::printf(
        "decision latency on the search over halls, variable update -> next command sent\n"
        "(%d updates per case for the replanner, %d for the baseline; %d sought persons per case)\n\n",
        updates, baseline_updates, sought);
    std::vector<Case> cases;
    if (auto paper = paper_case(settings)) cases.push_back(std::move(*paper));
    for (const auto& [size, target] : sizes) {
        auto c = generated_case(size.first, size.second, sought, target, settings);
        if (!c) return 1;
        cases.push_back(std::move(*c));
    }
    std::printf("\n");
    for (auto& c : cases) measure(c, updates, baseline_updates, settings);
    return 0;
}
