// Test helpers: a real mosquitto on a free loopback port in its own temp dir,
// a wait-for-condition with a deadline, and a small robot peer that answers
// every command (the stand-in for a robot driver behind the endpoint).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <netinet/in.h>
#include <pwd.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "robot/robot_link.h"

extern char** environ;

namespace optio::robot::testing {

namespace fs = std::filesystem;

// Polls `condition` until it holds or `timeout` passes; polling, not sleeping blind.
inline bool wait_until(const std::function<bool()>& condition,
                       std::chrono::milliseconds timeout = std::chrono::milliseconds(10000)) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!condition()) {
        if (std::chrono::steady_clock::now() > deadline) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return true;
}

inline fs::path make_temp_dir(const std::string& prefix) {
    std::string pattern = (fs::temp_directory_path() / (prefix + "-XXXXXX")).string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    return pattern;
}

// A port nobody listens on right now (bound, read, released).
inline int free_port() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = 0;
    ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
    socklen_t length = sizeof address;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
    ::close(fd);
    return ntohs(address.sin_port);
}

inline bool accepts_connections(int port) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = htons(static_cast<std::uint16_t>(port));
    const bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
    ::close(fd);
    return ok;
}

// Runs a program to completion (stdout and stderr dropped); returns its exit code.
inline int run_program(std::vector<std::string> args) {
    std::vector<char*> argv;
    for (auto& arg : args) argv.push_back(arg.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    pid_t pid = -1;
    const int rc = ::posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) return 127;
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// A broker account (the broker then refuses anonymous clients).
struct BrokerUser {
    std::string name;
    std::string password;
};

// A TLS listener's certificate, its key, and the CA file the broker trusts.
struct BrokerTls {
    fs::path certfile;
    fs::path keyfile;
    fs::path cafile;
};

class Broker {
public:
    explicit Broker(bool persistence = true, const std::vector<BrokerUser>& users = {},
                    const std::optional<BrokerTls>& tls = std::nullopt)
        : dir_(make_temp_dir("optio-mosquitto")), port_(free_port()) {
        const fs::path password_file = dir_ / "passwords";
        for (std::size_t i = 0; i < users.size(); ++i) {
            std::vector<std::string> args{"mosquitto_passwd", "-b"};
            if (i == 0) args.emplace_back("-c");  // create the file with the first user
            args.insert(args.end(), {password_file.string(), users[i].name, users[i].password});
            if (run_program(args) != 0) throw std::runtime_error("mosquitto_passwd failed");
        }
        std::ofstream config(dir_ / "mosquitto.conf");
        // Run as whoever runs the test (as root, mosquitto would switch to user
        // "mosquitto" and could not write its log and persistence file here).
        const passwd* me = ::getpwuid(::getuid());
        config << "user " << (me ? me->pw_name : "root") << "\n"
               << "listener " << port_ << " 127.0.0.1\n";
        if (tls) {
            config << "certfile " << tls->certfile.string() << "\n"
                   << "keyfile " << tls->keyfile.string() << "\n"
                   << "cafile " << tls->cafile.string() << "\n";
        }
        config << "allow_anonymous " << (users.empty() ? "true" : "false") << "\n"
               << "set_tcp_nodelay true\n"
               << "persistence " << (persistence ? "true" : "false") << "\n"
               << "persistence_location " << dir_.string() << "/\n"
               << "autosave_interval 1\n"
               << "log_dest file " << (dir_ / "mosquitto.log").string() << "\n";
        if (!users.empty()) config << "password_file " << password_file.string() << "\n";
        config.close();
        start();
    }
    ~Broker() {
        kill(SIGTERM);
        std::error_code ignored;
        fs::remove_all(dir_, ignored);
    }
    Broker(const Broker&) = delete;
    Broker& operator=(const Broker&) = delete;

    void start() {
        std::vector<std::string> args{MOSQUITTO_BINARY, "-c", (dir_ / "mosquitto.conf").string()};
        std::vector<char*> argv;
        for (auto& arg : args) argv.push_back(arg.data());
        argv.push_back(nullptr);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        const std::string console = (dir_ / "console.log").string();
        posix_spawn_file_actions_addopen(&actions, 1, console.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
        posix_spawn_file_actions_adddup2(&actions, 1, 2);
        const int rc = ::posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        if (rc != 0) throw std::runtime_error("cannot start mosquitto");
        if (!wait_until([this] { return accepts_connections(port_); }))
            throw std::runtime_error("mosquitto did not accept connections on port " + std::to_string(port_));
    }
    // SIGKILL: the broker vanishes without saving or sending wills, as in a crash.
    void kill(int signal = SIGKILL) {
        if (pid_ <= 0) return;
        ::kill(pid_, signal);
        int status = 0;
        ::waitpid(pid_, &status, 0);
        pid_ = -1;
    }
    void restart() {
        kill(SIGKILL);
        start();
    }
    [[nodiscard]] int port() const { return port_; }
    [[nodiscard]] pid_t pid() const { return pid_; }  // for CPU and memory figures
    [[nodiscard]] std::string url(const std::string& robot) const {
        return "mqtt://127.0.0.1:" + std::to_string(port_) + "/" + robot;
    }
    [[nodiscard]] const fs::path& dir() const { return dir_; }

private:
    fs::path dir_;
    int port_;
    pid_t pid_ = -1;
};

// A child process with stdout and stderr in one file, for the CLI and the bridges.
class Child {
public:
    Child(std::vector<std::string> args, fs::path output) : output_(std::move(output)) {
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, 1, output_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_adddup2(&actions, 1, 2);
        std::vector<char*> argv;
        for (auto& arg : args) argv.push_back(arg.data());
        argv.push_back(nullptr);
        const int rc = ::posix_spawnp(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        if (rc != 0) throw std::runtime_error("cannot start " + args[0]);
    }
    ~Child() {
        if (pid_ > 0) {
            ::kill(pid_, SIGKILL);
            wait();
        }
    }
    Child(const Child&) = delete;
    Child& operator=(const Child&) = delete;
    void signal(int number) { ::kill(pid_, number); }
    // The exit code, or 128 + signal, like a shell.
    int wait() {
        int status = 0;
        ::waitpid(pid_, &status, 0);
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    [[nodiscard]] std::string output() const {
        std::ifstream in(output_);
        return std::string(std::istreambuf_iterator<char>(in), {});
    }

private:
    fs::path output_;
    pid_t pid_ = -1;
};

// Collects events from a link, thread-safe, with waits on conditions.
class EventLog {
public:
    void operator()(const RobotEvent& event) {
        std::lock_guard lock(mutex_);
        events_.push_back(event);
    }
    std::function<void(const RobotEvent&)> handler() {
        return [this](const RobotEvent& event) { (*this)(event); };
    }
    template <class T>
    std::vector<T> all() const {
        std::lock_guard lock(mutex_);
        std::vector<T> out;
        for (const auto& event : events_)
            if (const auto* item = std::get_if<T>(&event)) out.push_back(*item);
        return out;
    }
    template <class T>
    bool wait_for_count(std::size_t count,
                        std::chrono::milliseconds timeout = std::chrono::milliseconds(10000)) {
        return wait_until([&] { return all<T>().size() >= count; }, timeout);
    }
    std::vector<CommandResult> finals() const {
        std::vector<CommandResult> out;
        for (const auto& result : all<CommandResult>())
            if (result.outcome != CommandOutcome::accepted) out.push_back(result);
        return out;
    }

private:
    mutable std::mutex mutex_;
    std::vector<RobotEvent> events_;
};

// A robot driver stand-in: answers accepted at once and done after `delay`,
// fails commands named "fail", and can publish variables.
class EchoRobot final : public RobotLink {
public:
    explicit EchoRobot(std::chrono::milliseconds delay = std::chrono::milliseconds(0)) : delay_(delay) {}
    ~EchoRobot() override { disconnect(); }
    void set_event_handler(std::function<void(const RobotEvent&)> handler) override {
        std::lock_guard lock(mutex_);
        handler_ = std::move(handler);
    }
    void connect() override {
        std::lock_guard lock(mutex_);
        if (worker_.joinable()) return;
        stopping_ = false;
        worker_ = std::thread([this] { run(); });
    }
    void send(const LowCommand& command) override {
        emit(CommandResult{command.id, CommandOutcome::accepted, ""});
        std::lock_guard lock(mutex_);
        queue_.push_back(command);
        wake_.notify_all();
    }
    void stop() override { ++stops_; }
    void disconnect() override {
        {
            std::lock_guard lock(mutex_);
            stopping_ = true;
        }
        wake_.notify_all();
        if (worker_.joinable()) worker_.join();
    }
    [[nodiscard]] std::string describe() const override { return "echo robot"; }
    void publish(const std::string& name, const std::string& value) { emit(VariableUpdate{name, value, 0}); }
    std::vector<LowCommand> received() const {
        std::lock_guard lock(mutex_);
        return received_;
    }
    int stops() const { return stops_; }

private:
    void emit(const RobotEvent& event) {
        std::function<void(const RobotEvent&)> handler;
        {
            std::lock_guard lock(mutex_);
            handler = handler_;
        }
        if (handler) handler(event);
    }
    void run() {
        std::unique_lock lock(mutex_);
        while (true) {
            wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
            if (stopping_) return;
            LowCommand command = queue_.front();
            queue_.pop_front();
            received_.push_back(command);
            // The command "runs" for delay_; a stop request during it does not cut it short.
            wake_.wait_for(lock, delay_, [this] { return stopping_; });
            if (stopping_) return;
            lock.unlock();
            if (command.name == "fail") {
                emit(CommandResult{command.id, CommandOutcome::failed, "asked to fail"});
            } else {
                emit(CommandResult{command.id, CommandOutcome::done, ""});
            }
            lock.lock();
        }
    }

    std::chrono::milliseconds delay_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::function<void(const RobotEvent&)> handler_;
    std::deque<LowCommand> queue_;
    std::vector<LowCommand> received_;
    std::atomic<int> stops_{0};
    bool stopping_ = false;
    std::thread worker_;
};

}  // namespace optio::robot::testing
