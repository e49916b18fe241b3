#include "rules/checker.h"

#include <algorithm>
#include <set>

#include "core/text.h"

namespace optio::rules {

namespace {

class Checker {
public:
    Checker(const RuleSet& rules, const Catalogue& catalogue, const CheckOptions& options)
        : rules_(rules), catalogue_(catalogue), options_(options) {}

    DiagnosticList run() {
        for (std::size_t i = 0; i < rules_.high_to_low.size(); ++i) high_rule(i);
        for (const auto& rule : rules_.low_to_high) low_rule(rule);
        if (options_.report_unused) unused();
        return std::move(out_);
    }

private:
    Diagnostic& error(std::string code, const SourceSpan& span, std::string message,
                      const std::string& element) {
        Diagnostic& d = out_.error(std::move(code), span, std::move(message));
        d.element = element;
        return d;
    }
    static void suggest(Diagnostic& d, const std::string& name, const std::vector<std::string>& candidates) {
        std::string near = closest_match(name, candidates);
        if (!near.empty()) d.notes.push_back("did you mean '" + near + "'?");
    }

    void high_rule(std::size_t index) {
        const HighToLowRule& rule = rules_.high_to_low[index];
        for (std::size_t j = 0; j < index; ++j) {
            const HighToLowRule& earlier = rules_.high_to_low[j];
            if (to_lower(earlier.action) == to_lower(rule.action) &&
                earlier.parameters.size() == rule.parameters.size() &&
                earlier.conditions == rule.conditions) {
                Diagnostic& d = out_.warning(
                    "rules.shadowed-variant", rule.span,
                    "this variant of '" + rule.action +
                        "' has the same arity and conditions as an earlier one and never applies");
                d.element = rule.action;
                d.notes.push_back("the earlier variant is at " + earlier.span.to_string());
                break;
            }
        }
        for (const LowCall& call : rule.lows) low_call(rule, call);
    }

    void low_call(const HighToLowRule& rule, const LowCall& call) {
        const LowActionSpec* spec = catalogue_.find_low_action(call.name);
        if (!spec) {
            std::vector<std::string> names;
            for (const auto& a : catalogue_.low_actions) names.push_back(a.name);
            Diagnostic& d = error("rules.unknown-low-action", call.span,
                                  "the robot has no low-level action '" + call.name + "'", rule.action);
            suggest(d, call.name, names);
            return;
        }
        used_low_.insert(spec->name);
        if (call.args.size() != spec->parameters.size()) {
            std::string list;
            for (const auto& p : spec->parameters) list += (list.empty() ? "" : ", ") + p.name;
            Diagnostic& d = error("rules.low-action-arity", call.span,
                                  "'" + call.name + "' takes " + std::to_string(spec->parameters.size()) +
                                      " argument(s), given " + std::to_string(call.args.size()),
                                  rule.action);
            d.notes.push_back("declared as " + spec->name + "(" + list + ") at " + spec->span.to_string());
            return;
        }
        for (std::size_t a = 0; a < call.args.size(); ++a) {
            ParameterKind kind = spec->parameters[a].kind;
            if (kind == ParameterKind::text) continue;
            const Expression& expression = call.args[a];
            bool constant = std::all_of(expression.terms.begin(), expression.terms.end(),
                                        [](const Term& t) { return t.kind == Term::Kind::literal; });
            if (!constant) {
                (kind == ParameterKind::speech ? dynamic_speech_ : dynamic_animation_) = true;
                continue;
            }
            std::string value;
            for (const auto& term : expression.terms) value += term.literal.text;
            if (kind == ParameterKind::speech)
                speech_argument(rule, expression, value);
            else
                animation_argument(rule, expression, value);
        }
    }

    void speech_argument(const HighToLowRule& rule, const Expression& expression, const std::string& value) {
        if (catalogue_.has_speech_type(value)) {
            used_speech_.insert(value);
            return;
        }
        if (const SpeechEntry* entry = catalogue_.find_speech_id(value)) {
            used_speech_.insert(entry->type);
            return;
        }
        std::vector<std::string> types = catalogue_.speech_types();
        Diagnostic& d =
            error("rules.unknown-speech-type", expression.span,
                  "no speech of type (or with id) '" + value + "' in the Speech catalogue", rule.action);
        suggest(d, value, types);
        if (types.empty()) d.notes.push_back("the robot has no Speech catalogue");
    }

    void animation_argument(const HighToLowRule& rule, const Expression& expression,
                            const std::string& value) {
        if (catalogue_.find_animation(value)) {
            used_animations_.insert(value);
            return;
        }
        std::vector<std::string> names;
        for (const auto& a : catalogue_.animations) names.push_back(a.name);
        Diagnostic& d = error("rules.unknown-animation", expression.span,
                              "no animation '" + value + "' in the Animations catalogue", rule.action);
        suggest(d, value, names);
        if (names.empty()) d.notes.push_back("the robot has no Animations catalogue");
    }

    const VariableSpec* variable(const ParameterRef& ref, bool report) {
        const VariableSpec* spec = catalogue_.find_variable(ref.name);
        if (spec) {
            used_variables_.insert(spec->name);
        } else if (report) {
            std::vector<std::string> names;
            for (const auto& v : catalogue_.variables) names.push_back(v.name);
            Diagnostic& d = error("rules.unknown-variable", ref.span,
                                  "the robot has no variable '" + ref.name + "'", ref.name);
            suggest(d, ref.name, names);
        }
        return spec;
    }

    // A `$name` of an effect: a variable, else a plan-context binding (checked when known).
    const VariableSpec* binding(const ParameterRef& ref) {
        const VariableSpec* spec = variable(ref, false);
        if (spec || !options_.bindings) return spec;
        const auto& names = *options_.bindings;
        if (std::find(names.begin(), names.end(), ref.name) != names.end()) return nullptr;
        std::vector<std::string> candidates = names;
        for (const auto& v : catalogue_.variables) candidates.push_back(v.name);
        std::string message = "'";
        message += ref.sigil;
        message += ref.name;
        message += "' is neither a robot variable nor bound by the plan context";
        Diagnostic& d = error("rules.unbound-parameter", ref.span, std::move(message), ref.name);
        suggest(d, ref.name, candidates);
        return nullptr;
    }

    void low_rule(const LowToHighRule& rule) {
        for (const auto& condition : rule.conditions) {
            const VariableSpec* spec = variable(condition.variable, true);
            if (!spec) continue;
            const ValueType& type = spec->type;
            bool ordering = condition.comparison == Comparison::less ||
                            condition.comparison == Comparison::less_equal ||
                            condition.comparison == Comparison::greater ||
                            condition.comparison == Comparison::greater_equal;
            if (ordering && !type.numeric()) {
                Diagnostic& d = error("rules.bad-comparison", condition.span,
                                      std::string("'") + to_string(condition.comparison) +
                                          "' needs a number, but '" + spec->name + "' is " + to_string(type),
                                      spec->name);
                d.notes.push_back("use 'is' or 'is not' for bool, string and enum variables");
                continue;
            }
            bool fits = type.numeric() ? parse_number(condition.value.text).has_value()
                                       : value_fits(type, condition.value.text);
            if (!fits) {
                Diagnostic& d = error("rules.value-type-mismatch", condition.value.span,
                                      "'" + condition.value.text + "' is not a value of '" + spec->name +
                                          "' (" + to_string(type) + ")",
                                      spec->name);
                d.notes.push_back("declared at " + spec->span.to_string());
                if (type.kind == ValueType::Kind::enumeration)
                    suggest(d, condition.value.text, type.enumerators);
            }
        }
        for (const auto& effect : rule.effects) {
            for (const auto& arg : effect.args)
                if (arg.kind == Argument::Kind::parameter) binding(arg.parameter);
            if (!effect.value) continue;
            const Argument& value = *effect.value;
            if (value.kind == Argument::Kind::constant) {
                if (!parse_number(value.constant))
                    error("rules.value-type-mismatch", value.span,
                          std::string("'") + to_string(effect.kind) + "' needs a number, got '" +
                              value.constant + "'",
                          effect.name);
                continue;
            }
            const VariableSpec* spec = binding(value.parameter);
            if (spec && !spec->type.numeric())
                error("rules.value-type-mismatch", value.span,
                      std::string("'") + to_string(effect.kind) + "' needs a number, but '" + spec->name +
                          "' is " + to_string(spec->type),
                      effect.name);
        }
    }

    void unused() {
        for (const auto& action : catalogue_.low_actions)
            if (!used_low_.count(action.name))
                out_.info("profile.unused-low-action", action.span,
                          "low-level action '" + action.name + "' is not used by any rule")
                    .element = action.name;
        for (const auto& variable : catalogue_.variables)
            if (!used_variables_.count(variable.name))
                out_.info("profile.unused-variable", variable.span,
                          "variable '" + variable.name + "' is not read by any rule")
                    .element = variable.name;
        if (!dynamic_speech_) {
            std::set<std::string> reported;
            for (const auto& entry : catalogue_.speech)
                if (!used_speech_.count(entry.type) && reported.insert(entry.type).second)
                    out_.info("profile.unused-speech-type", entry.span,
                              "speech type '" + entry.type + "' is not used by any rule")
                        .element = entry.type;
        }
        if (!dynamic_animation_)
            for (const auto& animation : catalogue_.animations)
                if (!used_animations_.count(animation.name))
                    out_.info("profile.unused-animation", animation.span,
                              "animation '" + animation.name + "' is not used by any rule")
                        .element = animation.name;
    }

    const RuleSet& rules_;
    const Catalogue& catalogue_;
    const CheckOptions& options_;
    DiagnosticList out_;
    std::set<std::string> used_low_, used_variables_, used_speech_, used_animations_;
    bool dynamic_speech_ = false;
    bool dynamic_animation_ = false;
};

}  // namespace

DiagnosticList check_rules(const RuleSet& rules, const Catalogue& catalogue, const CheckOptions& options) {
    return Checker(rules, catalogue, options).run();
}

}  // namespace optio::rules
