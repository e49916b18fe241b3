// Runs a shell command line in a child process (popen) and collects what it
// prints on standard output, for the tests that drive the `optio` binary.
#pragma once

#include <array>
#include <cstdio>
#include <string>

#include <sys/wait.h>

namespace optio::testing {

struct CommandOutcome {
    int exit_code = -1;  // -1: not started, or ended by a signal
    std::string output;
};

// The single-quoted form of TEXT for a POSIX shell.
inline std::string shell_quote(const std::string& text) {
    std::string quoted = "'";
    for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

// The `optio` binary of this build, quoted for the shell.
inline std::string optio_command() {
    return shell_quote(std::string(OPTIO_BINARY_DIR) + "/src/cli/optio");
}

inline CommandOutcome run_command(const std::string& command_line) {
    CommandOutcome outcome;
    FILE* pipe = ::popen(command_line.c_str(), "r");
    if (pipe == nullptr) return outcome;
    std::array<char, 4096> buffer{};
    std::size_t n = 0;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
        outcome.output.append(buffer.data(), n);
    const int status = ::pclose(pipe);
    outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return outcome;
}

}  // namespace optio::testing
