#include "support.h"

#include <deque>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/text.h"
#include "executor/mission_loader.h"
#include "executor/planner_source.h"
#include "pddl/reader.h"
#include "rules/reader.h"
#include "usecase/robot_profile.h"

namespace optio::executor::testing {

namespace {

std::string key_of(const Belief& belief) {
    std::ostringstream out;
    for (const auto& atom : belief.facts()) {
        out << atom.predicate.value();
        for (const auto arg : atom.args) out << ',' << arg.value();
        out << ';';
    }
    for (const auto& value : belief.fluents())
        out << 'f' << value.function.value() << '=' << value.value << ';';
    return out.str();
}

// Every grounding of every action, by type.
std::vector<pddl::PlanStep> all_steps(const pddl::Domain& domain, const pddl::Problem& problem) {
    std::vector<pddl::PlanStep> steps;
    for (std::size_t a = 0; a < domain.actions.size(); ++a) {
        const auto& action = domain.actions[a];
        std::vector<std::vector<pddl::ObjectId>> choices;
        for (std::size_t p = 0; p < action.parameter_count; ++p) {
            std::vector<pddl::ObjectId> fits;
            for (std::size_t o = 0; o < problem.objects.size(); ++o) {
                bool ok = false;
                for (const auto type : problem.objects[o].types) {
                    for (const auto want : action.variables[p].types)
                        ok = ok || domain.is_subtype(type, want);
                }
                if (ok) fits.emplace_back(o);
            }
            choices.push_back(fits);
        }
        std::vector<std::vector<pddl::ObjectId>> combos{{}};
        for (const auto& choice : choices) {
            std::vector<std::vector<pddl::ObjectId>> next;
            for (const auto& combo : combos) {
                for (const auto object : choice) {
                    auto extended = combo;
                    extended.push_back(object);
                    next.push_back(extended);
                }
            }
            combos = next;
        }
        for (const auto& combo : combos) steps.push_back(pddl::PlanStep{pddl::ActionId(a), combo, {}});
    }
    return steps;
}

std::string read_text(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

}  // namespace

PlanAttempt BreadthFirstSource::plan(const Belief& belief, const GoalSet& goals) {
    ++calls;
    const auto steps = all_steps(belief.domain(), belief.problem());
    struct Node {
        Belief belief;
        std::vector<pddl::PlanStep> plan;
    };
    std::deque<Node> open;
    std::set<std::string> seen;
    open.push_back({belief, {}});
    seen.insert(key_of(belief));
    while (!open.empty() && seen.size() < 20000) {
        auto node = std::move(open.front());
        open.pop_front();
        if (goal_set_holds(goals, node.belief)) {
            PlanAttempt attempt;
            attempt.status = PlanStatus::found;
            attempt.plan.steps = node.plan;
            return attempt;
        }
        for (const auto& step : steps) {
            if (!node.belief.applicable(step)) continue;
            Belief next = node.belief;
            next.apply(step);
            if (!seen.insert(key_of(next)).second) continue;
            auto plan = node.plan;
            plan.push_back(step);
            open.push_back({std::move(next), std::move(plan)});
        }
    }
    PlanAttempt attempt;
    attempt.status = PlanStatus::unsolvable;
    attempt.message = "no state reachable from the belief satisfies the goals";
    return attempt;
}

std::string fixtures_dir() {
    return std::string(OPTIO_SOURCE_DIR) + "/tests/executor/fixtures/";
}
std::string clarc_dir() {
    return std::string(OPTIO_SOURCE_DIR) + "/examples/robots/clarc";
}

Mission fixture_mission(const std::string& name) {
    Mission mission;
    mission.use_case = name;
    auto domain = pddl::read_domain_file(fixtures_dir() + name + "_domain.pddl");
    if (!domain.ok()) throw std::runtime_error(format_diagnostics(domain.diagnostics()));
    auto shared_domain = std::make_shared<pddl::Domain>(std::move(domain).value());
    auto problem = pddl::read_problem_file(fixtures_dir() + name + "_problem.pddl", *shared_domain);
    if (!problem.ok()) throw std::runtime_error(format_diagnostics(problem.diagnostics()));
    mission.problem_name = problem->name;
    mission.problem = std::make_shared<pddl::Problem>(std::move(problem).value());
    mission.domain = shared_domain;
    auto rules = rules::read_rules(read_text(fixtures_dir() + name + ".rules"), name + ".rules");
    if (!rules.ok()) throw std::runtime_error(format_diagnostics(rules.diagnostics()));
    mission.rules = std::move(rules).value();
    auto profile = usecase::read_robot_profile(clarc_dir());
    if (!profile.ok()) throw std::runtime_error(format_diagnostics(profile.diagnostics()));
    mission.catalogue = profile->catalogue;
    mission.link = profile->link;
    return mission;
}

std::vector<std::string> command_lines(const std::vector<RunEvent>& events) {
    std::vector<std::string> out;
    for (const auto& event : events) {
        if (event.kind == EventKind::command_sent) out.push_back(event.command);
    }
    return out;
}

UseCaseRun::UseCaseRun(const std::string& use_case, const std::string& scenario_file,
                       const std::string& problem, RunOptions options) {
    auto loaded = load_mission(EXAMPLES + "usecases/" + use_case + ".yaml", problem);
    if (!loaded.ok()) throw std::runtime_error(format_diagnostics(loaded.diagnostics()));
    mission = std::move(loaded->mission);
    robot::sim::Scenario scenario;
    if (!scenario_file.empty()) {
        auto read = robot::sim::read_scenario_file(EXAMPLES + "scenarios/" + scenario_file);
        if (!read.ok()) throw std::runtime_error(format_diagnostics(read.diagnostics()));
        scenario = std::move(read).value();
    }
    robot = std::make_unique<robot::sim::SimulatedRobot>(clock, std::move(scenario), &robot_out);
    link = std::make_unique<robot::SimLink>(*robot);
    auto source = ReplannerSource::create(mission);
    if (!source.ok()) throw std::runtime_error(format_diagnostics(source.diagnostics()));
    planner = std::move(source).value();
    execution = std::make_unique<Execution>(mission, *planner, *link, clock, std::move(options));
    execution->subscribe([this](const RunEvent& event) {
        events.push_back(event);
        if (event.kind == EventKind::facts_changed) {
            for (const auto& fact : event.added) robot->observe_fact(fact);
        }
    });
}

const RunEvent* UseCaseRun::first(EventKind kind) const {
    for (const auto& event : events) {
        if (event.kind == kind) return &event;
    }
    return nullptr;
}

std::vector<const RunEvent*> UseCaseRun::all(EventKind kind) const {
    std::vector<const RunEvent*> out;
    for (const auto& event : events) {
        if (event.kind == kind) out.push_back(&event);
    }
    return out;
}

bool UseCaseRun::holds(const std::string& predicate, const std::vector<std::string>& args) const {
    return execution->belief().holds(atom_of(mission, predicate, args));
}

pddl::GroundAtom atom_of(const Mission& mission, const std::string& predicate,
                         const std::vector<std::string>& args) {
    pddl::GroundAtom atom{*mission.domain->find_predicate(predicate), {}, {}};
    for (const auto& arg : args) atom.args.push_back(*mission.problem->find_object(arg));
    return atom;
}

std::vector<std::string> step_trace(const std::vector<RunEvent>& events) {
    std::vector<std::string> out;
    for (const auto& event : events) {
        switch (event.kind) {
            case EventKind::action_done: out.push_back(event.action); break;
            case EventKind::divergence: out.push_back("divergence: " + event.reason); break;
            case EventKind::replan: out.push_back("replan"); break;
            case EventKind::fallback: out.push_back("fallback"); break;
            case EventKind::facts_changed:
                if (event.source != "observation") break;
                for (const auto& fact : event.added) out.push_back("observed +" + fact);
                for (const auto& fact : event.deleted) out.push_back("observed -" + fact);
                for (const auto& value : event.values) out.push_back("observed " + value);
                break;
            default: break;
        }
    }
    return out;
}

}  // namespace optio::executor::testing
