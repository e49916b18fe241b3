#include "rules/runtime.h"

#include <algorithm>

#include "core/text.h"

namespace optio::rules {

namespace {

Diagnostic make(std::string code, const SourceSpan& span, std::string message, std::string element) {
    Diagnostic d;
    d.code = std::move(code);
    d.span = span;
    d.message = std::move(message);
    d.element = std::move(element);
    return d;
}

bool condition_holds(const HighToLowRule& rule, const ParameterCondition& condition,
                     const GroundAction& action) {
    auto it = std::find(rule.parameters.begin(), rule.parameters.end(), condition.parameter.name);
    if (it == rule.parameters.end()) return false;  // the reader rejects this; stay safe on built values
    const std::string& bound = action.args[static_cast<std::size_t>(it - rule.parameters.begin())];
    bool equal = same_name(bound, condition.value.text);
    return equal != condition.negated;
}

std::string quoted(const std::string& text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

}  // namespace

std::string to_string(const Command& command) {
    std::string out = command.name + "(";
    for (std::size_t i = 0; i < command.args.size(); ++i) out += (i ? ", " : "") + quoted(command.args[i]);
    return out + ")";
}

std::optional<std::string> SpeechRotation::next(const Catalogue& catalogue, const std::string& type) {
    std::vector<const SpeechEntry*> texts;
    for (const auto& entry : catalogue.speech)
        if (entry.type == type) texts.push_back(&entry);
    if (texts.empty()) return std::nullopt;
    std::size_t& used = used_[type];
    return texts[used++ % texts.size()]->text;
}

std::optional<std::size_t> select_variant(const RuleSet& rules, const GroundAction& action) {
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < rules.high_to_low.size(); ++i) {
        const HighToLowRule& rule = rules.high_to_low[i];
        if (rule.parameters.size() != action.args.size() || !same_name(rule.action, action.name)) continue;
        bool applies = std::all_of(rule.conditions.begin(), rule.conditions.end(),
                                   [&](const auto& c) { return condition_holds(rule, c, action); });
        if (!applies) continue;
        // Most conditions wins; strict > keeps the first written on a tie.
        if (!best || rule.conditions.size() > rules.high_to_low[*best].conditions.size()) best = i;
    }
    return best;
}

Result<Expansion> expand(const RuleSet& rules, const GroundAction& action, const Catalogue& catalogue,
                         SpeechRotation& rotation) {
    std::optional<std::size_t> variant = select_variant(rules, action);
    if (!variant) {
        std::string shown = action.name + "(";
        for (std::size_t i = 0; i < action.args.size(); ++i) shown += (i ? ", " : "") + action.args[i];
        shown += ")";
        Diagnostic d = make("rules.no-rule-for-action", SourceSpan{rules.file, 0, 0, 0, 0},
                            "no high-to-low rule applies to '" + shown + "'", action.name);
        std::size_t named = 0;
        for (const auto& rule : rules.high_to_low)
            if (same_name(rule.action, action.name)) ++named;
        if (named > 0)
            d.notes.push_back(std::to_string(named) + " rule(s) for '" + action.name +
                              "' exist, but none has this arity and matching conditions");
        return Result<Expansion>(std::move(d));
    }
    const HighToLowRule& rule = rules.high_to_low[*variant];
    Expansion expansion;
    expansion.rule = *variant;
    // Within one expansion a speech type gives one text, so say() and
    // show_subtitles() of the same action agree.
    std::map<std::string, std::string> spoken;
    for (const LowCall& call : rule.lows) {
        Command command;
        command.name = call.name;
        const LowActionSpec* spec = catalogue.find_low_action(call.name);
        for (std::size_t a = 0; a < call.args.size(); ++a) {
            std::string value;
            for (const Term& term : call.args[a].terms) {
                if (term.kind == Term::Kind::literal) {
                    value += term.literal.text;
                    continue;
                }
                auto it = std::find(rule.parameters.begin(), rule.parameters.end(), term.parameter.name);
                if (it != rule.parameters.end())
                    value += action.args[static_cast<std::size_t>(it - rule.parameters.begin())];
            }
            ParameterKind kind = ParameterKind::text;
            if (spec && a < spec->parameters.size()) kind = spec->parameters[a].kind;
            if (kind == ParameterKind::speech) {
                if (auto cached = spoken.find(value); cached != spoken.end()) {
                    value = cached->second;
                } else if (auto text = rotation.next(catalogue, value)) {
                    spoken[value] = *text;
                    value = *text;
                } else if (const SpeechEntry* entry = catalogue.find_speech_id(value)) {
                    value = entry->text;
                }
            }
            command.args.push_back(std::move(value));
        }
        expansion.commands.push_back(std::move(command));
    }
    return expansion;
}

// ------------------------------------------------------------------ low to high

namespace {

class Evaluator {
public:
    Evaluator(const Catalogue& catalogue, const std::map<std::string, std::string>& values,
              const std::map<std::string, std::string>& bindings)
        : catalogue_(catalogue), values_(values), bindings_(bindings) {}

    // Throws DiagnosticError on a comparison that cannot be evaluated.
    [[nodiscard]] bool holds(const VariableCondition& condition) const {
        auto it = values_.find(condition.variable.name);
        if (it == values_.end()) return false;
        const std::string& value = it->second;
        const VariableSpec* spec = catalogue_.find_variable(condition.variable.name);
        ValueType type = spec ? spec->type : ValueType{};
        bool ordering =
            condition.comparison != Comparison::is && condition.comparison != Comparison::is_not &&
            condition.comparison != Comparison::equal && condition.comparison != Comparison::not_equal;
        bool negate =
            condition.comparison == Comparison::is_not || condition.comparison == Comparison::not_equal;
        if (type.numeric()) {
            auto left = parse_number(value);
            auto right = parse_number(condition.value.text);
            if (!right)
                throw DiagnosticError(make("rules.value-type-mismatch", condition.value.span,
                                           "'" + condition.value.text + "' is not a number, but '$" +
                                               condition.variable.name + "' is " + to_string(type),
                                           condition.variable.name));
            if (!left) return false;
            switch (condition.comparison) {
                case Comparison::less: return *left < *right;
                case Comparison::less_equal: return *left <= *right;
                case Comparison::greater: return *left > *right;
                case Comparison::greater_equal: return *left >= *right;
                case Comparison::is:
                case Comparison::equal: return *left == *right;
                case Comparison::is_not:
                case Comparison::not_equal: return *left != *right;
            }
            return false;
        }
        if (ordering)
            throw DiagnosticError(make("rules.bad-comparison", condition.span,
                                       std::string("'") + to_string(condition.comparison) +
                                           "' needs a number, but '$" + condition.variable.name + "' is " +
                                           to_string(type),
                                       condition.variable.name));
        bool equal = type.kind == ValueType::Kind::boolean ? to_lower(value) == to_lower(condition.value.text)
                                                           : value == condition.value.text;
        return equal != negate;
    }

    [[nodiscard]] std::string resolve(const Argument& argument) const {
        if (argument.kind == Argument::Kind::constant) return argument.constant;
        const std::string& name = argument.parameter.name;
        if (auto it = values_.find(name); it != values_.end()) return it->second;
        if (auto it = bindings_.find(name); it != bindings_.end()) return it->second;
        Diagnostic d =
            make("rules.unbound-parameter", argument.parameter.span,
                 "'$" + name + "' is neither a variable with a value nor bound in the plan context", name);
        if (!bindings_.empty()) {
            std::string known;
            for (const auto& [key, object] : bindings_) known += (known.empty() ? "" : ", ") + key;
            d.notes.push_back("bound parameters: " + known);
        }
        throw DiagnosticError(std::move(d));
    }

    [[nodiscard]] double number(const Argument& argument) const {
        std::string text = resolve(argument);
        auto value = parse_number(text);
        if (!value)
            throw DiagnosticError(make(
                "rules.not-a-number", argument.span, "numeric effect value '" + text + "' is not a number",
                argument.kind == Argument::Kind::parameter ? argument.parameter.name : text));
        return *value;
    }

private:
    const Catalogue& catalogue_;
    const std::map<std::string, std::string>& values_;
    const std::map<std::string, std::string>& bindings_;
};

}  // namespace

Result<Observation> observe(const RuleSet& rules, const VariableValue& update, const Catalogue& catalogue,
                            const Environment& environment) {
    const VariableSpec* spec = catalogue.find_variable(update.name);
    if (!spec) {
        std::vector<std::string> names;
        for (const auto& v : catalogue.variables) names.push_back(v.name);
        Diagnostic d = make("rules.unknown-variable", SourceSpan{}, "unknown variable '" + update.name + "'",
                            update.name);
        if (auto near = closest_match(update.name, names); !near.empty())
            d.notes.push_back("did you mean '" + near + "'?");
        return Result<Observation>(std::move(d));
    }
    if (!value_fits(spec->type, update.value)) {
        Diagnostic d =
            make("rules.value-type-mismatch", spec->span,
                 "value '" + update.value + "' of '" + update.name + "' is not a " + to_string(spec->type),
                 update.name);
        return Result<Observation>(std::move(d));
    }
    Observation observation;
    if (environment.only_on_change && spec->reporting == Reporting::level) {
        auto previous = environment.variables.find(update.name);
        if (previous != environment.variables.end() && previous->second == update.value) return observation;
    }
    std::map<std::string, std::string> values = environment.variables;
    values[update.name] = update.value;
    Evaluator evaluator(catalogue, values, environment.bindings);
    try {
        for (std::size_t i = 0; i < rules.low_to_high.size(); ++i) {
            const LowToHighRule& rule = rules.low_to_high[i];
            bool mentions = std::any_of(rule.conditions.begin(), rule.conditions.end(),
                                        [&](const auto& c) { return c.variable.name == update.name; });
            if (!mentions) continue;
            bool fires = true;
            for (const auto& condition : rule.conditions)
                if (!evaluator.holds(condition)) {
                    fires = false;
                    break;
                }
            if (!fires) continue;
            observation.fired.push_back(i);
            for (const Effect& effect : rule.effects) {
                std::vector<std::string> args;
                for (const auto& arg : effect.args) args.push_back(evaluator.resolve(arg));
                if (!effect.numeric()) {
                    observation.facts.push_back({effect.kind == EffectKind::add, effect.name, std::move(args),
                                                 effect.effective_target()});
                    continue;
                }
                double value = effect.value ? evaluator.number(*effect.value) : 0.0;
                observation.functions.push_back(
                    {effect.kind, effect.name, std::move(args), value, effect.effective_target()});
            }
        }
    } catch (const DiagnosticError& error) {
        return Result<Observation>(error.diagnostic());
    }
    return observation;
}

}  // namespace optio::rules
