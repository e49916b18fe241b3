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
#include "compiler/lifting.h"
#include "pddl/plan.h"
#include "pddl/writer.h"
#include "rules/reader.h"
#include "rules/writer.h"
#include "server/api_support.h"
#include "usecase/reader.h"
#include "usecase/robot_profile.h"
#include "usecase/validation.h"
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
    return diagnostic_json(d);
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

bool same_name(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) ==
                      std::tolower(static_cast<unsigned char>(y));
           });
}

// ------------------------------------------------------------ rules as JSON
// The JSON form of rules/ast.h for the studio's editors (docs/api.md).

[[noreturn]] void bad_rule(const std::string& message) {
    throw ProjectError(400, "studio.bad-field", "rules: " + message);
}

const json& member(const json& object, const char* name) {
    static const json none;
    if (!object.is_object()) bad_rule("expected an object");
    auto it = object.find(name);
    return it == object.end() ? none : *it;
}

std::string text_member(const json& object, const char* name, bool required = true) {
    const json& value = member(object, name);
    if (value.is_null() && !required) return {};
    if (!value.is_string()) bad_rule(std::string("field '") + name + "' must be a string");
    return value.get<std::string>();
}

bool flag_member(const json& object, const char* name) {
    const json& value = member(object, name);
    if (value.is_null()) return false;
    if (!value.is_boolean()) bad_rule(std::string("field '") + name + "' must be true or false");
    return value.get<bool>();
}

const json& list_member(const json& object, const char* name) {
    static const json empty = json::array();
    const json& value = member(object, name);
    if (value.is_null()) return empty;
    if (!value.is_array()) bad_rule(std::string("field '") + name + "' must be a list");
    return value;
}

json ref_json(const rules::ParameterRef& ref) {
    return {{"name", ref.name}, {"sigil", std::string(1, ref.sigil)}};
}

rules::ParameterRef ref_of(const json& j) {
    rules::ParameterRef ref;
    ref.name = text_member(j, "name");
    const std::string sigil = text_member(j, "sigil", false);
    ref.sigil = sigil == "?" ? '?' : '$';
    return ref;
}

json literal_json(const rules::Literal& literal) {
    return {{"text", literal.text}, {"quoted", literal.quoted}};
}

rules::Literal literal_of(const json& j) {
    rules::Literal literal;
    literal.text = text_member(j, "text");
    literal.quoted = flag_member(j, "quoted");
    return literal;
}

json expression_json(const rules::Expression& expression) {
    json terms = json::array();
    for (const auto& t : expression.terms) {
        if (t.kind == rules::Term::Kind::parameter) {
            json ref = ref_json(t.parameter);
            ref["kind"] = "parameter";
            terms.push_back(ref);
        } else {
            json literal = literal_json(t.literal);
            literal["kind"] = "literal";
            terms.push_back(literal);
        }
    }
    return terms;
}

rules::Expression expression_of(const json& j) {
    if (!j.is_array() || j.empty()) bad_rule("an argument is a non-empty list of terms");
    rules::Expression expression;
    for (const auto& t : j) {
        rules::Term term;
        if (text_member(t, "kind") == "parameter") {
            term.kind = rules::Term::Kind::parameter;
            term.parameter = ref_of(t);
        } else {
            term.literal = literal_of(t);
        }
        expression.terms.push_back(std::move(term));
    }
    return expression;
}

json argument_json(const rules::Argument& a) {
    if (a.kind == rules::Argument::Kind::parameter) {
        json ref = ref_json(a.parameter);
        ref["kind"] = "parameter";
        return ref;
    }
    return {{"kind", "constant"}, {"text", a.constant}};
}

rules::Argument argument_of(const json& j) {
    rules::Argument a;
    if (text_member(j, "kind") == "parameter") {
        a.kind = rules::Argument::Kind::parameter;
        a.parameter = ref_of(j);
    } else {
        a.constant = text_member(j, "text");
    }
    return a;
}

json rule_json(const rules::HighToLowRule& rule) {
    json conditions = json::array();
    for (const auto& c : rule.conditions) {
        conditions.push_back(
            {{"parameter", ref_json(c.parameter)}, {"negated", c.negated}, {"value", literal_json(c.value)}});
    }
    json lows = json::array();
    for (const auto& call : rule.lows) {
        json args = json::array();
        for (const auto& a : call.args) args.push_back(expression_json(a));
        lows.push_back({{"name", call.name}, {"args", args}});
    }
    return {
        {"action", rule.action}, {"parameters", rule.parameters}, {"conditions", conditions}, {"lows", lows}};
}

rules::HighToLowRule high_rule_of(const json& j) {
    rules::HighToLowRule rule;
    rule.action = text_member(j, "action");
    for (const auto& p : list_member(j, "parameters")) {
        if (!p.is_string()) bad_rule("a parameter is a name");
        rule.parameters.push_back(p.get<std::string>());
    }
    for (const auto& c : list_member(j, "conditions")) {
        rules::ParameterCondition condition;
        condition.parameter = ref_of(member(c, "parameter"));
        condition.negated = flag_member(c, "negated");
        condition.value = literal_of(member(c, "value"));
        rule.conditions.push_back(std::move(condition));
    }
    for (const auto& l : list_member(j, "lows")) {
        rules::LowCall call;
        call.name = text_member(l, "name");
        for (const auto& a : list_member(l, "args")) call.args.push_back(expression_of(a));
        rule.lows.push_back(std::move(call));
    }
    return rule;
}

rules::Comparison comparison_of(const std::string& text) {
    using rules::Comparison;
    for (Comparison c :
         {Comparison::is, Comparison::is_not, Comparison::less, Comparison::less_equal, Comparison::greater,
          Comparison::greater_equal, Comparison::equal, Comparison::not_equal}) {
        if (text == rules::to_string(c)) return c;
    }
    bad_rule("unknown comparison '" + text + "'");
}

rules::EffectKind effect_kind_of(const std::string& text) {
    using rules::EffectKind;
    for (EffectKind k :
         {EffectKind::add, EffectKind::del, EffectKind::set, EffectKind::increase, EffectKind::decrease}) {
        if (text == rules::to_string(k)) return k;
    }
    bad_rule("unknown effect '" + text + "'");
}

json rule_json(const rules::LowToHighRule& rule) {
    json conditions = json::array();
    for (const auto& c : rule.conditions) {
        conditions.push_back({{"variable", ref_json(c.variable)},
                              {"comparison", rules::to_string(c.comparison)},
                              {"value", literal_json(c.value)}});
    }
    json effects = json::array();
    for (const auto& e : rule.effects) {
        json args = json::array();
        for (const auto& a : e.args) args.push_back(argument_json(a));
        json effect = {{"kind", rules::to_string(e.kind)}, {"name", e.name}, {"args", args}};
        effect["value"] = e.value ? argument_json(*e.value) : json();
        effect["target"] = e.target ? json(rules::to_string(*e.target)) : json();
        effects.push_back(effect);
    }
    return {{"conditions", conditions}, {"effects", effects}};
}

rules::LowToHighRule low_rule_of(const json& j) {
    rules::LowToHighRule rule;
    for (const auto& c : list_member(j, "conditions")) {
        rules::VariableCondition condition;
        condition.variable = ref_of(member(c, "variable"));
        condition.comparison = comparison_of(text_member(c, "comparison"));
        condition.value = literal_of(member(c, "value"));
        rule.conditions.push_back(std::move(condition));
    }
    for (const auto& e : list_member(j, "effects")) {
        rules::Effect effect;
        effect.kind = effect_kind_of(text_member(e, "kind"));
        effect.name = text_member(e, "name");
        for (const auto& a : list_member(e, "args")) effect.args.push_back(argument_of(a));
        if (!member(e, "value").is_null()) effect.value = argument_of(member(e, "value"));
        const std::string target = text_member(e, "target", false);
        if (target == "goal_pddl")
            effect.target = rules::Target::goal;
        else if (target == "state_pddl")
            effect.target = rules::Target::state;
        else if (!target.empty())
            bad_rule("unknown target '" + target + "'");
        rule.effects.push_back(std::move(effect));
    }
    return rule;
}

// Byte offset of a 1-based line and column in `text` (clamped to its end).
std::size_t offset_of(const std::string& text, std::uint32_t line, std::uint32_t column) {
    std::size_t at = 0;
    for (std::uint32_t l = 1; l < line && at < text.size(); ++l) {
        const auto next = text.find('\n', at);
        if (next == std::string::npos) return text.size();
        at = next + 1;
    }
    return std::min(text.size(), at + (column > 0 ? column - 1 : 0));
}

// Where the rule in text[start, end) ends: blank and comment lines before the
// next rule (or the end) belong to neither rule, so that an edit or a removal
// of this rule keeps them. Its own first line always stays.
std::size_t content_end(const std::string& text, std::size_t start, std::size_t end) {
    while (end > start) {
        const std::size_t stop = text[end - 1] == '\n' ? end - 1 : end;  // the last line is [begin, stop)
        const std::size_t newline = stop > start ? text.rfind('\n', stop - 1) : std::string::npos;
        if (newline == std::string::npos || newline < start) break;
        const std::size_t begin = newline + 1;
        const std::string_view line(text.data() + begin, stop - begin);
        const auto first = line.find_first_not_of(" \t\r");
        if (first != std::string_view::npos && line[first] != '#') break;
        end = begin;
    }
    return end;
}

// Gives every rule of `list` (in text order) the range of the text it was read
// from: from its keyword to the end of its last line before the next rule's
// keyword or the end of the text (content_end).
template <class Rule>
void add_ranges(json& out, const std::vector<Rule>& list, const std::vector<std::size_t>& starts,
                const std::string& text) {
    for (std::size_t i = 0; i < list.size(); ++i) {
        json rule = rule_json(list[i]);
        const std::size_t start = offset_of(text, list[i].span.line, list[i].span.column);
        std::size_t end = text.size();
        for (std::size_t s : starts)
            if (s > start) end = std::min(end, s);
        end = content_end(text, start, end);
        rule["start"] = start;
        rule["end"] = end;
        rule["text"] = text.substr(start, end - start);
        out.push_back(rule);
    }
}

// What each arrow compiles to, for the studio to display instead of guessing:
// its ground changes (usecase::effective_changes, the very changes the compiler
// lifts), the action's parameters in compiled order with the object each stands
// for on this edge (the manifest's binding when the use case compiled, else the
// edge lifted on its own), and whether a high-to-low rule decomposes it.
json edges_of(const usecase::UseCase& use_case, const compiler::Bundle* bundle) {
    json edges = json::array();
    for (const auto& edge : use_case.edges) {
        const usecase::Changes changes = usecase::effective_changes(use_case, edge);
        json item = {{"id", edge.id.str()},         {"action", edge.action},
                     {"source", edge.source.str()}, {"target", edge.target.str()},
                     {"given", edge.changes_given}, {"bookkeeping", edge.bookkeeping}};
        json add = json::array(), del = json::array(), numeric = json::array();
        for (const auto& f : changes.add) add.push_back(f.text());
        for (const auto& f : changes.del) del.push_back(f.text());
        for (const auto& n : changes.numeric) numeric.push_back(n.text());
        item["add"] = add;
        item["delete"] = del;
        item["numeric"] = numeric;

        json parameters = json::array();
        const compiler::ActionOrigin* origin = bundle ? bundle->manifest.find_action(edge.action) : nullptr;
        const compiler::EdgeBinding* binding = nullptr;
        if (origin != nullptr) {
            for (const auto& b : origin->edges)
                if (b.edge == edge.id) binding = &b;
        }
        if (origin != nullptr && binding != nullptr) {
            for (std::size_t i = 0; i < origin->parameters.size(); ++i) {
                parameters.push_back(
                    {{"name", origin->parameters[i].first},
                     {"type", origin->parameters[i].second},
                     {"object", i < binding->arguments.size() ? binding->arguments[i] : ""}});
            }
            item["kind"] = compiler::to_string(origin->kind);
            item["compiled"] = true;
        } else {
            const auto schema = compiler::lifting::lift_edge(use_case, edge);
            for (std::size_t i = 0; i < schema.parameter_names.size(); ++i) {
                parameters.push_back({{"name", schema.parameter_names[i]},
                                      {"type", schema.parameter_types[i]},
                                      {"object", schema.arguments[i]}});
            }
            item["kind"] = schema.handler ? "handler" : "nominal";
            item["compiled"] = false;
        }
        item["parameters"] = parameters;

        const auto& rules = use_case.rules.high_to_low.high_to_low;
        const auto rule_count = std::count_if(rules.begin(), rules.end(), [&](const rules::HighToLowRule& r) {
            return same_name(r.action, edge.action);
        });
        item["rules"] = rule_count;
        item["needs_rule"] = !edge.bookkeeping && rule_count == 0;
        edges.push_back(item);
    }
    return edges;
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

json edges_answer(const Compiled& compiled) {
    if (!compiled.use_case) return json::array();
    return edges_of(*compiled.use_case, compiled.bundle ? &*compiled.bundle : nullptr);
}

}  // namespace

json UseCaseService::check(const std::string& yaml_text, const std::string& file_name) const {
    const auto start = Clock::now();
    Compiled compiled = compile_text(project_, yaml_text, file_name);
    json out = {{"ok", !compiled.diagnostics.has_errors() && compiled.bundle.has_value()},
                {"diagnostics", to_json(compiled.diagnostics)}};
    out["edges"] = edges_answer(compiled);
    out["time_ms"] = milliseconds_since(start);
    return out;
}

json UseCaseService::compile(const std::string& yaml_text, const std::string& file_name) const {
    const auto start = Clock::now();
    Compiled compiled = compile_text(project_, yaml_text, file_name);
    json out = {{"ok", compiled.bundle.has_value()}};
    out["files"] = compiled.bundle ? files_of(*compiled.bundle) : json::array();
    out["manifest"] =
        compiled.bundle ? json::parse(compiler::manifest_json(compiled.bundle->manifest)) : json();
    out["diagnostics"] = to_json(compiled.diagnostics);
    out["edges"] = edges_answer(compiled);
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
    out["edges"] = edges_answer(compiled);
    out["time_ms"] = milliseconds_since(start);
    return out;
}

std::string UseCaseService::canonical_text(const std::string& yaml_text) const {
    auto read = usecase::read_use_case(yaml_text, "<save>");
    if (!read.ok() || read.diagnostics().has_errors()) return yaml_text;
    return usecase::write_use_case(*read);
}

json UseCaseService::read_rules(const std::string& text) const {
    auto read = rules::read_rules(text, "<rules>");
    json out = {{"ok", read.ok()}, {"diagnostics", to_json(read.diagnostics())}};
    json high = json::array(), low = json::array();
    if (read.ok()) {
        std::vector<std::size_t> starts;
        for (const auto& r : read->high_to_low) starts.push_back(offset_of(text, r.span.line, r.span.column));
        for (const auto& r : read->low_to_high) starts.push_back(offset_of(text, r.span.line, r.span.column));
        add_ranges(high, read->high_to_low, starts, text);
        add_ranges(low, read->low_to_high, starts, text);
    }
    out["rules"] = {{"high_to_low", high}, {"low_to_high", low}};
    return out;
}

json UseCaseService::write_rules(const json& body) const {
    rules::RuleSet set;
    json high = json::array(), low = json::array();
    for (const auto& r : list_member(body, "high_to_low")) {
        set.high_to_low.push_back(high_rule_of(r));
        high.push_back(rules::write_rule(set.high_to_low.back()));
    }
    for (const auto& r : list_member(body, "low_to_high")) {
        set.low_to_high.push_back(low_rule_of(r));
        low.push_back(rules::write_rule(set.low_to_high.back()));
    }
    const std::string text = rules::write_rules(set);
    // What is written must read back as the same rules: refuse a name or value
    // the grammar cannot hold instead of saving text that does not read.
    auto again = rules::read_rules(text, "<rules>");
    if (!again.ok() || !(*again == set)) {
        const std::string why =
            again.diagnostics().empty() ? "it reads back differently" : again.diagnostics().begin()->message;
        throw ProjectError(400, "studio.bad-rule", "these rules cannot be written as rule text: " + why);
    }
    return {{"text", text}, {"high_to_low", high}, {"low_to_high", low}};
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
