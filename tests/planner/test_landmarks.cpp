// Landmark generation (RHW back-chaining) and LAMA's lm-count on hand-made tasks.
#include <algorithm>
#include <optional>
#include <set>

#include <gtest/gtest.h>

#include "planner/grounding.h"
#include "planner/landmarks.h"
#include "support.h"

namespace optio::planner {
namespace {

using testing::load_fixture;

struct Grounded {
    testing::Loaded loaded;
    GroundTask task;
};

Grounded ground_fixture(const std::string& stem, const std::string& problem = "") {
    auto t = load_fixture(stem, problem);
    Result<GroundTask> g = ground(t.domain, t.problem);
    if (!g.ok()) throw std::runtime_error(format_diagnostics(g.diagnostics()));
    GroundTask task = std::move(g).value();
    return {std::move(t), std::move(task)};
}

// "(at b)" / "(holding k1)|(holding k2)" names, for readable expectations.
std::string name(const Grounded& g, const Landmark& l) {
    std::string out;
    for (FactId f : l.facts) {
        if (!out.empty()) out += "|";
        out += g.task.fact_name(f, g.loaded.domain, g.loaded.problem);
    }
    return out;
}

std::set<std::string> names(const Grounded& g, const LandmarkGraph& graph) {
    std::set<std::string> out;
    for (const Landmark& l : graph.landmarks) out.insert(name(g, l));
    return out;
}

std::set<std::pair<std::string, std::string>> orderings(const Grounded& g, const LandmarkGraph& graph) {
    std::set<std::pair<std::string, std::string>> out;
    for (const Landmark& l : graph.landmarks)
        for (LandmarkId p : l.parents) out.emplace(name(g, graph.landmarks[p.index()]), name(g, l));
    return out;
}

FactId fact(const Grounded& g, const std::string& wanted) {
    for (std::size_t i = 0; i < g.task.fact_count(); ++i)
        if (g.task.fact_name(FactId(i), g.loaded.domain, g.loaded.problem) == wanted) return FactId(i);
    throw std::runtime_error("no fact " + wanted);
}

OperatorId action(const Grounded& g, const std::string& schema, const std::vector<std::string>& args) {
    for (std::size_t i = 0; i < g.task.actions.size(); ++i) {
        const GroundAction& a = g.task.actions[i];
        if (a.artificial() || g.loaded.domain.action(a.schema).name != schema) continue;
        std::vector<std::string> got;
        for (pddl::ObjectId o : a.args) got.push_back(g.loaded.problem.object(o).name);
        if (got == args) return OperatorId(i);
    }
    throw std::runtime_error("no action " + schema);
}

TEST(Landmarks, BackChainingFindsFactsDisjunctionsAndOrderings) {
    Grounded g = ground_fixture("keys");
    const State init = initial_state(g.task);
    LandmarkGraph graph = find_landmarks(g.task, init, g.task.goal);
    // (at c) needs (at b) and (open); (open) needs (at b) and one of the keys;
    // (at b) is first reached from (at a). The other move into b (from c) is
    // not a first achiever, so nothing else is shared.
    EXPECT_EQ(names(g, graph),
              (std::set<std::string>{"(at c)", "(open)", "(at b)", "(at a)", "(holding k1)|(holding k2)"}));
    EXPECT_EQ(orderings(g, graph), (std::set<std::pair<std::string, std::string>>{
                                       {"(at b)", "(at c)"},
                                       {"(open)", "(at c)"},
                                       {"(at b)", "(open)"},
                                       {"(holding k1)|(holding k2)", "(open)"},
                                       {"(at a)", "(at b)"},
                                   }));
    EXPECT_FALSE(graph.unsolvable);
    EXPECT_TRUE(graph.complete);
    const Landmark* goal = graph.find(fact(g, "(at c)"));
    ASSERT_NE(goal, nullptr);
    EXPECT_TRUE(goal->goal);
    EXPECT_FALSE(goal->initially_true);
    EXPECT_EQ(goal->achievers, (std::vector<OperatorId>{action(g, "pass", {"b", "c"})}));
    const Landmark* start = graph.find(fact(g, "(at a)"));
    ASSERT_NE(start, nullptr);
    EXPECT_TRUE(start->initially_true);
    const Landmark* keys = graph.find({fact(g, "(holding k2)"), fact(g, "(holding k1)")});
    ASSERT_NE(keys, nullptr);
    EXPECT_TRUE(keys->disjunctive());
}

TEST(Landmarks, WithoutDisjunctionsOnlyFactLandmarksRemain) {
    Grounded g = ground_fixture("keys");
    LandmarkOptions options;
    options.disjunctive = false;
    LandmarkGraph graph = find_landmarks(g.task, initial_state(g.task), g.task.goal, options);
    EXPECT_EQ(names(g, graph), (std::set<std::string>{"(at c)", "(open)", "(at b)", "(at a)"}));
}

TEST(Landmarks, DependOnTheStateTheyAreComputedFrom) {
    // Holding k1 in b already: (at b) holds, so it is not back-chained, and
    // the key disjunction is true at the start (it is no landmark to reach).
    Grounded g = ground_fixture("keys");
    State s = initial_state(g.task);
    s.clear(fact(g, "(at a)"));
    s.set(fact(g, "(at b)"));
    s.clear(fact(g, "(key-at k1 a)"));
    s.set(fact(g, "(holding k1)"));
    LandmarkGraph graph = find_landmarks(g.task, s, g.task.goal);
    EXPECT_EQ(names(g, graph), (std::set<std::string>{"(at c)", "(open)", "(at b)"}));
}

TEST(Landmarks, GenerationIsDeterministic) {
    Grounded g = ground_fixture("keys");
    LandmarkGraph a = find_landmarks(g.task, initial_state(g.task), g.task.goal);
    LandmarkGraph b = find_landmarks(g.task, initial_state(g.task), g.task.goal);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a.landmarks[i].facts, b.landmarks[i].facts);
        EXPECT_EQ(a.landmarks[i].parents, b.landmarks[i].parents);
    }
}

// Walks one path of a fixture's task and keeps lm-count's status along it.
class CountFixture : public ::testing::Test {
protected:
    // Grounds the fixture and returns lm-count in its initial node.
    double begin(const std::string& stem, const std::string& problem = "") {
        g_.emplace(ground_fixture(stem, problem));
        state_ = initial_state(g_->task);
        graph_.emplace(find_landmarks(g_->task, state_, g_->task.goal));
        h_.emplace(g_->task, *graph_);
        status_.assign(h_->words(), 0);
        h_->initial_status(state_, status_.data());
        return h_->value(status_.data());
    }
    // Applies the action to the current node and returns the new lm-count value.
    double step(const std::string& schema, const std::vector<std::string>& args) {
        const OperatorId op = action(*g_, schema, args);
        const GroundAction& a = g_->task.actions[op.index()];
        EXPECT_TRUE(applicable(a, state_));
        const State parent = state_;
        state_ = successor(a, state_);
        std::vector<std::uint64_t> next(h_->words());
        h_->progress(status_.data(), parent, state_, next.data());
        status_ = next;
        return h_->value(status_.data());
    }
    // Future bits follow the past bits (landmarks.h).
    bool future(const std::string& f) const {
        const Landmark* l = graph_->find(fact(*g_, f));
        const auto i = static_cast<std::size_t>(l - graph_->landmarks.data());
        return (status_[h_->words() / 2 + i / 64] >> (i % 64)) & 1u;
    }
    std::optional<Grounded> g_;
    State state_;
    std::optional<LandmarkGraph> graph_;
    std::optional<LandmarkCount> h_;
    std::vector<std::uint64_t> status_;
};

class LandmarkCountTest : public CountFixture {
protected:
    double start(const std::string& problem = "") { return begin("keys", problem); }
};

TEST_F(LandmarkCountTest, CountsLandmarksNotYetReachedAlongThePath) {
    EXPECT_EQ(start(), 4.0);  // five landmarks, (at a) accepted
    // (at a) is false now, but its only child (at b) is accepted: not required again.
    EXPECT_EQ(step("move", {"a", "b"}), 3.0);
    EXPECT_EQ(step("pick", {"k2", "b"}), 2.0);
    EXPECT_EQ(step("unlock", {"k2", "b", "c"}), 1.0);
    EXPECT_EQ(step("pass", {"b", "c"}), 0.0);
    EXPECT_TRUE(is_goal(g_->task, state_));
}

TEST_F(LandmarkCountTest, AcceptedGoalsMadeFalseAreRequiredAgain) {
    EXPECT_EQ(start("problem_ok_keys_goal_again.pddl"), 4.0);  // 6 landmarks, (at a) and (key-at k2 b) true
    ASSERT_NE(graph_->find(fact(*g_, "(key-at k2 b)")), nullptr);
    EXPECT_EQ(step("move", {"a", "b"}), 3.0);
    // Picking k2 accepts the key disjunction but makes the goal (key-at k2 b) false: required again.
    EXPECT_EQ(step("pick", {"k2", "b"}), 3.0);
}

TEST_F(LandmarkCountTest, ParentOfAnUnreachedLandmarkIsRequiredAgain) {
    start();
    step("move", {"a", "b"});
    step("pick", {"k2", "b"});
    // Back in a: (at b) is accepted but false, and (open) and (at c) need it
    // first: required again, so the count goes up by one.
    EXPECT_EQ(step("move", {"b", "a"}), 3.0);
    std::vector<OperatorId> preferred;
    h_->preferred(status_.data(), state_, {action(*g_, "move", {"a", "b"}), action(*g_, "pick", {"k1", "a"})},
                  preferred);
    // Moving to b re-achieves a required landmark; picking k1 does not (the disjunction is accepted).
    EXPECT_EQ(preferred, (std::vector<OperatorId>{action(*g_, "move", {"a", "b"})}));
}

TEST(NaturalOrderings, WhatCannotBeReachedWithoutALandmarkComesAfterIt) {
    // (at c) is unreachable without a key in hand, though it needs the key only through (open).
    const Grounded g = ground_fixture("keys");
    const LandmarkGraph graph = find_landmarks(g.task, initial_state(g.task), g.task.goal);
    const Landmark* at_c = graph.find(fact(g, "(at c)"));
    const Landmark* key = graph.find({fact(g, "(holding k1)"), fact(g, "(holding k2)")});
    ASSERT_NE(at_c, nullptr);
    ASSERT_NE(key, nullptr);
    std::set<std::string> natural;
    for (LandmarkId p : at_c->natural_parents) natural.insert(name(g, graph.landmarks[p.index()]));
    EXPECT_EQ(natural, (std::set<std::string>{"(holding k1)|(holding k2)"}));
    // Greedy-necessary orderings are not repeated as natural ones.
    const Landmark* open = graph.find(fact(g, "(open)"));
    ASSERT_NE(open, nullptr);
    for (LandmarkId p : open->natural_parents) EXPECT_NE(name(g, graph.landmarks[p.index()]), "(at b)");
}

TEST(ReasonableOrderings, TheLowerGoalComesFirstInATower) {
    const Grounded g = ground_fixture("blocks");
    const LandmarkGraph graph = find_landmarks(g.task, initial_state(g.task), g.task.goal);
    const Landmark* ab = graph.find(fact(g, "(on a b)"));
    const Landmark* bc = graph.find(fact(g, "(on b c)"));
    ASSERT_NE(ab, nullptr);
    ASSERT_NE(bc, nullptr);
    auto before = [&](const Landmark* first, const Landmark* then) {
        const LandmarkId id(static_cast<std::size_t>(first - graph.landmarks.data()));
        return std::find(then->reasonable_parents.begin(), then->reasonable_parents.end(), id) !=
               then->reasonable_parents.end();
    };
    // Stacking a on b first, b would have to be freed again to go onto c.
    EXPECT_TRUE(before(bc, ab));
    EXPECT_FALSE(before(ab, bc));
    EXPECT_GT(graph.reasonable_ordering_count(), 0u);

    LandmarkOptions without;
    without.reasonable_orderings = false;
    EXPECT_EQ(find_landmarks(g.task, initial_state(g.task), g.task.goal, without).reasonable_ordering_count(),
              0u);
}

class TowerCountTest : public CountFixture {
protected:
    void SetUp() override { begin("blocks"); }
};

TEST_F(TowerCountTest, AGoalReachedTooEarlyStaysFutureUntilMadeTrueAgain) {
    step("pick-up", {"a"});
    step("stack", {"a", "b"});
    // True, but (on b c) is not reached yet: it will have to come off again.
    EXPECT_TRUE(state_.has(fact(*g_, "(on a b)")));
    EXPECT_TRUE(future("(on a b)"));
    step("unstack", {"a", "b"});
    step("put-down", {"a"});
    step("pick-up", {"b"});
    step("stack", {"b", "c"});
    EXPECT_FALSE(future("(on b c)"));
    EXPECT_TRUE(future("(on a b)"));
    step("pick-up", {"a"});
    step("stack", {"a", "b"});
    EXPECT_FALSE(future("(on a b)"));
    EXPECT_TRUE(is_goal(g_->task, state_));
    EXPECT_EQ(h_->value(status_.data()), 0.0);
}

TEST_F(TowerCountTest, TheRightOrderNeverCountsAGoalTwice) {
    step("pick-up", {"b"});
    step("stack", {"b", "c"});
    EXPECT_FALSE(future("(on b c)"));
    step("pick-up", {"a"});
    step("stack", {"a", "b"});
    EXPECT_EQ(h_->value(status_.data()), 0.0);
}

}  // namespace
}  // namespace optio::planner
