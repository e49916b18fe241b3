#include "pddl/plan.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <unordered_map>

#include "core/text.h"

namespace optio::pddl {

namespace {

struct StringHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const noexcept { return std::hash<std::string_view>{}(s); }
};
using NameIndex = std::unordered_map<std::string, std::uint32_t, StringHash, std::equal_to<>>;

bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
    while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
    return s;
}

bool starts_with_nocase(std::string_view s, std::string_view prefix) {
    if (s.size() < prefix.size()) return false;
    return to_lower(s.substr(0, prefix.size())) == prefix;
}

// "; cost = 12 (unit cost)" -> 12
std::optional<double> cost_comment(std::string_view comment) {
    comment = trim(comment);
    while (!comment.empty() && comment.front() == ';') comment = trim(comment.substr(1));
    if (!starts_with_nocase(comment, "cost")) return std::nullopt;
    comment = trim(comment.substr(4));
    if (comment.empty() || (comment.front() != '=' && comment.front() != ':')) return std::nullopt;
    comment = trim(comment.substr(1));
    double value = 0.0;
    auto [ptr, ec] = std::from_chars(comment.data(), comment.data() + comment.size(), value);
    if (ec != std::errc() || ptr == comment.data()) return std::nullopt;
    return value;
}

std::string format_cost(double value) {
    if (value == std::floor(value) && std::fabs(value) < 1e15)
        return std::to_string(static_cast<long long>(value));
    char buffer[64];
    auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    return ec == std::errc() ? std::string(buffer, ptr) : "0";
}

class PlanParser {
public:
    PlanParser(std::string_view text, const Domain& domain, const Problem& problem, std::string file)
        : text_(text), domain_(domain), problem_(problem), file_(std::move(file)) {
        for (std::size_t i = 0; i < domain.actions.size(); ++i)
            actions_.emplace(domain.actions[i].name, static_cast<std::uint32_t>(i));
        objects_.reserve(problem.objects.size());
        for (std::size_t i = 0; i < problem.objects.size(); ++i)
            objects_.emplace(problem.objects[i].name, static_cast<std::uint32_t>(i));
    }

    Result<Plan> parse() {
        std::size_t pos = 0;
        std::uint32_t line_number = 0;
        while (pos <= text_.size() && diagnostics_.error_count() < 100) {
            const std::size_t end = std::min(text_.find('\n', pos), text_.size());
            ++line_number;
            line(text_.substr(pos, end - pos), line_number);
            pos = end + 1;
        }
        if (diagnostics_.has_errors()) return diagnostics_;
        return Result<Plan>(std::move(plan_), std::move(diagnostics_));
    }

private:
    Diagnostic& error(std::string code, std::uint32_t line, std::size_t column, std::size_t width,
                      std::string_view source, std::string message) {
        Diagnostic& d = diagnostics_.error(std::move(code), SourceSpan{}, std::move(message));
        d.span.file = file_;
        d.span.line = line;
        d.span.column = static_cast<std::uint32_t>(column + 1);
        d.span.end_line = line;
        d.span.end_column = static_cast<std::uint32_t>(column + std::max<std::size_t>(width, 1));
        d.source_line = std::string(source.substr(0, 200));
        return d;
    }

    void line(std::string_view raw, std::uint32_t number) {
        std::string_view body = raw;
        if (const std::size_t semicolon = raw.find(';'); semicolon != std::string_view::npos) {
            if (auto cost = cost_comment(raw.substr(semicolon))) plan_.cost = cost;
            body = raw.substr(0, semicolon);
        }
        for (std::size_t i = 0; i < body.size(); ++i) {
            const auto c = static_cast<unsigned char>(body[i]);
            if ((c < 0x20 && !is_space(body[i])) || c >= 0x7f) {
                error("plan.invalid-character", number, i, 1, raw,
                      "invalid byte in plan text (binary input?)");
                return;
            }
        }
        std::size_t at = 0;
        auto skip_space = [&] {
            while (at < body.size() && is_space(body[at])) ++at;
        };
        skip_space();
        if (at == body.size()) return;
        // Optional "step" and "N:" prefixes (FF and the numbered format).
        if (starts_with_nocase(body.substr(at), "step") && at + 4 < body.size() && is_space(body[at + 4])) {
            at += 4;
            skip_space();
        }
        std::size_t digits = at;
        while (digits < body.size() &&
               (std::isdigit(static_cast<unsigned char>(body[digits])) || body[digits] == '.'))
            ++digits;
        if (digits > at && digits < body.size() && body[digits] == ':') {
            at = digits + 1;
            skip_space();
        }
        if (at == body.size()) return;
        bool any = false;
        while (at < body.size()) {
            skip_space();
            if (at == body.size()) break;
            if (body[at] == '[') {  // "[duration]" of temporal plans
                const std::size_t close = body.find(']', at);
                at = close == std::string_view::npos ? body.size() : close + 1;
                continue;
            }
            const bool parenthesised = body[at] == '(';
            std::size_t start = at;
            std::size_t stop = body.size();
            if (parenthesised) {
                const std::size_t close = body.find(')', at);
                if (close == std::string_view::npos) {
                    error("plan.syntax", number, at, 1, raw, "'(' of a plan step is never closed");
                    return;
                }
                start = at + 1;
                stop = close;
                at = close + 1;
            } else {
                if (any) {
                    error("plan.syntax", number, at, 1, raw, "unexpected text after the plan step");
                    return;
                }
                at = body.size();
            }
            any = true;
            step(body.substr(start, stop - start), start, number, raw);
        }
    }

    void step(std::string_view content, std::size_t offset, std::uint32_t number, std::string_view raw) {
        std::vector<std::pair<std::string_view, std::size_t>> words;
        std::size_t i = 0;
        while (i < content.size()) {
            while (i < content.size() && is_space(content[i])) ++i;
            const std::size_t begin = i;
            while (i < content.size() && !is_space(content[i])) ++i;
            if (i > begin) words.emplace_back(content.substr(begin, i - begin), offset + begin);
        }
        if (words.empty()) {
            error("plan.syntax", number, offset, 1, raw, "empty plan step '()'");
            return;
        }
        PlanStep result;
        result.span.file = file_;
        result.span.line = number;
        result.span.column = static_cast<std::uint32_t>(words[0].second + 1);
        const std::string name = to_lower(words[0].first);
        auto it = actions_.find(name);
        if (it == actions_.end()) {
            Diagnostic& d = error("plan.unknown-action", number, words[0].second, name.size(), raw,
                                  "unknown action '" + name + "'");
            std::vector<std::string> names;
            for (const Action& a : domain_.actions) names.push_back(a.name);
            if (auto match = closest_match(name, names); !match.empty())
                d.notes.push_back("did you mean '" + match + "'?");
            return;
        }
        result.action = ActionId(it->second);
        const Action& action = domain_.action(result.action);
        if (words.size() - 1 != action.parameter_count) {
            error("plan.wrong-arity", number, words[0].second, name.size(), raw,
                  "action '" + name + "' takes " + std::to_string(action.parameter_count) + " argument" +
                      (action.parameter_count == 1 ? "" : "s") + ", given " +
                      std::to_string(words.size() - 1));
            return;
        }
        bool ok = true;
        for (std::size_t w = 1; w < words.size(); ++w) {
            const std::string object = to_lower(words[w].first);
            auto found = objects_.find(object);
            if (found == objects_.end()) {
                Diagnostic& d = error("plan.unknown-object", number, words[w].second, object.size(), raw,
                                      "unknown object '" + object + "'");
                std::vector<std::string> names;
                if (problem_.objects.size() < 5000)
                    for (const Object& o : problem_.objects) names.push_back(o.name);
                if (auto match = closest_match(object, names); !match.empty())
                    d.notes.push_back("did you mean '" + match + "'?");
                ok = false;
                continue;
            }
            result.args.emplace_back(found->second);
        }
        if (ok) plan_.steps.push_back(std::move(result));
    }

    std::string_view text_;
    const Domain& domain_;
    const Problem& problem_;
    std::string file_;
    NameIndex actions_;
    NameIndex objects_;
    Plan plan_;
    DiagnosticList diagnostics_;
};

}  // namespace

Result<Plan> read_plan(std::string_view text, const Domain& domain, const Problem& problem,
                       std::string file) {
    return PlanParser(text, domain, problem, std::move(file)).parse();
}

std::string step_to_string(const PlanStep& step, const Domain& domain, const Problem& problem) {
    std::string out = "(" + domain.action(step.action).name;
    for (ObjectId o : step.args) out += " " + problem.object(o).name;
    return out + ")";
}

std::string write_plan(const Plan& plan, const Domain& domain, const Problem& problem, PlanFormat format) {
    std::string out;
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
        const PlanStep& step = plan.steps[i];
        switch (format) {
            case PlanFormat::ipc: out += step_to_string(step, domain, problem) + "\n"; break;
            case PlanFormat::numbered:
                out += std::to_string(i) + ": " + to_upper(step_to_string(step, domain, problem)) + "\n";
                break;
            case PlanFormat::ff: {
                std::string line = domain.action(step.action).name;
                for (ObjectId o : step.args) line += " " + problem.object(o).name;
                std::string index = std::to_string(i);
                out += (i == 0 ? "step " : "     ") +
                       std::string(index.size() < 4 ? 4 - index.size() : 0, ' ') + index + ": " +
                       to_upper(line) + "\n";
                break;
            }
        }
    }
    if (plan.cost) out += "; cost = " + format_cost(*plan.cost) + "\n";
    return out;
}

}  // namespace optio::pddl
