// Two studio processes on one project folder: of the saves made from the same
// revision, exactly one wins and the rest get 409, as within one process.
// Stale temporary files of killed saves are removed at start-up.
#include <barrier>
#include <csignal>
#include <thread>
#include <utility>
#include <vector>

#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include "studio_fixture.h"

namespace optio::server::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A studio in a forked child: a process of its own, with its own Project
// and mutex. Its port comes back through a pipe.
class StudioProcess {
public:
    explicit StudioProcess(const fs::path& project) {
        int fds[2];
        if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
        pid_ = ::fork();
        if (pid_ < 0) throw std::runtime_error("fork failed");
        if (pid_ == 0) {
            ::close(fds[0]);
            ServerOptions options;
            options.project_dir = project;
            options.port = 0;
            options.threads = 8;
            StudioServer server(options);
            auto bound = server.bind();
            const int port = bound.ok() ? *bound : -1;
            if (::write(fds[1], &port, sizeof port) != sizeof port) ::_exit(2);
            ::close(fds[1]);
            if (port > 0) server.run();
            ::_exit(0);
        }
        ::close(fds[1]);
        if (::read(fds[0], &port_, sizeof port_) != sizeof port_) port_ = -1;
        ::close(fds[0]);
    }
    ~StudioProcess() {
        ::kill(pid_, SIGKILL);
        int status = 0;
        ::waitpid(pid_, &status, 0);
    }
    StudioProcess(const StudioProcess&) = delete;
    StudioProcess& operator=(const StudioProcess&) = delete;
    [[nodiscard]] int port() const { return port_; }

private:
    pid_t pid_ = -1;
    int port_ = -1;
};

fs::path fresh_project() {
    const fs::path project = make_temp_dir("optio-two-studios") / "project";
    write_text(project / "usecases" / "announcer.yaml", "name: announcer\nrobot: clarc\n");
    return project;
}

json body_of(const httplib::Result& result) {
    return result ? json::parse(result->body, nullptr, false) : json();
}

TEST(SavesAcrossProcesses, OneSaveWinsPerRevisionBetweenTwoStudios) {
    const fs::path project = fresh_project();
    StudioProcess first(project);
    StudioProcess second(project);
    ASSERT_GT(first.port(), 0);
    ASSERT_GT(second.port(), 0);
    constexpr int CLIENTS = 10;
    constexpr int ROUNDS = 20;
    for (int round = 0; round < ROUNDS; ++round) {
        SCOPED_TRACE("round " + std::to_string(round));
        httplib::Client reader("127.0.0.1", first.port());
        const std::string base = body_of(reader.Get("/api/usecases/announcer"))["revision"];
        std::vector<std::pair<int, std::string>> answers(CLIENTS);  // status, revision saved
        std::barrier start(CLIENTS);
        std::vector<std::thread> clients;
        for (int c = 0; c < CLIENTS; ++c) {
            clients.emplace_back([&, c] {
                httplib::Client client("127.0.0.1", c % 2 == 0 ? first.port() : second.port());
                client.set_read_timeout(10, 0);
                const json body = {
                    {"revision", base},
                    {"text", "name: announcer\nrobot: clarc\ndescription: round " + std::to_string(round) +
                                 " client " + std::to_string(c) + "\n"}};
                start.arrive_and_wait();
                auto result = client.Put("/api/usecases/announcer", body.dump(), "application/json");
                answers[c] = {result ? result->status : -1,
                              result ? body_of(result).value("revision", "") : ""};
            });
        }
        for (auto& t : clients) t.join();
        int won = 0;
        std::string winner;
        for (const auto& [status, revision] : answers) {
            if (status == 200) {
                ++won;
                winner = revision;
            } else {
                EXPECT_EQ(status, 409);
            }
        }
        ASSERT_EQ(won, 1);
        EXPECT_EQ(revision_of(read_text(project / "usecases" / "announcer.yaml")), winner);
    }
    std::error_code ignored;
    fs::remove_all(project.parent_path(), ignored);
}

TEST(SavesAcrossProcesses, StaleTemporariesAreRemovedAtStartUpButNotLockedOnes) {
    const fs::path project = fresh_project();
    const fs::path stale = project / "usecases" / ".announcer.yaml.tmp-4242-0";
    const fs::path fresh = project / "usecases" / ".announcer.yaml.tmp-4242-1";
    const fs::path in_use = project / "robots" / "clarc" / ".low_actions.csv.tmp-4243-0";
    const fs::path lookalike = project / "usecases" / "notes.tmp-1.yaml";
    for (const auto& path : {stale, fresh, in_use, lookalike}) write_text(path, "half a save");
    const auto old = fs::file_time_type::clock::now() - std::chrono::minutes(5);
    fs::last_write_time(stale, old);
    fs::last_write_time(in_use, old);
    fs::last_write_time(lookalike, old);
    // A save still under way in another process holds its temporary file locked.
    const int held = ::open(in_use.c_str(), O_RDONLY);
    ASSERT_GE(held, 0);
    ASSERT_EQ(::flock(held, LOCK_EX), 0);
    {
        StudioProcess studio(project);
        ASSERT_GT(studio.port(), 0);
        // Bound means the Project was built, so the clean-up has run.
        EXPECT_FALSE(fs::exists(stale));
        EXPECT_TRUE(fs::exists(fresh));
        EXPECT_TRUE(fs::exists(in_use));
        EXPECT_TRUE(fs::exists(lookalike));
        EXPECT_EQ(read_text(project / "usecases" / "announcer.yaml"), "name: announcer\nrobot: clarc\n");
    }
    ::close(held);
    std::error_code ignored;
    fs::remove_all(project.parent_path(), ignored);
}

}  // namespace
}  // namespace optio::server::testing
