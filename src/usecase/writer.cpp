#include "usecase/writer.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string_view>

#include "rules/writer.h"

namespace optio::usecase {

namespace {

// ASCII only, whatever the locale.
bool ascii_alnum(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

bool plain_first(char c) {
    return ascii_alnum(c) || c == '_' || c == '(';
}

bool plain_rest(char c) {
    static constexpr std::string_view extra = "_ ()<>=.+*/-";
    return ascii_alnum(c) || extra.find(c) != std::string_view::npos;
}

// A linear scan, not a regex: std::regex recurses per character and a long
// description overflowed the stack on save.
bool plain_safe(const std::string& text) {
    if (text.empty() || !plain_first(text.front()) || text.back() == ' ') return false;
    if (!std::all_of(text.begin() + 1, text.end(), plain_rest)) return false;
    if (text.size() > 5) return true;  // longer than any reserved word
    std::string lower;
    for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    static const char* const reserved[] = {"true", "false", "yes", "no", "null", "on", "off", "y", "n"};
    return std::none_of(std::begin(reserved), std::end(reserved),
                        [&](const char* word) { return lower == word; });
}

std::string quoted(const std::string& text) {
    std::string out = "\"";
    for (char c : text) {
        switch (c) {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case '\n': out += "\\n"; break;
            case '\t': out += "\\t"; break;
            default: out += c;
        }
    }
    return out + "\"";
}

std::string scalar(const std::string& text) {
    return plain_safe(text) ? text : quoted(text);
}

std::string number(double value) {
    NumericTerm term;
    term.number = value;
    return term.text();
}

class Writer {
public:
    std::string run(const UseCase& u) {
        line(0, "name", u.name);
        line(0, "robot", u.robot);
        text(0, "description", u.description);
        if (!u.types.empty()) {
            key(0, "types");
            for (const auto& t : u.types) {
                item(1, "name", t.name);
                if (!t.parent.empty()) line(2, "parent", t.parent);
            }
        }
        if (!u.objects.empty()) {
            key(0, "objects");
            for (const auto& o : u.objects) {
                item(1, "name", o.name);
                line(2, "type", o.type);
                if (o.fixed) raw(2, "fixed: true");
                text(2, "description", o.description);
            }
        }
        signatures("predicates", u.predicates);
        signatures("functions", u.functions);
        if (!u.states.empty()) {
            key(0, "states");
            for (const auto& s : u.states) {
                item(1, "id", s.id.str());
                text(2, "label", s.label);
                if (s.checkpoint) raw(2, "checkpoint: true");
                if (s.checkpoint_recovery == CheckpointRecovery::reachieve)
                    raw(2, "checkpoint_recovery: reachieve");
                if (s.position)
                    raw(2, "position: {x: " + number(s.position->x) + ", y: " + number(s.position->y) + "}");
                facts(2, "facts", s.facts);
                if (!s.conditions.empty()) {
                    key(2, "conditions");
                    for (const auto& c : s.conditions) list_item(3, c.text());
                }
            }
        }
        if (!u.edges.empty()) {
            key(0, "actions");
            for (const auto& e : u.edges) {
                item(1, "id", e.id.str());
                line(2, "name", e.action);
                line(2, "source", e.source.str());
                line(2, "target", e.target.str());
                if (!e.parameters.empty()) {
                    std::string list;
                    for (const auto& o : e.parameters) list += (list.empty() ? "" : ", ") + o;
                    raw(2, "parameters: [" + list + "]");
                }
                if (e.bookkeeping) raw(2, "bookkeeping: true");
                if (e.changes_given) {
                    // Keep explicit changes explicit even when empty ("this action changes nothing").
                    if (e.add.empty() && e.del.empty() && e.numeric.empty()) raw(2, "add: []");
                    facts(2, "add", e.add);
                    facts(2, "delete", e.del);
                    if (!e.numeric.empty()) {
                        key(2, "numeric");
                        for (const auto& n : e.numeric) list_item(3, n.text());
                    }
                }
            }
        }
        if (!u.options.empty()) {
            key(0, "options");
            for (const auto& o : u.options) {
                item(1, "name", o.id.str());
                if (!o.colour.empty()) line(2, "colour", o.colour);
                text(2, "description", o.description);
                if (!o.states.empty()) {
                    key(2, "states");
                    for (const auto& s : o.states) list_item(3, s.str());
                }
                if (!o.edges.empty()) {
                    key(2, "actions");
                    for (const auto& e : o.edges) list_item(3, e.str());
                }
            }
        }
        if (!u.events.empty()) {
            key(0, "events");
            for (const auto& e : u.events) {
                item(1, "predicate", e.predicate);
                line(2, "recovery", to_string(e.recovery));
                text(2, "description", e.description);
            }
        }
        if (!u.problems.empty()) {
            key(0, "problems");
            for (const auto& p : u.problems) {
                item(1, "name", p.id.str());
                text(2, "description", p.description);
                if (!p.parameters.empty()) {
                    key(2, "parameters");
                    for (const auto& parameter : p.parameters) {
                        item(3, "name", parameter.name);
                        line(4, "object", parameter.object);
                        if (!parameter.default_value.empty()) line(4, "default", parameter.default_value);
                        text(4, "description", parameter.description);
                    }
                }
                if (!p.init.empty() || !p.init_values.empty()) {
                    key(2, "initial");
                    for (const auto& f : p.init) list_item(3, f.text());
                    for (const auto& v : p.init_values) list_item(3, v.text());
                }
                goals(2, p.goals, p.goal_conditions);
                if (p.goals.empty() && p.goal_conditions.empty()) raw(2, "goals: []");
                if (p.metric) {
                    line(2, "metric",
                         std::string("(") + (p.metric->minimize ? "minimize " : "maximize ") +
                             p.metric->expression.text() + ")");
                }
            }
        }
        const std::string h2l = rule_text(u.rules.high_to_low, u.rules.high_to_low_text);
        const std::string l2h = rule_text(u.rules.low_to_high, u.rules.low_to_high_text);
        if (!h2l.empty() || !l2h.empty()) {
            key(0, "rules");
            if (!h2l.empty()) block(1, "high_to_low", h2l);
            if (!l2h.empty()) block(1, "low_to_high", l2h);
        }
        if (u.fallback) {
            key(0, "fallback");
            goals(1, u.fallback->goals, u.fallback->conditions);
        }
        return out_.str();
    }

private:
    void indent(int level) { out_ << std::string(static_cast<std::size_t>(level) * 2, ' '); }
    void raw(int level, const std::string& text) {
        indent(level);
        out_ << text << "\n";
    }
    void key(int level, const std::string& name) { raw(level, name + ":"); }
    void line(int level, const std::string& name, const std::string& value) {
        raw(level, name + ": " + scalar(value));
    }
    // A first key of a list item: "  - name: value".
    void item(int level, const std::string& name, const std::string& value) {
        raw(level, "- " + name + ": " + scalar(value));
    }
    void list_item(int level, const std::string& value) { raw(level, "- " + scalar(value)); }
    void text(int level, const std::string& name, const std::string& value) {
        if (value.empty()) return;
        if (value.find('\n') != std::string::npos) {
            block(level, name, value);
        } else {
            line(level, name, value);
        }
    }
    void block(int level, const std::string& name, std::string value) {
        // Chomping keeps the trailing newlines: "|-" none, "|" one, "|+" all of them.
        std::size_t newlines = 0;
        while (!value.empty() && value.back() == '\n') {
            value.pop_back();
            ++newlines;
        }
        const char* chomp = newlines == 0 ? "-" : newlines == 1 ? "" : "+";
        raw(level, name + ": |" + indentation_indicator(value) + chomp);
        if (newlines > 1) value.append(newlines, '\n');  // the empty lines after the last one
        std::istringstream lines(value);
        std::string l;
        while (std::getline(lines, l)) {
            if (l.empty()) {
                out_ << "\n";
            } else {
                raw(level + 1, l);
            }
        }
    }
    // YAML takes a block's indentation from its first line holding more than
    // spaces: when that line starts with a space, or a line of spaces only
    // comes before it, the block names its indentation instead ("|2": the
    // writer's two spaces per level).
    static std::string indentation_indicator(const std::string& value) {
        std::size_t begin = 0;
        while (begin < value.size()) {
            const std::size_t end = std::min(value.find('\n', begin), value.size());
            const std::string_view line(value.data() + begin, end - begin);
            if (line.find_first_not_of(' ') != std::string_view::npos) return line.front() == ' ' ? "2" : "";
            if (!line.empty()) return "2";
            begin = end + 1;
        }
        return "";
    }
    // A rules block as read while its set is unchanged, else the set written afresh.
    static std::string rule_text(const rules::RuleSet& set, const RuleBlockText& as_read) {
        std::string fresh = rules::write_rules(set);
        const bool current = !as_read.source.empty() && fresh == as_read.canonical;
        const bool blank = as_read.source.find_first_not_of(" \t\n") == std::string::npos;
        return current && !blank ? as_read.source : fresh;
    }
    void facts(int level, const std::string& name, const std::vector<Fact>& list) {
        if (list.empty()) return;
        key(level, name);
        for (const auto& f : list) list_item(level + 1, f.text());
    }
    // Facts first, then the numeric goals, as `initial` lists facts then values.
    void goals(int level, const std::vector<Fact>& list, const std::vector<NumericCondition>& conditions) {
        facts(level, "goals", list);
        if (conditions.empty()) return;
        if (list.empty()) key(level, "goals");
        for (const auto& c : conditions) list_item(level + 1, c.text());
    }
    void signatures(const std::string& name, const std::vector<Signature>& list) {
        if (list.empty()) return;
        key(0, name);
        for (const auto& s : list) {
            item(1, "name", s.name);
            std::string params = "parameters: [";
            for (std::size_t i = 0; i < s.parameters.size(); ++i) params += (i ? ", " : "") + s.parameters[i];
            raw(2, params + "]");
            text(2, "description", s.description);
        }
    }

    std::ostringstream out_;
};

}  // namespace

std::string write_use_case(const UseCase& use_case) {
    return Writer().run(use_case);
}

}  // namespace optio::usecase
