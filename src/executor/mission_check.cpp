#include <algorithm>

#include "core/text.h"
#include "executor/mission.h"

namespace optio::executor {

DiagnosticList check_mission(const Mission& mission) {
    DiagnosticList diagnostics;
    if (!mission.domain) return diagnostics;
    for (const auto& action : mission.domain->actions) {
        if (mission.recovery_actions.count(action.name) != 0 ||
            mission.bookkeeping_actions.count(action.name) != 0)
            continue;
        const bool decomposed = std::any_of(mission.rules.high_to_low.begin(),
                                            mission.rules.high_to_low.end(), [&](const auto& rule) {
                                                return same_name(rule.action, action.name) &&
                                                       rule.parameters.size() == action.parameter_count;
                                            });
        if (decomposed) continue;
        SourceSpan span;
        span.file = mission.rules_source;
        Diagnostic& d =
            diagnostics.error("executor.missing-rule", span,
                              "action '" + action.name + "' has no high-to-low rule with " +
                                  std::to_string(action.parameter_count) + " parameter(s) in " +
                                  (mission.rules_source.empty() ? "the rules" : mission.rules_source) +
                                  ": the robot would be sent nothing for it while its effects are believed");
        d.element = action.name;
        d.notes.push_back(
            "add a rule for it, or mark its arrow `bookkeeping: true` in the use case if the robot "
            "has nothing to do for it");
    }
    return diagnostics;
}

}  // namespace optio::executor
