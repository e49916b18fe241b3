// PlanSources backed by the planner module:
//  - ReplannerSource: the embedded planner's Replanner, grounded once when
//    made; every call plans from the belief (facts and fluents) with the same
//    ground task, towards the problem's goal or a GoalSet. Predicates that the
//    low-to-high rules add or delete are ground as fluent facts even where no
//    action changes them, so what the robot observes of them is state. The
//    belief is the whole state: when it contradicts the ground task otherwise
//    (a static atom or function changed) the task is re-grounded from it;
//  - ExternalSource: any PDDL planner binary; each call writes the belief as
//    a problem's initial state (an external planner cannot keep a ground task).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/result.h"
#include "executor/exclusion.h"
#include "executor/mission.h"
#include "executor/plan_source.h"
#include "planner/planner.h"

namespace optio::executor {

class ReplannerSource final : public PlanSource {
public:
    [[nodiscard]] static Result<std::unique_ptr<ReplannerSource>> create(const Mission& mission,
                                                                         planner::PlanOptions options = {});
    PlanAttempt plan(const Belief& belief, const GoalSet& goals) override;
    [[nodiscard]] std::string describe() const override { return "embedded planner"; }
    // Grounds again, once, with the exclusion compiled in.
    bool exclude(const pddl::PlanStep& step) override;
    [[nodiscard]] const planner::Replanner& replanner() const { return replanner_; }

private:
    ReplannerSource(const Mission& mission, planner::Replanner replanner, planner::PlanOptions options,
                    std::vector<pddl::PredicateId> observed)
        : domain_(mission.domain),
          problem_(mission.problem),
          options_(options),
          observed_(std::move(observed)),
          replanner_(std::move(replanner)) {}
    std::shared_ptr<const pddl::Domain> domain_;
    std::shared_ptr<const pddl::Problem> problem_;
    planner::PlanOptions options_;
    std::vector<pddl::PredicateId> observed_;  // predicates the low-to-high rules set (see create)
    std::vector<pddl::PlanStep> excluded_;
    ExcludedTask excluded_task_;  // owns the domain the replanner grounds once something is excluded
    planner::Replanner replanner_;
};

class ExternalSource final : public PlanSource {
public:
    ExternalSource(const Mission& mission, planner::ExternalPlannerConfig config,
                   planner::PlanOptions options = {});
    PlanAttempt plan(const Belief& belief, const GoalSet& goals) override;
    [[nodiscard]] std::string describe() const override;
    bool exclude(const pddl::PlanStep& step) override;

private:
    const Mission& mission_;
    std::vector<pddl::PlanStep> excluded_;
    ExcludedTask excluded_task_;
    planner::ExternalPlanner planner_;
    std::string command_;
    planner::PlanOptions options_;
};

// planner::PlanStatus -> executor::PlanStatus (input and planner errors are `error`).
[[nodiscard]] PlanStatus from_planner(planner::PlanStatus status);

// A copy of `problem` whose initial state is the belief and whose goal is `goals`.
[[nodiscard]] pddl::Problem problem_from(const Belief& belief, const GoalSet& goals);

}  // namespace optio::executor
