// Internal to the compiler: an edge lifted to a schema over typed parameters,
// before it becomes a pddl::Action. Two edges with the same action name must
// have equal canonical texts to share one PDDL action.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "usecase/use_case.h"
#include "usecase/validation.h"

namespace optio::compiler::lifting {

// A term of a lifted atom: parameter `index` or a constant (fixed object).
struct Arg {
    bool parameter = true;
    std::size_t index = 0;
    std::string constant;
};

struct Atom {
    std::string predicate;
    std::vector<Arg> args;
    bool negated = false;
    std::string origin;  // "state:x" / "edge:y"
    SourceSpan span;
};

struct Term {
    bool is_number = true;
    double number = 0.0;
    std::string function;
    std::vector<Arg> args;
};

struct Compare {
    usecase::Comparator comparator = usecase::Comparator::equal;
    Term lhs;
    Term rhs;
    std::string origin;
};

struct Change {
    usecase::ChangeKind kind = usecase::ChangeKind::assign;
    Term target;
    Term value;
    std::string origin;
};

struct Schema {
    std::vector<std::string> parameter_names;  // "?point1"
    std::vector<std::string> parameter_types;  // "point"
    std::vector<std::string> arguments;        // the edge's objects, one per parameter
    std::vector<Atom> preconditions;
    std::vector<Compare> conditions;
    std::vector<Atom> add;
    std::vector<Atom> del;
    std::vector<Change> numeric;
    bool handler = false;                        // the source state holds an event
    std::optional<usecase::StateId> checkpoint;  // the source state is a checkpoint

    [[nodiscard]] std::string text(const Atom& atom) const;
    [[nodiscard]] std::string text(const Term& term) const;
    [[nodiscard]] std::string text(const Compare& compare) const;
    [[nodiscard]] std::string text(const Change& change) const;
    // Order-independent description of everything but the argument binding.
    [[nodiscard]] std::vector<std::string> canonical_lines() const;
};

// Lifts objects in order of first appearance; fixed objects stay constants
// unless keep_fixed is false (then they are lifted like any other object).
class Lifter {
public:
    explicit Lifter(const usecase::UseCase& use_case, bool keep_fixed = true)
        : use_case_(use_case), keep_fixed_(keep_fixed) {}
    Arg arg(const std::string& object);
    Atom atom(const usecase::Fact& fact, std::string origin);
    Term term(const usecase::NumericTerm& term);
    void finish(Schema& schema) const;

private:
    const usecase::UseCase& use_case_;
    bool keep_fixed_ = true;
    std::map<std::string, std::size_t> index_;
    std::vector<std::string> objects_;
    std::vector<std::string> names_;
    std::vector<std::string> types_;
    std::map<std::string, int> counters_;
};

[[nodiscard]] Schema lift_edge(const usecase::UseCase& use_case, const usecase::Edge& edge,
                               bool keep_fixed = true);

}  // namespace optio::compiler::lifting
