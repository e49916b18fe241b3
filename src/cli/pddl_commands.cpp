// `optio pddl check | fmt | validate`: the PDDL layer on the command line.
// Human-readable diagnostics go to stderr; --json prints one JSON document on
// stdout (the studio reads it). Exit codes follow the bands of commands.h.
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/diagnostics_output.h"
#include "core/json_text.h"
#include "pddl/plan.h"
#include "pddl/reader.h"
#include "pddl/validator.h"
#include "pddl/writer.h"

namespace optio::cli {

namespace {

using nlohmann::json;

void print_human(const DiagnosticList& diagnostics) {
    std::cerr << format_diagnostics(diagnostics);
}

struct CheckOptions {
    std::string domain;
    std::vector<std::string> problems;
    bool json = false;
};

ExitCode run_check(const CheckOptions& options) {
    DiagnosticList all;
    json files = json::array();
    auto domain = pddl::read_domain_file(options.domain);
    all.append(domain.diagnostics());
    if (domain.ok()) {
        const pddl::Domain& d = *domain;
        files.push_back({{"file", options.domain},
                         {"kind", "domain"},
                         {"name", d.name},
                         {"ok", true},
                         {"types", d.types.size() - 1},
                         {"predicates", d.predicates.size()},
                         {"functions", d.functions.size()},
                         {"actions", d.actions.size()}});
        if (!options.json)
            std::cout << options.domain << ": domain '" << d.name << "' ok (" << d.types.size() - 1
                      << " types, " << d.predicates.size() << " predicates, " << d.functions.size()
                      << " functions, " << d.actions.size() << " actions)\n";
        for (const auto& path : options.problems) {
            auto problem = pddl::read_problem_file(path, d);
            all.append(problem.diagnostics());
            if (!problem.ok()) {
                files.push_back({{"file", path}, {"kind", "problem"}, {"ok", false}});
                continue;
            }
            const pddl::Problem& p = *problem;
            files.push_back({{"file", path},
                             {"kind", "problem"},
                             {"name", p.name},
                             {"ok", true},
                             {"objects", p.objects.size()},
                             {"init", p.init.size() + p.init_fluents.size()},
                             {"metric", p.metric.has_value()}});
            if (!options.json)
                std::cout << path << ": problem '" << p.name << "' ok (" << p.objects.size() << " objects, "
                          << p.init.size() + p.init_fluents.size() << " initial facts)\n";
        }
    } else {
        files.push_back({{"file", options.domain}, {"kind", "domain"}, {"ok", false}});
    }
    const ExitCode code = exit_code_for(all);
    if (options.json) {
        std::cout << dump_json_text(json{{"command", "pddl check"},
                                         {"ok", !all.has_errors()},
                                         {"exit_code", static_cast<int>(code)},
                                         {"files", files},
                                         {"diagnostics", diagnostics_to_json(all)}},
                                    2)
                  << "\n";
    } else {
        print_human(all);
        if (!options.problems.empty() || all.has_errors())
            std::cerr << all.error_count() << " error(s), " << (all.size() - all.error_count())
                      << " warning(s)\n";
    }
    return code;
}

struct FmtOptions {
    std::string file;
    std::string domain;
    bool in_place = false;
    bool json = false;
};

ExitCode run_fmt(const FmtOptions& options) {
    DiagnosticList all;
    std::string text;
    auto report = [&](ExitCode code) {
        if (options.json)
            std::cout << dump_json_text(json{{"command", "pddl fmt"},
                                             {"ok", !all.has_errors()},
                                             {"exit_code", static_cast<int>(code)},
                                             {"diagnostics", diagnostics_to_json(all)}},
                                        2)
                      << "\n";
        else
            print_human(all);
        return code;
    };
    if (options.domain.empty()) {
        auto domain = pddl::read_domain_file(options.file);
        all.append(domain.diagnostics());
        if (!domain.ok()) {
            const bool is_problem = !all.empty() && all.items().back().code == "pddl.expected-domain";
            if (is_problem)
                all.items().back().notes.push_back("to format a problem, pass its domain with --domain");
            return report(ExitCode::input_error);
        }
        text = pddl::write_domain(*domain);
    } else {
        auto domain = pddl::read_domain_file(options.domain);
        all.append(domain.diagnostics());
        if (!domain.ok()) return report(ExitCode::input_error);
        auto problem = pddl::read_problem_file(options.file, *domain);
        all.append(problem.diagnostics());
        if (!problem.ok()) return report(ExitCode::input_error);
        text = pddl::write_problem(*problem, *domain);
    }
    if (options.in_place) {
        const std::string temporary = options.file + ".optio-fmt.tmp";
        {
            std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
            out << text;
            if (!out) {
                all.error("cli.write-failed", SourceSpan{options.file}, "cannot write '" + temporary + "'");
                return report(ExitCode::input_error);
            }
        }
        if (std::rename(temporary.c_str(), options.file.c_str()) != 0) {
            std::remove(temporary.c_str());
            all.error("cli.write-failed", SourceSpan{options.file}, "cannot replace '" + options.file + "'");
            return report(ExitCode::input_error);
        }
    } else if (!options.json) {
        std::cout << text;
    }
    return report(exit_code_for(all));
}

struct ValidateOptions {
    std::string domain;
    std::string problem;
    std::string plan;
    bool json = false;
};

ExitCode run_validate(const ValidateOptions& options) {
    DiagnosticList all;
    json result{{"command", "pddl validate"}};
    auto finish = [&](ExitCode code) {
        if (options.json) {
            result["exit_code"] = static_cast<int>(code);
            result["diagnostics"] = diagnostics_to_json(all);
            std::cout << dump_json_text(result, 2) << "\n";
        } else {
            print_human(all);
        }
        return code;
    };
    auto domain = pddl::read_domain_file(options.domain);
    all.append(domain.diagnostics());
    if (!domain.ok()) return finish(ExitCode::input_error);
    auto problem = pddl::read_problem_file(options.problem, *domain);
    all.append(problem.diagnostics());
    if (!problem.ok()) return finish(ExitCode::input_error);
    std::ifstream in(options.plan, std::ios::binary);
    if (!in) {
        all.error("plan.file-not-readable", SourceSpan{options.plan},
                  "cannot open file '" + options.plan + "'");
        return finish(ExitCode::input_error);
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    auto plan = pddl::read_plan(text, *domain, *problem, options.plan);
    all.append(plan.diagnostics());
    if (!plan.ok()) return finish(ExitCode::input_error);
    const pddl::ValidationReport report = pddl::validate_plan(*domain, *problem, *plan);
    all.append(report.diagnostics);
    result["valid"] = report.valid;
    result["steps"] = plan->steps.size();
    result["cost"] = report.cost;
    result["failed_step"] = report.failed_step ? json(*report.failed_step) : json(nullptr);
    result["reason"] = report.reason;
    if (!options.json) {
        if (report.valid)
            std::cout << "plan valid: " << plan->steps.size() << " steps, cost " << report.cost << "\n";
        else
            std::cout << "plan invalid"
                      << (report.failed_step ? " at step " + std::to_string(*report.failed_step)
                                             : std::string())
                      << ": " << report.reason << "\n";
    }
    if (!report.valid) return finish(ExitCode::input_error);
    return finish(exit_code_for(all));
}

}  // namespace

void register_pddl_commands(CLI::App& app, Context& context) {
    CLI::App* pddl =
        app.add_subcommand("pddl", "Check, format and validate PDDL 2.1 domains, problems and plans");
    pddl->require_subcommand(1);

    auto check = std::make_shared<CheckOptions>();
    CLI::App* check_cmd = pddl->add_subcommand("check", "Read and check a domain and its problems");
    check_cmd->add_option("domain", check->domain, "Domain file")->required();
    check_cmd->add_option("problems", check->problems, "Problem files");
    check_cmd->add_flag("--json", check->json, "Print diagnostics as JSON on stdout");
    check_cmd->callback([check, &context] { context.set(run_check(*check)); });

    auto fmt = std::make_shared<FmtOptions>();
    CLI::App* fmt_cmd = pddl->add_subcommand("fmt", "Rewrite a domain or problem in canonical form");
    fmt_cmd->add_option("file", fmt->file, "Domain or problem file")->required();
    fmt_cmd->add_option("--domain", fmt->domain, "The domain, when FILE is a problem");
    fmt_cmd->add_flag("--in-place,-i", fmt->in_place, "Replace FILE instead of printing");
    fmt_cmd->add_flag("--json", fmt->json, "Print diagnostics as JSON on stdout");
    fmt_cmd->callback([fmt, &context] { context.set(run_fmt(*fmt)); });

    auto validate = std::make_shared<ValidateOptions>();
    CLI::App* validate_cmd = pddl->add_subcommand("validate", "Check that a plan solves a problem");
    validate_cmd->add_option("domain", validate->domain, "Domain file")->required();
    validate_cmd->add_option("problem", validate->problem, "Problem file")->required();
    validate_cmd->add_option("plan", validate->plan, "Plan file (IPC, numbered or FF style)")->required();
    validate_cmd->add_flag("--json", validate->json, "Print the report as JSON on stdout");
    validate_cmd->callback([validate, &context] { context.set(run_validate(*validate)); });
}

}  // namespace optio::cli
