// ProcessLink: a robot bridge run as a child process, speaking the Optio
// robot protocol (docs/robot-protocol.md) as JSON lines: commands, stop and
// sync requests on its stdin, results, variable updates and status on its
// stdout; its stderr is passed through, prefixed, and the last lines are kept
// for the report. A bridge can be written in any language. When the child
// dies, the link reports the robot offline with the exit status and fails
// every command still pending, so the executor never waits for a dead robot.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include <sys/types.h>

#include "robot/robot_link.h"

namespace optio::robot::process {

using Millis = std::chrono::milliseconds;

struct ProcessOptions {
    std::vector<std::string> argv;       // argv[0] is looked up in PATH
    std::string working_dir;             // empty: inherit
    Millis hello_timeout{5000};          // the bridge must print its status line within this
    Millis exit_grace{2000};             // after closing its stdin, before SIGTERM
    std::ostream* stderr_out = nullptr;  // where the bridge's stderr lines go (prefixed); null: dropped
};

// Splits "python3 bridge.py --robot 'my robot'" into argv (single and double quotes).
[[nodiscard]] std::vector<std::string> split_command_line(const std::string& text);

class ProcessLink final : public RobotLink {
public:
    explicit ProcessLink(ProcessOptions options);
    ~ProcessLink() override;
    ProcessLink(const ProcessLink&) = delete;
    ProcessLink& operator=(const ProcessLink&) = delete;

    void set_event_handler(std::function<void(const RobotEvent&)> handler) override;
    // Starts the child and waits for its first status line; throws std::runtime_error
    // naming the command when it cannot start, exits early or stays silent.
    void connect() override;
    void send(const LowCommand& command) override;
    void stop() override;
    void cancel(const std::string& command_id) override;
    void disconnect() override;
    [[nodiscard]] std::string describe() const override;

    [[nodiscard]] bool alive() const { return alive_; }
    [[nodiscard]] pid_t pid() const { return pid_; }

private:
    void read_stdout();
    void read_stderr();
    void write_line(const std::string& line);
    void child_exited();
    void emit(const RobotEvent& event);
    [[nodiscard]] std::string exit_description() const;

    ProcessOptions options_;
    std::function<void(const RobotEvent&)> handler_;
    pid_t pid_ = -1;
    int stdin_fd_ = -1;  // our end of the child's stdin (a socket: no SIGPIPE)
    int stdout_fd_ = -1;
    int stderr_fd_ = -1;
    int exit_status_ = 0;
    std::atomic<bool> alive_{false};
    std::atomic<bool> closing_{false};

    mutable std::mutex mutex_;
    std::condition_variable hello_;
    bool greeted_ = false;
    bool reaped_ = false;
    bool stderr_done_ = false;
    std::map<std::string, LowCommand> pending_;
    std::deque<std::string> stderr_tail_;
    std::thread stdout_thread_, stderr_thread_;
};

}  // namespace optio::robot::process
