#include "service/config.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "core/file.h"
#include "core/text.h"
#include "usecase/robot_profile.h"

namespace optio::service {

const char* to_string(Policy policy) {
    switch (policy) {
        case Policy::queue: return "queue";
        case Policy::preempt: return "preempt";
        case Policy::abandon: return "abandon";
    }
    return "queue";
}

bool NumericCondition::holds(double value) const {
    if (op == "<") return value < number;
    if (op == "<=") return value <= number;
    if (op == ">") return value > number;
    if (op == ">=") return value >= number;
    if (op == "==") return value == number;
    if (op == "!=") return value != number;
    return false;
}

UseCasePolicy ServiceConfig::policy_of(const std::string& use_case) const {
    const auto it = use_cases.find(use_case);
    UseCasePolicy policy = it == use_cases.end() ? UseCasePolicy{} : it->second;
    if (policy.label.empty()) policy.label = use_case;
    return policy;
}

namespace {

// Throws DiagnosticError; caught in parse_service_config.
class ConfigReader {
public:
    explicit ConfigReader(std::string file) : file_(std::move(file)) {}

    ServiceConfig read(const YAML::Node& root) {
        ServiceConfig config;
        if (!root || root.IsNull()) return config;
        if (!root.IsMap()) fail("service.config-shape", root, "service.yaml must be a mapping");
        for (const auto& entry : root) {
            const auto key = entry.first.as<std::string>();
            if (key == "usecases") {
                read_use_cases(entry.second, config);
            } else if (key == "idle") {
                config.idle = read_idle(entry.second);
            } else if (key == "world") {
                if (!entry.second.IsSequence())
                    fail("service.config-shape", entry.second, "'world' must be a list of predicate names");
                config.world_predicates.clear();
                for (const auto& item : entry.second)
                    config.world_predicates.insert(scalar(item, "world item"));
            } else {
                fail("service.config-key", entry.first, "unknown key '" + key + "' (usecases, idle, world)");
            }
        }
        return config;
    }

private:
    [[noreturn]] void fail(const std::string& code, const YAML::Node& node,
                           const std::string& message) const {
        throw DiagnosticError(yaml_error(code, file_, node.Mark(), message));
    }

    std::string scalar(const YAML::Node& node, const std::string& what) const {
        if (!node.IsScalar()) fail("service.config-shape", node, what + " must be a scalar");
        // Labels reach JSON answers, MQTT and the store: text that is not UTF-8 is refused here.
        if (!is_utf8(node.Scalar())) fail("service.config-shape", node, what + " is not UTF-8 text");
        return node.as<std::string>();
    }

    void read_use_cases(const YAML::Node& node, ServiceConfig& config) const {
        if (!node.IsMap()) fail("service.config-shape", node, "'usecases' must map use case ids to settings");
        for (const auto& entry : node) {
            const auto id = entry.first.as<std::string>();
            if (!entry.second.IsMap())
                fail("service.config-shape", entry.second, id + ": expected a mapping");
            UseCasePolicy policy;
            for (const auto& field : entry.second) {
                const auto key = field.first.as<std::string>();
                const auto value = scalar(field.second, id + "." + key);
                if (key == "priority") {
                    try {
                        std::size_t used = 0;
                        policy.priority = std::stoi(value, &used);
                        if (used != value.size()) throw std::invalid_argument(value);
                    } catch (const std::exception&) {
                        fail("service.config-priority", field.second, id + ".priority: expected an integer");
                    }
                } else if (key == "policy") {
                    if (value == "queue") {
                        policy.policy = Policy::queue;
                    } else if (value == "preempt") {
                        policy.policy = Policy::preempt;
                    } else if (value == "abandon") {
                        policy.policy = Policy::abandon;
                    } else {
                        fail("service.config-policy", field.second,
                             id + ".policy: expected queue, preempt or abandon, got '" + value + "'");
                    }
                } else if (key == "estimate") {
                    const auto duration = usecase::parse_duration(value);
                    if (!duration || duration->count() <= 0)
                        fail("service.config-duration", field.second,
                             id + ".estimate: expected a duration such as 90s or 10m");
                    policy.estimate_ms = duration->count();
                } else if (key == "label") {
                    policy.label = value;
                } else {
                    fail("service.config-key", field.first,
                         "unknown key '" + key + "' (priority, policy, estimate, label)");
                }
            }
            config.use_cases[id] = policy;
        }
    }

    IdleUseCase read_idle(const YAML::Node& node) const {
        if (!node.IsMap()) fail("service.config-shape", node, "'idle' must be a mapping");
        IdleUseCase idle;
        for (const auto& field : node) {
            const auto key = field.first.as<std::string>();
            const auto value = scalar(field.second, "idle." + key);
            if (key == "usecase") {
                idle.use_case = value;
            } else if (key == "problem") {
                idle.problem = value;
            } else if (key == "when") {
                auto condition = parse_condition(value, file_);
                if (!condition.ok()) {
                    // Located at the condition's node, as every other error of the file (its span
                    // held "FILE:LINE:COL" as a file name, with no line).
                    auto diagnostic = condition.diagnostics().items().front();
                    const auto mark = field.second.Mark();
                    diagnostic.span = span_at(file_, mark.line, mark.column);
                    throw DiagnosticError(diagnostic);
                }
                idle.when = std::move(condition).value();
            } else {
                fail("service.config-key", field.first, "unknown key '" + key + "' (usecase, problem, when)");
            }
        }
        if (idle.use_case.empty()) fail("service.config-shape", node, "idle: 'usecase' is missing");
        return idle;
    }

    std::string file_;
};

}  // namespace

Result<NumericCondition> parse_condition(const std::string& text, const std::string& where) {
    std::istringstream words(text);
    NumericCondition condition;
    std::string number;
    std::string rest;
    const bool ok =
        static_cast<bool>(words >> condition.variable >> condition.op >> number) && !(words >> rest);
    const bool known_op = condition.op == "<" || condition.op == "<=" || condition.op == ">" ||
                          condition.op == ">=" || condition.op == "==" || condition.op == "!=";
    bool numeric = false;
    if (ok && known_op) {
        try {
            std::size_t used = 0;
            condition.number = std::stod(number, &used);
            numeric = used == number.size() && std::isfinite(condition.number);
        } catch (const std::exception&) {
            numeric = false;
        }
    }
    if (!ok || !known_op || !numeric) {
        Diagnostic diagnostic;
        diagnostic.code = "service.bad-condition";
        diagnostic.span.file = where;
        diagnostic.message =
            "expected 'variable op number' with op one of < <= > >= == != (battery_level < 20), got '" +
            text + "'";
        return diagnostic;
    }
    condition.text = text;
    return condition;
}

Result<ServiceConfig> parse_service_config(const std::string& text, const std::string& file) {
    try {
        return ConfigReader(file).read(YAML::Load(text));
    } catch (const DiagnosticError& error) {
        return error.diagnostic();
    } catch (const YAML::Exception& error) {
        return yaml_error("service.config-syntax", file, error.mark, "invalid YAML: " + error.msg);
    }
}

Result<ServiceConfig> read_service_config(const std::string& path) {
    if (!std::filesystem::exists(path)) return ServiceConfig{};
    auto text = read_text_file(path, "service.config-missing", "service configuration");
    if (!text.ok()) return text.diagnostics();
    return parse_service_config(*text, path);
}

}  // namespace optio::service
