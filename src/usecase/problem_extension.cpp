#include "usecase/problem_extension.h"

#include <algorithm>
#include <map>

#include "core/text.h"
#include "usecase/reader.h"

namespace optio::usecase {

namespace {

SourceSpan argument_span(const std::string& option, std::size_t index, std::size_t column,
                         std::size_t length) {
    SourceSpan span;
    span.file = option;
    span.line = static_cast<std::uint32_t>(index + 1);
    span.column = static_cast<std::uint32_t>(column + 1);
    span.end_line = span.line;
    span.end_column = static_cast<std::uint32_t>(column + 1 + length);
    return span;
}

bool is_name(const std::string& text) {
    if (text.empty()) return false;
    for (char c : text) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                        c == '_' || c == '-';
        if (!ok) return false;
    }
    return true;
}

void add_objects(UseCase& use_case, const std::vector<std::string>& objects, DiagnosticList& out) {
    for (std::size_t i = 0; i < objects.size(); ++i) {
        const std::string& text = objects[i];
        const auto colon = text.find(':');
        const std::string name = text.substr(0, colon);
        const std::string type = colon == std::string::npos ? "" : text.substr(colon + 1);
        if (colon == std::string::npos || !is_name(name) || !is_name(type)) {
            Diagnostic& d =
                out.error("usecase.bad-object-argument", argument_span("--object", i, 0, text.size()),
                          "expected NAME:TYPE (letters, digits, '_' or '-'), found '" + text + "'");
            d.element = name;
            continue;
        }
        if (const ObjectDecl* known = use_case.find_object(name); known != nullptr) {
            if (known->type != type) {
                Diagnostic& d = out.error(
                    "usecase.bad-object-argument", argument_span("--object", i, colon + 1, type.size()),
                    "object '" + name + "' is already declared as a " + known->type + ", not a " + type);
                d.element = name;
            }
            continue;  // already declared with this type: nothing to add
        }
        ObjectDecl object;
        object.name = name;
        object.type = type;
        object.span = argument_span("--object", i, 0, text.size());
        object.type_span = argument_span("--object", i, colon + 1, type.size());
        use_case.objects.push_back(std::move(object));
    }
}

// With `conditions`, a comparison is a numeric goal, as in the file's `goals:`.
void add_facts(const std::string& option, const std::vector<std::string>& texts, bool allow_negation,
               std::vector<Fact>& into, DiagnosticList& out,
               std::vector<NumericCondition>* conditions = nullptr) {
    for (std::size_t i = 0; i < texts.size(); ++i) {
        if (conditions != nullptr && is_numeric_goal(texts[i])) {
            auto condition = parse_condition(texts[i], argument_span(option, i, 0, texts[i].size()));
            out.append(condition.diagnostics());
            if (condition.ok()) conditions->push_back(std::move(condition).value());
            continue;
        }
        auto fact = parse_fact(texts[i], argument_span(option, i, 0, texts[i].size()));
        out.append(fact.diagnostics());
        if (!fact.ok()) continue;
        if (fact->negated && !allow_negation) {
            out.error("usecase.bad-fact", fact->span,
                      "initial facts list what holds: drop the (not ...) of '" + texts[i] + "'")
                .element = option;
            continue;
        }
        into.push_back(std::move(fact).value());
    }
}

std::string parameter_names(const Problem& problem) {
    std::string all;
    for (const auto& parameter : problem.parameters) all += (all.empty() ? "" : ", ") + parameter.name;
    return all;
}

// The value each given "name=value" binds, checked against the declaration;
// refused ones are left out. Texts are folded to lower case, as the reader does.
std::map<std::string, std::pair<std::string, std::size_t>> given_parameters(
    const Problem& problem, const std::vector<std::string>& texts, DiagnosticList& out) {
    std::map<std::string, std::pair<std::string, std::size_t>> given;
    for (std::size_t i = 0; i < texts.size(); ++i) {
        const std::string text = to_lower(texts[i]);
        const auto equals = text.find('=');
        const std::string name = text.substr(0, equals);
        const std::string value = equals == std::string::npos ? "" : text.substr(equals + 1);
        if (equals == std::string::npos || !is_name(name) || !is_name(value)) {
            out.error("usecase.bad-parameter-argument", argument_span("--param", i, 0, text.size()),
                      "expected NAME=VALUE (letters, digits, '_' or '-'), found '" + texts[i] + "'")
                .element = name;
            continue;
        }
        const auto declared = std::find_if(problem.parameters.begin(), problem.parameters.end(),
                                           [&](const ProblemParameter& p) { return p.name == name; });
        if (declared == problem.parameters.end()) {
            Diagnostic& d =
                out.error("usecase.unknown-parameter", argument_span("--param", i, 0, name.size()),
                          problem.parameters.empty()
                              ? "problem '" + problem.id.str() + "' declares no parameters, so '" + name +
                                    "' is unknown"
                              : "problem '" + problem.id.str() + "' has no parameter '" + name + "'");
            d.element = name;
            std::vector<std::string> names;
            for (const auto& parameter : problem.parameters) names.push_back(parameter.name);
            if (const auto close = closest_match(name, names); !close.empty())
                d.notes.push_back("did you mean '" + close + "'?");
            if (!names.empty()) d.notes.push_back("parameters: " + parameter_names(problem));
            continue;
        }
        if (!given.emplace(name, std::make_pair(value, i)).second) {
            out.error("usecase.bad-parameter-argument", argument_span("--param", i, 0, text.size()),
                      "parameter '" + name + "' is given twice")
                .element = name;
        }
    }
    return given;
}

void rename_args(std::vector<std::string>& args, const std::map<std::string, std::string>& renamed) {
    for (auto& arg : args) {
        if (const auto it = renamed.find(arg); it != renamed.end()) arg = it->second;
    }
}

// Every parameter bound to its given value or default; the problem's facts
// name the values instead of the declared objects, and a new value becomes
// an object of the parameter's type.
void bind_parameters(UseCase& use_case, Problem& problem, const ProblemExtension& extension,
                     DiagnosticList& out) {
    const auto given = given_parameters(problem, extension.parameters, out);
    std::map<std::string, std::string> renamed;  // declared object -> value
    for (const auto& parameter : problem.parameters) {
        const ObjectDecl* object = use_case.find_object(parameter.object);
        if (object == nullptr) continue;  // the validator reports the declaration
        const std::string type = object->type;
        const auto it = given.find(parameter.name);
        const std::string value = it != given.end() ? it->second.first : parameter.default_value;
        if (value.empty()) {
            SourceSpan at;
            at.file = "--param";
            Diagnostic& d = out.error("usecase.missing-parameter", at,
                                      "problem '" + problem.id.str() + "' needs a value for parameter '" +
                                          parameter.name + "' (a " + type + "), which has no default");
            d.element = parameter.name;
            d.notes.push_back("give it as --param " + parameter.name + "=NAME, or in a mission request as " +
                              "\"parameters\": {\"" + parameter.name + "\": \"NAME\"}");
            if (!parameter.description.empty())
                d.notes.push_back(parameter.name + ": " + parameter.description);
            continue;
        }
        const std::size_t index = it != given.end() ? it->second.second : 0;
        const std::size_t column = parameter.name.size() + 1;
        const SourceSpan value_span = it != given.end()
                                          ? argument_span("--param", index, column, value.size())
                                          : parameter.default_span;
        if (const ObjectDecl* known = use_case.find_object(value); known != nullptr) {
            if (!use_case.is_subtype(known->type, type)) {
                out.error("usecase.wrong-parameter-type", value_span,
                          "parameter '" + parameter.name + "' takes a " + type + ", and '" + value +
                              "' is a " + known->type)
                    .element = parameter.name;
                continue;
            }
        } else {
            ObjectDecl added;
            added.name = value;
            added.type = type;
            added.span = value_span;
            added.type_span = parameter.object_span;
            use_case.objects.push_back(std::move(added));
        }
        if (value != parameter.object) renamed[parameter.object] = value;
    }
    if (renamed.empty()) return;
    for (auto& fact : problem.init) rename_args(fact.args, renamed);
    for (auto& fact : problem.goals) rename_args(fact.args, renamed);
    for (auto& value : problem.init_values) rename_args(value.target.args, renamed);
    for (auto& condition : problem.goal_conditions) {
        rename_args(condition.lhs.args, renamed);
        rename_args(condition.rhs.args, renamed);
    }
    if (problem.metric) rename_args(problem.metric->expression.args, renamed);
}

}  // namespace

DiagnosticList extend_problem(UseCase& use_case, const ProblemExtension& extension) {
    DiagnosticList out;
    if (extension.empty()) return out;
    Problem* problem = nullptr;
    for (auto& p : use_case.problems) {
        if (extension.problem.empty() || p.id.str() == extension.problem) {
            problem = &p;
            break;
        }
    }
    const bool given = !extension.parameters.empty() || !extension.objects.empty() ||
                       !extension.init.empty() || !extension.goals.empty();
    if (problem == nullptr && !given) return out;  // nothing given: the loader reports the problem
    if (problem == nullptr) {
        Diagnostic& d = out.error("usecase.unknown-problem", use_case.span,
                                  extension.problem.empty()
                                      ? "the use case has no problem to extend"
                                      : "the use case has no problem '" + extension.problem + "' to extend");
        d.element = extension.problem;
        return out;
    }
    if (extension.bind_parameters || !extension.parameters.empty())
        bind_parameters(use_case, *problem, extension, out);
    add_objects(use_case, extension.objects, out);
    add_facts("--init", extension.init, false, problem->init, out);
    add_facts("--goal", extension.goals, true, problem->goals, out, &problem->goal_conditions);
    return out;
}

}  // namespace optio::usecase
