#include "core/file.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace optio {

namespace {

// Closes the descriptor on every path out of read_text_file.
class Descriptor {
public:
    explicit Descriptor(int fd) : fd_(fd) {}
    Descriptor(const Descriptor&) = delete;
    Descriptor& operator=(const Descriptor&) = delete;
    ~Descriptor() {
        if (fd_ >= 0) ::close(fd_);
    }
    [[nodiscard]] int get() const { return fd_; }

private:
    int fd_;
};

Diagnostic failure(const std::filesystem::path& path, std::string code, std::string_view what,
                   FileFailure kind, const std::string& reason) {
    Diagnostic d;
    d.code = std::move(code);
    d.span.file = path.string();
    d.element = to_string(kind);
    d.message = "cannot read " + std::string(what) + " '" + path.string() + "': " + reason;
    return d;
}

ssize_t read_some(int fd, char* into, std::size_t count) {
    ssize_t got = 0;
    do {
        got = ::read(fd, into, count);
    } while (got < 0 && errno == EINTR);
    return got;
}

// The whole content: `known_size` bytes in one allocation, then whatever follows in chunks
// (the file grew, or it has no size: pipes, /proc). False on a read error, with errno set.
bool read_all(int fd, std::string& text, std::size_t known_size) {
    text.resize(known_size);
    std::size_t used = 0;
    while (used < text.size()) {
        const ssize_t got = read_some(fd, text.data() + used, text.size() - used);
        if (got < 0) return false;
        if (got == 0) break;  // the file shrank
        used += static_cast<std::size_t>(got);
    }
    text.resize(used);
    if (used < known_size) return true;
    char chunk[16 * 1024];
    for (;;) {
        const ssize_t got = read_some(fd, chunk, sizeof chunk);
        if (got < 0) return false;
        if (got == 0) return true;
        text.append(chunk, static_cast<std::size_t>(got));
    }
}

}  // namespace

const char* to_string(FileFailure failure) {
    switch (failure) {
        case FileFailure::missing: return "missing";
        case FileFailure::directory: return "directory";
        case FileFailure::unreadable: return "unreadable";
    }
    return "unreadable";
}

Result<std::string> read_text_file(const std::filesystem::path& path, std::string code,
                                   std::string_view what) {
    int fd = -1;
    do {
        fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    } while (fd < 0 && errno == EINTR);
    if (fd < 0) {
        const int error = errno;
        if (error == ENOENT || error == ENOTDIR)
            return failure(path, std::move(code), what, FileFailure::missing,
                           path.empty() ? "no file name given" : "no such file");
        return failure(path, std::move(code), what, FileFailure::unreadable, std::strerror(error));
    }
    const Descriptor descriptor(fd);
    struct stat info {};
    if (::fstat(fd, &info) != 0)
        return failure(path, std::move(code), what, FileFailure::unreadable, std::strerror(errno));
    if (S_ISDIR(info.st_mode))
        return failure(path, std::move(code), what, FileFailure::directory, "it is a directory, not a file");
    const std::size_t size = S_ISREG(info.st_mode) ? static_cast<std::size_t>(info.st_size) : 0;
    std::string text;
    if (!read_all(fd, text, size))
        return failure(path, std::move(code), what, FileFailure::unreadable, std::strerror(errno));
    return text;
}

}  // namespace optio
