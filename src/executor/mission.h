// Mission: what a run needs to know about the use case, independent of where
// it came from (a compiled bundle, a use case compiled on the fly, a test).
#pragma once

#include <memory>
#include <optional>
#include <set>
#include <string>

#include "core/diagnostic.h"
#include "executor/plan_source.h"
#include "pddl/ast.h"
#include "rules/ast.h"
#include "rules/catalogue.h"
#include "usecase/robot_profile.h"

namespace optio::executor {

struct Mission {
    std::string use_case;  // name, for traces and history
    std::string problem_name;
    std::shared_ptr<const pddl::Domain> domain;
    std::shared_ptr<const pddl::Problem> problem;
    rules::RuleSet rules;  // high-to-low and low-to-high, together
    rules::Catalogue catalogue;
    usecase::LinkSettings link;                 // per-command timeouts
    std::optional<GoalSet> fallback;            // what to achieve when the goals cannot be
    std::set<std::string> recovery_actions;     // PDDL names of checkpoint recovery actions
    std::set<std::string> event_predicates;     // exogenous events (reported as such in divergences)
    std::set<std::string> bookkeeping_actions;  // PDDL names of actions that send nothing on purpose
    std::string rules_source;                   // where the high-to-low rules were written, for messages
};

// Errors that forbid starting a run of the mission: executor.missing-rule
// for an action (neither a checkpoint recovery nor bookkeeping) that no
// high-to-low rule of its name and arity decomposes. Located at rules_source,
// element = the action.
[[nodiscard]] DiagnosticList check_mission(const Mission& mission);

// The problem's goal as a GoalSet: literal lists when it is a conjunction of
// (negated) atoms, else the formula itself.
[[nodiscard]] GoalSet problem_goals(const pddl::Problem& problem);

}  // namespace optio::executor
