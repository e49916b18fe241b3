// A replan loop is caught: when the new plan fails at once, at the same step
// for the same reason as the last one, with nothing done or observed in
// between, replanning cannot help; the run stops at once with a reason naming
// the atom instead of spending its 25 replans on it.
#include <algorithm>

#include <gtest/gtest.h>

#include "planner/planner.h"
#include "support.h"

using namespace optio;
using namespace optio::executor;
using optio::executor::testing::UseCaseRun;

namespace {

// A planner that disagrees with the belief: it keeps the initial truth of
// static atoms (the embedded planner before it was given the whole belief).
class StaticBlindSource final : public PlanSource {
public:
    explicit StaticBlindSource(const Mission& mission)
        : replanner_(planner::Replanner::create(*mission.domain, *mission.problem).value()) {}
    PlanAttempt plan(const Belief& belief, const GoalSet& goals) override {
        ++calls;
        planner::GoalSpec goal{goals.positive, goals.negative, {}};
        const auto result =
            replanner_.plan_from(belief.facts(), belief.fluents(), goal, planner::StateAtoms::fluent);
        PlanAttempt attempt;
        attempt.status = result.plan ? PlanStatus::found : PlanStatus::unsolvable;
        if (result.plan) attempt.plan = *result.plan;
        return attempt;
    }
    [[nodiscard]] std::string describe() const override { return "static-blind planner"; }
    int calls = 0;

private:
    planner::Replanner replanner_;
};

}  // namespace

TEST(ReplanLoop, APlanThatFailsAgainForTheSameReasonStopsTheRunNamingTheAtom) {
    UseCaseRun run("search", "search-found-in-last-hall.yaml");
    StaticBlindSource blind(run.mission);
    Execution execution(run.mission, blind, *run.link, run.clock);
    std::vector<RunEvent> events;
    execution.subscribe([&](const RunEvent& event) { events.push_back(event); });
    const auto result = execution.run();

    ASSERT_EQ(result.status, RunStatus::failed) << result.reason;
    EXPECT_NE(result.reason.find("replan loop"), std::string::npos) << result.reason;
    EXPECT_NE(result.reason.find("(maybe_in resident07 hall_01)"), std::string::npos) << result.reason;
    EXPECT_EQ(result.replans, 2) << "stopped at the first repeat, not after 25 replans";
    EXPECT_EQ(blind.calls, 3);

    // The miss in hall_01 (as in test_static_atoms_observed.cpp), then the loop.
    const auto trace = optio::executor::testing::step_trace(events);
    const auto miss = std::find(trace.begin(), trace.end(), "observed -(maybe_in resident07 hall_01)");
    ASSERT_NE(miss, trace.end());
    const std::vector<std::string> after_the_miss(miss + 1, trace.end());
    const std::string stale = "(look_for hall_01 resident07): (maybe_in resident07 hall_01) does not hold";
    const std::vector<std::string> expected = {
        "(look_for hall_01 resident07)",
        "divergence: step 2 (call_person hall_01 resident07): (maybe_in resident07 hall_01) does not hold",
        "replan",
        "divergence: step 0 " + stale,
        "replan",
        "divergence: step 0 " + stale,
    };
    EXPECT_EQ(after_the_miss, expected);
    ASSERT_FALSE(events.empty());
    EXPECT_EQ(events.back().kind, EventKind::run_finished);
    EXPECT_EQ(events.back().reason, result.reason);
    const auto commands = optio::executor::testing::command_lines(events);
    EXPECT_EQ(std::count(commands.begin(), commands.end(), "detect_person()"), 1);
}

TEST(ReplanLoop, ARetriedCommandIsNoLoop) {
    // A command that fails twice with the same reason, then works: the CLARC
    // profile retries a move twice (the failure policy), so the same plan goes
    // on; nothing is taken for a loop.
    UseCaseRun run("announcer", "command-failures.yaml");
    const auto result = run.execution->run();
    ASSERT_EQ(result.status, RunStatus::goals_reached) << result.reason;
    EXPECT_EQ(result.replans, 0);
    const auto commands = optio::executor::testing::command_lines(run.events);
    EXPECT_EQ(std::count(commands.begin(), commands.end(), "move(\"hall_announce\")"), 3);
}
