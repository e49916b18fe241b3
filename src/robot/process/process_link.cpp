#include "robot/process/process_link.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "robot/wire/protocol.h"

extern char** environ;

namespace optio::robot::process {
namespace {

constexpr std::size_t STDERR_TAIL_LINES = 5;

std::string join(const std::vector<std::string>& argv) {
    std::string out;
    for (const std::string& arg : argv) out += (out.empty() ? "" : " ") + arg;
    return out;
}

// Reads lines from a descriptor until EOF; returns false at EOF or error.
// Lines of a bridge's output. A line longer than wire::MAX_MESSAGE_BYTES is
// cut there (decode() then refuses it as too large) and the rest of it, up to
// its newline, is skipped, so a bridge cannot grow the buffer without bound.
class LineReader {
public:
    explicit LineReader(int fd) : fd_(fd) {}
    bool next(std::string& line) {
        while (true) {
            const auto newline = buffer_.find('\n');
            if (newline != std::string::npos) {
                if (skipping_) {
                    skipping_ = false;
                    buffer_.erase(0, newline + 1);
                    continue;
                }
                line = buffer_.substr(0, newline);
                buffer_.erase(0, newline + 1);
                if (!line.empty() && line.back() == '\r') line.pop_back();
                return true;
            }
            if (buffer_.size() > wire::MAX_MESSAGE_BYTES) {
                const bool report = !skipping_;
                skipping_ = true;
                if (report) {
                    line = std::move(buffer_);
                    buffer_.clear();
                    return true;
                }
                buffer_.clear();
            }
            char chunk[4096];
            const ssize_t n = ::read(fd_, chunk, sizeof chunk);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                if (buffer_.empty() || skipping_) return false;
                line = std::move(buffer_);  // a last line without newline still counts
                buffer_.clear();
                return true;
            }
            buffer_.append(chunk, static_cast<std::size_t>(n));
        }
    }

private:
    int fd_;
    std::string buffer_;
    bool skipping_ = false;  // inside an overlong line, until its newline
};

}  // namespace

std::vector<std::string> split_command_line(const std::string& text) {
    std::vector<std::string> out;
    std::string current;
    bool in_word = false;
    char quote = 0;
    for (const char c : text) {
        if (quote) {
            if (c == quote) {
                quote = 0;
            } else {
                current += c;
            }
        } else if (c == '\'' || c == '"') {
            quote = c;
            in_word = true;
        } else if (c == ' ' || c == '\t') {
            if (in_word) out.push_back(std::move(current));
            current.clear();
            in_word = false;
        } else {
            current += c;
            in_word = true;
        }
    }
    if (in_word) out.push_back(std::move(current));
    return out;
}

ProcessLink::ProcessLink(ProcessOptions options) : options_(std::move(options)) {
    if (options_.argv.empty()) throw std::invalid_argument("a process link needs a command to run");
}

ProcessLink::~ProcessLink() {
    disconnect();
}

std::string ProcessLink::describe() const {
    return "process: " + join(options_.argv);
}

void ProcessLink::set_event_handler(std::function<void(const RobotEvent&)> handler) {
    std::lock_guard lock(mutex_);
    handler_ = std::move(handler);
}

void ProcessLink::emit(const RobotEvent& event) {
    std::function<void(const RobotEvent&)> handler;
    {
        std::lock_guard lock(mutex_);
        handler = handler_;
    }
    if (handler) handler(event);
}

void ProcessLink::connect() {
    if (pid_ > 0) return;
    int in_pair[2], out_pair[2], err_pipe[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, in_pair) != 0 ||
        ::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, out_pair) != 0 ||
        ::pipe2(err_pipe, O_CLOEXEC) != 0)
        throw std::runtime_error(std::string("cannot create pipes for the robot bridge: ") +
                                 std::strerror(errno));

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in_pair[1], 0);
    posix_spawn_file_actions_adddup2(&actions, out_pair[1], 1);
    posix_spawn_file_actions_adddup2(&actions, err_pipe[1], 2);
    if (!options_.working_dir.empty())
        posix_spawn_file_actions_addchdir_np(&actions, options_.working_dir.c_str());
    // The bridge must not inherit our ignored or blocked signals.
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    sigset_t all, none;
    sigfillset(&all);
    sigemptyset(&none);
    posix_spawnattr_setsigdefault(&attributes, &all);
    posix_spawnattr_setsigmask(&attributes, &none);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);

    std::vector<char*> argv;
    for (std::string& arg : options_.argv) argv.push_back(arg.data());
    argv.push_back(nullptr);
    const int rc = ::posix_spawnp(&pid_, argv[0], &actions, &attributes, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    ::close(in_pair[1]);
    ::close(out_pair[1]);
    ::close(err_pipe[1]);
    stdin_fd_ = in_pair[0];
    stdout_fd_ = out_pair[0];
    stderr_fd_ = err_pipe[0];
    if (rc != 0) {
        pid_ = -1;
        ::close(stdin_fd_);
        ::close(stdout_fd_);
        ::close(stderr_fd_);
        stdin_fd_ = stdout_fd_ = stderr_fd_ = -1;
        throw std::runtime_error("cannot start robot bridge '" + join(options_.argv) +
                                 "': " + std::strerror(rc));
    }
    alive_ = true;
    stderr_thread_ = std::thread([this] { read_stderr(); });
    stdout_thread_ = std::thread([this] { read_stdout(); });

    std::unique_lock lock(mutex_);
    if (!hello_.wait_for(lock, options_.hello_timeout, [this] { return greeted_ || reaped_; })) {
        lock.unlock();
        disconnect();
        throw std::runtime_error("robot bridge '" + join(options_.argv) +
                                 "' did not print its status line within " +
                                 std::to_string(options_.hello_timeout.count()) + " ms");
    }
    if (!greeted_) {
        const std::string why = exit_description();
        lock.unlock();
        disconnect();
        throw std::runtime_error("robot bridge '" + join(options_.argv) + "' " + why +
                                 " before announcing itself");
    }
}

std::string ProcessLink::exit_description() const {
    std::string text;
    if (WIFEXITED(exit_status_)) {
        text = "exited with code " + std::to_string(WEXITSTATUS(exit_status_));
    } else if (WIFSIGNALED(exit_status_)) {
        text = "was killed by signal " + std::to_string(WTERMSIG(exit_status_)) + " (" +
               ::strsignal(WTERMSIG(exit_status_)) + ")";
    } else {
        text = "stopped";
    }
    if (!stderr_tail_.empty()) {
        text += "; last stderr:";
        for (const std::string& line : stderr_tail_) text += " | " + line;
    }
    return text;
}

void ProcessLink::read_stderr() {
    LineReader reader(stderr_fd_);
    std::string line;
    while (reader.next(line)) {
        std::lock_guard lock(mutex_);
        if (options_.stderr_out) *options_.stderr_out << "[bridge] " << line << '\n' << std::flush;
        stderr_tail_.push_back(line);
        if (stderr_tail_.size() > STDERR_TAIL_LINES) stderr_tail_.pop_front();
    }
    std::lock_guard lock(mutex_);
    stderr_done_ = true;
    hello_.notify_all();
}

void ProcessLink::read_stdout() {
    LineReader reader(stdout_fd_);
    std::string line;
    while (reader.next(line)) {
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        auto decoded = wire::decode(line, "bridge stdout");
        if (!decoded) {
            emit(MalformedMessage{wire::clip_raw(line), wire::describe_error(decoded.diagnostics())});
            continue;
        }
        wire::Message& message = decoded.value();
        if (auto* result = std::get_if<CommandResult>(&message)) {
            bool known = false;
            {
                std::lock_guard lock(mutex_);
                known = pending_.count(result->id) > 0;
                if (known && result->outcome != CommandOutcome::accepted) pending_.erase(result->id);
            }
            if (known) {
                emit(*result);
            } else {
                emit(MalformedMessage{wire::clip_raw(line), "result for unknown command id '" + result->id +
                                                                "' [robot.wire.unknown-id]"});
            }
        } else if (auto* update = std::get_if<VariableUpdate>(&message)) {
            emit(*update);
        } else if (auto* status = std::get_if<wire::StatusMessage>(&message)) {
            {
                std::lock_guard lock(mutex_);
                greeted_ = true;
            }
            hello_.notify_all();
            emit(RobotStatus{status->state, status->detail});
        } else {
            emit(MalformedMessage{wire::clip_raw(line),
                                  "unexpected '" + wire::message_type(message) +
                                      "' message from the bridge [robot.wire.wrong-direction]"});
        }
    }
    child_exited();
}

void ProcessLink::child_exited() {
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    alive_ = false;
    std::map<std::string, LowCommand> orphans;
    std::string why;
    {
        std::unique_lock lock(mutex_);
        exit_status_ = status;
        // Let the stderr reader catch the last words (a traceback) before reporting.
        hello_.wait_for(lock, Millis(500), [this] { return stderr_done_; });
        reaped_ = true;
        orphans.swap(pending_);
        why = "robot bridge " + exit_description();
    }
    hello_.notify_all();
    if (closing_) return;
    for (const auto& [id, command] : orphans) emit(CommandResult{id, CommandOutcome::failed, why});
    emit(RobotStatus{RobotState::offline, why});
}

void ProcessLink::write_line(const std::string& line) {
    std::lock_guard lock(mutex_);
    if (stdin_fd_ < 0) return;
    std::string data = line + '\n';
    std::size_t written = 0;
    while (written < data.size()) {
        const ssize_t n = ::send(stdin_fd_, data.data() + written, data.size() - written, MSG_NOSIGNAL);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return;  // the child is gone; its death is reported by the reader
        written += static_cast<std::size_t>(n);
    }
}

void ProcessLink::send(const LowCommand& command) {
    if (!alive_) {
        emit(CommandResult{command.id, CommandOutcome::failed, "robot bridge is not running"});
        return;
    }
    {
        std::lock_guard lock(mutex_);
        pending_.emplace(command.id, command);
    }
    write_line(wire::encode(command));
}

void ProcessLink::stop() {
    write_line(wire::encode(wire::StopRequest{}));
}

// The protocol's stop, naming the command (docs/robot-protocol.md, "Cancelling a command").
void ProcessLink::cancel(const std::string& command_id) {
    write_line(wire::encode(wire::StopRequest{command_id}));
}

void ProcessLink::disconnect() {
    if (pid_ <= 0) return;
    closing_ = true;
    {
        std::lock_guard lock(mutex_);
        if (stdin_fd_ >= 0) ::shutdown(stdin_fd_, SHUT_WR);  // EOF on the bridge's stdin: please exit
    }
    {
        std::unique_lock lock(mutex_);
        if (!hello_.wait_for(lock, options_.exit_grace, [this] { return reaped_; })) {
            ::kill(pid_, SIGTERM);
            if (!hello_.wait_for(lock, options_.exit_grace, [this] { return reaped_; }))
                ::kill(pid_, SIGKILL);
        }
    }
    if (stdout_thread_.joinable()) stdout_thread_.join();
    if (stderr_thread_.joinable()) stderr_thread_.join();
    std::lock_guard lock(mutex_);
    for (int* fd : {&stdin_fd_, &stdout_fd_, &stderr_fd_}) {
        if (*fd >= 0) ::close(*fd);
        *fd = -1;
    }
    pid_ = -1;
}

}  // namespace optio::robot::process
