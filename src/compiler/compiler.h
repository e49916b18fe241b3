// The use case compiler: a drawing (usecase::UseCase) and a robot
// (usecase::RobotProfile) become a Bundle: a PDDL 2.1 domain, one problem per
// use case problem, the translation rules, and a manifest mapping every PDDL
// element back to the states and edges it came from (docs/compiler.md).
//
// Semantics, as in the paper:
//  - an edge's preconditions are the facts (and numeric conditions) of the
//    state it leaves; its effects are the changes set on the edge (or the
//    difference between its states, usecase::effective_changes);
//  - its parameters are the non-fixed objects involved, those the edge's
//    `parameters` list first, then in order of first appearance (source
//    facts, conditions, added, deleted, numeric changes),
//    named after their types (?point1, ?point2, ?patient1); fixed objects
//    stay constants;
//  - edges sharing an action name compile to one PDDL action when they derive
//    the same schema, each keeping its argument binding; otherwise
//    compiler.conflicting-schema names both edges;
//  - every exogenous event is a negative precondition of every nominal action
//    (universally quantified when the event has parameters); handler actions
//    (leaving a state that holds the event) do not get it;
//  - the actions leaving a checkpoint state mark it reached with a generated
//    fact (checkpoint_<state>); for each checkpoint event and checkpoint a
//    recovery action clears the event and deletes the facts added downstream
//    of the checkpoint, so the nominal flow restarts there;
//  - :requirements are declared from what is used.
// Diagnostics (beyond usecase validation and the rule checker):
// compiler.conflicting-schema, compiler.unreachable-goal,
// compiler.action-never-applies, compiler.missing-rule, compiler.rule-arity,
// compiler.checkpoint-shared-action, compiler.fallback-numeric-goal.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/result.h"
#include "pddl/ast.h"
#include "rules/ast.h"
#include "usecase/problem_extension.h"
#include "usecase/robot_profile.h"
#include "usecase/use_case.h"

namespace optio::compiler {

enum class ActionKind { nominal, handler, recovery };
[[nodiscard]] const char* to_string(ActionKind kind);

// One edge compiled into an action: the objects its parameters stand for.
struct EdgeBinding {
    usecase::EdgeId edge;
    usecase::StateId source;
    usecase::StateId target;
    std::vector<std::string> arguments;  // one object per action parameter
};

// Where a precondition or an effect of a PDDL action came from.
struct ElementOrigin {
    std::string pddl;    // lifted text, e.g. "(robot_at ?point1)"
    std::string origin;  // "state:at_base", "edge:go_hall", "event:call_cancelled", "checkpoint:in_room"
};

struct ActionOrigin {
    std::string action;  // PDDL name
    ActionKind kind = ActionKind::nominal;
    std::vector<std::pair<std::string, std::string>> parameters;  // ("?point1", "point")
    std::vector<EdgeBinding> edges;                               // empty for recovery actions
    usecase::StateId checkpoint;                                  // recovery actions
    std::string event;                                            // recovery actions
    bool bookkeeping = false;  // every edge says `bookkeeping: true`: sends nothing, needs no rule
    std::vector<ElementOrigin> preconditions;
    std::vector<ElementOrigin> effects;
};

struct PredicateOrigin {
    std::string predicate;
    bool generated = false;                // checkpoint facts
    std::vector<usecase::StateId> states;  // states whose facts use it
    std::vector<usecase::EdgeId> edges;    // edges whose changes use it
    std::string event;                     // the event it is, if any
};

struct SourceFile {
    std::string role;  // "use case", "LowActions.csv", ...
    std::string path;
    std::string hash;  // "sha256:<64 hex digits>" (see bundle.h)
};

struct Manifest {
    std::string optio_version;
    std::string use_case;
    std::string robot;
    std::vector<SourceFile> sources;
    std::vector<ActionOrigin> actions;  // in domain order
    std::vector<PredicateOrigin> predicates;
    std::vector<std::pair<std::string, std::string>> problems;  // (problem name, file name)
    std::vector<std::string> fallback;                          // goal facts, then numeric goals, PDDL text

    [[nodiscard]] const ActionOrigin* find_action(std::string_view name) const;
    // The edge a plan step came from: the edge whose binding equals `args`
    // (object names), else the action's first edge; nullptr for generated actions.
    [[nodiscard]] const EdgeBinding* edge_for(std::string_view action,
                                              const std::vector<std::string>& args) const;
};

struct CompiledProblem {
    std::string name;
    std::string file;  // "problem-<name>.pddl"
    pddl::Problem problem;
};

struct Bundle {
    pddl::Domain domain;
    std::vector<CompiledProblem> problems;
    // Fallback goals, valid for every problem (all problems share the use case's objects).
    std::vector<pddl::GroundAtom> fallback;
    // Numeric fallback goals, each a function against a number ("(>= (battery_level) 20)").
    std::vector<usecase::NumericCondition> fallback_conditions;
    rules::RuleSet high_to_low;
    rules::RuleSet low_to_high;
    Manifest manifest;
    DiagnosticList diagnostics;  // warnings and infos of a successful compilation

    [[nodiscard]] const CompiledProblem* find_problem(std::string_view name) const;
};

struct Options {
    bool reachability = true;      // relaxed-reachability diagnostics
    bool unused_catalogue = true;  // profile.unused-* infos
    // Objects, initial facts and goals added to one problem before the use
    // case is checked and compiled (missions with parameters).
    usecase::ProblemExtension extension;
};

// `robot` may be null: the robot checks are skipped with a warning
// (compiler.no-robot). Errors (from validation, rules or compilation) give a
// Result without value.
[[nodiscard]] Result<Bundle> compile(const usecase::UseCase& use_case, const usecase::RobotProfile* robot,
                                     const Options& options = {});

// Reads the use case file and its robot (by default `<dir of file>/../robots/<robot>`),
// validates and compiles. Diagnostics of every stage are gathered.
[[nodiscard]] Result<Bundle> compile_file(const std::string& use_case_path, const std::string& robot_dir = "",
                                          const Options& options = {});

}  // namespace optio::compiler
