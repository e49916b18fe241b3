// `optio plan DOMAIN PROBLEM`: the plan on stdout (or --out), statistics on stderr.
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>
#include <sys/resource.h>

#include "cli/commands.h"
#include "core/diagnostic.h"
#include "core/json_text.h"
#include "pddl/reader.h"
#include "planner/planner.h"

namespace optio::cli {
namespace {

struct PlanArguments {
    std::string domain;
    std::string problem;
    std::string search = "gbfs";
    double weight = 5.0;
    double time_limit = 0.0;
    std::size_t memory_limit = 0;
    double anytime = 0.0;
    std::string out;
    std::string format = "ipc";
    std::string planner = "embedded";
    std::string command;
    bool json = false;
};

std::string upper(std::string s) {
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

std::string plan_text(const pddl::Plan& plan, const pddl::Domain& domain, const pddl::Problem& problem,
                      bool numbered) {
    std::ostringstream out;
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
        std::string step = "(" + domain.action(plan.steps[i].action).name;
        for (pddl::ObjectId o : plan.steps[i].args) step += " " + problem.object(o).name;
        step += ")";
        if (numbered)
            out << i << ": " << upper(step) << "\n";
        else
            out << step << "\n";
    }
    if (!numbered && plan.cost) out << "; cost = " << *plan.cost << " (general cost)\n";
    return out.str();
}

ExitCode exit_code_of(planner::PlanStatus status) {
    switch (status) {
        case planner::PlanStatus::solved: return ExitCode::ok;
        case planner::PlanStatus::unsolvable: return ExitCode::unsolvable;
        case planner::PlanStatus::no_plan_found: return ExitCode::no_plan_found;
        case planner::PlanStatus::time_limit: return ExitCode::time_limit;
        case planner::PlanStatus::memory_limit: return ExitCode::memory_limit;
        case planner::PlanStatus::input_error: return ExitCode::input_error;
        case planner::PlanStatus::planner_error: return ExitCode::internal_error;
    }
    return ExitCode::internal_error;
}

nlohmann::json statistics_json(const planner::PlanStatistics& s) {
    nlohmann::json j = {{"facts", s.facts},
                        {"actions", s.actions},
                        {"numeric_variables", s.numeric_variables},
                        {"axioms", s.axioms},
                        {"grounding_seconds", s.grounding_seconds},
                        {"search_seconds", s.search_seconds},
                        {"total_seconds", s.total_seconds},
                        {"expansions", s.expansions},
                        {"evaluations", s.evaluations},
                        {"generated", s.generated},
                        {"peak_memory_mb", s.peak_memory_mb}};
    if (s.exit_status) j["exit_status"] = *s.exit_status;
    if (s.signal) j["signal"] = *s.signal;
    if (!s.planner_stderr.empty()) j["planner_stderr"] = s.planner_stderr;
    return j;
}

void run_plan(const PlanArguments& args, Context& context) {
    Result<pddl::Domain> domain = pddl::read_domain_file(args.domain);
    if (!domain.diagnostics().empty()) std::cerr << format_diagnostics(domain.diagnostics());
    if (!domain.ok()) return context.set(ExitCode::input_error);
    Result<pddl::Problem> problem = pddl::read_problem_file(args.problem, domain.value());
    if (!problem.diagnostics().empty()) std::cerr << format_diagnostics(problem.diagnostics());
    if (!problem.ok()) return context.set(ExitCode::input_error);

    static const std::map<std::string, planner::SearchAlgorithm> searches = {
        {"ehc", planner::SearchAlgorithm::ehc},
        {"gbfs", planner::SearchAlgorithm::gbfs},
        {"lama", planner::SearchAlgorithm::gbfs},
        {"wastar", planner::SearchAlgorithm::wastar},
        {"astar", planner::SearchAlgorithm::astar}};
    planner::PlanOptions options;
    options.algorithm = searches.at(args.search);
    options.weight = args.weight;
    if (args.time_limit > 0) options.time_limit_seconds = args.time_limit;
    options.memory_limit_mb = args.memory_limit;
    if (args.anytime > 0) options.anytime_seconds = args.anytime;

    std::unique_ptr<planner::Planner> planner;
    if (args.planner == "external") {
        if (args.command.empty()) {
            std::cerr << "optio plan: --planner external needs --command \"... {domain} {problem} {plan}\"\n";
            return context.set(ExitCode::input_error);
        }
        planner::ExternalPlannerConfig config;
        config.command = args.command;
        config.domain_file = args.domain;
        config.problem_file = args.problem;
        planner = std::make_unique<planner::ExternalPlanner>(config);
    } else {
        if (args.memory_limit > 0) {
            // A hard cap as well as the planner's own resident-size check.
            const rlim_t bytes = static_cast<rlim_t>(args.memory_limit + 64) * 1024 * 1024;
            rlimit limit{bytes, bytes};
            setrlimit(RLIMIT_AS, &limit);
        }
        planner = std::make_unique<planner::EmbeddedPlanner>();
    }
    const planner::PlanResult result = planner->plan(domain.value(), problem.value(), options);
    if (!result.diagnostics.empty()) std::cerr << format_diagnostics(result.diagnostics);

    const bool numbered = args.format == "numbered";
    std::string text = result.plan ? plan_text(*result.plan, domain.value(), problem.value(), numbered) : "";
    if (!args.out.empty() && result.plan) {
        std::ofstream file(args.out);
        file << text;
        if (!file) {
            std::cerr << "optio plan: cannot write " << args.out << "\n";
            return context.set(ExitCode::input_error);
        }
    }
    const planner::PlanStatistics& s = result.statistics;
    if (args.json) {
        nlohmann::json j = {{"status", planner::to_string(result.status)},
                            {"planner", planner->name()},
                            {"statistics", statistics_json(s)}};
        if (result.plan) {
            nlohmann::json steps = nlohmann::json::array();
            for (const pddl::PlanStep& step : result.plan->steps) {
                nlohmann::json st = {{"action", domain->action(step.action).name},
                                     {"args", nlohmann::json::array()}};
                for (pddl::ObjectId o : step.args) st["args"].push_back(problem->object(o).name);
                steps.push_back(st);
            }
            j["plan"] = steps;
            j["length"] = result.plan->steps.size();
            j["cost"] = result.cost;
        }
        std::cout << dump_json_text(j, 2) << "\n";
    } else {
        if (args.out.empty()) std::cout << text;
        std::cerr << "status: " << planner::to_string(result.status) << "\n";
        if (result.plan)
            std::cerr << "plan length: " << result.plan->steps.size() << "\ncost: " << result.cost << "\n";
        std::cerr << "facts: " << s.facts << "\nactions: " << s.actions
                  << "\nnumeric variables: " << s.numeric_variables << "\naxioms: " << s.axioms
                  << "\ngrounding time: " << s.grounding_seconds << " s\nsearch time: " << s.search_seconds
                  << " s\ntotal time: " << s.total_seconds << " s\nexpansions: " << s.expansions
                  << "\nevaluations: " << s.evaluations << "\npeak memory: " << s.peak_memory_mb << " MB\n";
        if (s.exit_status) std::cerr << "planner exit status: " << *s.exit_status << "\n";
        if (s.signal) std::cerr << "planner signal: " << *s.signal << "\n";
        if (!s.planner_stderr.empty()) std::cerr << "planner stderr:\n" << s.planner_stderr << "\n";
    }
    context.set(exit_code_of(result.status));
}

}  // namespace

void register_planner_commands(CLI::App& app, Context& context) {
    auto args = std::make_shared<PlanArguments>();
    CLI::App* plan = app.add_subcommand("plan", "Find a plan for a PDDL domain and problem");
    plan->add_option("domain", args->domain, "PDDL domain file")->required();
    plan->add_option("problem", args->problem, "PDDL problem file")->required();
    plan->add_option("--search", args->search, "Search: ehc, gbfs (default), lama (= gbfs), wastar, astar")
        ->check(CLI::IsMember({"ehc", "gbfs", "lama", "wastar", "astar"}));
    plan->add_option("--weight", args->weight, "Weight for wastar (default 5)")->check(CLI::PositiveNumber);
    plan->add_option("--time-limit", args->time_limit, "Time limit in seconds")->check(CLI::PositiveNumber);
    plan->add_option("--memory-limit", args->memory_limit, "Memory limit in MB")->check(CLI::PositiveNumber);
    plan->add_option("--anytime", args->anytime, "Keep improving the plan for this many seconds");
    plan->add_option("--out", args->out, "Write the plan to this file instead of stdout");
    plan->add_option("--format", args->format, "Plan format: ipc (default) or numbered")
        ->check(CLI::IsMember({"ipc", "numbered"}));
    plan->add_option("--planner", args->planner, "embedded (default) or external")
        ->check(CLI::IsMember({"embedded", "external"}));
    plan->add_option("--command", args->command,
                     "External planner command template: {domain} {problem} {plan}");
    plan->add_flag("--json", args->json, "Print the result as JSON on stdout");
    plan->callback([args, &context] { run_plan(*args, context); });
}

}  // namespace optio::cli
