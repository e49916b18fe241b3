// Rules checked against what a robot can do (catalogue.h). Located at the
// rule element (file:line:col of the rules) or, for catalogue infos, at the
// CSV row. Codes:
//   errors   rules.unknown-low-action, rules.low-action-arity,
//            rules.unknown-speech-type, rules.unknown-animation,
//            rules.unknown-variable, rules.value-type-mismatch,
//            rules.bad-comparison, rules.unbound-parameter (with bindings)
//   warnings rules.shadowed-variant (same action, arity and conditions as an
//            earlier variant: it can never apply)
//   infos    profile.unused-low-action, profile.unused-variable,
//            profile.unused-speech-type, profile.unused-animation
// Speech and animation arguments built from parameters are only known at run
// time; when any exists, unused speech types / animations are not reported.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "rules/ast.h"
#include "rules/catalogue.h"

namespace optio::rules {

struct CheckOptions {
    bool report_unused = true;  // the infos above
    // The names the executor binds from the plan context (for example the
    // use case's parameter and type names: `patient`). When given, a `$name`
    // in a low-to-high effect that is neither a variable nor one of these is
    // an error, rules.unbound-parameter; when absent it is left to run time.
    std::optional<std::vector<std::string>> bindings;
};

[[nodiscard]] DiagnosticList check_rules(const RuleSet& rules, const Catalogue& catalogue,
                                         const CheckOptions& options = {});

}  // namespace optio::rules
