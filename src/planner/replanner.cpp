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

    // Whether every static atom true in the base init is listed in `atoms`.
    bool lists_every_static_atom(const std::vector<pddl::GroundAtom>& atoms) {
        mark_given(atoms);
        return std::all_of(static_init.begin(), static_init.end(),
                           [&](const auto& item) { return given[item.second] != 0; });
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
            pddl::ConditionNode conjunction;
            conjunction.kind = pddl::ConditionKind::conjunction;
            auto atom_node = [&](const pddl::GroundAtom& a) {
                pddl::ConditionNode n;
                n.kind = pddl::ConditionKind::atom;
                n.predicate = a.predicate;
                for (pddl::ObjectId o : a.args) n.args.push_back(pddl::Term::object(o));
                return p.formulas.add(std::move(n));
            };
            for (const pddl::GroundAtom& a : goal->atoms) conjunction.children.push_back(atom_node(a));
            for (const pddl::GroundAtom& a : goal->negated) {
                pddl::ConditionNode n;
                n.kind = pddl::ConditionKind::negation;
                n.children.push_back(atom_node(a));
                conjunction.children.push_back(p.formulas.add(std::move(n)));
            }
            for (const NumericGoal& g : goal->numeric) {
                pddl::ExpressionNode f;
                f.kind = pddl::ExpressionKind::fluent;
                f.function = g.function;
                for (pddl::ObjectId o : g.args) f.args.push_back(pddl::Term::object(o));
                pddl::ExpressionNode value;
                value.kind = pddl::ExpressionKind::number;
                value.value = g.value;
                pddl::ConditionNode n;
                n.kind = pddl::ConditionKind::compare;
                n.comparator = g.comparator;
                n.lhs = p.formulas.add(std::move(f));
                n.rhs = p.formulas.add(std::move(value));
                conjunction.children.push_back(p.formulas.add(std::move(n)));
            }
            p.goal = p.formulas.add(std::move(conjunction));
            p.goal_variables.clear();
        }
    }
};

// ---------------------------------------------------------------- replanning

Result<Replanner> Replanner::create(const pddl::Domain& domain, const pddl::Problem& problem,
                                    PlanOptions options) {
    Replanner replanner(domain, problem, options);
    GroundingOptions go;
    if (options.time_limit_seconds) go.deadline = deadline_of(options, Clock::now());
    Result<GroundTask> grounded = ground(domain, problem, go);
    if (!grounded.ok()) return Result<Replanner>(grounded.diagnostics());
    replanner.task_ = std::make_unique<GroundTask>(std::move(grounded).value());
    replanner.state_ = std::make_shared<ReplanState>(*replanner.task_, replanner.problem_);
    return replanner;
}

PlanResult Replanner::plan_from(const std::vector<pddl::GroundAtom>& atoms,
                                const std::vector<pddl::FluentValue>& fluents,
                                const std::optional<GoalSpec>& goal, StateAtoms listed) {
    const auto start = Clock::now();
    const auto deadline = deadline_of(options_, start);
    PlanResult result;
    ReplanState* mapping = state_.get();
    using Place = ReplanState::Place;

    // Does the state (and goal) stay inside the grounded universe?
    bool inside = true;
    std::vector<FactId> facts;
    facts.reserve(atoms.size());
    for (const pddl::GroundAtom& a : atoms) {
        FactId f;
        switch (mapping->place(*task_, a, f)) {
            case Place::fact: facts.push_back(f); break;
            case Place::static_true: break;
            case Place::static_false:
            case Place::outside: inside = false; break;
        }
    }
    // A complete state that no longer holds a static atom of the grounding
    // contradicts the ground task: re-ground from the state.
    if (inside && listed == StateAtoms::complete && !mapping->lists_every_static_atom(atoms)) inside = false;
    std::vector<double> values = task_->initial_values;
    for (const pddl::FluentValue& v : fluents) {
        if (task_->index.static_function[v.function.index()]) {
            const std::uint32_t entry = mapping->static_values.find(v.function.value(), v.args);
            if (entry == SymbolTable::NONE ||
                mapping->static_numbers[mapping->static_values.value(entry)] != v.value)
                inside = false;
            continue;
        }
        const std::uint32_t entry = mapping->numeric_vars.find(v.function.value(), v.args);
        if (entry != SymbolTable::NONE) values[mapping->numeric_vars.value(entry)] = v.value;
    }
    Condition target = task_->goal;
    bool goal_impossible = task_->goal_impossible;
    if (goal) {
        target = Condition{};
        goal_impossible = false;
        for (const pddl::GroundAtom& a : goal->atoms) {
            FactId f;
            switch (mapping->place(*task_, a, f)) {
                case Place::fact: target.positive.push_back(f); break;
                case Place::static_true: break;
                // Outside the universe: unreachable from inside it.
                case Place::static_false:
                case Place::outside: goal_impossible = true; break;
            }
        }
        for (const pddl::GroundAtom& a : goal->negated) {
            FactId f;
            switch (mapping->place(*task_, a, f)) {
                case Place::fact: target.negative.push_back(f); break;
                case Place::static_true: goal_impossible = true; break;
                case Place::static_false:
                case Place::outside: break;  // never true
            }
        }
        for (const NumericGoal& g : goal->numeric) {
            const std::uint32_t entry = mapping->numeric_vars.find(g.function.value(), g.args);
            if (entry == SymbolTable::NONE) {
                inside = false;  // not tracked by this grounding: re-ground with the goal
                continue;
            }
            NumericCondition c;
            c.expression.constant = -g.value;
            c.expression.terms.emplace_back(NumericVarId(mapping->numeric_vars.value(entry)), 1.0);
            c.comparator = g.comparator;
            target.numeric.push_back(std::move(c));
        }
    }

    try {
        if (!inside) {
            pddl::Problem stated = problem_;
            mapping->restate(stated, problem_, atoms, fluents, goal, listed);
            GroundingOptions go;
            go.deadline = deadline;
            Result<GroundTask> grounded = ground(*domain_, stated, go);
            if (!grounded.ok()) {
                result = grounding_failure(grounded);
                return result;
            }
            task_ = std::make_unique<GroundTask>(std::move(grounded).value());
            problem_ = std::move(stated);
            ++regroundings_;
            prepared_.reset();  // a new task object (its address may even be the old one's)
            state_ = std::make_shared<ReplanState>(*task_, problem_);
            mapping = state_.get();
            facts = task_->initial_facts;
            values = task_->initial_values;
            target = task_->goal;
            goal_impossible = task_->goal_impossible;
            result.statistics.grounding_seconds = std::chrono::duration<double>(Clock::now() - start).count();
        }
        // The validator checks the plan against the lifted problem as stated now.
        mapping->restate(mapping->stated, problem_, atoms, fluents, goal, listed);
        fill_task_statistics(*task_, result.statistics);
        if (goal_impossible) {
            result.status = PlanStatus::unsolvable;
        } else {
            std::sort(target.positive.begin(), target.positive.end());
            // Only the greedy search (also ehc's fallback) uses the prepared parts.
            const bool greedy =
                options_.algorithm == SearchAlgorithm::gbfs || options_.algorithm == SearchAlgorithm::ehc;
            if (greedy && (!prepared_ || !prepared_->serves(*task_, target))) {
                prepared_ = std::make_shared<PreparedSearch>(*task_, target);
                ++preparations_;
            }
            solve(*task_, make_state(*task_, facts, values), target, options_, deadline, *domain_,
                  mapping->stated, result, greedy ? prepared_ : nullptr);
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
