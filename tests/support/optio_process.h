// The real `optio` program as a child process, for tests of the command line
// and of the studio (a CLI run beside it, a studio to kill).
#pragma once

#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace optio::testing {

inline const std::string OPTIO_PROGRAM = std::string(OPTIO_BINARY_DIR) + "/src/cli/optio";

// Starts `optio` with `args`, its stdout and stderr into `out_file`; returns its pid.
inline pid_t spawn_optio(const std::vector<std::string>& args, const std::string& out_file) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        const int fd = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ::dup2(fd, 1);
        ::dup2(fd, 2);
        std::vector<char*> argv;
        argv.push_back(const_cast<char*>(OPTIO_PROGRAM.c_str()));
        for (const auto& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
        argv.push_back(nullptr);
        ::execv(OPTIO_PROGRAM.c_str(), argv.data());
        ::_exit(127);
    }
    return pid;
}

// Blocks until the child ends: its exit code, 128 + the signal that killed it, -1 if not a child.
inline int wait_exit(pid_t pid) {
    int status = 0;
    if (::waitpid(pid, &status, 0) != pid) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace optio::testing
