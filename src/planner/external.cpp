// ExternalPlanner: runs any PDDL planner binary through /bin/sh with a command
// template, under setrlimit memory/CPU caps and a wall-clock SIGKILL, then
// reads its plan (IPC file or FF-style stdout) back into a typed plan.
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "planner/planner.h"
#if OPTIO_HAVE_PDDL_VALIDATOR
#include "pddl/validator.h"
#endif
#if OPTIO_HAVE_PDDL_WRITER
#include "pddl/writer.h"
#endif

namespace optio::planner {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string read_text(const fs::path& path) {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    return text;
}

// One step "name arg..." -> PlanStep, or a diagnostic naming the line.
bool parse_step(const std::string& words, const pddl::Domain& domain, const pddl::Problem& problem,
                pddl::Plan& plan, DiagnosticList& diagnostics, const std::string& file, std::uint32_t line) {
    std::istringstream in(lower(words));
    std::string name;
    in >> name;
    if (name.empty()) return true;
    auto action = domain.find_action(name);
    if (!action) {
        diagnostics.error("planner.external-plan", SourceSpan{file, line, 1},
                          "the planner's plan names an unknown action '" + name + "'");
        return false;
    }
    pddl::PlanStep step;
    step.action = *action;
    std::string arg;
    while (in >> arg) {
        auto object = problem.find_object(arg);
        if (!object) {
            diagnostics.error("planner.external-plan", SourceSpan{file, line, 1},
                              "the planner's plan names an unknown object '" + arg + "'");
            return false;
        }
        step.args.push_back(*object);
    }
    plan.steps.push_back(std::move(step));
    return true;
}

// IPC lines "(a x y)" (';' comments), or FF's "step 0: A X Y" / "        1: B".
std::optional<pddl::Plan> parse_plan_output(const std::string& text, const pddl::Domain& domain,
                                            const pddl::Problem& problem, DiagnosticList& diagnostics,
                                            const std::string& file, bool ff_style) {
    pddl::Plan plan;
    std::istringstream in(text);
    std::string raw;
    std::uint32_t line = 0;
    bool in_ff_plan = false;
    bool any = false;
    while (std::getline(in, raw)) {
        ++line;
        std::string s = raw.substr(0, raw.find(';'));
        const auto open = s.find('(');
        if (!ff_style) {
            if (open == std::string::npos) continue;
            const auto close = s.find(')', open);
            if (close == std::string::npos) continue;
            if (!parse_step(s.substr(open + 1, close - open - 1), domain, problem, plan, diagnostics, file,
                            line))
                return std::nullopt;
            any = true;
            continue;
        }
        const std::string l = lower(s);
        // FF: "step    0: A X Y", continued by "        1: B Y".
        const auto colon = l.find(':');
        if (colon == std::string::npos) continue;
        std::string head = l.substr(0, colon);
        const auto step_at = head.find("step");
        if (step_at != std::string::npos) {
            in_ff_plan = true;
            head = head.substr(step_at + 4);
        }
        if (!in_ff_plan) continue;
        const bool numbered_line = head.find_first_of("0123456789") != std::string::npos &&
                                   head.find_first_not_of(" \t0123456789") == std::string::npos;
        if (!numbered_line) continue;
        std::string rest = l.substr(colon + 1);
        rest = replace_all(replace_all(rest, "(", " "), ")", " ");
        if (!parse_step(rest, domain, problem, plan, diagnostics, file, line)) return std::nullopt;
        any = true;
    }
    if (!any && text.find("plan found") == std::string::npos &&
        text.find("found legal plan") == std::string::npos)
        return std::nullopt;
    return plan;
}

}  // namespace

PlanResult ExternalPlanner::plan(const pddl::Domain& domain, const pddl::Problem& problem,
                                 const PlanOptions& options) {
    const auto start = Clock::now();
    PlanResult result;
    fs::path dir = config_.work_directory;
    if (dir.empty()) {
        std::string pattern = (fs::temp_directory_path() / "optio-plan-XXXXXX").string();
        if (mkdtemp(pattern.data()) == nullptr) {
            result.diagnostics.error("planner.external-setup", {}, "cannot create a temporary directory");
            return result;
        }
        dir = pattern;
    } else {
        fs::create_directories(dir);
    }
    auto file_for = [&](const std::optional<std::string>& given, const std::string& model_file,
                        const char* name, auto writer) -> std::string {
        if (given) return *given;
        if (!model_file.empty() && fs::exists(model_file)) return model_file;
        const fs::path out = dir / name;
        std::ofstream(out) << writer();
        return out.string();
    };
#if OPTIO_HAVE_PDDL_WRITER
    const std::string domain_file =
        file_for(config_.domain_file, domain.file, "domain.pddl", [&] { return pddl::write_domain(domain); });
    const std::string problem_file = file_for(config_.problem_file, problem.file, "problem.pddl",
                                              [&] { return pddl::write_problem(problem, domain); });
#else
    const std::string domain_file =
        file_for(config_.domain_file, domain.file, "domain.pddl", [] { return ""; });
    const std::string problem_file =
        file_for(config_.problem_file, problem.file, "problem.pddl", [] { return ""; });
#endif
    const fs::path plan_file = dir / "plan.txt";
    const fs::path out_file = dir / "stdout.txt";
    const fs::path err_file = dir / "stderr.txt";
    std::string command = replace_all(config_.command, "{domain}", domain_file);
    command = replace_all(command, "{problem}", problem_file);
    command = replace_all(command, "{plan}", plan_file.string());

    const pid_t pid = fork();
    if (pid < 0) {
        result.diagnostics.error("planner.external-setup", {},
                                 std::string("fork failed: ") + std::strerror(errno));
        return result;
    }
    if (pid == 0) {
        setpgid(0, 0);
        if (options.memory_limit_mb > 0) {
            const rlim_t bytes = static_cast<rlim_t>(options.memory_limit_mb) * 1024 * 1024;
            rlimit limit{bytes, bytes};
            setrlimit(RLIMIT_AS, &limit);
        }
        if (options.time_limit_seconds) {
            const auto seconds = static_cast<rlim_t>(*options.time_limit_seconds + 1.0);
            rlimit limit{seconds, seconds + 1};
            setrlimit(RLIMIT_CPU, &limit);
        }
        if (!freopen(out_file.c_str(), "w", stdout) || !freopen(err_file.c_str(), "w", stderr)) _exit(127);
        if (chdir(dir.c_str()) != 0) _exit(127);
        execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    setpgid(pid, pid);
    int status = 0;
    bool killed_for_time = false;
    for (;;) {
        const pid_t done = waitpid(pid, &status, WNOHANG);
        if (done == pid) break;
        if (options.time_limit_seconds &&
            std::chrono::duration<double>(Clock::now() - start).count() > *options.time_limit_seconds) {
            kill(-pid, SIGKILL);
            waitpid(pid, &status, 0);
            killed_for_time = true;
            break;
        }
        // Polling keeps this free of signal handlers; 2 ms is far below any planner's start-up.
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    kill(-pid, SIGKILL);  // stray children of the shell
    result.statistics.total_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    result.statistics.search_seconds = result.statistics.total_seconds;
    if (WIFEXITED(status)) result.statistics.exit_status = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) result.statistics.signal = WTERMSIG(status);
    std::string err = read_text(err_file);
    if (err.size() > 4000) err = err.substr(err.size() - 4000);
    result.statistics.planner_stderr = err;
    rusage children{};
    getrusage(RUSAGE_CHILDREN, &children);
    result.statistics.peak_memory_mb = static_cast<std::size_t>(children.ru_maxrss) / 1024;

    const std::string out = read_text(out_file);
    const std::string lower_out = lower(out + err);
    if (killed_for_time || (result.statistics.signal && *result.statistics.signal == SIGXCPU)) {
        result.status = PlanStatus::time_limit;
        return result;
    }
    std::optional<pddl::Plan> plan;
    if (fs::exists(plan_file) && fs::file_size(plan_file) > 0)
        plan = parse_plan_output(read_text(plan_file), domain, problem, result.diagnostics,
                                 plan_file.string(), false);
    if (!plan && result.diagnostics.empty()) {
        const bool ff =
            out.find("step") != std::string::npos || lower_out.find("found legal plan") != std::string::npos;
        plan = parse_plan_output(out, domain, problem, result.diagnostics, "<stdout>", ff);
    }
    if (!plan) {
        if (result.diagnostics.has_errors()) {
            result.status = PlanStatus::planner_error;
        } else if (lower_out.find("unsolvable") != std::string::npos ||
                   lower_out.find("goal can be simplified to false") != std::string::npos) {
            result.status = PlanStatus::unsolvable;
        } else if (options.memory_limit_mb > 0 &&
                   (lower_out.find("memory") != std::string::npos ||
                    lower_out.find("bad_alloc") != std::string::npos ||
                    (result.statistics.signal &&
                     (*result.statistics.signal == SIGSEGV || *result.statistics.signal == SIGABRT)))) {
            result.status = PlanStatus::memory_limit;
        } else if (result.statistics.exit_status && *result.statistics.exit_status == 0) {
            result.status = PlanStatus::no_plan_found;
        } else {
            result.status = PlanStatus::planner_error;
            result.diagnostics.error(
                "planner.external-failed", {},
                "the external planner ended without a plan (" +
                    (result.statistics.signal
                         ? "signal " + std::to_string(*result.statistics.signal)
                         : "exit status " + std::to_string(result.statistics.exit_status.value_or(-1))) +
                    ")");
        }
        return result;
    }
    result.status = PlanStatus::solved;
    result.plan = std::move(plan);
    result.cost = static_cast<double>(result.plan->steps.size());
#if OPTIO_HAVE_PDDL_VALIDATOR
    if (options.validate) {
        const pddl::ValidationReport report = pddl::validate_plan(domain, problem, *result.plan);
        if (!report.valid) {
            result.status = PlanStatus::planner_error;
            result.diagnostics.error(
                "planner.invalid-plan", SourceSpan{problem.file},
                "the external planner's plan does not pass the validator: " + report.reason);
            result.plan.reset();
        } else {
            result.cost = report.cost;
            result.plan->cost = report.cost;
        }
    }
#endif
    std::error_code ignored;
    if (config_.work_directory.empty()) fs::remove_all(dir, ignored);
    return result;
}

}  // namespace optio::planner
