// The planner interface: one call from a lifted task to a typed, validated plan.
//
//   Planner            interface: plan(domain, problem, options) -> PlanResult
//   EmbeddedPlanner    grounding + heuristic search inside this process
//   ExternalPlanner    any PDDL planner binary, driven by a command template
//                      "{domain} {problem} {plan}"; the plan is read from the
//                      {plan} file (IPC format) or from stdout (IPC lines or
//                      FF's "step 0: MOVE A B" listing); time and memory
//                      limits enforced with setrlimit and SIGKILL.
//
// Every returned plan has been checked with pddl::validate_plan (PlanStatus
// planner_error if a planner returns a plan the validator rejects).
//
// Replanning (for the executor): ground once, then plan from any state.
//
//   auto replanner = Replanner::create(domain, problem, options);   // grounds
//   PlanResult r = replanner->plan_from(atoms, fluents);            // problem's goal
//   PlanResult r2 = replanner->plan_from(atoms, fluents, GoalSpec{...});  // new goal
//
//   - `atoms` lists the fluent atoms that are true (closed world); with
//     StateAtoms::fluent (the default) atoms of static predicates may be
//     omitted: they keep their initial truth. With StateAtoms::complete (the
//     executor's belief) `atoms` is the whole state: a static atom true in the
//     grounding and not listed is false. The first time that happens for a
//     predicate, the same problem is ground again with that predicate as
//     fluent facts (GroundingOptions::fluent_predicates), and its atoms are
//     part of the state from then on: later deletions, and atoms added back,
//     need no grounding.
//   - `fluents` gives numeric values; functions not listed keep the problem's
//     initial values.
//   - Re-grounding happens only when the state or goal leaves the grounded
//     universe: a true fluent atom that grounding found unreachable, a static
//     atom that was false in the initial state, a static function with a new
//     value, or a numeric goal on a function the search does not track. Then
//     the task is re-grounded from that state (and goal) once, and kept for
//     the next calls. statistics().regroundings counts these and the
//     groundings that make a static predicate fluent (above).
//   - The Domain passed to create() must outlive the Replanner.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/result.h"
#include "pddl/ast.h"
#include "pddl/plan.h"
#include "planner/search.h"
#include "planner/task.h"

namespace optio::planner {

enum class PlanStatus {
    solved,
    unsolvable,
    no_plan_found,
    time_limit,
    memory_limit,
    input_error,
    planner_error
};

[[nodiscard]] const char* to_string(PlanStatus status);

struct PlanStatistics {
    std::size_t facts = 0;
    std::size_t actions = 0;
    std::size_t numeric_variables = 0;
    std::size_t axioms = 0;  // ground axioms (derived predicates, compiled conditions)
    double grounding_seconds = 0.0;
    double search_seconds = 0.0;
    double total_seconds = 0.0;
    std::uint64_t expansions = 0;
    std::uint64_t evaluations = 0;
    std::uint64_t generated = 0;
    std::size_t peak_memory_mb = 0;
    std::size_t regroundings = 0;    // Replanner only
    std::optional<int> exit_status;  // ExternalPlanner: the process's exit status
    std::optional<int> signal;       // ExternalPlanner: the signal that ended it
    std::string planner_stderr;      // ExternalPlanner: tail of its stderr
};

struct PlanOptions {
    SearchAlgorithm algorithm = SearchAlgorithm::gbfs;
    double weight = 5.0;
    std::optional<double> time_limit_seconds;
    std::size_t memory_limit_mb = 0;        // 0 = none
    std::optional<double> anytime_seconds;  // keep improving the first plan for this long
    bool validate = true;
    // A person reads and a robot executes the plan, so on small tasks (the size
    // of drawn use cases) a plan found by ehc/gbfs/wastar is shortened with a
    // bounded A* (h_max) search: the result is then the shortest plan. The
    // budget counts expansions, not seconds, so the outcome stays deterministic.
    bool shorten_small_tasks = true;
    // At every size, ehc/gbfs/wastar plans then go through plan improvement
    // (plan_improvement.h: shortcuts and action elimination, bounded by work,
    // not seconds): no detour that one step replaces, no step that can be left out.
    bool improve_plans = true;
};

// Tasks with at most this many ground actions and axioms are shortened (PlanOptions::shorten_small_tasks).
inline constexpr std::size_t SHORTEN_MAX_ACTIONS = 2000;
// A* expansions allowed for shortening; past that the first plan is kept. The
// budget shrinks with the task (50,000 expansions x actions in all, see
// planner.cpp): 1,500 on a 32-action use case, 25 at 2000 actions.
inline constexpr std::uint64_t SHORTEN_MAX_EXPANSIONS = 20000;

struct PlanResult {
    PlanStatus status = PlanStatus::planner_error;
    std::optional<pddl::Plan> plan;
    double cost = 0.0;  // metric value (validator), else plan length
    PlanStatistics statistics;
    DiagnosticList diagnostics;
};

class Planner {
public:
    virtual ~Planner() = default;
    [[nodiscard]] virtual std::string name() const = 0;
    [[nodiscard]] virtual PlanResult plan(const pddl::Domain& domain, const pddl::Problem& problem,
                                          const PlanOptions& options) = 0;
};

class EmbeddedPlanner final : public Planner {
public:
    [[nodiscard]] std::string name() const override { return "embedded"; }
    [[nodiscard]] PlanResult plan(const pddl::Domain& domain, const pddl::Problem& problem,
                                  const PlanOptions& options) override;
};

struct ExternalPlannerConfig {
    std::string command;                     // e.g. "ff -o {domain} -f {problem}"; run with /bin/sh -c
    std::optional<std::string> domain_file;  // use these files as they are, else write the model
    std::optional<std::string> problem_file;
    std::string work_directory;  // "" = a fresh directory under $TMPDIR
};

class ExternalPlanner final : public Planner {
public:
    explicit ExternalPlanner(ExternalPlannerConfig config) : config_(std::move(config)) {}
    [[nodiscard]] std::string name() const override { return "external"; }
    [[nodiscard]] PlanResult plan(const pddl::Domain& domain, const pddl::Problem& problem,
                                  const PlanOptions& options) override;

private:
    ExternalPlannerConfig config_;
};

// A numeric goal "(comparator (function args) value)".
struct NumericGoal {
    pddl::FunctionId function;
    std::vector<pddl::ObjectId> args;
    pddl::Comparator comparator = pddl::Comparator::greater_equal;
    double value = 0.0;
};

struct GoalSpec {
    std::vector<pddl::GroundAtom> atoms;    // must be true
    std::vector<pddl::GroundAtom> negated;  // must be false
    std::vector<NumericGoal> numeric;
};

// `goal` as one conjunction added to `problem`'s formulas, after `first` when
// valid (a problem's own goal kept beside goals added at run time).
[[nodiscard]] pddl::ConditionId add_goal_conjunction(pddl::Problem& problem, const GoalSpec& goal,
                                                     pddl::ConditionId first = {});

// Internal to replanner.cpp: the grounded universe as hashed lookup tables.
struct ReplanState;

// What Replanner::plan_from's `atoms` lists.
enum class StateAtoms {
    fluent,    // the true fluent atoms; an unlisted static atom keeps its initial truth
    complete,  // every true atom, static ones too: an unlisted atom is false
};

class Replanner {
public:
    // `observed`: predicates that no action changes but the world may (the
    // executor's low-to-high rules set them); they are ground as fluent facts
    // from the start, so their changes never need a grounding.
    [[nodiscard]] static Result<Replanner> create(const pddl::Domain& domain, const pddl::Problem& problem,
                                                  PlanOptions options = {},
                                                  std::vector<pddl::PredicateId> observed = {});
    [[nodiscard]] PlanResult plan_from(const std::vector<pddl::GroundAtom>& atoms,
                                       const std::vector<pddl::FluentValue>& fluents,
                                       const std::optional<GoalSpec>& goal = std::nullopt,
                                       StateAtoms listed = StateAtoms::fluent);
    [[nodiscard]] const GroundTask& task() const { return *task_; }
    [[nodiscard]] std::size_t regroundings() const { return regroundings_; }
    // How often the search's goal-dependent parts were built: once per
    // grounding and goal, not once per replan.
    [[nodiscard]] std::size_t preparations() const { return preparations_; }
    void set_options(const PlanOptions& options) { options_ = options; }

private:
    // Grounds `problem` (static predicates in promoted_ as fluents) and makes it the task.
    bool reground(pddl::Problem problem, std::optional<std::chrono::steady_clock::time_point> deadline,
                  PlanResult& result);

    Replanner(const pddl::Domain& domain, pddl::Problem problem, PlanOptions options)
        : domain_(&domain), problem_(std::move(problem)), options_(options) {}

    const pddl::Domain* domain_;
    pddl::Problem problem_;
    PlanOptions options_;
    std::unique_ptr<GroundTask> task_;
    std::shared_ptr<ReplanState> state_;        // rebuilt with task_
    std::shared_ptr<PreparedSearch> prepared_;  // for task_ and the last goal; reset with task_
    // Static predicates whose atoms a complete state changed: ground as fluents from then on.
    std::vector<pddl::PredicateId> promoted_;
    std::size_t regroundings_ = 0;
    std::size_t preparations_ = 0;
};

// Converts a search plan to a typed plan (artificial goal actions dropped).
[[nodiscard]] pddl::Plan to_plan(const GroundTask& task, const std::vector<OperatorId>& operators);

}  // namespace optio::planner
