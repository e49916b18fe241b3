#include "executor/mission_loader.h"

#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/file.h"
#include "core/json_text.h"
#include "core/text.h"
#include "pddl/reader.h"
#include "rules/reader.h"
#include "usecase/reader.h"

namespace optio::executor {

namespace {

namespace fs = std::filesystem;

Diagnostic error_at(const std::string& code, const std::string& file, const std::string& message) {
    Diagnostic diagnostic;
    diagnostic.code = code;
    diagnostic.span.file = file;
    diagnostic.message = message;
    return diagnostic;
}

// "(robot_at charging_base)" -> atom, or nullopt when a name is unknown.
std::optional<pddl::GroundAtom> parse_atom(const std::string& text, const pddl::Domain& domain,
                                           const pddl::Problem& problem) {
    std::string cleaned;
    for (const char c : text) cleaned += (c == '(' || c == ')') ? ' ' : c;
    std::istringstream words(to_lower(cleaned));
    std::string name;
    if (!(words >> name)) return std::nullopt;
    const auto predicate = domain.find_predicate(name);
    if (!predicate) return std::nullopt;
    pddl::GroundAtom atom{*predicate, {}, {}};
    std::string arg;
    while (words >> arg) {
        const auto object = problem.find_object(arg);
        if (!object) return std::nullopt;
        atom.args.push_back(*object);
    }
    return atom;
}

// "(>= (battery_level) 20)" of a fallback (the compiler puts the function
// first) -> the planner's numeric goal, or nullopt when a name is unknown.
std::optional<planner::NumericGoal> numeric_goal(const usecase::NumericCondition& condition,
                                                 const pddl::Domain& domain, const pddl::Problem& problem) {
    if (condition.lhs.is_number || !condition.rhs.is_number) return std::nullopt;
    const auto function = domain.find_function(condition.lhs.function);
    if (!function) return std::nullopt;
    planner::NumericGoal goal;
    goal.function = *function;
    for (const auto& arg : condition.lhs.args) {
        const auto object = problem.find_object(arg);
        if (!object) return std::nullopt;
        goal.args.push_back(*object);
    }
    static constexpr pddl::Comparator COMPARATORS[] = {
        pddl::Comparator::less, pddl::Comparator::less_equal, pddl::Comparator::equal,
        pddl::Comparator::greater_equal, pddl::Comparator::greater};
    goal.comparator = COMPARATORS[static_cast<int>(condition.comparator)];  // usecase::Comparator's order
    goal.value = condition.rhs.number;
    return goal;
}

Result<std::size_t> pick_problem(const std::vector<std::string>& names, const std::string& wanted,
                                 const std::string& file) {
    if (names.empty())
        return error_at("executor.unknown-problem", file, "the use case has no problem to run");
    if (wanted.empty()) return std::size_t{0};
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i] == wanted) return i;
    }
    auto diagnostic = error_at("executor.unknown-problem", file, "no problem named '" + wanted + "'");
    const auto suggestion = closest_match(wanted, names);
    if (!suggestion.empty()) diagnostic.notes.push_back("did you mean '" + suggestion + "'?");
    std::string all;
    for (const auto& name : names) all += (all.empty() ? "" : ", ") + name;
    diagnostic.notes.push_back("problems: " + all);
    return diagnostic;
}

void merge_rules(Mission& mission, const rules::RuleSet& high_to_low, const rules::RuleSet& low_to_high) {
    mission.rules.high_to_low = high_to_low.high_to_low;
    mission.rules.low_to_high = low_to_high.low_to_high;
    // A single file may hold both directions.
    for (const auto& rule : high_to_low.low_to_high) mission.rules.low_to_high.push_back(rule);
    for (const auto& rule : low_to_high.high_to_low) mission.rules.high_to_low.push_back(rule);
}

// "" when every field the loader reads has the type it expects, else what is wrong.
std::string manifest_shape_error(const nlohmann::json& manifest) {
    if (!manifest.is_object()) return "manifest.json must be a JSON object";
    const auto string_or_absent = [](const nlohmann::json& object, const char* key) {
        const auto it = object.find(key);
        return it == object.end() || it->is_string();
    };
    if (!string_or_absent(manifest, "use_case")) return "'use_case' must be a string";
    const std::pair<const char*, std::vector<const char*>> lists[] = {
        {"problems", {"name", "file"}}, {"actions", {"kind", "action"}}, {"predicates", {"predicate"}}};
    for (const auto& [list, keys] : lists) {
        const auto it = manifest.find(list);
        if (it == manifest.end()) continue;
        if (!it->is_array()) return std::string("'") + list + "' must be a list";
        for (std::size_t i = 0; i < it->size(); ++i) {
            const auto& entry = (*it)[i];
            const std::string where = std::string(list) + "[" + std::to_string(i) + "]";
            if (!entry.is_object()) return where + " must be an object";
            for (const char* key : keys) {
                if (!string_or_absent(entry, key)) return where + "." + key + " must be a string";
            }
        }
    }
    if (const auto fallback = manifest.find("fallback"); fallback != manifest.end()) {
        if (!fallback->is_array()) return "'fallback' must be a list of facts";
        for (const auto& fact : *fallback) {
            if (!fact.is_string()) return "'fallback' must be a list of facts (strings)";
        }
    }
    return {};
}

Result<LoadedMission> load_bundle_folder(const std::string& folder, const std::string& problem_name,
                                         const std::string& robot_override) {
    const auto manifest_path = (fs::path(folder) / "manifest.json").string();
    // A missing manifest, or a folder in its place, means the folder is no bundle.
    auto manifest_text =
        read_text_file(manifest_path, "executor.bundle-incomplete", "the bundle's manifest.json");
    if (!manifest_text.ok()) return manifest_text.diagnostics();
    auto parsed = parse_json_text(manifest_text.value(), manifest_path, "executor.bundle-manifest");
    if (!parsed.ok()) return parsed.diagnostics();
    const nlohmann::json& manifest = parsed.value();
    if (const auto shape = manifest_shape_error(manifest); !shape.empty())
        return error_at("executor.bundle-manifest", manifest_path, "malformed manifest: " + shape);
    auto domain = pddl::read_domain_file((fs::path(folder) / "domain.pddl").string());
    if (!domain.ok()) return domain.diagnostics();
    auto shared_domain = std::make_shared<pddl::Domain>(std::move(domain).value());

    std::vector<std::string> names;
    std::vector<std::string> files;
    for (const auto& entry : manifest.value("problems", nlohmann::json::array())) {
        names.push_back(entry.value("name", ""));
        files.push_back(entry.value("file", ""));
    }
    const auto index = pick_problem(names, problem_name, manifest_path);
    if (!index.ok()) return index.diagnostics();
    auto problem = pddl::read_problem_file((fs::path(folder) / files[*index]).string(), *shared_domain);
    if (!problem.ok()) return problem.diagnostics();

    LoadedMission loaded;
    loaded.problem_names = names;
    loaded.robot_dir = robot_override.empty() ? (fs::path(folder) / "robot").string() : robot_override;
    auto robot = usecase::read_robot_profile(loaded.robot_dir);
    if (!robot.ok()) return robot.diagnostics();

    auto& mission = loaded.mission;
    mission.use_case = manifest.value("use_case", fs::path(folder).filename().string());
    mission.problem_name = names[*index];
    mission.domain = shared_domain;
    mission.problem = std::make_shared<pddl::Problem>(std::move(problem).value());
    auto high = rules::read_rules_file((fs::path(folder) / "high_to_low.rules").string());
    if (!high.ok()) return high.diagnostics();
    auto low = rules::read_rules_file((fs::path(folder) / "low_to_high.rules").string());
    if (!low.ok()) return low.diagnostics();
    merge_rules(mission, *high, *low);
    mission.rules_source = (fs::path(folder) / "high_to_low.rules").string();
    mission.catalogue = robot->catalogue;
    mission.link = robot->link;
    for (const auto& action : manifest.value("actions", nlohmann::json::array())) {
        if (action.value("kind", "") == "recovery")
            mission.recovery_actions.insert(action.value("action", ""));
        if (action.value("bookkeeping", false))
            mission.bookkeeping_actions.insert(action.value("action", ""));
    }
    for (const auto& predicate : manifest.value("predicates", nlohmann::json::array())) {
        if (predicate.contains("event")) mission.event_predicates.insert(predicate.value("predicate", ""));
    }
    const auto fallback = manifest.value("fallback", std::vector<std::string>{});
    if (!fallback.empty()) {
        GoalSet goals;
        goals.label = "fallback";
        for (const auto& text : fallback) {
            if (usecase::is_numeric_goal(text)) {
                const auto condition = usecase::parse_condition(text);
                const auto goal = condition.ok() ? numeric_goal(*condition, *mission.domain, *mission.problem)
                                                 : std::nullopt;
                if (!goal) {
                    return error_at("executor.bundle-manifest", manifest_path,
                                    "fallback goal '" + text +
                                        "' must compare a known function of known objects with a number");
                }
                goals.numeric.push_back(*goal);
                continue;
            }
            const auto atom = parse_atom(text, *mission.domain, *mission.problem);
            if (!atom) {
                return error_at("executor.bundle-manifest", manifest_path,
                                "fallback fact '" + text + "' names an unknown predicate or object");
            }
            goals.positive.push_back(*atom);
        }
        mission.fallback = goals;
    }
    return loaded;
}

}  // namespace

Result<Mission> mission_from_bundle(const compiler::Bundle& bundle, const usecase::RobotProfile& robot,
                                    const std::string& problem) {
    std::vector<std::string> names;
    for (const auto& compiled : bundle.problems) names.push_back(compiled.name);
    const auto index = pick_problem(names, problem, bundle.manifest.use_case);
    if (!index.ok()) return index.diagnostics();
    Mission mission;
    mission.use_case = bundle.manifest.use_case;
    mission.problem_name = names[*index];
    auto domain = std::make_shared<pddl::Domain>(bundle.domain);
    mission.problem = std::make_shared<pddl::Problem>(bundle.problems[*index].problem);
    mission.domain = domain;
    merge_rules(mission, bundle.high_to_low, bundle.low_to_high);
    mission.catalogue = robot.catalogue;
    mission.link = robot.link;
    for (const auto& action : bundle.manifest.actions) {
        if (action.kind == compiler::ActionKind::recovery) mission.recovery_actions.insert(action.action);
        if (action.bookkeeping) mission.bookkeeping_actions.insert(action.action);
    }
    mission.rules_source = "the use case's rules (high_to_low)";
    for (const auto& source : bundle.manifest.sources) {
        if (source.role == "use case") mission.rules_source = source.path + " (rules.high_to_low)";
    }
    for (const auto& predicate : bundle.manifest.predicates) {
        if (!predicate.event.empty()) mission.event_predicates.insert(predicate.predicate);
    }
    if (!bundle.fallback.empty() || !bundle.fallback_conditions.empty()) {
        GoalSet goals;
        goals.label = "fallback";
        goals.positive = bundle.fallback;
        for (const auto& condition : bundle.fallback_conditions) {
            // The compiler checked the names and put the function first.
            if (auto goal = numeric_goal(condition, *mission.domain, *mission.problem))
                goals.numeric.push_back(*goal);
        }
        mission.fallback = goals;
    }
    return mission;
}

Result<LoadedMission> load_mission(const std::string& path, const std::string& problem,
                                   const std::string& robot_dir, const usecase::ProblemExtension& extension) {
    std::error_code error;
    if (!fs::exists(path, error)) {
        return error_at("executor.no-such-input", path,
                        "no use case file or bundle folder at '" + path + "'");
    }
    if (fs::is_directory(path, error)) {
        if (!extension.empty()) {
            return error_at("executor.extension-needs-use-case", path,
                            "parameters, objects, initial facts and goals can only be given to a use case "
                            "file, not to the "
                            "compiled bundle '" +
                                path + "': run the use case's .yaml file");
        }
        return load_bundle_folder(path, problem, robot_dir);
    }
    compiler::Options options;
    options.extension = extension;
    options.extension.problem = problem;
    options.extension.bind_parameters = true;  // a mission: declared parameters are bound or refused
    auto bundle = compiler::compile_file(path, robot_dir, options);
    if (!bundle.ok()) return bundle.diagnostics();
    // The profile the compiler used: given, else <dir of file>/../robots/<robot>.
    std::string profile_dir = robot_dir;
    if (profile_dir.empty()) {
        profile_dir = (fs::path(path).parent_path() / ".." / "robots" / bundle->manifest.robot)
                          .lexically_normal()
                          .string();
        for (const auto& source : bundle->manifest.sources) {
            if (source.role == "robot.yaml") profile_dir = fs::path(source.path).parent_path().string();
        }
    }
    auto robot = usecase::read_robot_profile(profile_dir);
    if (!robot.ok()) return robot.diagnostics();
    auto mission = mission_from_bundle(*bundle, *robot, problem);
    if (!mission.ok()) return mission.diagnostics();
    LoadedMission loaded;
    loaded.mission = std::move(mission).value();
    loaded.robot_dir = profile_dir;
    for (const auto& compiled : bundle->problems) loaded.problem_names.push_back(compiled.name);
    loaded.warnings = bundle->diagnostics;
    return loaded;
}

}  // namespace optio::executor
