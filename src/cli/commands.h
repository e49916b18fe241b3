// The `optio` command line: every module adds its subcommands through one
// register_* function, defined in its own file beside main.cpp.
#pragma once

#include <CLI/CLI.hpp>

namespace optio::cli {

// Exit-code bands, documented in docs/cli.md and pinned by tests/cli.
enum class ExitCode : int {
    ok = 0,              // success: clean, plan found, run completed
    warnings = 1,        // success with warnings only
    input_error = 2,     // bad input or usage: the message names file:line:col
    internal_error = 3,  // a bug in Optio: please report it
    unsolvable = 10,     // the task was proved unsolvable
    no_plan_found = 11,  // an incomplete search gave up without a plan
    time_limit = 20,     // time limit reached
    memory_limit = 21,   // memory limit reached
    run_fallback = 30,   // a run ended in the use case's fallback instead of its goals
    run_failed = 31,     // a run could not continue (robot lost, no plan and no fallback)
    interrupted = 130,   // SIGINT/SIGTERM
};

// Shared state between main() and the subcommand callbacks.
struct Context {
    ExitCode exit_code = ExitCode::ok;
    void set(ExitCode code) { exit_code = code; }
};

void register_pddl_commands(CLI::App& app, Context& context);
void register_planner_commands(CLI::App& app, Context& context);
void register_usecase_commands(CLI::App& app, Context& context);
void register_executor_commands(CLI::App& app, Context& context);
void register_robot_commands(CLI::App& app, Context& context);
void register_studio_commands(CLI::App& app, Context& context);
void register_serve_commands(CLI::App& app, Context& context);

}  // namespace optio::cli
