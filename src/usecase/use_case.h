// The use case model: what a person draws in the studio, as value types.
//
// A use case names a robot (a profile folder, usecase/robot_profile.h) and
// holds the planning vocabulary (types, objects, predicates, functions), the
// drawing (partial states as boxes, actions as edges between them, options
// grouping both), the exogenous events, the problems to solve, the translation
// rules and a fallback. Everything is concrete: facts name objects
// ("(robot_at hall_announce)"); the compiler (compiler/compiler.h) lifts them
// to typed PDDL parameters.
//
// Element ids (StateId, EdgeId, ...) are the user's own names, kept as typed
// strings so a state id cannot be passed where an edge id is expected. Every
// element keeps the span (file:line:col) it was read from, for diagnostics;
// spans are unknown for elements built in memory.
//
// Files: usecase/reader.h (YAML in), usecase/writer.h (YAML out, stable order),
// usecase/validation.h (names, arity, types, states against edges).
#pragma once

#include <compare>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "rules/ast.h"

namespace optio::usecase {

// A user-given identifier with a tag, so ids of different kinds do not mix.
template <class Tag>
class TextId {
public:
    TextId() = default;
    explicit TextId(std::string text) : text_(std::move(text)) {}
    [[nodiscard]] const std::string& str() const { return text_; }
    [[nodiscard]] bool empty() const { return text_.empty(); }
    auto operator<=>(const TextId&) const = default;

private:
    std::string text_;
};

using StateId = TextId<struct StateTag>;
using EdgeId = TextId<struct EdgeTag>;
using OptionId = TextId<struct OptionTag>;
using ProblemId = TextId<struct ProblemTag>;

// A fact over objects: "(robot_at hall_announce)", or its negation
// "(not (robot_at hall_announce))" where a state requires it to be false.
struct Fact {
    std::string predicate;
    std::vector<std::string> args;
    bool negated = false;
    SourceSpan span;                    // the whole fact
    std::vector<SourceSpan> arg_spans;  // one per argument when read from text
    std::string text() const;           // "(robot_at hall_announce)", lower case as stored
    bool same_atom(const Fact& other) const { return predicate == other.predicate && args == other.args; }
};

// A number or a function term "(battery_level)" / "(distance a b)".
struct NumericTerm {
    bool is_number = true;
    double number = 0.0;
    std::string function;
    std::vector<std::string> args;
    std::string text() const;
};

enum class Comparator { less, less_equal, equal, greater_equal, greater };
[[nodiscard]] const char* to_string(Comparator comparator);  // "<", "<=", "=", ">=", ">"

// "(>= (battery_level) 20)"
struct NumericCondition {
    Comparator comparator = Comparator::greater_equal;
    NumericTerm lhs;
    NumericTerm rhs;
    SourceSpan span;
    std::string text() const;
};

enum class ChangeKind { assign, increase, decrease };
[[nodiscard]] const char* to_string(ChangeKind kind);  // "assign", "increase", "decrease"

// "(decrease (battery_level) 5)"
struct NumericChange {
    ChangeKind kind = ChangeKind::assign;
    NumericTerm target;  // always a function term
    NumericTerm value;
    SourceSpan span;
    std::string text() const;
};

// "(= (battery_level) 100)" in an initial state.
struct NumericValue {
    NumericTerm target;
    double value = 0.0;
    SourceSpan span;
    std::string text() const;
};

struct TypeDecl {
    std::string name;
    std::string parent;  // "" means the root type "object"
    SourceSpan span;
};

struct ObjectDecl {
    std::string name;
    std::string type;
    bool fixed = false;  // stays a PDDL constant instead of being lifted to a parameter
    std::string description;
    SourceSpan span;
    SourceSpan type_span;
};

// A predicate or a function: name and the types of its arguments.
struct Signature {
    std::string name;
    std::vector<std::string> parameters;  // type names
    std::string description;
    SourceSpan span;
};

struct Position {
    double x = 0.0;
    double y = 0.0;
};

// A box of the drawing: the facts that must hold for the robot to be "there".
// What a checkpoint recovery does with the checkpoint's own facts.
enum class CheckpointRecovery {
    keep,       // they stay: the flow resumes just after the checkpoint (no greeting again)
    reachieve,  // the ones the flow achieved are deleted too: the flow redoes the checkpoint's own step
};

struct PartialState {
    StateId id;
    std::string label;
    std::vector<Fact> facts;
    std::vector<NumericCondition> conditions;
    bool checkpoint = false;
    CheckpointRecovery checkpoint_recovery = CheckpointRecovery::keep;  // `checkpoint_recovery:`
    std::optional<Position> position;
    SourceSpan span;
};

// An edge of the drawing: a robot action from one partial state to another.
// Without explicit changes, the changes are the difference between the target
// and the source state (compiler/compiler.h, suggested_changes()).
struct Edge {
    EdgeId id;
    std::string action;  // the PDDL action name; several edges may share it
    StateId source;
    StateId target;
    bool changes_given = false;  // any of add / delete / numeric present in the file
    std::vector<Fact> add;
    std::vector<Fact> del;
    std::vector<NumericChange> numeric;
    // Bookkeeping: the action sends the robot nothing and its effects are
    // believed (`bookkeeping: true`). Any other action needs a high-to-low
    // rule before a run may start.
    bool bookkeeping = false;
    // `parameters:` the objects in the order the action's parameters take
    // them (the studio's reorder); objects not listed follow in order of first
    // appearance, and a listed object the edge does not involve is ignored.
    std::vector<std::string> parameters;
    std::vector<SourceSpan> parameter_spans;
    SourceSpan span;
    SourceSpan action_span;
    SourceSpan source_span;
    SourceSpan target_span;
};

// A named group of states and edges, with a colour: documentation for people.
struct Option {
    OptionId id;
    std::string colour;  // "#rrggbb"
    std::string description;
    std::vector<StateId> states;
    std::vector<EdgeId> edges;
    std::vector<SourceSpan> state_spans;
    std::vector<SourceSpan> edge_spans;
    SourceSpan span;
};

// How the flow recovers once the event has become true.
enum class Recovery {
    handlers,    // ordinary actions whose source state holds the event; one of them clears it
    checkpoint,  // generated actions restart the nominal flow from the last checkpoint reached
};
[[nodiscard]] const char* to_string(Recovery recovery);

// A fact set from outside (low-to-high rules) that interrupts the nominal flow.
struct ExogenousEvent {
    std::string predicate;
    Recovery recovery = Recovery::handlers;
    std::string description;
    SourceSpan span;
};

struct Metric {
    bool minimize = true;
    NumericTerm expression;
    SourceSpan span;
};

// `parameters:` of a problem: an object of the problem that a mission may
// replace ("patient" stands for patient01). The parameter's type is the
// object's declared type. A mission (usecase/problem_extension.h) binds each
// parameter to a value, else to its default; one with neither is refused.
struct ProblemParameter {
    std::string name;           // "patient"
    std::string object;         // "patient01": the object it replaces in the problem
    std::string default_value;  // "" = none: a mission must give it
    std::string description;    // for people, e.g. the studio's booking form
    SourceSpan span;
    SourceSpan object_span;
    SourceSpan default_span;
};

struct Problem {
    ProblemId id;
    std::string description;
    std::vector<ProblemParameter> parameters;
    std::vector<Fact> init;
    std::vector<NumericValue> init_values;
    std::vector<Fact> goals;
    // Numeric goals "(>= (battery_level) 20)", read from the same `goals:`
    // list as the facts (a comparison's head is no predicate name).
    std::vector<NumericCondition> goal_conditions;
    std::optional<Metric> metric;
    SourceSpan span;
};

// A rules block's text as read, comments and layout included, and the
// canonical text (rules::write_rules) of the set read from it: while the set
// still writes to `canonical`, usecase/writer.h prints `source` unchanged;
// once code has changed the set, it prints the set afresh. Both are empty for
// rules built in memory.
struct RuleBlockText {
    std::string source;
    std::string canonical;
};

// The translation rules, as written inside the use case; the spans locate
// each block in the YAML file (rule diagnostics are shifted to it).
struct Rules {
    rules::RuleSet high_to_low;
    rules::RuleSet low_to_high;
    SourceSpan high_to_low_span;
    SourceSpan low_to_high_span;
    RuleBlockText high_to_low_text;
    RuleBlockText low_to_high_text;
};

// What the robot pursues when no plan reaches the problem's goals.
struct Fallback {
    std::vector<Fact> goals;
    std::vector<NumericCondition> conditions;  // numeric goals, from the same `goals:` list
    SourceSpan span;
};

struct UseCase {
    std::string name;
    std::string robot;  // a folder name under the robots directory
    std::string description;
    std::vector<TypeDecl> types;
    std::vector<ObjectDecl> objects;
    std::vector<Signature> predicates;
    std::vector<Signature> functions;
    std::vector<PartialState> states;
    std::vector<Edge> edges;
    std::vector<Option> options;
    std::vector<ExogenousEvent> events;
    std::vector<Problem> problems;
    Rules rules;
    std::optional<Fallback> fallback;
    std::string file;  // where it was read from
    SourceSpan span;

    [[nodiscard]] const PartialState* find_state(const StateId& id) const;
    [[nodiscard]] const Edge* find_edge(const EdgeId& id) const;
    [[nodiscard]] const ObjectDecl* find_object(std::string_view name) const;
    [[nodiscard]] const TypeDecl* find_type(std::string_view name) const;
    [[nodiscard]] const Signature* find_predicate(std::string_view name) const;
    [[nodiscard]] const Signature* find_function(std::string_view name) const;
    [[nodiscard]] const ExogenousEvent* find_event(std::string_view predicate) const;
    [[nodiscard]] const Problem* find_problem(std::string_view name) const;
    // True if `type` equals `ancestor` or descends from it ("object" is everyone's ancestor).
    [[nodiscard]] bool is_subtype(std::string_view type, std::string_view ancestor) const;
};

}  // namespace optio::usecase

template <class Tag>
struct std::hash<optio::usecase::TextId<Tag>> {
    std::size_t operator()(const optio::usecase::TextId<Tag>& id) const noexcept {
        return std::hash<std::string>{}(id.str());
    }
};
