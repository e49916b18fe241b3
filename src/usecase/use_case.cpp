#include "usecase/use_case.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace optio::usecase {

namespace {

std::string number_text(double value) {
    if (std::isfinite(value) && value == std::floor(value) && std::fabs(value) < 1e15) {
        return std::to_string(static_cast<long long>(value));
    }
    std::ostringstream out;
    out.precision(15);
    out << value;
    return out.str();
}

template <class T, class Key>
const T* find_by(const std::vector<T>& items, Key key) {
    auto it = std::find_if(items.begin(), items.end(), key);
    return it == items.end() ? nullptr : &*it;
}

}  // namespace

std::string Fact::text() const {
    std::string out = "(" + predicate;
    for (const auto& arg : args) out += " " + arg;
    out += ")";
    return negated ? "(not " + out + ")" : out;
}

std::string NumericTerm::text() const {
    if (is_number) return number_text(number);
    std::string out = "(" + function;
    for (const auto& arg : args) out += " " + arg;
    return out + ")";
}

const char* to_string(Comparator comparator) {
    switch (comparator) {
        case Comparator::less: return "<";
        case Comparator::less_equal: return "<=";
        case Comparator::equal: return "=";
        case Comparator::greater_equal: return ">=";
        case Comparator::greater: return ">";
    }
    return "=";
}

const char* to_string(ChangeKind kind) {
    switch (kind) {
        case ChangeKind::assign: return "assign";
        case ChangeKind::increase: return "increase";
        case ChangeKind::decrease: return "decrease";
    }
    return "assign";
}

const char* to_string(Recovery recovery) {
    return recovery == Recovery::checkpoint ? "checkpoint" : "handlers";
}

std::string NumericCondition::text() const {
    return std::string("(") + to_string(comparator) + " " + lhs.text() + " " + rhs.text() + ")";
}

std::string NumericChange::text() const {
    return std::string("(") + to_string(kind) + " " + target.text() + " " + value.text() + ")";
}

std::string NumericValue::text() const {
    return "(= " + target.text() + " " + number_text(value) + ")";
}

const PartialState* UseCase::find_state(const StateId& id) const {
    return find_by(states, [&](const PartialState& s) { return s.id == id; });
}
const Edge* UseCase::find_edge(const EdgeId& id) const {
    return find_by(edges, [&](const Edge& e) { return e.id == id; });
}
const ObjectDecl* UseCase::find_object(std::string_view name) const {
    return find_by(objects, [&](const ObjectDecl& o) { return o.name == name; });
}
const TypeDecl* UseCase::find_type(std::string_view name) const {
    return find_by(types, [&](const TypeDecl& t) { return t.name == name; });
}
const Signature* UseCase::find_predicate(std::string_view name) const {
    return find_by(predicates, [&](const Signature& p) { return p.name == name; });
}
const Signature* UseCase::find_function(std::string_view name) const {
    return find_by(functions, [&](const Signature& f) { return f.name == name; });
}
const ExogenousEvent* UseCase::find_event(std::string_view predicate) const {
    return find_by(events, [&](const ExogenousEvent& e) { return e.predicate == predicate; });
}
const Problem* UseCase::find_problem(std::string_view name) const {
    return find_by(problems, [&](const Problem& p) { return p.id.str() == name; });
}

bool UseCase::is_subtype(std::string_view type, std::string_view ancestor) const {
    if (ancestor == "object") return true;
    std::string current(type);
    // Bounded walk: a cyclic hierarchy (reported by validation) must not hang us.
    for (std::size_t steps = 0; steps <= types.size() && !current.empty(); ++steps) {
        if (current == ancestor) return true;
        const TypeDecl* decl = find_type(current);
        if (decl == nullptr) return false;
        current = decl->parent;
    }
    return false;
}

}  // namespace optio::usecase
