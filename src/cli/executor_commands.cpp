// `optio run`: plan, dispatch, monitor and replan a use case on a robot;
// `optio runs list|show`: the run history. Exit codes: ok when the goals are
// reached, run_fallback when the run ended in the fallback, run_failed when it
// could not continue, interrupted on SIGINT/SIGTERM, input_error for bad input.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>
#include <pthread.h>
#include <signal.h>

#include "cli/commands.h"
#include "cli/sim_repertoire.h"
#include "core/diagnostic.h"
#include "executor/executor.h"
#include "executor/mission_loader.h"
#include "executor/planner_source.h"
#include "executor/run_history.h"
#include "executor/sim_world.h"
#include "executor/trace_jsonl.h"
#include "robot/clock.h"
#include "robot/remote_link.h"
#include "robot/sim/scenario.h"
#include "robot/sim/simulated_robot.h"
#include "robot/sim_link.h"

namespace optio::cli {
namespace {

constexpr const char* DEFAULT_HISTORY = ".optio/runs.sqlite";
// How often a run looks for a stop request in its history (the studio's stop button).
constexpr std::chrono::milliseconds STOP_REQUEST_POLL{200};

// The history a run records into by default: the project's
// (PROJECT/.optio/runs.sqlite) when the use case is a file in a project's
// `usecases/` folder, so the studio of that project sees the run; else
// `.optio/runs.sqlite` in the current folder.
std::string default_history_for(const std::string& input) {
    std::error_code error;
    const auto path = std::filesystem::absolute(input, error);
    if (error || !std::filesystem::is_regular_file(path, error)) return DEFAULT_HISTORY;
    const auto folder = path.parent_path();
    if (folder.filename() != "usecases") return DEFAULT_HISTORY;
    return (folder.parent_path() / DEFAULT_HISTORY).string();
}

struct RunArgs {
    std::string input;
    std::string problem;
    std::string robot = "sim";
    std::string robot_profile;
    std::string scenario;
    std::string planner = "embedded";
    std::string planner_command;
    double time_limit = 10.0;
    std::string trace;
    std::string history;  // "": default_history_for(input)
    bool no_history = false;
    bool virtual_time = false;
    bool verbose = false;
    bool quiet = false;
    int max_replans = 25;
    usecase::ProblemExtension extension;  // --param, --object, --init, --goal
};

struct RunsArgs {
    std::string history = DEFAULT_HISTORY;
    int limit = 20;
    std::int64_t id = 0;
    bool json = false;
};

// SIGINT/SIGTERM are blocked in every thread and taken by one watcher thread,
// which asks the run to stop; no work happens inside a signal handler.
class SignalWatcher {
public:
    explicit SignalWatcher(std::function<void(int)> on_signal) : on_signal_(std::move(on_signal)) {
        thread_ = std::thread([this] {
            sigset_t set;
            sigemptyset(&set);
            sigaddset(&set, SIGINT);
            sigaddset(&set, SIGTERM);
            const timespec tick{0, 50'000'000};
            while (!done_) {
                const int signal = sigtimedwait(&set, nullptr, &tick);
                if (signal > 0) {
                    caught_ = signal;
                    on_signal_(signal);
                }
            }
        });
    }
    ~SignalWatcher() {
        done_ = true;
        thread_.join();
    }
    SignalWatcher(const SignalWatcher&) = delete;
    SignalWatcher& operator=(const SignalWatcher&) = delete;
    [[nodiscard]] int caught() const { return caught_; }

    static void block() {
        sigset_t set;
        sigemptyset(&set);
        sigaddset(&set, SIGINT);
        sigaddset(&set, SIGTERM);
        pthread_sigmask(SIG_BLOCK, &set, nullptr);
    }

private:
    std::function<void(int)> on_signal_;
    std::atomic<bool> done_{false};
    std::atomic<int> caught_{0};
    std::thread thread_;
};

ExitCode exit_code_of(executor::RunStatus status, bool signalled) {
    switch (status) {
        case executor::RunStatus::goals_reached: return ExitCode::ok;
        case executor::RunStatus::fallback_reached: return ExitCode::run_fallback;
        case executor::RunStatus::stopped: return signalled ? ExitCode::interrupted : ExitCode::run_failed;
        case executor::RunStatus::failed:
        case executor::RunStatus::running: return ExitCode::run_failed;
    }
    return ExitCode::run_failed;
}

ExitCode run_command(const RunArgs& args) {
    // Before any thread exists, so every thread inherits the mask.
    SignalWatcher::block();
    auto loaded = executor::load_mission(args.input, args.problem, args.robot_profile, args.extension);
    if (!loaded.ok()) {
        std::cerr << format_diagnostics(loaded.diagnostics());
        return ExitCode::input_error;
    }
    const executor::Mission& mission = loaded->mission;
    if (const auto refused = executor::check_mission(mission); refused.has_errors()) {
        std::cerr << format_diagnostics(refused);
        return ExitCode::input_error;
    }

    std::unique_ptr<executor::PlanSource> planner;
    planner::PlanOptions plan_options;
    plan_options.time_limit_seconds = args.time_limit;
    if (args.planner == "embedded") {
        auto source = executor::ReplannerSource::create(mission, plan_options);
        if (!source.ok()) {
            std::cerr << format_diagnostics(source.diagnostics());
            return ExitCode::input_error;
        }
        planner = std::move(source).value();
    } else if (args.planner == "external") {
        if (args.planner_command.empty()) {
            std::cerr << "optio run: --planner external needs --planner-command \"... {domain} {problem} "
                         "{plan}\"\n";
            return ExitCode::input_error;
        }
        planner = std::make_unique<executor::ExternalSource>(
            mission, planner::ExternalPlannerConfig{args.planner_command, std::nullopt, std::nullopt, ""},
            plan_options);
    } else {
        std::cerr << "optio run: unknown planner '" << args.planner << "' (embedded or external)\n";
        return ExitCode::input_error;
    }

    std::unique_ptr<robot::Clock> clock;
    if (args.virtual_time) {
        clock = std::make_unique<robot::VirtualClock>();
    } else {
        clock = std::make_unique<robot::SystemClock>();
    }
    std::unique_ptr<robot::sim::SimulatedRobot> sim;
    std::unique_ptr<robot::RobotLink> link;
    if (args.robot == "sim") {
        robot::sim::Scenario scenario;
        if (!args.scenario.empty()) {
            auto read = robot::sim::read_scenario_file(args.scenario);
            if (!read.ok()) {
                std::cerr << format_diagnostics(read.diagnostics());
                return ExitCode::input_error;
            }
            scenario = std::move(read).value();
        }
        if (scenario.world.empty()) scenario.world = executor::default_sim_world(mission);
        // -q silences the simulated robot's lines too.
        sim = std::make_unique<robot::sim::SimulatedRobot>(*clock, std::move(scenario),
                                                           args.quiet ? nullptr : &std::cout);
        sim->set_repertoire(sim_repertoire(mission.catalogue));
        link = std::make_unique<robot::SimLink>(*sim);
    } else if (robot::is_remote_link(args.robot)) {
        if (!args.scenario.empty()) {
            std::cerr << "optio run: --scenario drives the simulator; give it to `optio robot sim` instead\n";
            return ExitCode::input_error;
        }
        auto remote = robot::make_remote_link(args.robot, loaded->robot_dir);
        if (!remote.ok()) {
            std::cerr << format_diagnostics(remote.diagnostics());
            return ExitCode::input_error;
        }
        link = std::move(remote).value();
    } else {
        std::cerr << "optio run: unknown robot '" << args.robot
                  << "' (sim, mqtt://host[:port]/robot, mqtts://..., process:COMMAND, ice:HOST:PORT)\n";
        return ExitCode::input_error;
    }

    std::unique_ptr<executor::TraceWriter> trace;
    if (!args.trace.empty()) {
        auto opened = executor::TraceWriter::open(args.trace);
        if (!opened.ok()) {
            std::cerr << format_diagnostics(opened.diagnostics());
            return ExitCode::input_error;
        }
        trace = std::move(opened).value();
    }
    std::unique_ptr<executor::RunHistory> history;
    if (!args.no_history) {
        auto opened =
            executor::RunHistory::open(args.history.empty() ? default_history_for(args.input) : args.history);
        if (!opened.ok()) {
            std::cerr << format_diagnostics(opened.diagnostics());
            return ExitCode::input_error;
        }
        history = std::move(opened).value();
    }

    executor::RunOptions options;
    options.max_replans = args.max_replans;
    std::int64_t run_id = 0;
    if (history) {
        auto record = executor::run_record(mission, *link, *planner, "cli");
        record.trace_file = args.trace;
        run_id = history->begin(record);
        options.run_id = "run" + std::to_string(run_id);
    }
    executor::Execution execution(mission, *planner, *link, *clock, options);
    executor::ProgressPrinter progress(std::cerr, args.verbose);
    execution.subscribe([&](const executor::RunEvent& event) {
        if (trace) trace->write(event);
        if (history) history->record(run_id, event);
        if (!args.quiet) progress.print(event);
        if (sim && event.kind == executor::EventKind::facts_changed) {
            for (const auto& fact : event.added) sim->observe_fact(fact);
        }
    });
    executor::RunResult result;
    int signal = 0;
    std::atomic<bool> stopped_from_history{false};
    {
        SignalWatcher watcher(
            [&](int caught) { execution.request_stop(caught == SIGINT ? "SIGINT" : "SIGTERM"); });
        // The studio stops a run of another process with a row in the history (docs/executor.md).
        std::unique_ptr<executor::StopRequestWatcher> stop_requests;
        if (history) {
            stop_requests = std::make_unique<executor::StopRequestWatcher>(
                history->path(), run_id, STOP_REQUEST_POLL,
                [&execution, &stopped_from_history](const std::string& reason) {
                    stopped_from_history = true;
                    execution.request_stop(reason);
                });
        }
        result = execution.run();
        signal = watcher.caught();
    }
    if (history) history->finish(run_id, result);
    link->disconnect();
    if (sim) sim->shutdown();
    if (history && !args.quiet) std::cerr << "run " << run_id << " recorded in " << history->path() << "\n";
    // Stopped by a person, from a terminal or the studio: 130, as for SIGINT.
    return exit_code_of(result.status, signal != 0 || stopped_from_history);
}

nlohmann::ordered_json run_json(const executor::RunRecord& run) {
    return {{"id", run.id},
            {"use_case", run.use_case},
            {"problem", run.problem},
            {"robot", run.robot},
            {"planner", run.planner},
            {"started_at", run.started_at},
            {"finished_at", run.finished_at},
            {"status", run.status},
            {"reason", run.reason},
            {"actions", run.actions},
            {"commands", run.commands},
            {"replans", run.replans},
            {"events", run.event_count},
            {"alerts", run.alerts},
            {"origin", run.origin},
            {"trace_file", run.trace_file},
            {"optio_version", run.optio_version}};
}

// Rows as aligned columns: each column as wide as its widest cell, two spaces
// apart, nothing after the last cell.
void print_columns(std::ostream& out, const std::vector<std::vector<std::string>>& rows) {
    std::vector<std::size_t> widths;
    for (const auto& row : rows) {
        if (widths.size() < row.size()) widths.resize(row.size(), 0);
        for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], row[c].size());
    }
    for (const auto& row : rows) {
        std::string line;
        for (std::size_t c = 0; c < row.size(); ++c) {
            line += row[c];
            if (c + 1 < row.size()) line += std::string(widths[c] - row[c].size() + 2, ' ');
        }
        out << line << "\n";
    }
}

ExitCode runs_list(const RunsArgs& args) {
    auto history = executor::RunHistory::open(args.history);
    if (!history.ok()) {
        std::cerr << format_diagnostics(history.diagnostics());
        return ExitCode::input_error;
    }
    const auto runs = (*history)->list(args.limit);
    if (args.json) {
        auto list = nlohmann::ordered_json::array();
        for (const auto& run : runs) list.push_back(run_json(run));
        std::cout << list.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
        return ExitCode::ok;
    }
    if (runs.empty()) {
        std::cout << "no runs recorded in " << args.history << "\n";
        return ExitCode::ok;
    }
    std::vector<std::vector<std::string>> rows = {
        {"ID", "STARTED", "STATUS", "USE CASE / PROBLEM", "ACTIONS", "REPLANS"}};
    for (const auto& run : runs) {
        rows.push_back({std::to_string(run.id), run.started_at, run.status,
                        run.use_case + " / " + run.problem, std::to_string(run.actions),
                        std::to_string(run.replans)});
    }
    print_columns(std::cout, rows);
    return ExitCode::ok;
}

ExitCode runs_show(const RunsArgs& args) {
    auto history = executor::RunHistory::open(args.history);
    if (!history.ok()) {
        std::cerr << format_diagnostics(history.diagnostics());
        return ExitCode::input_error;
    }
    const auto run = (*history)->find(args.id);
    if (!run) {
        std::cerr << args.history << ": error: no run with id " << args.id << " [executor.unknown-run]\n";
        return ExitCode::input_error;
    }
    const auto events = (*history)->events(args.id);
    if (args.json) {
        auto json = run_json(*run);
        auto list = nlohmann::ordered_json::array();
        for (const auto& event : events) {
            // The history file may have been damaged or edited: an unreadable event is shown as
            // its text, with the reason, instead of ending the command.
            auto parsed = nlohmann::ordered_json::parse(event.json, nullptr, false);
            if (parsed.is_discarded()) {
                parsed = nlohmann::ordered_json{{"seq", event.sequence},
                                                {"unreadable", "not valid JSON in the run history"},
                                                {"data", event.json}};
            }
            list.push_back(std::move(parsed));
        }
        json["trace"] = list;
        std::cout << json.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
        return ExitCode::ok;
    }
    std::cout << "run " << run->id << ": " << run->use_case << " / " << run->problem << "\n"
              << "  robot:    " << run->robot << "\n"
              << "  planner:  " << run->planner << "\n"
              << "  started:  " << run->started_at << "\n"
              << "  finished: " << (run->finished_at.empty() ? "-" : run->finished_at) << "\n"
              << "  status:   " << run->status << (run->reason.empty() ? "" : " (" + run->reason + ")")
              << "\n"
              << "  actions " << run->actions << ", commands " << run->commands << ", replans "
              << run->replans << ", events " << run->event_count << "\n";
    for (const auto& event : events) {
        std::cout << "  " << std::right << std::setw(4) << event.sequence << " " << std::setw(8)
                  << event.at_ms << " ms  " << std::left << std::setw(20) << event.kind << event.message
                  << "\n";
    }
    return ExitCode::ok;
}

}  // namespace

void register_executor_commands(CLI::App& app, Context& context) {
    auto run_args = std::make_shared<RunArgs>();
    auto* run = app.add_subcommand("run", "Run a use case on a robot: plan, dispatch, monitor and replan");
    run->add_option("input", run_args->input, "Use case file (.yaml) or bundle folder from `optio compile`")
        ->required();
    run->add_option("--problem", run_args->problem, "Problem to run (default: the first)");
    run->add_option("--param", run_args->extension.parameters,
                    "NAME=VALUE: binds a parameter the problem declares, e.g. patient=ana (repeatable)");
    run->add_option("--object", run_args->extension.objects,
                    "NAME:TYPE: an object added to the problem for this run (repeatable)");
    run->add_option("--init", run_args->extension.init,
                    "FACT: an initial fact added to the problem, e.g. \"(in_hall ana h03)\" (repeatable)");
    run->add_option("--goal", run_args->extension.goals,
                    "FACT: a goal added to the problem, e.g. \"(videocall_done ana)\" (repeatable)");
    run->add_option(
        "--robot", run_args->robot,
        "sim (default), mqtt://host[:port]/robot, mqtts://..., process:COMMAND, or ice:HOST:PORT");
    run->add_option("--robot-profile", run_args->robot_profile,
                    "Robot profile folder (default: the use case's)");
    run->add_option("--scenario", run_args->scenario,
                    "Scenario file for the simulated robot (docs/scenario-format.md)");
    run->add_option("--planner", run_args->planner, "embedded (default) or external");
    run->add_option("--planner-command", run_args->planner_command,
                    "External planner command template with {domain} {problem} {plan}");
    run->add_option("--time-limit", run_args->time_limit,
                    "Planner time limit per (re)plan in seconds (default 10)")
        ->check(CLI::PositiveNumber);
    run->add_option("--max-replans", run_args->max_replans, "Replans before the fallback (default 25)")
        ->check(CLI::NonNegativeNumber);
    run->add_option("--trace", run_args->trace, "Write every event as JSON lines to this file");
    run->add_option("--history", run_args->history,
                    "Run history database (default: PROJECT/.optio/runs.sqlite for a use case in "
                    "PROJECT/usecases/, else .optio/runs.sqlite)");
    run->add_flag("--no-history", run_args->no_history, "Do not record the run");
    run->add_flag("--virtual-time", run_args->virtual_time,
                  "Simulated robot only: run in virtual time (instant, deterministic)");
    run->add_flag("-v,--verbose", run_args->verbose, "Show every event, also command results and effects");
    run->add_flag("-q,--quiet", run_args->quiet, "No progress on the terminal");
    run->callback([run_args, &context] { context.set(run_command(*run_args)); });

    auto runs_args = std::make_shared<RunsArgs>();
    auto* runs = app.add_subcommand("runs", "The run history: `runs list`, `runs show ID`");
    runs->require_subcommand(1);
    auto* list = runs->add_subcommand("list", "List recorded runs, newest first");
    list->add_option("--history", runs_args->history, "Run history database (default .optio/runs.sqlite)");
    list->add_option("--limit", runs_args->limit, "How many runs (default 20)")->check(CLI::PositiveNumber);
    list->add_flag("--json", runs_args->json, "Machine-readable output");
    list->callback([runs_args, &context] { context.set(runs_list(*runs_args)); });
    auto* show = runs->add_subcommand("show", "Show one run with every event");
    show->add_option("id", runs_args->id, "Run id (from `optio runs list`)")->required();
    show->add_option("--history", runs_args->history, "Run history database (default .optio/runs.sqlite)");
    show->add_flag("--json", runs_args->json, "Machine-readable output");
    show->callback([runs_args, &context] { context.set(runs_show(*runs_args)); });
}

}  // namespace optio::cli
