#include "usecase/reader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <set>

#include <yaml-cpp/yaml.h>

#include "core/file.h"
#include "core/text.h"
#include "rules/reader.h"
#include "rules/writer.h"

namespace optio::usecase {

namespace {

// ------------------------------------------------------------ s-expressions

struct Sexp {
    bool atom = true;
    std::string text;  // atom text, lower case
    std::vector<Sexp> items;
    std::uint32_t offset = 0;  // 0-based column offset inside the scalar
};

struct SexpError {
    std::uint32_t offset;
    std::string message;
};

class SexpParser {
public:
    explicit SexpParser(std::string_view text) : text_(text) {}

    // A whole scalar: one s-expression, or bare words read as one list ("robot_at hall").
    Sexp parse_all() {
        skip_space();
        if (pos_ < text_.size() && text_[pos_] == '(') {
            Sexp result = parse();
            skip_space();
            if (pos_ != text_.size()) fail("unexpected text after the closing ')'");
            return result;
        }
        Sexp list;
        list.atom = false;
        list.offset = static_cast<std::uint32_t>(pos_);
        while (pos_ < text_.size()) {
            if (text_[pos_] == '(' || text_[pos_] == ')')
                fail("unexpected parenthesis; write the fact as (name args...)");
            list.items.push_back(parse());
            skip_space();
        }
        if (list.items.empty()) fail("empty fact");
        return list;
    }

private:
    Sexp parse() {
        skip_space();
        if (pos_ >= text_.size()) fail("unexpected end of text");
        Sexp node;
        node.offset = static_cast<std::uint32_t>(pos_);
        if (text_[pos_] == '(') {
            node.atom = false;
            ++pos_;
            for (;;) {
                skip_space();
                if (pos_ >= text_.size()) fail("missing ')'");
                if (text_[pos_] == ')') {
                    ++pos_;
                    return node;
                }
                node.items.push_back(parse());
            }
        }
        if (text_[pos_] == ')') fail("unexpected ')'");
        std::size_t start = pos_;
        while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])) &&
               text_[pos_] != '(' && text_[pos_] != ')') {
            ++pos_;
        }
        node.text = to_lower(text_.substr(start, pos_ - start));
        return node;
    }
    void skip_space() {
        while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    }
    [[noreturn]] void fail(std::string message) const {
        throw SexpError{static_cast<std::uint32_t>(std::min(pos_, text_.size())), std::move(message)};
    }

    std::string_view text_;
    std::size_t pos_ = 0;
};

bool is_name(std::string_view text) {
    if (text.empty() || !std::isalpha(static_cast<unsigned char>(text[0]))) return false;
    return std::all_of(text.begin(), text.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
}

// A decimal number ("15", "-0.5", "2e3"); nullopt for anything else,
// including "inf", "nan", hexadecimal and numbers out of double range.
std::optional<double> to_number(std::string_view text) {
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    if (text.empty()) return std::nullopt;
    double value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
        return std::nullopt;
    return value;
}

// True for text that reads as a number but does not fit a double ("1e999").
bool out_of_range_number(std::string_view text) {
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    double value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc::result_out_of_range && end == text.data() + text.size();
}

constexpr const char* OUT_OF_RANGE =
    " is out of range (a number must be finite, at most about 1.8e308 in magnitude)";

SourceSpan shifted(const SourceSpan& at, std::uint32_t offset) {
    SourceSpan span = at;
    if (span.known()) span.column += offset;
    return span;
}

// Interprets s-expressions as facts and numeric expressions; throws SexpError.
Fact fact_from(const Sexp& node, const SourceSpan& at) {
    if (node.atom) throw SexpError{node.offset, "expected a fact such as (robot_at hall1)"};
    if (node.items.empty()) throw SexpError{node.offset, "empty fact ()"};
    const Sexp& head = node.items[0];
    if (!head.atom) throw SexpError{head.offset, "expected a predicate name"};
    if (head.text == "not") {
        if (node.items.size() != 2) throw SexpError{node.offset, "(not ...) takes exactly one fact"};
        Fact inner = fact_from(node.items[1], at);
        if (inner.negated) throw SexpError{node.items[1].offset, "double negation"};
        inner.negated = true;
        inner.span = shifted(at, node.offset);
        return inner;
    }
    if (!is_name(head.text))
        throw SexpError{head.offset, "'" + head.text + "' is not a valid predicate name"};
    Fact fact;
    fact.predicate = head.text;
    fact.span = shifted(at, node.offset);
    for (std::size_t i = 1; i < node.items.size(); ++i) {
        const Sexp& arg = node.items[i];
        if (!arg.atom) throw SexpError{arg.offset, "expected an object name, found a nested list"};
        if (!is_name(arg.text)) throw SexpError{arg.offset, "'" + arg.text + "' is not a valid object name"};
        fact.args.push_back(arg.text);
        fact.arg_spans.push_back(shifted(at, arg.offset));
    }
    return fact;
}

NumericTerm term_from(const Sexp& node, bool allow_number) {
    NumericTerm term;
    if (node.atom) {
        auto number = to_number(node.text);
        if (!number && out_of_range_number(node.text))
            throw SexpError{node.offset, "'" + node.text + "'" + OUT_OF_RANGE};
        if (!number)
            throw SexpError{node.offset, "expected a number or a function term such as (battery_level)"};
        if (!allow_number) throw SexpError{node.offset, "expected a function term such as (battery_level)"};
        term.number = *number;
        return term;
    }
    if (node.items.empty() || !node.items[0].atom || !is_name(node.items[0].text)) {
        throw SexpError{node.offset, "expected a function term such as (battery_level)"};
    }
    term.is_number = false;
    term.function = node.items[0].text;
    for (std::size_t i = 1; i < node.items.size(); ++i) {
        if (!node.items[i].atom || !is_name(node.items[i].text)) {
            throw SexpError{node.items[i].offset, "expected an object name"};
        }
        term.args.push_back(node.items[i].text);
    }
    return term;
}

// "(>= (f) 20)", "(= (f) 3)": the head is a comparator, not a predicate.
bool is_comparison(std::string_view text) {
    const auto first = text.find_first_not_of(" \t(");
    return first != std::string_view::npos &&
           (text[first] == '<' || text[first] == '>' || text[first] == '=');
}

const Sexp& list_head(const Sexp& node, std::size_t arity, const char* form) {
    if (node.atom || node.items.size() != arity + 1 || !node.items[0].atom) {
        throw SexpError{node.offset, std::string("expected ") + form};
    }
    return node.items[0];
}

NumericCondition condition_from(const Sexp& node, const SourceSpan& at) {
    const Sexp& head = list_head(node, 2, "a comparison such as (>= (battery_level) 20)");
    NumericCondition condition;
    static const std::vector<std::pair<std::string, Comparator>> comparators = {
        {"<", Comparator::less},
        {"<=", Comparator::less_equal},
        {"=", Comparator::equal},
        {">=", Comparator::greater_equal},
        {">", Comparator::greater}};
    auto it =
        std::find_if(comparators.begin(), comparators.end(), [&](auto& c) { return c.first == head.text; });
    if (it == comparators.end()) throw SexpError{head.offset, "expected one of <, <=, =, >=, >"};
    condition.comparator = it->second;
    condition.lhs = term_from(node.items[1], true);
    condition.rhs = term_from(node.items[2], true);
    condition.span = shifted(at, node.offset);
    return condition;
}

NumericChange change_from(const Sexp& node, const SourceSpan& at) {
    const Sexp& head = list_head(node, 2, "a change such as (decrease (battery_level) 5)");
    NumericChange change;
    if (head.text == "assign") {
        change.kind = ChangeKind::assign;
    } else if (head.text == "increase") {
        change.kind = ChangeKind::increase;
    } else if (head.text == "decrease") {
        change.kind = ChangeKind::decrease;
    } else {
        throw SexpError{head.offset, "expected assign, increase or decrease"};
    }
    change.target = term_from(node.items[1], false);
    change.value = term_from(node.items[2], true);
    change.span = shifted(at, node.offset);
    return change;
}

// ------------------------------------------------------------------- YAML

using Keys = std::vector<std::string>;

class Reader {
public:
    Reader(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {}

    Result<UseCase> run() {
        YAML::Node root;
        try {
            root = YAML::Load(std::string(text_));
        } catch (const YAML::ParserException& e) {
            error("usecase.yaml-syntax", mark_span(e.mark), "malformed YAML: " + e.msg, "");
            return Result<UseCase>(std::move(diagnostics_));
        }
        UseCase use_case;
        use_case.file = file_;
        if (!root.IsDefined() || root.IsNull()) {
            SourceSpan start;
            start.file = file_;
            start.line = 1;
            start.column = 1;
            error("usecase.empty", start, "the use case file is empty", "");
            return Result<UseCase>(std::move(diagnostics_));
        }
        if (!expect_map(root, "the use case", "")) return Result<UseCase>(std::move(diagnostics_));
        use_case.span = span(root);
        check_keys(root,
                   {"name", "robot", "description", "types", "objects", "predicates", "functions", "states",
                    "actions", "options", "events", "problems", "rules", "fallback"},
                   "");
        use_case.name = required_name(root, "name", "the use case", "");
        use_case.robot = required_name(root, "robot", "the use case", "", false);
        use_case.description = optional_text(root, "description", "");
        for_each_item(root, "types", [&](const YAML::Node& n) { read_type(n, use_case); });
        for_each_item(root, "objects", [&](const YAML::Node& n) { read_object(n, use_case); });
        for_each_item(root, "predicates",
                      [&](const YAML::Node& n) { read_signature(n, use_case.predicates, "predicate"); });
        for_each_item(root, "functions",
                      [&](const YAML::Node& n) { read_signature(n, use_case.functions, "function"); });
        for_each_item(root, "states", [&](const YAML::Node& n) { read_state(n, use_case); });
        for_each_item(root, "actions", [&](const YAML::Node& n) { read_edge(n, use_case); });
        for_each_item(root, "options", [&](const YAML::Node& n) { read_option(n, use_case); });
        for_each_item(root, "events", [&](const YAML::Node& n) { read_event(n, use_case); });
        for_each_item(root, "problems", [&](const YAML::Node& n) { read_problem(n, use_case); });
        if (auto rules_node = get(root, "rules")) read_rules_block(*rules_node, use_case);
        if (auto fallback = get(root, "fallback")) read_fallback(*fallback, use_case);
        if (diagnostics_.has_errors()) return Result<UseCase>(std::move(diagnostics_));
        return Result<UseCase>(std::move(use_case), std::move(diagnostics_));
    }

private:
    // ---------------------------------------------------------- locations
    SourceSpan mark_span(const YAML::Mark& mark) const {
        SourceSpan s;
        s.file = file_;
        if (mark.line >= 0) {
            s.line = static_cast<std::uint32_t>(mark.line + 1);
            s.column = static_cast<std::uint32_t>(mark.column + 1);
        }
        return s;
    }
    SourceSpan span(const YAML::Node& node) const { return mark_span(node.Mark()); }
    // Where a scalar's text starts: past the opening quote of a quoted scalar.
    SourceSpan content_span(const YAML::Node& node) const {
        SourceSpan s = span(node);
        const auto pos = node.Mark().pos;
        if (pos >= 0 && static_cast<std::size_t>(pos) < text_.size() &&
            (text_[static_cast<std::size_t>(pos)] == '"' || text_[static_cast<std::size_t>(pos)] == '\'')) {
            s.column += 1;
        }
        return s;
    }

    Diagnostic& error(std::string code, SourceSpan at, std::string message, const std::string& element) {
        Diagnostic& d = diagnostics_.error(std::move(code), at, std::move(message));
        d.element = element;
        if (at.known()) d.source_line = line_of(text_, at.line);
        return d;
    }

    // ---------------------------------------------------------- structure
    static const char* kind_name(const YAML::Node& node) {
        switch (node.Type()) {
            case YAML::NodeType::Map: return "a mapping";
            case YAML::NodeType::Sequence: return "a list";
            case YAML::NodeType::Scalar: return "a scalar";
            case YAML::NodeType::Null: return "nothing";
            default: return "an undefined node";
        }
    }

    bool expect_map(const YAML::Node& node, const std::string& what, const std::string& element) {
        if (node.IsMap()) return true;
        error("usecase.wrong-type", span(node),
              what + " must be a mapping (key: value), found " + kind_name(node), element);
        return false;
    }

    // Duplicate keys are an error (YAML says so; yaml-cpp keeps the first silently).
    void check_keys(const YAML::Node& map, const Keys& allowed, const std::string& element) {
        std::set<std::string> seen;
        for (const auto& kv : map) {
            if (!kv.first.IsScalar()) {
                error("usecase.wrong-type", span(kv.first), "a key must be a plain word", element);
                continue;
            }
            const std::string key = kv.first.Scalar();
            if (!seen.insert(key).second) {
                error("usecase.duplicate-key", span(kv.first), "duplicate key '" + key + "'", element);
                continue;
            }
            if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
                Diagnostic& d =
                    error("usecase.unknown-key", span(kv.first), "unknown key '" + key + "'", element);
                std::string near = closest_match(key, allowed);
                if (!near.empty()) d.notes.push_back("did you mean '" + near + "'?");
            }
        }
    }

    static std::optional<YAML::Node> get(const YAML::Node& map, const std::string& key) {
        for (const auto& kv : map) {
            if (kv.first.IsScalar() && kv.first.Scalar() == key) return kv.second;
        }
        return std::nullopt;
    }

    std::optional<std::string> scalar(const YAML::Node& node, const std::string& what,
                                      const std::string& element) {
        if (node.IsScalar()) return node.Scalar();
        error("usecase.wrong-type", span(node), what + " must be a single value, found " + kind_name(node),
              element);
        return std::nullopt;
    }

    std::string required_name(const YAML::Node& map, const std::string& key, const std::string& what,
                              const std::string& element, bool fold = true) {
        auto node = get(map, key);
        if (!node) {
            error("usecase.missing-key", span(map), what + " needs '" + key + "'", element);
            return {};
        }
        return name_value(*node, key, element, fold);
    }

    std::string name_value(const YAML::Node& node, const std::string& key, const std::string& element,
                           bool fold = true) {
        auto text = scalar(node, "'" + key + "'", element);
        if (!text) return {};
        if (!is_name(*text)) {
            error("usecase.bad-name", content_span(node),
                  "'" + *text + "' is not a valid name for '" + key +
                      "' (a letter, then letters, digits, '_' or '-')",
                  element);
            return {};
        }
        return fold ? to_lower(*text) : *text;
    }

    std::string optional_text(const YAML::Node& map, const std::string& key, const std::string& element) {
        auto node = get(map, key);
        if (!node || node->IsNull()) return {};
        return scalar(*node, "'" + key + "'", element).value_or("");
    }

    bool optional_bool(const YAML::Node& map, const std::string& key, const std::string& element) {
        auto node = get(map, key);
        if (!node || node->IsNull()) return false;
        auto text = scalar(*node, "'" + key + "'", element);
        if (!text) return false;
        if (*text == "true" || *text == "yes") return true;
        if (*text == "false" || *text == "no") return false;
        error("usecase.wrong-type", content_span(*node),
              "'" + key + "' must be true or false, found '" + *text + "'", element);
        return false;
    }

    template <class F>
    void for_each_item(const YAML::Node& map, const std::string& key, F&& read_one) {
        auto node = get(map, key);
        if (!node || node->IsNull()) return;
        if (!node->IsSequence()) {
            error("usecase.wrong-type", span(*node),
                  "'" + key + "' must be a list, found " + kind_name(*node), "");
            return;
        }
        for (const auto& item : *node) read_one(item);
    }

    // Items of a list of scalars (facts, ids, type names).
    template <class F>
    void for_each_scalar(const YAML::Node& map, const std::string& key, const std::string& element,
                         F&& read_one) {
        auto node = get(map, key);
        if (!node || node->IsNull()) return;
        if (!node->IsSequence()) {
            error("usecase.wrong-type", span(*node),
                  "'" + key + "' must be a list, found " + kind_name(*node), element);
            return;
        }
        for (const auto& item : *node) {
            if (!item.IsScalar()) {
                error("usecase.wrong-type", span(item),
                      "each entry of '" + key + "' must be a single value, found " + kind_name(item),
                      element);
                continue;
            }
            read_one(item);
        }
    }

    // Runs an s-expression interpretation on a scalar, reporting errors at the right column.
    template <class F>
    auto with_sexp(const YAML::Node& node, const std::string& code, const std::string& element, F&& interpret)
        -> std::optional<decltype(interpret(std::declval<const Sexp&>(), SourceSpan{}))> {
        const SourceSpan at = content_span(node);
        try {
            Sexp tree = SexpParser(node.Scalar()).parse_all();
            return interpret(tree, at);
        } catch (const SexpError& e) {
            error(code, shifted(at, e.offset), e.message + " in '" + node.Scalar() + "'", element);
            return std::nullopt;
        }
    }

    void read_facts(const YAML::Node& map, const std::string& key, const std::string& element,
                    std::vector<Fact>& out, bool allow_negation) {
        for_each_scalar(map, key, element, [&](const YAML::Node& item) {
            auto fact = with_sexp(item, "usecase.bad-fact", element, fact_from);
            if (!fact) return;
            if (fact->negated && !allow_negation) {
                error("usecase.bad-fact", fact->span,
                      "'" + key + "' lists facts; (not ...) is not allowed here", element);
                return;
            }
            out.push_back(std::move(*fact));
        });
    }

    // A goal list: facts, and numeric comparisons "(>= (battery_level) 20)"
    // read as a state's conditions are (a comparator is no predicate name).
    void read_goals(const YAML::Node& map, const std::string& element, std::vector<Fact>& facts,
                    std::vector<NumericCondition>& conditions) {
        for_each_scalar(map, "goals", element, [&](const YAML::Node& item) {
            if (is_comparison(item.Scalar())) {
                if (auto c = with_sexp(item, "usecase.bad-expression", element, condition_from))
                    conditions.push_back(*c);
                return;
            }
            if (auto fact = with_sexp(item, "usecase.bad-fact", element, fact_from))
                facts.push_back(std::move(*fact));
        });
    }

    // ----------------------------------------------------------- elements
    void read_type(const YAML::Node& node, UseCase& use_case) {
        if (!expect_map(node, "a type", "")) return;
        TypeDecl type;
        type.span = span(node);
        type.name = required_name(node, "name", "a type", "");
        check_keys(node, {"name", "parent"}, type.name);
        if (auto parent = get(node, "parent"); parent && !parent->IsNull())
            type.parent = name_value(*parent, "parent", type.name);
        if (type.parent == "object") type.parent.clear();
        if (!type.name.empty()) use_case.types.push_back(std::move(type));
    }

    void read_object(const YAML::Node& node, UseCase& use_case) {
        if (!expect_map(node, "an object", "")) return;
        ObjectDecl object;
        object.span = span(node);
        object.name = required_name(node, "name", "an object", "");
        check_keys(node, {"name", "type", "fixed", "description"}, object.name);
        object.type = required_name(node, "type", "object '" + object.name + "'", object.name);
        if (auto type = get(node, "type")) object.type_span = content_span(*type);
        object.fixed = optional_bool(node, "fixed", object.name);
        object.description = optional_text(node, "description", object.name);
        if (!object.name.empty()) use_case.objects.push_back(std::move(object));
    }

    void read_signature(const YAML::Node& node, std::vector<Signature>& out, const std::string& what) {
        if (!expect_map(node, "a " + what, "")) return;
        Signature signature;
        signature.span = span(node);
        signature.name = required_name(node, "name", "a " + what, "");
        check_keys(node, {"name", "parameters", "description"}, signature.name);
        for_each_scalar(node, "parameters", signature.name, [&](const YAML::Node& item) {
            std::string type = name_value(item, "parameters", signature.name);
            if (!type.empty()) signature.parameters.push_back(type);
        });
        signature.description = optional_text(node, "description", signature.name);
        if (!signature.name.empty()) out.push_back(std::move(signature));
    }

    StateId read_id(const YAML::Node& map, const std::string& what) {
        return StateId(required_name(map, "id", what, "", false));
    }

    void read_state(const YAML::Node& node, UseCase& use_case) {
        if (!expect_map(node, "a state", "")) return;
        PartialState state;
        state.span = span(node);
        state.id = read_id(node, "a state");
        const std::string element = state.id.str();
        check_keys(node,
                   {"id", "label", "facts", "conditions", "checkpoint", "checkpoint_recovery", "position"},
                   element);
        state.label = optional_text(node, "label", element);
        read_facts(node, "facts", element, state.facts, true);
        for_each_scalar(node, "conditions", element, [&](const YAML::Node& item) {
            if (auto c = with_sexp(item, "usecase.bad-expression", element, condition_from))
                state.conditions.push_back(*c);
        });
        state.checkpoint = optional_bool(node, "checkpoint", element);
        if (auto recovery = get(node, "checkpoint_recovery"); recovery && !recovery->IsNull()) {
            auto text = scalar(*recovery, "'checkpoint_recovery'", element);
            if (text && *text == "reachieve") {
                state.checkpoint_recovery = CheckpointRecovery::reachieve;
            } else if (text && *text != "keep") {
                error("usecase.wrong-type", content_span(*recovery),
                      "'checkpoint_recovery' must be 'keep' or 'reachieve', found '" + *text + "'", element);
            }
            if (!state.checkpoint) {
                error("usecase.wrong-type", content_span(*recovery),
                      "'checkpoint_recovery' needs 'checkpoint: true' on the same state", element);
            }
        }
        if (auto position = get(node, "position"); position && !position->IsNull()) {
            if (expect_map(*position, "'position'", element)) {
                check_keys(*position, {"x", "y"}, element);
                Position p;
                p.x = number_value(*position, "x", element);
                p.y = number_value(*position, "y", element);
                state.position = p;
            }
        }
        if (!state.id.empty()) use_case.states.push_back(std::move(state));
    }

    double number_value(const YAML::Node& map, const std::string& key, const std::string& element) {
        auto node = get(map, key);
        if (!node) {
            error("usecase.missing-key", span(map), "'position' needs '" + key + "'", element);
            return 0.0;
        }
        auto text = scalar(*node, "'" + key + "'", element);
        if (!text) return 0.0;
        auto number = to_number(*text);
        if (!number) {
            error("usecase.wrong-type", content_span(*node),
                  "'" + key + "' must be a number, found '" + *text + "'" +
                      (out_of_range_number(*text) ? std::string(", which") + OUT_OF_RANGE : std::string()),
                  element);
            return 0.0;
        }
        return *number;
    }

    void read_edge(const YAML::Node& node, UseCase& use_case) {
        if (!expect_map(node, "an action", "")) return;
        Edge edge;
        edge.span = span(node);
        edge.id = EdgeId(required_name(node, "id", "an action", "", false));
        const std::string element = edge.id.str();
        check_keys(
            node, {"id", "name", "source", "target", "parameters", "add", "delete", "numeric", "bookkeeping"},
            element);
        edge.action = required_name(node, "name", "action '" + element + "'", element);
        if (auto n = get(node, "name")) edge.action_span = content_span(*n);
        edge.source = StateId(required_name(node, "source", "action '" + element + "'", element, false));
        if (auto n = get(node, "source")) edge.source_span = content_span(*n);
        edge.target = StateId(required_name(node, "target", "action '" + element + "'", element, false));
        if (auto n = get(node, "target")) edge.target_span = content_span(*n);
        edge.bookkeeping = optional_bool(node, "bookkeeping", element);
        for_each_scalar(node, "parameters", element, [&](const YAML::Node& item) {
            const std::string object = name_value(item, "parameters", element);
            if (object.empty()) return;
            edge.parameters.push_back(object);
            edge.parameter_spans.push_back(content_span(item));
        });
        edge.changes_given = get(node, "add") || get(node, "delete") || get(node, "numeric");
        read_facts(node, "add", element, edge.add, false);
        read_facts(node, "delete", element, edge.del, false);
        for_each_scalar(node, "numeric", element, [&](const YAML::Node& item) {
            if (auto c = with_sexp(item, "usecase.bad-expression", element, change_from))
                edge.numeric.push_back(*c);
        });
        if (!edge.id.empty()) use_case.edges.push_back(std::move(edge));
    }

    void read_option(const YAML::Node& node, UseCase& use_case) {
        if (!expect_map(node, "an option", "")) return;
        Option option;
        option.span = span(node);
        // Option names are for people: any text ("call cancelled").
        if (auto name = get(node, "name")) {
            option.id = OptionId(scalar(*name, "'name'", "").value_or(""));
            if (option.id.empty()) error("usecase.missing-key", span(*name), "an option needs a 'name'", "");
        } else {
            error("usecase.missing-key", span(node), "an option needs 'name'", "");
        }
        const std::string element = option.id.str();
        check_keys(node, {"name", "colour", "description", "states", "actions"}, element);
        option.colour = optional_text(node, "colour", element);
        if (!option.colour.empty()) {
            const bool ok = option.colour.size() == 7 && option.colour[0] == '#' &&
                            std::all_of(option.colour.begin() + 1, option.colour.end(),
                                        [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
            if (!ok) {
                error("usecase.wrong-type", content_span(*get(node, "colour")),
                      "'colour' must be written #rrggbb, found '" + option.colour + "'", element);
            }
        }
        option.description = optional_text(node, "description", element);
        for_each_scalar(node, "states", element, [&](const YAML::Node& item) {
            option.states.emplace_back(item.Scalar());
            option.state_spans.push_back(content_span(item));
        });
        for_each_scalar(node, "actions", element, [&](const YAML::Node& item) {
            option.edges.emplace_back(item.Scalar());
            option.edge_spans.push_back(content_span(item));
        });
        if (!option.id.empty()) use_case.options.push_back(std::move(option));
    }

    void read_event(const YAML::Node& node, UseCase& use_case) {
        if (!expect_map(node, "an event", "")) return;
        ExogenousEvent event;
        event.span = span(node);
        event.predicate = required_name(node, "predicate", "an event", "");
        check_keys(node, {"predicate", "recovery", "description"}, event.predicate);
        if (auto recovery = get(node, "recovery"); recovery && !recovery->IsNull()) {
            auto text = scalar(*recovery, "'recovery'", event.predicate);
            if (text && *text == "checkpoint") {
                event.recovery = Recovery::checkpoint;
            } else if (text && *text != "handlers") {
                error("usecase.wrong-type", content_span(*recovery),
                      "'recovery' must be 'handlers' or 'checkpoint', found '" + *text + "'",
                      event.predicate);
            }
        }
        event.description = optional_text(node, "description", event.predicate);
        if (!event.predicate.empty()) use_case.events.push_back(std::move(event));
    }

    void read_problem(const YAML::Node& node, UseCase& use_case) {
        if (!expect_map(node, "a problem", "")) return;
        Problem problem;
        problem.span = span(node);
        problem.id = ProblemId(required_name(node, "name", "a problem", "", false));
        const std::string element = problem.id.str();
        check_keys(node, {"name", "description", "parameters", "initial", "goals", "metric"}, element);
        problem.description = optional_text(node, "description", element);
        for_each_item(node, "parameters", [&](const YAML::Node& n) { read_parameter(n, problem); });
        for_each_scalar(node, "initial", element, [&](const YAML::Node& item) {
            // "(= (f) 3)" is a numeric value, anything else a fact.
            if (is_comparison(item.Scalar())) {
                auto value =
                    with_sexp(item, "usecase.bad-expression", element, [](const Sexp& s, SourceSpan at) {
                        NumericCondition c = condition_from(s, at);
                        if (c.lhs.is_number || !c.rhs.is_number) {
                            throw SexpError{s.offset,
                                            "expected an initial value such as (= (battery_level) 100)"};
                        }
                        return NumericValue{c.lhs, c.rhs.number, c.span};
                    });
                if (value) problem.init_values.push_back(*value);
                return;
            }
            auto fact = with_sexp(item, "usecase.bad-fact", element, fact_from);
            if (!fact) return;
            if (fact->negated) {
                error("usecase.bad-fact", fact->span,
                      "the initial state lists the facts that hold; leave out the ones that do not", element);
                return;
            }
            problem.init.push_back(std::move(*fact));
        });
        if (!get(node, "goals"))
            error("usecase.missing-key", span(node), "problem '" + element + "' needs 'goals'", element);
        read_goals(node, element, problem.goals, problem.goal_conditions);
        if (auto metric = get(node, "metric"); metric && !metric->IsNull()) {
            if (scalar(*metric, "'metric'", element)) {
                problem.metric =
                    with_sexp(*metric, "usecase.bad-expression", element, [](const Sexp& s, SourceSpan at) {
                        const Sexp& head = list_head(s, 1, "(minimize (f)) or (maximize (f))");
                        if (head.text != "minimize" && head.text != "maximize") {
                            throw SexpError{head.offset, "expected minimize or maximize"};
                        }
                        return Metric{head.text == "minimize", term_from(s.items[1], false),
                                      shifted(at, s.offset)};
                    });
            }
        }
        if (!problem.id.empty()) use_case.problems.push_back(std::move(problem));
    }

    void read_parameter(const YAML::Node& node, Problem& problem) {
        const std::string problem_name = problem.id.str();
        if (!expect_map(node, "a parameter of problem '" + problem_name + "'", problem_name)) return;
        ProblemParameter parameter;
        parameter.span = span(node);
        parameter.name = required_name(node, "name", "a parameter", problem_name);
        const std::string element = parameter.name.empty() ? problem_name : parameter.name;
        check_keys(node, {"name", "object", "default", "description"}, element);
        parameter.object = required_name(node, "object", "parameter '" + parameter.name + "'", element);
        if (auto n = get(node, "object")) parameter.object_span = content_span(*n);
        if (auto n = get(node, "default"); n && !n->IsNull()) {
            parameter.default_value = name_value(*n, "default", element);
            parameter.default_span = content_span(*n);
        }
        parameter.description = optional_text(node, "description", element);
        if (!parameter.name.empty() && !parameter.object.empty())
            problem.parameters.push_back(std::move(parameter));
    }

    void read_fallback(const YAML::Node& node, UseCase& use_case) {
        if (node.IsNull()) return;
        if (!expect_map(node, "'fallback'", "fallback")) return;
        check_keys(node, {"goals"}, "fallback");
        Fallback fallback;
        fallback.span = span(node);
        read_goals(node, "fallback", fallback.goals, fallback.conditions);
        use_case.fallback = std::move(fallback);
    }

    // --------------------------------------------------------------- rules
    void read_rules_block(const YAML::Node& node, UseCase& use_case) {
        if (node.IsNull()) return;
        if (!expect_map(node, "'rules'", "rules")) return;
        check_keys(node, {"high_to_low", "low_to_high"}, "rules");
        if (auto block = get(node, "high_to_low"); block && !block->IsNull()) {
            read_rule_text(*block, "high_to_low", use_case.rules.high_to_low, use_case.rules.high_to_low_span,
                           use_case.rules.high_to_low_text);
            if (!use_case.rules.high_to_low.low_to_high.empty()) {
                error("usecase.misplaced-rule", use_case.rules.high_to_low.low_to_high.front().span,
                      "an If: rule belongs under 'low_to_high'", "rules.high_to_low");
            }
        }
        if (auto block = get(node, "low_to_high"); block && !block->IsNull()) {
            read_rule_text(*block, "low_to_high", use_case.rules.low_to_high, use_case.rules.low_to_high_span,
                           use_case.rules.low_to_high_text);
            if (!use_case.rules.low_to_high.high_to_low.empty()) {
                error("usecase.misplaced-rule", use_case.rules.low_to_high.high_to_low.front().span,
                      "a High: rule belongs under 'high_to_low'", "rules.low_to_high");
            }
        }
    }

    // Line and column in the YAML file of line 1, column 1 of a rule block.
    struct Origin {
        std::uint32_t line = 0;    // file line of block line 1
        std::uint32_t column = 1;  // file column of block column 1
    };

    Origin block_origin(const YAML::Node& node) const {
        Origin origin;
        const SourceSpan at = span(node);
        origin.line = at.line;
        origin.column = at.column;
        const auto pos = node.Mark().pos;
        if (pos < 0 || static_cast<std::size_t>(pos) >= text_.size()) return origin;
        const char first = text_[static_cast<std::size_t>(pos)];
        if (first == '|' || first == '>') {
            // Block scalar: line 1 of the value is the line after the indicator; its column
            // is the indentation of the first non-blank content line.
            origin.line = at.line + 1;
            for (std::uint32_t l = at.line + 1;; ++l) {
                std::string line = line_of(text_, l);
                if (line.empty() && l > at.line + 1 && line_of(text_, l + 1).empty()) break;
                const auto indent = line.find_first_not_of(' ');
                if (indent != std::string::npos) {
                    origin.column = static_cast<std::uint32_t>(indent + 1);
                    break;
                }
                if (l > at.line + 1000) break;
            }
        } else if (first == '"' || first == '\'') {
            origin.column = at.column + 1;
        }
        return origin;
    }

    void shift(SourceSpan& s, const Origin& origin) const {
        if (!s.known()) {
            s.file = file_;
            return;
        }
        s.column += origin.column - 1;  // a block scalar strips the same indentation from every line
        s.line += origin.line - 1;
        if (s.end_line != 0) {
            s.end_column += origin.column - 1;
            s.end_line += origin.line - 1;
        }
        s.file = file_;
    }

    void shift_all(rules::RuleSet& set, const Origin& o) const {
        for (auto& rule : set.high_to_low) {
            shift(rule.span, o);
            for (auto& c : rule.conditions) {
                shift(c.span, o);
                shift(c.parameter.span, o);
                shift(c.value.span, o);
            }
            for (auto& low : rule.lows) {
                shift(low.span, o);
                for (auto& arg : low.args) {
                    shift(arg.span, o);
                    for (auto& term : arg.terms) {
                        shift(term.literal.span, o);
                        shift(term.parameter.span, o);
                    }
                }
            }
        }
        for (auto& rule : set.low_to_high) {
            shift(rule.span, o);
            for (auto& c : rule.conditions) {
                shift(c.span, o);
                shift(c.variable.span, o);
                shift(c.value.span, o);
            }
            for (auto& effect : rule.effects) {
                shift(effect.span, o);
                for (auto& arg : effect.args) {
                    shift(arg.span, o);
                    shift(arg.parameter.span, o);
                }
                if (effect.value) {
                    shift(effect.value->span, o);
                    shift(effect.value->parameter.span, o);
                }
            }
        }
    }

    void read_rule_text(const YAML::Node& node, const std::string& key, rules::RuleSet& out,
                        SourceSpan& where, RuleBlockText& as_read) {
        auto text = scalar(node, "'" + key + "'", "rules." + key);
        if (!text) return;
        const Origin origin = block_origin(node);
        where = span(node);
        auto result = rules::read_rules(*text, file_);
        for (Diagnostic d : result.diagnostics()) {
            shift(d.span, origin);
            if (d.span.known()) d.source_line = line_of(text_, d.span.line);
            if (d.element.empty()) d.element = "rules." + key;
            diagnostics_.add(std::move(d));
        }
        if (!result.ok()) return;
        out = std::move(result.value());
        out.file = file_;
        shift_all(out, origin);
        as_read.source = *text;
        as_read.canonical = rules::write_rules(out);
    }

    std::string_view text_;
    std::string file_;
    DiagnosticList diagnostics_;
};

}  // namespace

Result<UseCase> read_use_case(std::string_view text, std::string file) {
    return Reader(text, std::move(file)).run();
}

Result<UseCase> read_use_case_file(const std::string& path) {
    auto text = read_text_file(path, "usecase.missing-file", "the use case file");  // refuses directories too
    if (!text) return Result<UseCase>(std::move(text.diagnostics()));
    return read_use_case(*text, path);
}

namespace {

template <class T, class F>
Result<T> parse_text(std::string_view text, const SourceSpan& at, const char* code, F&& interpret) {
    try {
        return interpret(SexpParser(text).parse_all(), at);
    } catch (const SexpError& e) {
        Diagnostic d;
        d.code = code;
        d.span = shifted(at, e.offset);
        d.message = e.message + " in '" + std::string(text) + "'";
        return Result<T>(std::move(d));
    }
}

}  // namespace

Result<Fact> parse_fact(std::string_view text, const SourceSpan& at) {
    return parse_text<Fact>(text, at, "usecase.bad-fact", fact_from);
}

Result<NumericCondition> parse_condition(std::string_view text, const SourceSpan& at) {
    return parse_text<NumericCondition>(text, at, "usecase.bad-expression", condition_from);
}

bool is_numeric_goal(std::string_view text) {
    return is_comparison(text);
}

}  // namespace optio::usecase
