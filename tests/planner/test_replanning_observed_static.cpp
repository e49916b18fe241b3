// The replanner given complete states (the executor's belief) in which the
// world changed atoms that no action changes (static for the grounding): the
// first such change grounds the problem once more with that predicate as
// fluent facts; later changes to its atoms (deleted, added back) are changes
// of the state. Every plan equals the one a fresh grounding of the state
// gives (EmbeddedPlanner on the state as a problem's initial state).
#include <algorithm>

#include <gtest/gtest.h>

#include "support.h"

namespace optio::planner {
namespace {

using testing::atom;
using testing::load_fixture;
using testing::Loaded;

// The plan of a fresh grounding and search of `atoms` as the problem's initial state.
PlanResult fresh_plan(const Loaded& t, const std::vector<pddl::GroundAtom>& atoms) {
    pddl::Problem problem = t.problem;
    problem.init = atoms;
    EmbeddedPlanner planner;
    return planner.plan(t.domain, problem, PlanOptions{});
}

std::string text(const Loaded& t, const PlanResult& r) {
    if (!r.plan) return std::string("no plan: ") + to_string(r.status);
    std::string out;
    for (const pddl::PlanStep& s : r.plan->steps) {
        out += "(" + t.domain.action(s.action).name;
        for (pddl::ObjectId o : s.args) out += " " + t.problem.object(o).name;
        out += ") ";
    }
    return out;
}

// A complete state kept beside the replanner, changed as the world changes it.
class World {
public:
    explicit World(const Loaded& t) : t_(t), atoms_(t.problem.init) {}
    void remove(const std::string& predicate, const std::vector<std::string>& args) {
        const pddl::GroundAtom a = atom(t_, predicate, args);
        atoms_.erase(std::remove(atoms_.begin(), atoms_.end(), a), atoms_.end());
    }
    void add(const std::string& predicate, const std::vector<std::string>& args) {
        atoms_.push_back(atom(t_, predicate, args));
    }
    [[nodiscard]] const std::vector<pddl::GroundAtom>& atoms() const { return atoms_; }

private:
    const Loaded& t_;
    std::vector<pddl::GroundAtom> atoms_;
};

// Plans `world` with the replanner and with a fresh grounding: the same plan.
void expect_fresh_plan(Replanner& replanner, const Loaded& t, const World& world, const std::string& what) {
    const PlanResult kept = replanner.plan_from(world.atoms(), {}, std::nullopt, StateAtoms::complete);
    const PlanResult fresh = fresh_plan(t, world.atoms());
    EXPECT_EQ(kept.status, fresh.status) << what;
    EXPECT_EQ(text(t, kept), text(t, fresh)) << what;
}

TEST(ReplanningObservedStatic, ADeletedStaticAtomGroundsOnceThenIsState) {
    const Loaded t = load_fixture("search");
    Result<Replanner> replanner = Replanner::create(t.domain, t.problem);
    ASSERT_TRUE(replanner.ok()) << format_diagnostics(replanner.diagnostics());
    World world(t);
    expect_fresh_plan(*replanner, t, world, "the initial state");
    EXPECT_EQ(replanner->regroundings(), 0u);

    // Nobody in hall1: its maybe_in is deleted; maybe_in becomes fluent facts.
    world.remove("maybe_in", {"ana", "hall1"});
    expect_fresh_plan(*replanner, t, world, "ana not in hall1");
    EXPECT_EQ(replanner->regroundings(), 1u);
    EXPECT_TRUE(replanner->task().find_fact(*t.domain.find_predicate("maybe_in"),
                                            atom(t, "maybe_in", {"ana", "hall1"}).args))
        << "the deleted atom is a fact of the task now";

    // Nobody in hall4 either: a change of the state only.
    world.remove("maybe_in", {"ana", "hall4"});
    const PlanResult only_hall3 = replanner->plan_from(world.atoms(), {}, std::nullopt, StateAtoms::complete);
    expect_fresh_plan(*replanner, t, world, "ana only maybe in the closed hall3");
    EXPECT_EQ(only_hall3.status, PlanStatus::unsolvable) << text(t, only_hall3);
    EXPECT_EQ(replanner->regroundings(), 1u);

    // Ana may be in hall1 after all (added back): the state again.
    world.add("maybe_in", {"ana", "hall1"});
    expect_fresh_plan(*replanner, t, world, "ana maybe in hall1 again");
    EXPECT_EQ(replanner->regroundings(), 1u);
    EXPECT_EQ(replanner->preparations(), 2u) << "one per grounding and goal";
}

TEST(ReplanningObservedStatic, AStaticAtomUnderNegationDeletedThenAddedBack) {
    const Loaded t = load_fixture("search");
    Result<Replanner> replanner = Replanner::create(t.domain, t.problem);
    ASSERT_TRUE(replanner.ok());
    World world(t);
    world.remove("maybe_in", {"ana", "hall1"});
    world.remove("maybe_in", {"ana", "hall4"});
    // hall3's door opens: move to hall3 was never ground, now it is.
    world.remove("closed", {"hall3"});
    const PlanResult open = replanner->plan_from(world.atoms(), {}, std::nullopt, StateAtoms::complete);
    ASSERT_EQ(open.status, PlanStatus::solved);
    EXPECT_EQ(text(t, open),
              "(move base hall3) (look_for hall3 ana) (call_person hall3 ana) (move hall3 base) ");
    expect_fresh_plan(*replanner, t, world, "hall3 open, ana only maybe there");
    EXPECT_EQ(replanner->regroundings(), 1u) << "both predicates promoted by one grounding";

    // The door closes again, then hall4 is a candidate again.
    world.add("closed", {"hall3"});
    expect_fresh_plan(*replanner, t, world, "hall3 closed again");
    world.add("maybe_in", {"ana", "hall4"});
    expect_fresh_plan(*replanner, t, world, "ana maybe in hall4 again");
    EXPECT_EQ(replanner->regroundings(), 1u);
}

TEST(ReplanningObservedStatic, FromEveryStateOfARunThePlansEqualFreshGroundings) {
    const Loaded t = load_fixture("search");
    Result<Replanner> replanner = Replanner::create(t.domain, t.problem);
    ASSERT_TRUE(replanner.ok());
    // The robot at each hall in turn, with a different set of candidates left.
    const std::vector<std::string> halls{"base", "hall1", "hall2", "hall4"};
    const std::vector<std::vector<std::string>> gone{{}, {"hall1"}, {"hall1", "hall4"}, {"hall4"}};
    for (const std::string& at : halls)
        for (const auto& missing : gone) {
            World world(t);
            world.remove("robot_at", {"base"});
            world.add("robot_at", {at});
            for (const std::string& h : missing) world.remove("maybe_in", {"ana", h});
            expect_fresh_plan(*replanner, t, world,
                              "at " + at + ", " + std::to_string(missing.size()) + " gone");
        }
    EXPECT_EQ(replanner->regroundings(), 1u);
}

TEST(ReplanningObservedStatic, PredicatesNamedAtCreationAreStateFromTheStart) {
    const Loaded t = load_fixture("search");
    Result<Replanner> replanner =
        Replanner::create(t.domain, t.problem, PlanOptions{}, {*t.domain.find_predicate("maybe_in")});
    ASSERT_TRUE(replanner.ok());
    World world(t);
    expect_fresh_plan(*replanner, t, world, "the initial state");
    world.remove("maybe_in", {"ana", "hall1"});
    expect_fresh_plan(*replanner, t, world, "ana not in hall1");
    world.add("maybe_in", {"ana", "hall1"});
    expect_fresh_plan(*replanner, t, world, "ana maybe in hall1 again");
    EXPECT_EQ(replanner->regroundings(), 0u);
}

TEST(ReplanningObservedStatic, ListedFluentAtomsKeepPromotedAtomsAtTheirInitialTruth) {
    const Loaded t = load_fixture("search");
    Result<Replanner> replanner = Replanner::create(t.domain, t.problem);
    ASSERT_TRUE(replanner.ok());
    const PlanResult before = replanner->plan_from({atom(t, "robot_at", {"base"})}, {});
    World world(t);
    world.remove("maybe_in", {"bob", "hall2"});
    ASSERT_EQ(replanner->plan_from(world.atoms(), {}, std::nullopt, StateAtoms::complete).status,
              PlanStatus::solved);
    ASSERT_EQ(replanner->regroundings(), 1u);
    // StateAtoms::fluent: maybe_in is not listed, so it keeps the problem's initial truth.
    const PlanResult after = replanner->plan_from({atom(t, "robot_at", {"base"})}, {});
    ASSERT_EQ(after.status, PlanStatus::solved) << format_diagnostics(after.diagnostics);
    EXPECT_EQ(text(t, after), text(t, before));
}

}  // namespace
}  // namespace optio::planner
