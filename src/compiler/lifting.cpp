#include "compiler/lifting.h"

#include <algorithm>

namespace optio::compiler::lifting {

Arg Lifter::arg(const std::string& object) {
    const usecase::ObjectDecl* decl = use_case_.find_object(object);
    if (decl != nullptr && decl->fixed && keep_fixed_) return Arg{false, 0, object};
    auto it = index_.find(object);
    if (it != index_.end()) return Arg{true, it->second, {}};
    const std::string type = decl != nullptr && !decl->type.empty() ? decl->type : "object";
    const std::size_t index = objects_.size();
    index_.emplace(object, index);
    objects_.push_back(object);
    types_.push_back(type);
    names_.push_back("?" + type + std::to_string(++counters_[type]));
    return Arg{true, index, {}};
}

Atom Lifter::atom(const usecase::Fact& fact, std::string origin) {
    Atom atom;
    atom.predicate = fact.predicate;
    atom.negated = fact.negated;
    atom.origin = std::move(origin);
    atom.span = fact.span;
    for (const auto& a : fact.args) atom.args.push_back(arg(a));
    return atom;
}

Term Lifter::term(const usecase::NumericTerm& term) {
    Term t;
    t.is_number = term.is_number;
    t.number = term.number;
    t.function = term.function;
    for (const auto& a : term.args) t.args.push_back(arg(a));
    return t;
}

void Lifter::finish(Schema& schema) const {
    schema.parameter_names = names_;
    schema.parameter_types = types_;
    schema.arguments = objects_;
}

namespace {
std::string args_text(const Schema& s, const std::vector<Arg>& args) {
    std::string out;
    for (const auto& a : args) out += " " + (a.parameter ? s.parameter_names[a.index] : a.constant);
    return out;
}
}  // namespace

std::string Schema::text(const Atom& atom) const {
    std::string out = "(" + atom.predicate + args_text(*this, atom.args) + ")";
    return atom.negated ? "(not " + out + ")" : out;
}

std::string Schema::text(const Term& term) const {
    if (term.is_number) {
        usecase::NumericTerm n;
        n.number = term.number;
        return n.text();
    }
    return "(" + term.function + args_text(*this, term.args) + ")";
}

std::string Schema::text(const Compare& c) const {
    return std::string("(") + usecase::to_string(c.comparator) + " " + text(c.lhs) + " " + text(c.rhs) + ")";
}

std::string Schema::text(const Change& c) const {
    return std::string("(") + usecase::to_string(c.kind) + " " + text(c.target) + " " + text(c.value) + ")";
}

std::vector<std::string> Schema::canonical_lines() const {
    std::vector<std::string> lines;
    std::string params = "parameters:";
    for (std::size_t i = 0; i < parameter_names.size(); ++i)
        params += " " + parameter_names[i] + " - " + parameter_types[i];
    lines.push_back(params);
    auto section = [&](const std::string& name, std::vector<std::string> items) {
        std::sort(items.begin(), items.end());
        items.erase(std::unique(items.begin(), items.end()), items.end());
        for (auto& item : items) lines.push_back(name + " " + item);
    };
    std::vector<std::string> pre, add_lines, del_lines, num;
    for (const auto& a : preconditions) pre.push_back(text(a));
    for (const auto& c : conditions) pre.push_back(text(c));
    for (const auto& a : add) add_lines.push_back(text(a));
    for (const auto& a : del) del_lines.push_back(text(a));
    for (const auto& c : numeric) num.push_back(text(c));
    section("requires", pre);
    section("adds", add_lines);
    section("deletes", del_lines);
    section("changes", num);
    if (handler) lines.emplace_back("handles an event");
    if (checkpoint) lines.push_back("leaves checkpoint " + checkpoint->str());
    return lines;
}

namespace {
// Every object an edge involves: its source state's facts and conditions and its changes.
std::vector<std::string> involved_objects(const usecase::UseCase& u, const usecase::Edge& edge,
                                          const usecase::Changes& changes) {
    std::vector<std::string> out;
    auto add = [&](const std::vector<std::string>& args) { out.insert(out.end(), args.begin(), args.end()); };
    if (const usecase::PartialState* source = u.find_state(edge.source)) {
        for (const auto& f : source->facts) add(f.args);
        for (const auto& c : source->conditions) add(c.lhs.args), add(c.rhs.args);
    }
    for (const auto& f : changes.add) add(f.args);
    for (const auto& f : changes.del) add(f.args);
    for (const auto& n : changes.numeric) add(n.target.args), add(n.value.args);
    return out;
}
}  // namespace

Schema lift_edge(const usecase::UseCase& u, const usecase::Edge& edge, bool keep_fixed) {
    Schema schema;
    Lifter lifter(u, keep_fixed);
    const usecase::Changes changes = usecase::effective_changes(u, edge);
    // The order the edge asks for comes first (usecase::Edge::parameters).
    if (!edge.parameters.empty()) {
        const auto involved = involved_objects(u, edge, changes);
        for (const auto& object : edge.parameters) {
            if (std::find(involved.begin(), involved.end(), object) != involved.end())
                (void)lifter.arg(object);
        }
    }
    const usecase::PartialState* source = u.find_state(edge.source);
    const std::string from_state = "state:" + edge.source.str();
    const std::string from_edge = "edge:" + edge.id.str();
    if (source != nullptr) {
        for (const auto& f : source->facts) {
            schema.preconditions.push_back(lifter.atom(f, from_state));
            if (!f.negated && u.find_event(f.predicate)) schema.handler = true;
        }
        for (const auto& c : source->conditions) {
            schema.conditions.push_back(
                Compare{c.comparator, lifter.term(c.lhs), lifter.term(c.rhs), from_state});
        }
        if (source->checkpoint) schema.checkpoint = source->id;
    }
    for (const auto& f : changes.add) schema.add.push_back(lifter.atom(f, from_edge));
    for (const auto& f : changes.del) schema.del.push_back(lifter.atom(f, from_edge));
    for (const auto& n : changes.numeric) {
        schema.numeric.push_back(Change{n.kind, lifter.term(n.target), lifter.term(n.value), from_edge});
    }
    lifter.finish(schema);
    return schema;
}

}  // namespace optio::compiler::lifting
