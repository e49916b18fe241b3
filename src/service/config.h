// PROJECT/service.yaml: how the service arbitrates between use cases.
//
//   usecases:
//     announcer: {priority: 5, policy: queue, estimate: 10m}
//     videocall: {priority: 3, policy: preempt, estimate: 15m}
//     reminder:  {priority: 4, policy: abandon, estimate: 10m, label: medication round}
//   idle:
//     usecase: charge
//     problem: charge         # optional
//     when: battery_level < 20  # optional: also before queued missions
//   world: [robot_at]          # predicates carried from run to run (service/world.h)
//
// `policy` says what happens to a running mission of this use case when a
// mission of higher priority is ready: queue (it goes on, the other waits),
// preempt (it stops at the next safe point and is resumed later by
// replanning), abandon (it stops at the next safe point and pursues its
// fallback; it is not resumed). Codes: service.config-*.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "core/result.h"

namespace optio::service {

enum class Policy { queue, preempt, abandon };

[[nodiscard]] const char* to_string(Policy policy);

struct UseCasePolicy {
    int priority = 0;
    Policy policy = Policy::queue;
    std::int64_t estimate_ms = 5 * 60 * 1000;  // until a run of the use case was timed
    std::string label;                         // "medication round"; default the use case id
};

// `variable op number`, op one of < <= > >= == !=, on the robot's reported values.
struct NumericCondition {
    std::string variable;
    std::string op;
    double number = 0.0;
    std::string text;
    [[nodiscard]] bool holds(double value) const;
};

struct IdleUseCase {
    std::string use_case;
    std::string problem;
    std::optional<NumericCondition> when;
};

struct ServiceConfig {
    std::map<std::string, UseCasePolicy> use_cases;
    std::optional<IdleUseCase> idle;
    std::set<std::string> world_predicates{"robot_at"};
    [[nodiscard]] UseCasePolicy policy_of(const std::string& use_case) const;
};

[[nodiscard]] Result<NumericCondition> parse_condition(const std::string& text, const std::string& where);
// A missing file is the empty configuration.
[[nodiscard]] Result<ServiceConfig> read_service_config(const std::string& path);
[[nodiscard]] Result<ServiceConfig> parse_service_config(const std::string& text, const std::string& file);

}  // namespace optio::service
