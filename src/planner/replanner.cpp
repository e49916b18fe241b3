// Replanner: one grounding, plans from any state and goal (see planner.h).
//
// Every plan_from call maps the caller's atoms, fluents and goal into the
// grounded universe through hashed (symbol, args) tables built once per
// grounding (no string key per atom), and states the lifted problem for the
// validator in a scratch copy made once per grounding: only its init, fluents
// and goal change between calls.
#include <algorithm>
#include <cstring>
#include <new>

#include "planner/grounding.h"
#include "planner/planner.h"
#include "planner/solving.h"

namespace optio::planner {

namespace {

// (symbol, args) -> value, open addressing; keys are compared against stored copies.
class SymbolTable {
public:
    static constexpr std::uint32_t NONE = 0xffffffffu;

    void reserve(std::size_t count) {
        std::size_t size = 16;
        while (size < 2 * count) size *= 2;
        slots_.assign(size, NONE);
        entries_.reserve(count);
    }
    // Inserts the key if absent; returns its entry (dense, from 0). `value` set in both cases.
    std::uint32_t put(std::uint32_t symbol, const std::uint32_t* args, std::size_t arity,
                      std::uint32_t value) {
        if (2 * (entries_.size() + 1) > slots_.size()) grow();
        auto arg = [&](std::size_t i) { return args[i]; };
        const std::uint64_t h = hash(symbol, arity, arg);
        std::size_t slot = h & (slots_.size() - 1);
        while (slots_[slot] != NONE) {
            Entry& e = entries_[slots_[slot]];
            if (e.hash == h && same(e, symbol, arity, arg)) {
                e.value = value;
                return slots_[slot];
            }
            slot = (slot + 1) & (slots_.size() - 1);
        }
        const auto id = static_cast<std::uint32_t>(entries_.size());
        entries_.push_back(Entry{h, symbol, static_cast<std::uint32_t>(args_.size()),
                                 static_cast<std::uint32_t>(arity), value});
        args_.insert(args_.end(), args, args + arity);
        slots_[slot] = id;
        return id;
    }
    // The entry of the key, or NONE.
    [[nodiscard]] std::uint32_t find(std::uint32_t symbol, const std::vector<pddl::ObjectId>& args) const {
        if (entries_.empty()) return NONE;
        auto arg = [&](std::size_t i) { return args[i].value(); };
        const std::uint64_t h = hash(symbol, args.size(), arg);
        std::size_t slot = h & (slots_.size() - 1);
        while (slots_[slot] != NONE) {
            const Entry& e = entries_[slots_[slot]];
            if (e.hash == h && same(e, symbol, args.size(), arg)) return slots_[slot];
            slot = (slot + 1) & (slots_.size() - 1);
        }
        return NONE;
    }
    [[nodiscard]] std::uint32_t value(std::uint32_t entry) const { return entries_[entry].value; }
    [[nodiscard]] std::size_t size() const { return entries_.size(); }

private:
    struct Entry {
        std::uint64_t hash;
        std::uint32_t symbol;
        std::uint32_t first;  // in args_
        std::uint32_t arity;
        std::uint32_t value;
    };

    template <class Arg>
    static std::uint64_t hash(std::uint32_t symbol, std::size_t arity, Arg arg) {
        std::uint64_t h = 0xcbf29ce484222325ull ^ symbol;
        h *= 0x100000001b3ull;
        for (std::size_t i = 0; i < arity; ++i) {
            h ^= arg(i) + 0x9e3779b97f4a7c15ull;
            h *= 0x100000001b3ull;
        }
        return h ^ (h >> 29);
    }
    template <class Arg>
    bool same(const Entry& e, std::uint32_t symbol, std::size_t arity, Arg arg) const {
        if (e.symbol != symbol || e.arity != arity) return false;
        for (std::size_t i = 0; i < arity; ++i)
            if (args_[e.first + i] != arg(i)) return false;
        return true;
    }
    void grow() {
        std::vector<Entry> entries = std::move(entries_);
        std::vector<std::uint32_t> args = std::move(args_);
        entries_.clear();
        args_.clear();
        reserve(2 * entries.size() + 8);
        for (const Entry& e : entries) put(e.symbol, args.data() + e.first, e.arity, e.value);
    }

    std::vector<Entry> entries_;
    std::vector<std::uint32_t> args_;
    std::vector<std::uint32_t> slots_;  // entry index or NONE
};

void put_atom(SymbolTable& table, std::uint32_t symbol, const std::vector<pddl::ObjectId>& args,
              std::uint32_t value) {
    std::vector<std::uint32_t> raw(args.size());
    for (std::size_t i = 0; i < args.size(); ++i) raw[i] = args[i].value();
    table.put(symbol, raw.data(), raw.size(), value);
}

// Decodes a GroundingIndex byte key (see symbol_key) into the table.
void put_key(SymbolTable& table, const std::string& key, std::uint32_t value) {
    std::vector<std::uint32_t> raw(key.size() / 4);
    std::memcpy(raw.data(), key.data(), raw.size() * 4);
    table.put(raw.front(), raw.data() + 1, raw.size() - 1, value);
}

}  // namespace

// Built once per grounding: the grounded universe as hashed tables, and the
// problem as stated for the last call.
struct ReplanState {
    SymbolTable facts;          // fluent atoms -> FactId
    SymbolTable static_true;    // static atoms true in the base init
    SymbolTable numeric_vars;   // relevant numeric variables -> NumericVarId
    SymbolTable static_values;  // static functions -> index in static_numbers
    std::vector<double> static_numbers;
    // The base init's static atoms in order, each with its static_true entry.
    std::vector<std::pair<pddl::GroundAtom, std::uint32_t>> static_init;
    // The base init's atoms of promoted predicates (static in the domain, ground
    // as fluents), each with its fact: with StateAtoms::fluent they keep their
    // initial truth when not listed, as static atoms do.
    std::vector<std::pair<pddl::GroundAtom, FactId>> promoted_init;
    std::vector<char> listed;     // per fact, scratch
    SymbolTable fluent_position;  // base init_fluents -> position (last one wins)
    // The base problem, restated in place on every call (for the validator).
    pddl::Problem stated;
    std::size_t base_conditions = 0;
    std::size_t base_expressions = 0;
    std::vector<char> given;  // per static_true entry, scratch

    ReplanState(const GroundTask& task, const pddl::Problem& problem) : stated(problem) {
        const GroundingIndex& index = task.index;
        facts.reserve(index.facts.size());
        for (const auto& [key, id] : index.facts) put_key(facts, key, static_cast<std::uint32_t>(id.value()));
        numeric_vars.reserve(index.numeric_vars.size());
        for (const auto& [key, id] : index.numeric_vars)
            put_key(numeric_vars, key, static_cast<std::uint32_t>(id.value()));
        static_values.reserve(index.static_values.size());
        for (const auto& [key, number] : index.static_values) {
            put_key(static_values, key, static_cast<std::uint32_t>(static_numbers.size()));
            static_numbers.push_back(number);
        }
        static_true.reserve(index.static_true.size());
        for (const auto& key : index.static_true) put_key(static_true, key, 0);
        for (const pddl::GroundAtom& a : problem.init) {
            if (index.promoted_predicate[a.predicate.index()]) {
                const std::uint32_t entry = facts.find(a.predicate.value(), a.args);
                if (entry != SymbolTable::NONE) promoted_init.emplace_back(a, FactId(facts.value(entry)));
                continue;
            }
            if (!index.static_predicate[a.predicate.index()]) continue;
            const std::uint32_t entry = static_true.find(a.predicate.value(), a.args);
            if (entry != SymbolTable::NONE) static_init.emplace_back(a, entry);
        }
        fluent_position.reserve(problem.init_fluents.size());
        for (std::size_t i = 0; i < problem.init_fluents.size(); ++i)
            put_atom(fluent_position, problem.init_fluents[i].function.value(), problem.init_fluents[i].args,
                     static_cast<std::uint32_t>(i));
        base_conditions = problem.formulas.conditions.size();
        base_expressions = problem.formulas.expressions.size();
    }

    // Where an atom lies in the grounded universe.
    enum class Place { fact, static_true, static_false, outside };
    Place place(const GroundTask& task, const pddl::GroundAtom& a, FactId& fact) const {
        if (task.index.static_predicate[a.predicate.index()])
            return static_true.find(a.predicate.value(), a.args) != SymbolTable::NONE ? Place::static_true
                                                                                      : Place::static_false;
        const std::uint32_t entry = facts.find(a.predicate.value(), a.args);
        if (entry == SymbolTable::NONE) return Place::outside;
        fact = FactId(facts.value(entry));
        return Place::fact;
    }

    // `p` (a copy of the base problem, formulas at their base size) with
    // `atoms`/`fluents` as its initial state and `goal` (if any) as its goal.
    // Marks in `given` the static atoms true in the base init that `atoms` lists.
    void mark_given(const std::vector<pddl::GroundAtom>& atoms) {
        given.assign(static_true.size(), 0);
        for (const pddl::GroundAtom& a : atoms) {
            const std::uint32_t entry = static_true.find(a.predicate.value(), a.args);
            if (entry != SymbolTable::NONE) given[entry] = 1;
        }
    }

    // Marks in `listed` the facts of the universe that `atoms` lists.
    void mark_listed(const std::vector<pddl::GroundAtom>& atoms) {
        listed.assign(facts.size(), 0);
        for (const pddl::GroundAtom& a : atoms) {
            const std::uint32_t entry = facts.find(a.predicate.value(), a.args);
            if (entry != SymbolTable::NONE) listed[facts.value(entry)] = 1;
        }
    }

    // The predicates of the static atoms true in the base init that `atoms` does not list.
    std::vector<pddl::PredicateId> unlisted_static_predicates(const std::vector<pddl::GroundAtom>& atoms) {
        mark_given(atoms);
        std::vector<pddl::PredicateId> out;
        for (const auto& [atom, entry] : static_init)
            if (!given[entry] && std::find(out.begin(), out.end(), atom.predicate) == out.end())
                out.push_back(atom.predicate);
        return out;
    }

    void restate(pddl::Problem& p, const pddl::Problem& base, const std::vector<pddl::GroundAtom>& atoms,
                 const std::vector<pddl::FluentValue>& fluents, const std::optional<GoalSpec>& goal,
                 StateAtoms listed) {
        p.init.clear();
        // With StateAtoms::fluent, static atoms the caller did not list keep their initial truth.
        if (listed == StateAtoms::fluent) {
            mark_given(atoms);
            for (const auto& [atom, entry] : static_init)
                if (!given[entry]) p.init.push_back(atom);
            mark_listed(atoms);
            for (const auto& [atom, fact] : promoted_init)
                if (!this->listed[fact.index()]) p.init.push_back(atom);
        }
        p.init.insert(p.init.end(), atoms.begin(), atoms.end());
        p.init_fluents = base.init_fluents;
        for (const pddl::FluentValue& v : fluents) {
            const std::uint32_t entry = fluent_position.find(v.function.value(), v.args);
            if (entry != SymbolTable::NONE)
                p.init_fluents[fluent_position.value(entry)].value = v.value;
            else
                p.init_fluents.push_back(v);
        }
        p.formulas.conditions.erase(
            p.formulas.conditions.begin() + static_cast<std::ptrdiff_t>(base_conditions),
            p.formulas.conditions.end());
        p.formulas.expressions.erase(
            p.formulas.expressions.begin() + static_cast<std::ptrdiff_t>(base_expressions),
            p.formulas.expressions.end());
        p.goal = base.goal;
        p.goal_variables = base.goal_variables;
        if (goal) {
            p.goal = add_goal_conjunction(p, *goal);
            p.goal_variables.clear();
        }
    }
};

// ---------------------------------------------------------------- replanning

Result<Replanner> Replanner::create(const pddl::Domain& domain, const pddl::Problem& problem,
                                    PlanOptions options, std::vector<pddl::PredicateId> observed) {
    Replanner replanner(domain, problem, options);
    replanner.promoted_ = std::move(observed);
    GroundingOptions go;
    go.fluent_predicates = replanner.promoted_;
    if (options.time_limit_seconds) go.deadline = deadline_of(options, Clock::now());
    Result<GroundTask> grounded = ground(domain, problem, go);
    if (!grounded.ok()) return Result<Replanner>(grounded.diagnostics());
    replanner.task_ = std::make_unique<GroundTask>(std::move(grounded).value());
    replanner.state_ = std::make_shared<ReplanState>(*replanner.task_, replanner.problem_);
    return replanner;
}

namespace {

// The caller's state and goal in the current grounding.
struct MappedState {
    bool inside = true;  // in the grounded universe, but for `deleted`
    // Complete states: the predicates of static atoms true in the grounding
    // that the state no longer holds (the world changed what no action does).
    std::vector<pddl::PredicateId> deleted;
    std::vector<FactId> facts;
    std::vector<double> values;
    Condition target;
    bool goal_impossible = false;
};

MappedState map_state(const GroundTask& task, ReplanState& mapping,
                      const std::vector<pddl::GroundAtom>& atoms,
                      const std::vector<pddl::FluentValue>& fluents, const std::optional<GoalSpec>& goal,
                      StateAtoms listed) {
    using Place = ReplanState::Place;
    MappedState m;
    m.facts.reserve(atoms.size());
    for (const pddl::GroundAtom& a : atoms) {
        FactId f;
        switch (mapping.place(task, a, f)) {
            case Place::fact: m.facts.push_back(f); break;
            case Place::static_true: break;
            case Place::static_false:
            case Place::outside: m.inside = false; break;
        }
    }
    if (listed == StateAtoms::complete) {
        m.deleted = mapping.unlisted_static_predicates(atoms);
    } else {
        // Unlisted atoms of promoted predicates keep their initial truth, as static ones do.
        for (const auto& [atom, fact] : mapping.promoted_init) m.facts.push_back(fact);
    }
    m.values = task.initial_values;
    for (const pddl::FluentValue& v : fluents) {
        if (task.index.static_function[v.function.index()]) {
            const std::uint32_t entry = mapping.static_values.find(v.function.value(), v.args);
            if (entry == SymbolTable::NONE ||
                mapping.static_numbers[mapping.static_values.value(entry)] != v.value)
                m.inside = false;
            continue;
        }
        const std::uint32_t entry = mapping.numeric_vars.find(v.function.value(), v.args);
        if (entry != SymbolTable::NONE) m.values[mapping.numeric_vars.value(entry)] = v.value;
    }
    m.target = task.goal;
    m.goal_impossible = task.goal_impossible;
    if (!goal) return m;
    m.target = Condition{};
    m.goal_impossible = false;
    for (const pddl::GroundAtom& a : goal->atoms) {
        FactId f;
        switch (mapping.place(task, a, f)) {
            case Place::fact: m.target.positive.push_back(f); break;
            case Place::static_true: break;
            // Outside the universe: unreachable from inside it.
            case Place::static_false:
            case Place::outside: m.goal_impossible = true; break;
        }
    }
    for (const pddl::GroundAtom& a : goal->negated) {
        FactId f;
        switch (mapping.place(task, a, f)) {
            case Place::fact: m.target.negative.push_back(f); break;
            case Place::static_true: m.goal_impossible = true; break;
            case Place::static_false:
            case Place::outside: break;  // never true
        }
    }
    for (const NumericGoal& g : goal->numeric) {
        const std::uint32_t entry = mapping.numeric_vars.find(g.function.value(), g.args);
        if (entry == SymbolTable::NONE) {
            m.inside = false;  // not tracked by this grounding: re-ground with the goal
            continue;
        }
        NumericCondition c;
        c.expression.constant = -g.value;
        c.expression.terms.emplace_back(NumericVarId(mapping.numeric_vars.value(entry)), 1.0);
        c.comparator = g.comparator;
        m.target.numeric.push_back(std::move(c));
    }
    close_halves(task, m.target);  // no half action left pending (task.h, ActionPart)
    return m;
}

}  // namespace

bool Replanner::reground(pddl::Problem problem, std::optional<Clock::time_point> deadline,
                         PlanResult& result) {
    GroundingOptions go;
    go.deadline = deadline;
    go.fluent_predicates = promoted_;
    Result<GroundTask> grounded = ground(*domain_, problem, go);
    if (!grounded.ok()) {
        result = grounding_failure(grounded);
        return false;
    }
    task_ = std::make_unique<GroundTask>(std::move(grounded).value());
    problem_ = std::move(problem);
    ++regroundings_;
    prepared_.reset();  // a new task object (its address may even be the old one's)
    state_ = std::make_shared<ReplanState>(*task_, problem_);
    return true;
}

PlanResult Replanner::plan_from(const std::vector<pddl::GroundAtom>& atoms,
                                const std::vector<pddl::FluentValue>& fluents,
                                const std::optional<GoalSpec>& goal, StateAtoms listed) {
    const auto start = Clock::now();
    const auto deadline = deadline_of(options_, start);
    PlanResult result;
    const std::size_t regroundings_before = regroundings_;

    try {
        MappedState m = map_state(*task_, *state_, atoms, fluents, goal, listed);
        if (!m.deleted.empty()) {
            // The world changed atoms that no action changes: from now on their
            // predicates are ground as fluents, so this change and the later
            // ones (deleted again, added back) are changes of the state, not of
            // the task. Ground the same problem once with them as fluents: its
            // universe is the old one plus their atoms.
            for (pddl::PredicateId p : m.deleted)
                if (std::find(promoted_.begin(), promoted_.end(), p) == promoted_.end())
                    promoted_.push_back(p);
            if (m.inside) {
                if (!reground(problem_, deadline, result)) return result;
                m = map_state(*task_, *state_, atoms, fluents, goal, listed);
            }
        }
        if (!m.inside || !m.deleted.empty()) {
            // The state or the goal leaves the universe: ground the problem as stated now.
            pddl::Problem stated = problem_;
            state_->restate(stated, problem_, atoms, fluents, goal, listed);
            if (!reground(std::move(stated), deadline, result)) return result;
            m.facts = task_->initial_facts;
            m.values = task_->initial_values;
            m.target = task_->goal;
            m.goal_impossible = task_->goal_impossible;
        }
        if (regroundings_ != regroundings_before)
            result.statistics.grounding_seconds = std::chrono::duration<double>(Clock::now() - start).count();
        // The validator checks the plan against the lifted problem as stated now.
        state_->restate(state_->stated, problem_, atoms, fluents, goal, listed);
        fill_task_statistics(*task_, result.statistics);
        if (m.goal_impossible) {
            result.status = PlanStatus::unsolvable;
        } else {
            std::sort(m.target.positive.begin(), m.target.positive.end());
            // Only the greedy search (also ehc's fallback) uses the prepared parts.
            const bool greedy =
                options_.algorithm == SearchAlgorithm::gbfs || options_.algorithm == SearchAlgorithm::ehc;
            if (greedy && (!prepared_ || !prepared_->serves(*task_, m.target))) {
                prepared_ = std::make_shared<PreparedSearch>(*task_, m.target);
                ++preparations_;
            }
            solve(*task_, make_state(*task_, m.facts, m.values), m.target, options_, deadline, *domain_,
                  state_->stated, result, greedy ? prepared_ : nullptr);
        }
    } catch (const std::bad_alloc&) {
        result = PlanResult{};
        result.status = PlanStatus::memory_limit;
    }
    result.statistics.regroundings = regroundings_;
    result.statistics.total_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return result;
}

}  // namespace optio::planner
