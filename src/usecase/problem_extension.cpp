#include "usecase/problem_extension.h"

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

void add_facts(const std::string& option, const std::vector<std::string>& texts, bool allow_negation,
               std::vector<Fact>& into, DiagnosticList& out) {
    for (std::size_t i = 0; i < texts.size(); ++i) {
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
    if (problem == nullptr) {
        Diagnostic& d = out.error("usecase.unknown-problem", use_case.span,
                                  extension.problem.empty()
                                      ? "the use case has no problem to extend"
                                      : "the use case has no problem '" + extension.problem + "' to extend");
        d.element = extension.problem;
        return out;
    }
    add_objects(use_case, extension.objects, out);
    add_facts("--init", extension.init, false, problem->init, out);
    add_facts("--goal", extension.goals, true, problem->goals, out);
    return out;
}

}  // namespace optio::usecase
