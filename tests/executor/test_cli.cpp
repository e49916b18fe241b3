// `optio run` and `optio runs` as a real child process: exit codes, trace
// file, run history, and SIGINT in the middle of a run.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "executor/run_history.h"

namespace fs = std::filesystem;
using namespace optio::executor;

namespace {

const std::string OPTIO = std::string(OPTIO_BINARY_DIR) + "/src/cli/optio";
const std::string FIXTURES = std::string(OPTIO_SOURCE_DIR) + "/tests/executor/fixtures/";

// A bundle folder (as `optio compile` writes it) from the hand-written announcer fixture.
class BundleDir {
public:
    BundleDir() {
        root_ = fs::temp_directory_path() /
                ("optio-exec-" + std::to_string(::getpid()) + "-" + std::to_string(counter_++));
        fs::remove_all(root_);
        fs::create_directories(root_ / "bundle" / "robot");
        fs::copy_file(FIXTURES + "announcer_domain.pddl", root_ / "bundle" / "domain.pddl");
        fs::copy_file(FIXTURES + "announcer_problem.pddl", root_ / "bundle" / "problem-lunch.pddl");
        fs::copy_file(FIXTURES + "announcer.rules", root_ / "bundle" / "high_to_low.rules");
        std::ofstream(root_ / "bundle" / "low_to_high.rules") << "";
        for (const auto& entry :
             fs::directory_iterator(std::string(OPTIO_SOURCE_DIR) + "/examples/robots/clarc")) {
            fs::copy_file(entry.path(), root_ / "bundle" / "robot" / entry.path().filename());
        }
        std::ofstream(root_ / "bundle" / "manifest.json")
            << R"J({"use_case": "announcer", "problems": [{"name": "lunch", "file": "problem-lunch.pddl"}],)J"
            << R"J( "actions": [], "predicates": [], "fallback": ["(robot_at charging_base)"]})J";
    }
    ~BundleDir() { fs::remove_all(root_); }
    [[nodiscard]] std::string path(const std::string& name) const { return (root_ / name).string(); }
    void write(const std::string& name, const std::string& text) const {
        std::ofstream(root_ / name) << text;
    }

private:
    fs::path root_;
    static inline int counter_ = 0;
};

struct Child {
    pid_t pid = -1;
    std::string out_file;
};

Child spawn(const std::vector<std::string>& args, const std::string& out_file) {
    Child child;
    child.out_file = out_file;
    child.pid = ::fork();
    if (child.pid == 0) {
        const int fd = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(fd, 1);
        ::dup2(fd, 2);
        std::vector<char*> argv;
        argv.push_back(const_cast<char*>(OPTIO.c_str()));
        for (const auto& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
        argv.push_back(nullptr);
        ::execv(OPTIO.c_str(), argv.data());
        ::_exit(127);
    }
    return child;
}

// Exit status, or -1 if the child did not end before the deadline (then it is killed).
int wait_for(pid_t pid, std::chrono::seconds limit) {
    const auto deadline = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < deadline) {
        int status = 0;
        if (::waitpid(pid, &status, WNOHANG) == pid) {
            return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    return -1;
}

std::string read_file(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

bool wait_until_file_contains(const std::string& path, const std::string& needle,
                              std::chrono::seconds limit) {
    const auto deadline = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < deadline) {
        if (read_file(path).find(needle) != std::string::npos) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
}

std::string last_line(const std::string& text) {
    auto end = text.find_last_not_of('\n');
    if (end == std::string::npos) return {};
    const auto start = text.rfind('\n', end);
    return text.substr(start == std::string::npos ? 0 : start + 1,
                       end - (start == std::string::npos ? 0 : start + 1) + 1);
}

}  // namespace

TEST(Cli, RunCompletesWritesTraceAndHistory) {
    BundleDir dir;
    const auto child = spawn({"run", dir.path("bundle"), "--virtual-time", "--trace", dir.path("trace.jsonl"),
                              "--history", dir.path("runs.sqlite")},
                             dir.path("out.txt"));
    ASSERT_EQ(wait_for(child.pid, std::chrono::seconds(60)), 0) << read_file(dir.path("out.txt"));
    const auto output = read_file(dir.path("out.txt"));
    EXPECT_NE(output.find("robot: MOVE TO hall_announce"), std::string::npos) << output;
    EXPECT_NE(output.find("goals reached"), std::string::npos);
    const auto trace = read_file(dir.path("trace.jsonl"));
    EXPECT_EQ(trace.rfind("{\"seq\":1,\"t_ms\":0,\"event\":\"run_started\"", 0), 0u) << trace.substr(0, 200);
    EXPECT_NE(last_line(trace).find("\"event\":\"run_finished\""), std::string::npos);
    EXPECT_NE(trace.find("\"command\":\"say(\\\"I have finished for now"), std::string::npos);

    auto history = RunHistory::open(dir.path("runs.sqlite"));
    ASSERT_TRUE(history.ok());
    const auto runs = (*history)->list();
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].status, "goals-reached");
    EXPECT_EQ(runs[0].use_case, "announcer");
    EXPECT_EQ(runs[0].problem, "lunch");
    EXPECT_EQ(runs[0].actions, 4);
    EXPECT_EQ(runs[0].commands, 9);
    const auto events = (*history)->events(runs[0].id);
    ASSERT_FALSE(events.empty());
    EXPECT_EQ(events.back().kind, "run_finished");
    EXPECT_EQ(static_cast<std::int64_t>(events.size()), runs[0].event_count);

    const auto show =
        spawn({"runs", "show", std::to_string(runs[0].id), "--history", dir.path("runs.sqlite")},
              dir.path("show.txt"));
    ASSERT_EQ(wait_for(show.pid, std::chrono::seconds(30)), 0);
    EXPECT_NE(read_file(dir.path("show.txt")).find("status:   goals-reached"), std::string::npos)
        << read_file(dir.path("show.txt"));
    const auto missing =
        spawn({"runs", "show", "999", "--history", dir.path("runs.sqlite")}, dir.path("missing.txt"));
    EXPECT_EQ(wait_for(missing.pid, std::chrono::seconds(30)), 2);
    EXPECT_NE(read_file(dir.path("missing.txt")).find("no run with id 999"), std::string::npos);
}

TEST(Cli, SigintMidRunLeavesACompleteRunRecord) {
    BundleDir dir;
    dir.write("slow.yaml", "durations: {default: 50ms, move: 60s}\n");
    const auto child = spawn({"run", dir.path("bundle"), "--scenario", dir.path("slow.yaml"), "--trace",
                              dir.path("trace.jsonl"), "--history", dir.path("runs.sqlite")},
                             dir.path("out.txt"));
    ASSERT_TRUE(wait_until_file_contains(dir.path("trace.jsonl"), "move(\\\"hall_announce\\\")",
                                         std::chrono::seconds(30)))
        << read_file(dir.path("out.txt"));
    ASSERT_EQ(::kill(child.pid, SIGINT), 0);
    EXPECT_EQ(wait_for(child.pid, std::chrono::seconds(30)), 130) << read_file(dir.path("out.txt"));

    const auto trace = read_file(dir.path("trace.jsonl"));
    EXPECT_NE(trace.find("\"event\":\"stop_requested\""), std::string::npos);
    EXPECT_NE(last_line(trace).find("\"event\":\"run_finished\""), std::string::npos) << last_line(trace);
    auto history = RunHistory::open(dir.path("runs.sqlite"));
    ASSERT_TRUE(history.ok());
    const auto runs = (*history)->list();
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].status, "stopped");
    EXPECT_EQ(runs[0].reason, "SIGINT");
    EXPECT_FALSE(runs[0].finished_at.empty());
    const auto events = (*history)->events(runs[0].id);
    ASSERT_FALSE(events.empty());
    EXPECT_EQ(events.back().kind, "run_finished");
    // The robot was told to stop: the running move is reported failed "stopped".
    EXPECT_NE(read_file(dir.path("out.txt")).find("robot: stop"), std::string::npos)
        << read_file(dir.path("out.txt"));
}

TEST(Cli, KilledRunShowsAsInterruptedWithItsEvents) {
    BundleDir dir;
    dir.write("slow.yaml", "durations: {default: 50ms, move: 60s}\n");
    const auto child = spawn({"run", dir.path("bundle"), "--scenario", dir.path("slow.yaml"), "--trace",
                              dir.path("trace.jsonl"), "--history", dir.path("runs.sqlite"), "-q"},
                             dir.path("out.txt"));
    ASSERT_TRUE(wait_until_file_contains(dir.path("trace.jsonl"), "move(\\\"hall_announce\\\")",
                                         std::chrono::seconds(30)));
    ASSERT_EQ(::kill(child.pid, SIGKILL), 0);
    EXPECT_EQ(wait_for(child.pid, std::chrono::seconds(30)), 128 + SIGKILL);
    auto history = RunHistory::open(dir.path("runs.sqlite"));
    ASSERT_TRUE(history.ok());
    const auto runs = (*history)->list();
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].status, "interrupted");
    EXPECT_GE(runs[0].event_count, 5);
}

TEST(Cli, BadInputsExitWithInputError) {
    BundleDir dir;
    auto run = [&](std::vector<std::string> args) {
        const auto child = spawn(args, dir.path("bad.txt"));
        return wait_for(child.pid, std::chrono::seconds(30));
    };
    EXPECT_EQ(run({"run", dir.path("nothing-here"), "--no-history"}), 2);
    EXPECT_NE(read_file(dir.path("bad.txt")).find("executor.no-such-input"), std::string::npos);
    EXPECT_EQ(run({"run", dir.path("bundle"), "--problem", "lunh", "--no-history"}), 2);
    EXPECT_NE(read_file(dir.path("bad.txt")).find("did you mean 'lunch'?"), std::string::npos);
    dir.write("bad-scenario.yaml", "faults:\n  - command: move\n    fial: 1\n");
    EXPECT_EQ(run({"run", dir.path("bundle"), "--scenario", dir.path("bad-scenario.yaml"), "--no-history"}),
              2);
    EXPECT_NE(read_file(dir.path("bad.txt")).find("bad-scenario.yaml:3:5"), std::string::npos)
        << read_file(dir.path("bad.txt"));
    EXPECT_EQ(run({"run", dir.path("bundle"), "--robot", "carrier-pigeon", "--no-history"}), 2);
}

TEST(Cli, NoPlanEndsInTheFallbackWithItsExitCode) {
    BundleDir dir;
    // A blocked door from the start; the fallback (robot at the base) already holds.
    dir.write("bundle/low_to_high.rules", "If: $person_detected is true\n    add(door_blocked)\n");
    dir.write("blocked.yaml", "events:\n  - when: start\n    set: {person_detected: true}\n");
    const auto child = spawn(
        {"run", dir.path("bundle"), "--virtual-time", "--scenario", dir.path("blocked.yaml"), "--no-history"},
        dir.path("out.txt"));
    EXPECT_EQ(wait_for(child.pid, std::chrono::seconds(60)), 30) << read_file(dir.path("out.txt"));
    EXPECT_NE(read_file(dir.path("out.txt")).find("pursuing the fallback"), std::string::npos);
}

TEST(Cli, QuietSilencesTheSimulatedRobotToo) {
    BundleDir dir;
    const auto child =
        spawn({"run", dir.path("bundle"), "--virtual-time", "-q", "--no-history"}, dir.path("out.txt"));
    ASSERT_EQ(wait_for(child.pid, std::chrono::seconds(60)), 0) << read_file(dir.path("out.txt"));
    const auto output = read_file(dir.path("out.txt"));
    EXPECT_EQ(output.find("robot: "), std::string::npos) << output;
    EXPECT_EQ(output.find("MOVE TO"), std::string::npos) << output;
}

TEST(Cli, RunsListAlignsItsColumnsAndCountsReplansAcrossTheFallback) {
    BundleDir dir;
    const std::string examples = std::string(OPTIO_SOURCE_DIR) + "/examples/";
    // One replan for the goals (the first "no"), then the budget of 1 is spent:
    // the second "no" leads to the fallback, planned by a second replan.
    const auto reminder = spawn({"run", examples + "usecases/reminder.yaml", "--scenario",
                                 examples + "scenarios/reminder-refuses-twice.yaml", "--max-replans", "1",
                                 "--virtual-time", "-q", "--history", dir.path("runs.sqlite")},
                                dir.path("reminder.txt"));
    ASSERT_EQ(wait_for(reminder.pid, std::chrono::seconds(60)), 30) << read_file(dir.path("reminder.txt"));
    // A use case and problem longer than any fixed column width.
    const auto checkpoint =
        spawn({"run", examples + "usecases/videocall-checkpoint.yaml", "--problem", "person_left_during_call",
               "--virtual-time", "-q", "--history", dir.path("runs.sqlite")},
              dir.path("checkpoint.txt"));
    ASSERT_EQ(wait_for(checkpoint.pid, std::chrono::seconds(60)), 0) << read_file(dir.path("checkpoint.txt"));

    auto history = RunHistory::open(dir.path("runs.sqlite"));
    ASSERT_TRUE(history.ok());
    const auto runs = (*history)->list();
    ASSERT_EQ(runs.size(), 2u);
    const auto& fallback = runs[0].use_case == "reminder" ? runs[0] : runs[1];
    EXPECT_EQ(fallback.status, "fallback-reached");
    EXPECT_EQ(fallback.replans, 2) << "the replan towards the fallback counts too";

    const auto list = spawn({"runs", "list", "--history", dir.path("runs.sqlite")}, dir.path("list.txt"));
    ASSERT_EQ(wait_for(list.pid, std::chrono::seconds(30)), 0);
    std::istringstream lines(read_file(dir.path("list.txt")));
    std::vector<std::string> rows;
    for (std::string line; std::getline(lines, line);) rows.push_back(line);
    ASSERT_EQ(rows.size(), 3u) << read_file(dir.path("list.txt"));
    // Every column starts where its header does, however long the cells.
    for (const std::string header : {"STARTED", "STATUS", "USE CASE / PROBLEM", "ACTIONS", "REPLANS"}) {
        const auto column = rows[0].find(header);
        ASSERT_NE(column, std::string::npos) << header;
        for (std::size_t r = 1; r < rows.size(); ++r) {
            ASSERT_GT(rows[r].size(), column) << rows[r];
            EXPECT_EQ(rows[r][column - 1], ' ') << header << " in: " << rows[r];
            EXPECT_NE(rows[r][column], ' ') << header << " in: " << rows[r];
        }
    }
    EXPECT_NE(read_file(dir.path("list.txt")).find("reminder / morning"), std::string::npos);
    EXPECT_NE(read_file(dir.path("list.txt")).find("videocall-checkpoint / person_left_during_call"),
              std::string::npos);
}
