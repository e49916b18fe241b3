#include "executor/executor.h"

#include <algorithm>
#include <set>
#include <sstream>

#include "core/text.h"

namespace optio::executor {

namespace {

std::string command_text(const std::string& name, const std::vector<std::string>& args) {
    return rules::to_string(rules::Command{name, args});
}

std::string number_text(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

}  // namespace

const char* to_string(RunStatus status) {
    switch (status) {
        case RunStatus::running: return "running";
        case RunStatus::goals_reached: return "goals-reached";
        case RunStatus::fallback_reached: return "fallback-reached";
        case RunStatus::failed: return "failed";
        case RunStatus::stopped: return "stopped";
    }
    return "failed";
}

const char* to_string(EventKind kind) {
    switch (kind) {
        case EventKind::run_started: return "run_started";
        case EventKind::plan: return "plan";
        case EventKind::replan: return "replan";
        case EventKind::no_plan: return "no_plan";
        case EventKind::fallback: return "fallback";
        case EventKind::action_started: return "action_started";
        case EventKind::action_done: return "action_done";
        case EventKind::action_failed: return "action_failed";
        case EventKind::checkpoint_recovery: return "checkpoint_recovery";
        case EventKind::command_sent: return "command_sent";
        case EventKind::command_accepted: return "command_accepted";
        case EventKind::command_done: return "command_done";
        case EventKind::command_failed: return "command_failed";
        case EventKind::command_timeout: return "command_timeout";
        case EventKind::command_cancelled: return "command_cancelled";
        case EventKind::variable_update: return "variable_update";
        case EventKind::facts_changed: return "facts_changed";
        case EventKind::divergence: return "divergence";
        case EventKind::robot_status: return "robot_status";
        case EventKind::malformed_message: return "malformed_message";
        case EventKind::warning: return "warning";
        case EventKind::alert: return "alert";
        case EventKind::stop_requested: return "stop_requested";
        case EventKind::goal_reached: return "goal_reached";
        case EventKind::run_finished: return "run_finished";
    }
    return "unknown";
}

namespace {

// "(>= (battery_level) 20)" or "(<= 20 (battery_level))" over objects, as the
// planner's numeric goal (function first); nullopt for any other comparison.
std::optional<planner::NumericGoal> numeric_goal(const pddl::Formulas& formulas,
                                                 const pddl::ConditionNode& node) {
    const auto* lhs = &formulas.at(node.lhs);
    const auto* rhs = &formulas.at(node.rhs);
    auto comparator = node.comparator;
    if (lhs->kind == pddl::ExpressionKind::number) {
        std::swap(lhs, rhs);
        static constexpr pddl::Comparator MIRRORED[] = {
            pddl::Comparator::greater, pddl::Comparator::greater_equal, pddl::Comparator::equal,
            pddl::Comparator::less_equal, pddl::Comparator::less};
        comparator = MIRRORED[static_cast<int>(comparator)];
    }
    if (lhs->kind != pddl::ExpressionKind::fluent || rhs->kind != pddl::ExpressionKind::number)
        return std::nullopt;
    planner::NumericGoal goal;
    goal.function = lhs->function;
    for (const auto term : lhs->args) {
        if (term.is_variable()) return std::nullopt;
        goal.args.push_back(term.object_id());
    }
    goal.comparator = comparator;
    goal.value = rhs->value;
    return goal;
}

}  // namespace

GoalSet problem_goals(const pddl::Problem& problem) {
    GoalSet goals;
    if (!problem.goal.valid()) return goals;
    const auto& formulas = problem.formulas;
    std::vector<pddl::ConditionId> literals;
    const auto& root = formulas.at(problem.goal);
    if (root.kind == pddl::ConditionKind::conjunction) {
        literals = root.children;
    } else {
        literals.push_back(problem.goal);
    }
    for (const auto id : literals) {
        const auto* node = &formulas.at(id);
        bool negative = false;
        if (node->kind == pddl::ConditionKind::negation) {
            negative = true;
            node = &formulas.at(node->children[0]);
        }
        if (node->kind == pddl::ConditionKind::truth) continue;
        if (!negative && node->kind == pddl::ConditionKind::compare) {
            // A function against a number is a numeric goal; anything else keeps the formula.
            auto numeric = numeric_goal(formulas, *node);
            if (!numeric) return GoalSet{true, {}, {}, "goals", {}};
            goals.numeric.push_back(std::move(*numeric));
            continue;
        }
        const bool ground =
            std::all_of(node->args.begin(), node->args.end(), [](auto t) { return !t.is_variable(); });
        if (node->kind != pddl::ConditionKind::atom || !ground) {
            return GoalSet{true, {}, {}, "goals", {}};  // not a literal conjunction: keep the formula
        }
        pddl::GroundAtom atom{node->predicate, {}, {}};
        for (const auto term : node->args) atom.args.push_back(term.object_id());
        (negative ? goals.negative : goals.positive).push_back(std::move(atom));
    }
    return goals;
}

Execution::Execution(const Mission& mission, PlanSource& planner, robot::RobotLink& link, robot::Clock& clock,
                     RunOptions options)
    : mission_(mission),
      planner_(planner),
      link_(link),
      clock_(clock),
      options_(std::move(options)),
      belief_(*mission.domain, *mission.problem),
      goals_(problem_goals(*mission.problem)) {
    if (options_.start_on_fallback && mission_.fallback) {
        goals_ = *mission_.fallback;
        on_fallback_ = true;
    }
    // `$patient` in a low-to-high rule: a type with a single object names it.
    const auto& problem = *mission_.problem;
    const auto& domain = *mission_.domain;
    std::map<std::string, int> per_type;
    std::map<std::string, std::string> only;
    for (const auto& object : problem.objects) {
        for (const auto type : object.types) {
            const auto& name = domain.type(type).name;
            ++per_type[name];
            only[name] = object.name;
        }
    }
    for (const auto& [type, count] : per_type) {
        if (count == 1) base_bindings_[type] = only[type];
    }
    bindings_ = base_bindings_;
}

void Execution::subscribe(std::function<void(const RunEvent&)> subscriber) {
    subscribers_.push_back(std::move(subscriber));
}

void Execution::inject(robot::VariableUpdate update) {
    // The same size limit as values from a robot link: an oversized one is reported, not stored.
    push(Input{robot::checked_update(std::move(update)), std::chrono::steady_clock::now()});
}

void Execution::request_stop(std::string reason) {
    push(Input{StopRequest{std::move(reason)}, std::chrono::steady_clock::now()});
}

void Execution::push(Input input) {
    {
        std::lock_guard lock(mutex_);
        queue_.push_back(std::move(input));
    }
    arrived_.notify_all();
}

std::optional<Execution::Input> Execution::wait_next(robot::Millis deadline) {
    while (true) {
        {
            std::unique_lock lock(mutex_);
            if (!queue_.empty()) {
                auto input = std::move(queue_.front());
                queue_.pop_front();
                return input;
            }
            if (!clock_.is_virtual()) {
                const auto left = deadline - clock_.now();
                if (left <= robot::Millis{0}) return std::nullopt;
                arrived_.wait_for(lock, left, [&] { return !queue_.empty(); });
                continue;
            }
        }
        // Virtual time: let the next timer fire (the simulated robot answers), or time out.
        if (!clock_.advance(deadline)) {
            std::lock_guard lock(mutex_);
            if (queue_.empty()) return std::nullopt;
        }
    }
}

void Execution::drain() {
    while (true) {
        std::optional<Input> input;
        {
            std::lock_guard lock(mutex_);
            if (queue_.empty()) return;
            input = std::move(queue_.front());
            queue_.pop_front();
        }
        process(*input);
    }
}

RunEvent& Execution::event(EventKind kind, std::string message) {
    pending_ = RunEvent{};
    pending_.sequence = ++sequence_;
    pending_.kind = kind;
    pending_.at_ms = clock_.now().count();
    pending_.message = std::move(message);
    return pending_;
}

void Execution::emit() {
    for (const auto& subscriber : subscribers_) subscriber(pending_);
}

void Execution::process(const Input& input) {
    if (const auto* stop = std::get_if<StopRequest>(&input.what)) {
        if (!stop_) {
            stop_ = true;
            stop_reason_ = stop->reason;
            event(EventKind::stop_requested, "stop requested: " + stop->reason).reason = stop->reason;
            emit();
        }
        return;
    }
    const auto& robot_event = std::get<robot::RobotEvent>(input.what);
    if (const auto* result = std::get_if<robot::CommandResult>(&robot_event)) {
        if (result->id != awaited_id_) {
            if (result->outcome != robot::CommandOutcome::accepted) {
                auto& e = event(EventKind::warning, "ignored a late result for command " + result->id);
                e.command_id = result->id;
                emit();
            }
            return;
        }
        if (result->outcome == robot::CommandOutcome::accepted) {
            event(EventKind::command_accepted, "accepted").command_id = result->id;
            emit();
            return;
        }
        awaited_result_ = *result;
        return;
    }
    if (const auto* update = std::get_if<robot::VariableUpdate>(&robot_event)) {
        observe(*update, input.arrived);
        return;
    }
    if (const auto* status = std::get_if<robot::RobotStatus>(&robot_event)) {
        stuck_ = status->state != robot::RobotState::online;
        const char* state = status->state == robot::RobotState::online  ? "online"
                            : status->state == robot::RobotState::stuck ? "stuck"
                                                                        : "offline";
        auto& e = event(EventKind::robot_status, std::string("robot ") + state +
                                                     (status->detail.empty() ? "" : ": " + status->detail));
        e.value = state;
        e.reason = status->detail;
        emit();
        return;
    }
    if (const auto* bad = std::get_if<robot::MalformedMessage>(&robot_event)) {
        auto& e = event(EventKind::malformed_message, "ignored a robot message: " + bad->reason);
        e.value = bad->raw;
        e.reason = bad->reason;
        emit();
    }
}

void Execution::observe(const robot::VariableUpdate& update, std::chrono::steady_clock::time_point arrived) {
    {
        auto& e = event(EventKind::variable_update, update.name + " = " + update.value);
        e.variable = update.name;
        e.value = update.value;
        emit();
    }
    rules::Environment environment;
    environment.variables = variables_;
    environment.bindings = bindings_;
    const auto observation = rules::observe(mission_.rules, rules::VariableValue{update.name, update.value},
                                            mission_.catalogue, environment);
    if (!observation.ok()) {
        const auto& first = observation.diagnostics().items().front();
        auto& e = event(EventKind::malformed_message, "ignored " + update.name + " = " + update.value + ": " +
                                                          first.message + " [" + first.code + "]");
        e.variable = update.name;
        e.value = update.value;
        e.reason = first.code;
        emit();
        return;
    }
    variables_[update.name] = update.value;
    if (!update_arrived_) update_arrived_ = arrived;

    const auto& domain = *mission_.domain;
    const auto& problem = *mission_.problem;
    auto& changed = event(EventKind::facts_changed, "");
    changed.source = "observation";
    changed.variable = update.name;
    std::vector<std::string> problems;
    auto resolve =
        [&](const std::string& name, const std::vector<std::string>& args,
            bool function) -> std::optional<std::pair<std::uint32_t, std::vector<pddl::ObjectId>>> {
        const auto lowered = to_lower(name);
        std::uint32_t symbol = 0;
        if (function) {
            const auto id = domain.find_function(lowered);
            if (!id) {
                problems.push_back("unknown function '" + name + "'");
                return std::nullopt;
            }
            symbol = id->value();
        } else {
            const auto id = domain.find_predicate(lowered);
            if (!id) {
                problems.push_back("unknown predicate '" + name + "'");
                return std::nullopt;
            }
            symbol = id->value();
        }
        std::vector<pddl::ObjectId> objects;
        for (const auto& arg : args) {
            const auto object = problem.find_object(to_lower(arg));
            if (!object) {
                problems.push_back("unknown object '" + arg + "'");
                return std::nullopt;
            }
            objects.push_back(*object);
        }
        return std::make_pair(symbol, objects);
    };
    for (const auto& fact : observation->facts) {
        const auto resolved = resolve(fact.predicate, fact.args, false);
        if (!resolved) continue;
        pddl::GroundAtom atom{pddl::PredicateId(resolved->first), resolved->second, {}};
        if (fact.target == rules::Target::goal) {
            auto& list = goals_.positive;
            const auto it = std::find(list.begin(), list.end(), atom);
            if (fact.add && it == list.end()) {
                list.push_back(atom);
                goals_changed_ = true;
            } else if (!fact.add && it != list.end()) {
                list.erase(it);
                goals_changed_ = true;
            }
            continue;
        }
        if (acting_) sensed_.note(atom);
        if (fact.add ? belief_.add(atom) : belief_.remove(atom)) {
            (fact.add ? changed.added : changed.deleted).push_back(belief_.to_string(atom));
            (fact.add ? observed_since_plan_.added : observed_since_plan_.deleted).push_back(atom);
        }
    }
    for (const auto& change : observation->functions) {
        const auto resolved = resolve(change.function, change.args, true);
        if (!resolved) continue;
        const pddl::FunctionId function(resolved->first);
        const auto current = belief_.value(function, resolved->second).value_or(0.0);
        double value = change.value;
        if (change.op == rules::EffectKind::increase) value = current + change.value;
        if (change.op == rules::EffectKind::decrease) value = current - change.value;
        belief_.set(function, resolved->second, value);
        if (acting_) sensed_.note(function, resolved->second);
        pddl::FluentValue fluent{function, resolved->second, value, {}};
        changed.values.push_back(belief_.to_string(fluent));
        observed_since_plan_.fluents.push_back(std::move(fluent));
    }
    if (!changed.added.empty() || !changed.deleted.empty() || !changed.values.empty()) {
        std::string message = "observed";
        for (const auto& fact : changed.added) message += " +" + fact;
        for (const auto& fact : changed.deleted) message += " -" + fact;
        for (const auto& value : changed.values) message += " " + value;
        changed.message = message;
        emit();
    }
    for (const auto& problem_text : problems) {
        auto& e = event(EventKind::malformed_message,
                        "ignored part of " + update.name + " = " + update.value + ": " + problem_text);
        e.variable = update.name;
        e.value = update.value;
        e.reason = problem_text;
        emit();
    }
}

std::vector<std::string> Execution::plan_text() const {
    std::vector<std::string> out;
    out.reserve(plan_.steps.size());
    for (const auto& step : plan_.steps) out.push_back(belief_.to_string(step));
    return out;
}

bool Execution::make_plan() {
    while (true) {
        if (planned_once_ && replans_for_goals_ >= options_.max_replans) {
            const std::string why = "gave up after " + std::to_string(replans_for_goals_) + " replans";
            if (on_fallback_ || !mission_.fallback) {
                finish(RunStatus::failed, why);
                return false;
            }
            on_fallback_ = true;
            goals_ = *mission_.fallback;
            replans_for_goals_ = 0;  // a new budget for the fallback; result_.replans counts them all
            auto& e = event(EventKind::fallback, "pursuing the fallback: " + why);
            e.reason = why;
            emit();
            alert("pursuing the fallback: " + why, {}, why);
        }
        const auto attempt = planner_.plan(belief_, goals_);
        if (attempt.status == PlanStatus::found) {
            plan_ = attempt.plan;
            cursor_ = 0;
            // `$patient` while the robot moves: the one patient the plan is about.
            std::map<std::string, std::set<std::string>> used;
            for (const auto& step : plan_.steps) {
                const auto& action = mission_.domain->action(step.action);
                for (std::size_t i = 0; i < step.args.size() && i < action.variables.size(); ++i) {
                    for (const auto type : action.variables[i].types) {
                        used[mission_.domain->type(type).name].insert(
                            mission_.problem->object(step.args[i]).name);
                    }
                }
            }
            plan_bindings_.clear();
            for (const auto& [type, objects] : used) {
                if (objects.size() == 1) plan_bindings_[type] = *objects.begin();
            }
            bindings_ = base_bindings_;
            for (const auto& [name, object] : plan_bindings_) bindings_[name] = object;
            observed_since_plan_ = {};
            goals_changed_ = false;
            fresh_plan_ = true;
            const bool first = !planned_once_;
            if (!first) {
                ++result_.replans;
                ++replans_for_goals_;
            }
            planned_once_ = true;
            auto& e = event(first ? EventKind::plan : EventKind::replan,
                            std::string(first ? "plan" : "replan") + " for the " + goals_.label + ": " +
                                std::to_string(plan_.steps.size()) + " actions (" +
                                number_text(attempt.seconds * 1000.0) + " ms)");
            e.plan = plan_text();
            emit();
            return true;
        }
        const std::string why = std::string("no plan (") + to_string(attempt.status) + ")" +
                                (attempt.message.empty() ? "" : ": " + attempt.message);
        auto& e = event(EventKind::no_plan, why + " for the " + goals_.label);
        e.reason = why;
        emit();
        if (on_fallback_ || !mission_.fallback) {
            finish(RunStatus::failed,
                   why + (mission_.fallback ? " (fallback included)" : " and no fallback"));
            return false;
        }
        on_fallback_ = true;
        goals_ = *mission_.fallback;
        auto& f = event(EventKind::fallback, "pursuing the fallback: " + why);
        f.reason = why;
        emit();
        alert("pursuing the fallback: " + why, {}, why);
    }
}

void Execution::report_divergence(const std::string& divergence) {
    auto& e = event(EventKind::divergence, "divergence: " + divergence);
    e.reason = divergence;
    for (const auto& atom : observed_since_plan_.added) {
        e.added.push_back(belief_.to_string(atom));
        if (mission_.event_predicates.count(mission_.domain->predicate(atom.predicate).name) != 0)
            e.message += " (exogenous event " + e.added.back() + ")";
    }
    for (const auto& atom : observed_since_plan_.deleted) e.deleted.push_back(belief_.to_string(atom));
    for (const auto& value : observed_since_plan_.fluents) e.values.push_back(belief_.to_string(value));
    emit();
}

std::string Execution::check_rest_of_plan() {
    return check_plan_from(cursor_, false);
}

// While step `cursor_` runs: does the plan after it still hold, with its
// predicted effects? Its own preconditions were met when it started, and what
// it senses is its result, not a reason to cancel it.
std::string Execution::check_plan_after_running_step() {
    return check_plan_from(cursor_, true);
}

std::string Execution::check_plan_from(std::size_t first, bool first_is_running) {
    if (goals_changed_) return "the goals changed";
    Belief future = belief_;
    std::size_t i = first;
    if (first_is_running && i < plan_.steps.size()) future.apply(plan_.steps[i++]);
    for (; i < plan_.steps.size(); ++i) {
        const auto& step = plan_.steps[i];
        if (!future.applicable(step)) {
            return "step " + std::to_string(i) + " " + future.to_string(step) + ": " +
                   future.explain_step(step) + " does not hold";
        }
        future.apply(step);
    }
    const auto missing = goal_set_explain(goals_, future);
    if (!missing.empty()) return "goal " + missing + " would not hold at the end of the plan";
    return {};
}

bool Execution::replan_loop(const std::string& divergence) const {
    // The plan was just made from this very belief and already fails where the
    // last one did: the planner does not follow the belief, and asking again
    // gives the same plan.
    return fresh_plan_ && observed_since_plan_.empty() && !goals_changed_ && divergence == last_divergence_;
}

void Execution::bind(const pddl::PlanStep& step) {
    bindings_ = base_bindings_;
    for (const auto& [name, object] : plan_bindings_) bindings_[name] = object;
    const auto& domain = *mission_.domain;
    const auto& action = domain.action(step.action);
    for (std::size_t i = 0; i < step.args.size() && i < action.variables.size(); ++i) {
        const auto& object = mission_.problem->object(step.args[i]).name;
        auto name = action.variables[i].name;
        if (!name.empty() && name.front() == '?') name.erase(0, 1);
        bindings_[name] = object;
        for (const auto type : action.variables[i].types) bindings_[domain.type(type).name] = object;
    }
    if (const auto variant = rules::select_variant(
            mission_.rules, rules::GroundAction{action.name, [&] {
                                                    std::vector<std::string> args;
                                                    for (const auto arg : step.args)
                                                        args.push_back(mission_.problem->object(arg).name);
                                                    return args;
                                                }()})) {
        const auto& rule = mission_.rules.high_to_low[*variant];
        for (std::size_t i = 0; i < rule.parameters.size() && i < step.args.size(); ++i) {
            bindings_[rule.parameters[i]] = mission_.problem->object(step.args[i]).name;
        }
    }
}

bool Execution::wait_while_stuck() {
    const auto deadline = clock_.now() + options_.stuck_timeout;
    while (stuck_ && !stop_) {
        auto input = wait_next(deadline);
        if (!input) return false;
        process(*input);
    }
    return true;
}

Execution::ActionOutcome Execution::execute(const pddl::PlanStep& step, std::string& reason) {
    const auto& action = mission_.domain->action(step.action);
    rules::GroundAction ground{action.name, {}};
    for (const auto arg : step.args) ground.args.push_back(mission_.problem->object(arg).name);
    const auto text = belief_.to_string(step);
    bind(step);
    std::vector<rules::Command> commands;
    const auto expansion = rules::expand(mission_.rules, ground, mission_.catalogue, rotation_);
    if (expansion.ok()) {
        commands = expansion->commands;
    } else {
        const auto& first = expansion.diagnostics().items().front();
        auto& w =
            event(EventKind::warning, text + ": " + first.message + "; the robot is sent nothing for it");
        w.action = text;
        w.reason = first.code;
        emit();
    }
    if (mission_.recovery_actions.count(action.name) != 0) {
        auto& r = event(EventKind::checkpoint_recovery, "back to a checkpoint: " + text);
        r.action = text;
        r.step = static_cast<int>(cursor_);
        emit();
    }
    {
        auto& e = event(EventKind::action_started, "action " + std::to_string(cursor_) + ": " + text);
        e.action = text;
        e.step = static_cast<int>(cursor_);
        emit();
    }
    sensed_.clear();
    for (const auto& command : commands) {
        const auto command_string = command_text(command.name, command.args);
        const int retries = mission_.link.retries_for(command.name);
        for (int attempt = 0;; ++attempt) {
            const auto sent = send_command(command, command_string, text, reason);
            if (sent != ActionOutcome::failed) {
                if (sent == ActionOutcome::stopped || sent == ActionOutcome::cancelled) return sent;
                break;
            }
            if (attempt >= retries) return ActionOutcome::failed;
            // Back-off doubles per attempt: retry k waits retry_backoff x 2^(k-1).
            const auto backoff = mission_.link.retry_backoff * (std::int64_t{1} << attempt);
            alert("retrying " + command_string + " (" + std::to_string(attempt + 1) + " of " +
                      std::to_string(retries) + ") in " + std::to_string(backoff.count()) + " ms: " + reason,
                  text, reason);
            if (!pause(backoff)) return ActionOutcome::stopped;
        }
    }
    return ActionOutcome::done;
}

// One command sent and awaited (its result, or its timeout).
Execution::ActionOutcome Execution::send_command(const rules::Command& command,
                                                 const std::string& command_string, const std::string& text,
                                                 std::string& reason) {
    const auto id = options_.run_id + "-" + std::to_string(++command_counter_);
    awaited_id_ = id;
    awaited_result_.reset();
    {
        auto& e = event(EventKind::command_sent, command_string);
        e.command_id = id;
        e.command = command_string;
        e.action = text;
        e.step = static_cast<int>(cursor_);
        emit();
    }
    if (update_arrived_) {
        latencies_.push_back(std::chrono::steady_clock::now() - *update_arrived_);
        update_arrived_.reset();
    }
    ++result_.commands_sent;
    acting_ = true;  // from the first command on, the robot's values overrule the prediction
    try {
        link_.send(robot::LowCommand{id, command.name, command.args});
    } catch (const std::exception& error) {
        reason = std::string("could not send ") + command_string + ": " + error.what();
        auto& e = event(EventKind::command_failed, reason);
        e.command_id = id;
        e.command = command_string;
        e.reason = reason;
        emit();
        return ActionOutcome::failed;
    }
    const auto deadline = clock_.now() + mission_.link.timeout_for(command.name);
    std::string cancelling;  // why the running command was cancelled, once it is
    while (!awaited_result_) {
        auto input = wait_next(deadline);
        if (!input && !cancelling.empty()) {
            awaited_id_.clear();
            reason = cancelling + " (the robot did not confirm the cancel of " + command_string +
                     " within its timeout)";
            return ActionOutcome::cancelled;
        }
        if (!input) {
            reason = command_string + " timed out after " +
                     std::to_string(mission_.link.timeout_for(command.name).count()) + " ms";
            auto& e = event(EventKind::command_timeout, reason);
            e.command_id = id;
            e.command = command_string;
            e.reason = reason;
            emit();
            awaited_id_.clear();
            link_.stop();
            return ActionOutcome::failed;
        }
        process(*input);
        if (stop_) {
            awaited_id_.clear();
            return ActionOutcome::stopped;
        }
        if (cancelling.empty() && !awaited_result_) {
            // Preemption: the world changed under a long command (a call cancelled during a
            // 180 s move). Cancel it, then wait for the robot to confirm, or for its timeout.
            cancelling = check_plan_after_running_step();
            if (!cancelling.empty()) {
                auto& e =
                    event(EventKind::command_cancelled, "cancelling " + command_string + ": " + cancelling);
                e.command_id = id;
                e.command = command_string;
                e.reason = cancelling;
                emit();
                link_.cancel(id);
            }
        }
    }
    awaited_id_.clear();
    // Done all the same (the robot finished first): the action happened, and the check
    // between actions replans. Stopped: the action did not happen.
    if (!cancelling.empty() && awaited_result_->outcome != robot::CommandOutcome::done) {
        reason = cancelling;
        return ActionOutcome::cancelled;
    }
    if (awaited_result_->outcome == robot::CommandOutcome::failed) {
        reason = command_string + " failed" +
                 (awaited_result_->reason.empty() ? "" : ": " + awaited_result_->reason);
        auto& e = event(EventKind::command_failed, reason);
        e.command_id = id;
        e.command = command_string;
        e.reason = awaited_result_->reason;
        emit();
        return ActionOutcome::failed;
    }
    auto& e = event(EventKind::command_done, command_string + " done");
    e.command_id = id;
    e.command = command_string;
    emit();
    return ActionOutcome::done;
}

// Waits `span` on the run's clock while handling what arrives; false when stopped.
bool Execution::pause(robot::Millis span) {
    const auto deadline = clock_.now() + span;
    while (auto input = wait_next(deadline)) {
        process(*input);
        if (stop_) return false;
    }
    return true;
}

void Execution::alert(const std::string& message, const std::string& action, const std::string& reason) {
    auto& e = event(EventKind::alert, message);
    e.action = action;
    e.reason = reason;
    emit();
    link_.report_alert(robot::RunAlert{options_.run_id, message, action, reason});
}

void Execution::report_effects(const std::string& action, const BeliefChanges& changes) {
    auto& e = event(EventKind::facts_changed, "");
    e.source = "action";
    e.action = action;
    std::string message = "effects";
    for (const auto& atom : changes.added) {
        e.added.push_back(belief_.to_string(atom));
        message += " +" + e.added.back();
    }
    for (const auto& atom : changes.deleted) {
        e.deleted.push_back(belief_.to_string(atom));
        message += " -" + e.deleted.back();
    }
    for (const auto& value : changes.fluents) {
        e.values.push_back(belief_.to_string(value));
        message += " " + e.values.back();
    }
    for (const auto& atom : changes.overruled) {
        e.overruled.push_back(belief_.to_string(atom));
        message += std::string(" (sensed ") + (belief_.holds(atom) ? "+" : "-") + e.overruled.back() +
                   " overrules the prediction)";
    }
    for (const auto& value : changes.overruled_values) {
        const pddl::FluentValue sensed{
            value.function, value.args, belief_.value(value.function, value.args).value_or(0.0), {}};
        e.overruled.push_back(belief_.to_string(sensed));
        message +=
            " (sensed " + e.overruled.back() + " overrules the predicted " + number_text(value.value) + ")";
    }
    e.message = message;
    emit();
}

RunResult Execution::finish(RunStatus status, std::string reason) {
    result_.status = status;
    result_.reason = std::move(reason);
    // A run that ends without its goals leaves nothing running on the robot.
    if (status == RunStatus::stopped || status == RunStatus::failed) {
        try {
            link_.stop();
        } catch (const std::exception&) {
            // The robot may already be gone; the run still ends cleanly.
        }
    }
    if (status == RunStatus::goals_reached || status == RunStatus::fallback_reached) {
        event(EventKind::goal_reached,
              status == RunStatus::goals_reached ? "goals reached" : "fallback reached");
        emit();
    }
    auto& e = event(EventKind::run_finished, std::string("run ") + to_string(status) +
                                                 (result_.reason.empty() ? "" : ": " + result_.reason));
    e.value = to_string(status);
    e.reason = result_.reason;
    emit();
    return result_;
}

RunResult Execution::run() {
    // Whatever escapes the loop (a subscriber's disk error, a link that throws)
    // ends the run as failed, and finish() tells the robot to stop first.
    try {
        return run_loop();
    } catch (const std::exception& error) {
        return abort_run(std::string("the executor aborted: ") + error.what());
    } catch (...) {
        return abort_run("the executor aborted on an unknown error");
    }
}

RunResult Execution::abort_run(std::string reason) {
    try {
        return finish(RunStatus::failed, reason);
    } catch (...) {
        // A subscriber failed again while reporting the end; the robot was told to stop already.
        result_.status = RunStatus::failed;
        result_.reason = std::move(reason);
        return result_;
    }
}

RunResult Execution::run_loop() {
    link_.set_event_handler([this](const robot::RobotEvent& robot_event) {
        push(Input{robot_event, std::chrono::steady_clock::now()});
    });
    {
        auto& e =
            event(EventKind::run_started, "run of " + mission_.use_case + " / " + mission_.problem_name +
                                              " on " + link_.describe() + " with " + planner_.describe());
        e.value = mission_.use_case;
        emit();
    }
    // A run whose actions would silently send the robot nothing never starts.
    if (const auto refused = check_mission(mission_); refused.has_errors()) {
        return finish(RunStatus::failed, refused.items().front().message);
    }
    if (options_.start_on_fallback && !mission_.fallback) {
        return finish(RunStatus::failed, "asked to pursue the fallback, but the use case has none");
    }
    try {
        link_.connect();
    } catch (const std::exception& error) {
        return finish(RunStatus::failed, std::string("cannot reach the robot: ") + error.what());
    }
    bool need_plan = true;
    while (true) {
        drain();
        if (stop_) return finish(RunStatus::stopped, stop_reason_);
        if (stuck_ && !wait_while_stuck()) {
            return finish(RunStatus::failed, "the robot stayed stuck for " +
                                                 std::to_string(options_.stuck_timeout.count()) + " ms");
        }
        if (stop_) return finish(RunStatus::stopped, stop_reason_);
        if (need_plan) {
            if (!make_plan()) return result_;
            need_plan = false;
        }
        const auto divergence = check_rest_of_plan();
        if (!divergence.empty()) {
            report_divergence(divergence);
            if (replan_loop(divergence)) {
                return finish(RunStatus::failed,
                              "replan loop: the new plan fails where the last one did, at " + divergence +
                                  ", with nothing done or observed in between; the planner does not follow "
                                  "the belief there");
            }
            last_divergence_ = divergence;
            need_plan = true;
            continue;
        }
        if (cursor_ == plan_.steps.size()) {
            return finish(on_fallback_ ? RunStatus::fallback_reached : RunStatus::goals_reached, {});
        }
        const auto step = plan_.steps[cursor_];
        std::string reason;
        fresh_plan_ = false;
        const auto outcome = execute(step, reason);
        acting_ = false;
        if (outcome == ActionOutcome::stopped) return finish(RunStatus::stopped, stop_reason_);
        if (outcome == ActionOutcome::cancelled) {
            // Not a failure of the action: the plan no longer holds. Replan from what is observed.
            report_divergence(reason);
            last_divergence_ = reason;
            need_plan = true;
            continue;
        }
        const auto text = belief_.to_string(step);
        if (outcome == ActionOutcome::failed) {
            auto& e =
                event(EventKind::action_failed, "action " + std::to_string(cursor_) + " failed: " + reason);
            e.action = text;
            e.step = static_cast<int>(cursor_);
            e.reason = reason;
            emit();
            // Failure policy: its retries are spent, so this ground action is out of the run's
            // next plans; when no plan does without it, make_plan turns to the fallback.
            if (planner_.exclude(step)) {
                alert("gave up on " + text + " for the rest of this run: " + reason, text, reason);
            } else {
                alert("gave up on " + text + ", but " + planner_.describe() +
                          " cannot leave it out of new plans",
                      text, reason);
            }
            need_plan = true;
            continue;
        }
        const auto changes = belief_.apply(step, sensed_);
        // A predicted effect the robot's values contradicted counts as observed.
        for (const auto& atom : changes.overruled)
            (belief_.holds(atom) ? observed_since_plan_.added : observed_since_plan_.deleted).push_back(atom);
        ++result_.actions_done;
        {
            auto& e = event(EventKind::action_done, "done: " + text);
            e.action = text;
            e.step = static_cast<int>(cursor_);
            emit();
        }
        if (!changes.empty()) report_effects(text, changes);
        ++cursor_;
    }
}

BackgroundRun::BackgroundRun(const Mission& mission, PlanSource& planner, robot::RobotLink& link,
                             robot::Clock& clock, RunOptions options)
    : execution_(mission, planner, link, clock, std::move(options)) {
    execution_.subscribe([this](const RunEvent& event) {
        {
            std::lock_guard lock(mutex_);
            events_.push_back(event);
        }
        changed_.notify_all();
    });
}

BackgroundRun::~BackgroundRun() {
    if (thread_.joinable()) {
        execution_.request_stop("the run's owner went away");
        thread_.join();
    }
}

void BackgroundRun::subscribe(std::function<void(const RunEvent&)> subscriber) {
    execution_.subscribe(std::move(subscriber));
}

void BackgroundRun::start() {
    thread_ = std::thread([this] {
        auto result = execution_.run();
        {
            std::lock_guard lock(mutex_);
            result_ = std::move(result);
            finished_ = true;
        }
        changed_.notify_all();
    });
}

std::vector<RunEvent> BackgroundRun::events_since(std::size_t from, std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, timeout, [&] { return events_.size() > from || finished_; });
    if (from >= events_.size()) return {};
    return {events_.begin() + static_cast<std::ptrdiff_t>(from), events_.end()};
}

bool BackgroundRun::finished() const {
    std::lock_guard lock(mutex_);
    return finished_;
}

RunResult BackgroundRun::wait() {
    if (thread_.joinable()) thread_.join();
    std::lock_guard lock(mutex_);
    return result_;
}

}  // namespace optio::executor
