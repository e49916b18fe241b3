#include "rules/ast.h"

namespace optio::rules {

const char* to_string(Comparison comparison) {
    switch (comparison) {
        case Comparison::is: return "is";
        case Comparison::is_not: return "is not";
        case Comparison::less: return "<";
        case Comparison::less_equal: return "<=";
        case Comparison::greater: return ">";
        case Comparison::greater_equal: return ">=";
        case Comparison::equal: return "==";
        case Comparison::not_equal: return "!=";
    }
    return "is";
}

const char* to_string(Target target) {
    return target == Target::goal ? "goal_pddl" : "state_pddl";
}

const char* to_string(EffectKind kind) {
    switch (kind) {
        case EffectKind::add: return "add";
        case EffectKind::del: return "del";
        case EffectKind::set: return "set";
        case EffectKind::increase: return "increase";
        case EffectKind::decrease: return "decrease";
    }
    return "add";
}

}  // namespace optio::rules
