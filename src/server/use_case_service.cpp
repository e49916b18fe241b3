#include "server/use_case_service.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "compiler/bundle.h"
#include "compiler/compiler.h"
#include "pddl/plan.h"
#include "pddl/writer.h"
#include "rules/writer.h"
#include "usecase/reader.h"
#include "usecase/robot_profile.h"
#include "usecase/writer.h"

// The planner lands in its own commits; until its header exists the studio
// compiles and checks but answers plan requests with a clear message.
#if __has_include("planner/planner.h")
#include "planner/planner.h"
#define OPTIO_STUDIO_HAVE_PLANNER 1
#endif

namespace optio::server {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;

double milliseconds_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

json to_json(const Diagnostic& d) {
    json out = {{"code", d.code},         {"severity", to_string(d.severity)},
                {"message", d.message},   {"element", d.element},
                {"file", d.span.file},    {"line", d.span.line},
                {"column", d.span.column}};
    out["notes"] = d.notes;
    return out;
}

json to_json(const DiagnosticList& list) {
    json out = json::array();
    for (const auto& d : list) out.push_back(to_json(d));
    return out;
}

std::string upper(std::string text) {
    for (auto& c : text) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return text;
}

// A use case read, with its robot profile and compiled bundle when they could be made.
struct Compiled {
    DiagnosticList diagnostics;
    std::optional<usecase::UseCase> use_case;
    std::optional<usecase::RobotProfile> robot;
    std::optional<compiler::Bundle> bundle;
};

Compiled compile_text(const Project& project, const std::string& text, const std::string& file_name) {
    Compiled out;
    auto read = usecase::read_use_case(text, file_name);
    out.diagnostics.append(read.diagnostics());
    if (!read.ok()) return out;
    out.use_case = std::move(read).value();
    const std::string& robot = out.use_case->robot;
    if (!robot.empty()) {
        bool found = false;
        try {
            found = project.has_robot(robot);
        } catch (const ProjectError&) {
            found = false;
        }
        if (found) {
            auto profile = usecase::read_robot_profile(project.robot_dir(robot).string());
            out.diagnostics.append(profile.diagnostics());
            if (profile.ok()) out.robot = std::move(profile).value();
        } else {
            Diagnostic& d = out.diagnostics.error(
                "studio.unknown-robot", {}, "robot '" + robot + "' is not in this project's robots folder");
            d.element = "robot";
            d.span.file = file_name;
        }
    }
    auto bundle = compiler::compile(*out.use_case, out.robot ? &*out.robot : nullptr);
    out.diagnostics.append(bundle.diagnostics());
    if (bundle.ok()) {
        // The bundle repeats the warnings of its Result: keep each diagnostic once.
        for (const auto& d : bundle->diagnostics) {
            const bool seen =
                std::any_of(out.diagnostics.begin(), out.diagnostics.end(), [&](const Diagnostic& o) {
                    return o.code == d.code && o.message == d.message && o.element == d.element;
                });
            if (!seen) out.diagnostics.add(d);
        }
        out.bundle = std::move(bundle).value();
    }
    return out;
}

json files_of(const compiler::Bundle& bundle) {
    json files = json::array();
    files.push_back(
        {{"name", "domain.pddl"}, {"kind", "domain"}, {"text", pddl::write_domain(bundle.domain)}});
    for (const auto& p : bundle.problems) {
        files.push_back({{"name", p.file},
                         {"kind", "problem"},
                         {"problem", p.name},
                         {"text", pddl::write_problem(p.problem, bundle.domain)}});
    }
    files.push_back(
        {{"name", "high_to_low.rules"}, {"kind", "rules"}, {"text", rules::write_rules(bundle.high_to_low)}});
    files.push_back(
        {{"name", "low_to_high.rules"}, {"kind", "rules"}, {"text", rules::write_rules(bundle.low_to_high)}});
    files.push_back({{"name", "manifest.json"},
                     {"kind", "manifest"},
                     {"text", compiler::manifest_json(bundle.manifest)}});
    return files;
}

json plan_of(const compiler::Bundle& bundle, const std::string& problem_name, DiagnosticList& diagnostics) {
    if (bundle.problems.empty()) {
        return {{"status", "no-problem"}, {"message", "add a problem (a start and a goal) to plan"}};
    }
    const compiler::CompiledProblem* problem =
        problem_name.empty() ? &bundle.problems.front() : bundle.find_problem(problem_name);
    if (problem == nullptr) {
        Diagnostic& d =
            diagnostics.error("studio.unknown-problem", {}, "no problem named '" + problem_name + "'");
        d.element = problem_name;
        return {{"status", "no-problem"}, {"message", "no problem named '" + problem_name + "'"}};
    }
#ifndef OPTIO_STUDIO_HAVE_PLANNER
    Diagnostic& missing =
        diagnostics.error("studio.planner-unavailable", {}, "this build of Optio has no planner");
    missing.element = problem->name;
    return {{"problem", problem->name}, {"status", "planner-unavailable"}, {"steps", json::array()}};
#else
    // A person reads the plan: prefer the shortest one (A*), and fall back to
    // the default greedy search when A* cannot finish within a short budget.
    planner::EmbeddedPlanner planner;
    const auto start = Clock::now();
    planner::PlanOptions shortest;
    shortest.algorithm = planner::SearchAlgorithm::astar;
    shortest.time_limit_seconds = 2.0;
    planner::PlanResult result = planner.plan(bundle.domain, problem->problem, shortest);
    if (result.status == planner::PlanStatus::time_limit ||
        result.status == planner::PlanStatus::memory_limit) {
        planner::PlanOptions greedy;
        greedy.time_limit_seconds = 10.0;
        result = planner.plan(bundle.domain, problem->problem, greedy);
    }
    const double elapsed = milliseconds_since(start);
    diagnostics.append(result.diagnostics);
    json out = {
        {"problem", problem->name}, {"status", planner::to_string(result.status)}, {"time_ms", elapsed}};
    out["statistics"] = {{"expansions", result.statistics.expansions},
                         {"facts", result.statistics.facts},
                         {"actions", result.statistics.actions}};
    json steps = json::array();
    if (result.plan) {
        const auto& domain = bundle.domain;
        const auto& task = problem->problem;
        for (std::size_t i = 0; i < result.plan->steps.size(); ++i) {
            const auto& step = result.plan->steps[i];
            const std::string action = domain.action(step.action).name;
            std::vector<std::string> args;
            std::string text = "(" + upper(action);
            for (const auto& arg : step.args) {
                args.push_back(task.object(arg).name);
                text += " " + upper(args.back());
            }
            text += ")";
            json item = {{"index", i}, {"text", text}, {"action", action}, {"args", args}};
            if (const auto* binding = bundle.manifest.edge_for(action, args)) {
                item["edge"] = binding->edge.str();
                item["source"] = binding->source.str();
                item["target"] = binding->target.str();
            } else {
                item["edge"] = nullptr;
            }
            steps.push_back(item);
        }
        out["numbered"] = pddl::write_plan(*result.plan, domain, task, pddl::PlanFormat::numbered);
        out["cost"] = result.cost;
    }
    out["steps"] = steps;
    return out;
#endif
}

}  // namespace

json UseCaseService::check(const std::string& yaml_text, const std::string& file_name) const {
    const auto start = Clock::now();
    Compiled compiled = compile_text(project_, yaml_text, file_name);
    return {{"ok", !compiled.diagnostics.has_errors() && compiled.bundle.has_value()},
            {"diagnostics", to_json(compiled.diagnostics)},
            {"time_ms", milliseconds_since(start)}};
}

json UseCaseService::compile(const std::string& yaml_text, const std::string& file_name) const {
    const auto start = Clock::now();
    Compiled compiled = compile_text(project_, yaml_text, file_name);
    json out = {{"ok", compiled.bundle.has_value()}};
    out["files"] = compiled.bundle ? files_of(*compiled.bundle) : json::array();
    out["manifest"] =
        compiled.bundle ? json::parse(compiler::manifest_json(compiled.bundle->manifest)) : json();
    out["diagnostics"] = to_json(compiled.diagnostics);
    out["time_ms"] = milliseconds_since(start);
    return out;
}

json UseCaseService::plan(const std::string& yaml_text, const std::string& file_name,
                          const std::string& problem) const {
    const auto start = Clock::now();
    Compiled compiled = compile_text(project_, yaml_text, file_name);
    json out = {{"ok", false}};
    if (compiled.bundle) {
        out["plan"] = plan_of(*compiled.bundle, problem, compiled.diagnostics);
        out["ok"] = out["plan"]["status"] == "solved";
    } else {
        out["plan"] = {
            {"status", "not-compiled"}, {"message", "fix the errors first"}, {"steps", json::array()}};
    }
    out["diagnostics"] = to_json(compiled.diagnostics);
    out["time_ms"] = milliseconds_since(start);
    return out;
}

json UseCaseService::refresh(const std::string& yaml_text, const std::string& file_name,
                             const std::string& problem) const {
    const auto start = Clock::now();
    Compiled compiled = compile_text(project_, yaml_text, file_name);
    json out = {{"ok", compiled.bundle.has_value()}};
    if (compiled.bundle) {
        out["files"] = files_of(*compiled.bundle);
        out["plan"] = plan_of(*compiled.bundle, problem, compiled.diagnostics);
    } else {
        out["files"] = json::array();
        out["plan"] = {
            {"status", "not-compiled"}, {"message", "fix the errors first"}, {"steps", json::array()}};
    }
    out["diagnostics"] = to_json(compiled.diagnostics);
    out["time_ms"] = milliseconds_since(start);
    return out;
}

std::string UseCaseService::canonical_text(const std::string& yaml_text) const {
    auto read = usecase::read_use_case(yaml_text, "<save>");
    if (!read.ok() || read.diagnostics().has_errors()) return yaml_text;
    return usecase::write_use_case(*read);
}

std::vector<ZipEntry> UseCaseService::bundle(const std::string& yaml_text, const std::string& file_name,
                                             json& diagnostics) const {
    Compiled compiled = compile_text(project_, yaml_text, file_name);
    diagnostics = to_json(compiled.diagnostics);
    if (!compiled.bundle) return {};
    // Reuse the compiler's own bundle layout: write it to a scratch folder, then archive it.
    std::string pattern = (fs::temp_directory_path() / "optio-bundle-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
        throw ProjectError(500, "studio.write-failed", "no scratch folder");
    const fs::path scratch = pattern;
    std::vector<ZipEntry> entries;
    auto written = compiler::write_bundle(*compiled.bundle, scratch.string());
    if (written.ok()) {
        std::vector<fs::path> paths;
        for (const auto& entry : fs::recursive_directory_iterator(scratch)) {
            if (entry.is_regular_file()) paths.push_back(entry.path());
        }
        std::sort(paths.begin(), paths.end());
        for (const auto& path : paths) {
            std::ifstream in(path, std::ios::binary);
            std::ostringstream content;
            content << in.rdbuf();
            entries.push_back({fs::relative(path, scratch).generic_string(), content.str()});
        }
    } else {
        diagnostics = to_json(written.diagnostics());
    }
    std::error_code error;
    fs::remove_all(scratch, error);
    return entries;
}

}  // namespace optio::server
