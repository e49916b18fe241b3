#include "server/connections.h"

#include <cerrno>

#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace optio::server {

using Clock = std::chrono::steady_clock;

ConnectionThreads::ConnectionThreads(std::size_t ready, std::size_t most) : most_(std::max(ready, most)) {
    std::lock_guard lock(mutex_);
    for (std::size_t i = 0; i < ready; ++i) start_thread();
}

ConnectionThreads::~ConnectionThreads() {
    shutdown();
}

void ConnectionThreads::start_thread() {
    threads_.emplace_back([this] { work(); });
}

void ConnectionThreads::enqueue(std::function<void()> task) {
    std::lock_guard lock(mutex_);
    tasks_.push_back(std::move(task));
    // Every waiting task gets a thread while the cap allows.
    if (tasks_.size() > idle_ && threads_.size() < most_) start_thread();
    ready_.notify_one();
}

void ConnectionThreads::shutdown() {
    {
        std::lock_guard lock(mutex_);
        if (shutdown_) return;
        shutdown_ = true;
    }
    ready_.notify_all();
    for (auto& thread : threads_) thread.join();
}

std::size_t ConnectionThreads::started() const {
    std::lock_guard lock(mutex_);
    return threads_.size();
}

void ConnectionThreads::work() {
    std::unique_lock lock(mutex_);
    for (;;) {
        ++idle_;
        ready_.wait(lock, [this] { return shutdown_ || !tasks_.empty(); });
        --idle_;
        if (tasks_.empty()) return;  // shut down and nothing left
        auto task = std::move(tasks_.front());
        tasks_.pop_front();
        lock.unlock();
        task();
        lock.lock();
    }
}

namespace {

constexpr auto SLICE = std::chrono::milliseconds(200);  // how often a wait looks for a server stop

std::string numeric_address(const sockaddr_storage& address, socklen_t length, int& port) {
    char host[NI_MAXHOST] = {};
    char service[NI_MAXSERV] = {};
    if (::getnameinfo(reinterpret_cast<const sockaddr*>(&address), length, host, sizeof host, service,
                      sizeof service, NI_NUMERICHOST | NI_NUMERICSERV) != 0) {
        port = 0;
        return {};
    }
    port = std::atoi(service);
    return host;
}

std::string peer_address(socket_t sock, int& port) {
    sockaddr_storage address{};
    socklen_t length = sizeof address;
    if (::getpeername(sock, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
        port = 0;
        return {};
    }
    return numeric_address(address, length, port);
}

// One connection's socket as cpp-httplib's Stream: reads are buffered and end
// at the current deadline (the headers', then the body's), every wait gives
// up when the server stops.
class GuardedStream final : public httplib::Stream {
public:
    GuardedStream(socket_t sock, const std::atomic<socket_t>& listening, std::chrono::seconds write_timeout)
        : sock_(sock), listening_(listening), write_timeout_(write_timeout) {}

    void set_deadline(Clock::time_point deadline) {
        deadline_ = deadline;
        timed_out_ = false;
    }
    [[nodiscard]] bool timed_out() const { return timed_out_; }
    [[nodiscard]] bool has_buffered() const { return offset_ < size_; }

    // Waits until the socket is ready for `events`, the deadline passes or the server stops.
    [[nodiscard]] bool wait(short events, Clock::time_point deadline) const {
        for (;;) {
            if (listening_ == INVALID_SOCKET) return false;
            const auto now = Clock::now();
            if (now >= deadline) return false;
            const auto slice = std::min<Clock::duration>(SLICE, deadline - now);
            pollfd fd{sock_, events, 0};
            const int ready =
                ::poll(&fd, 1, static_cast<int>(std::chrono::ceil<std::chrono::milliseconds>(slice).count()));
            if (ready > 0) return true;
            if (ready < 0 && errno != EINTR) return false;
        }
    }

    bool is_readable() const override { return has_buffered() || wait_for_data(); }

    bool is_writable() const override {
        if (!wait(POLLOUT, Clock::now() + write_timeout_)) return false;
        // A closed peer reads as end of file: an event stream notices a closed tab here.
        pollfd fd{sock_, POLLIN, 0};
        if (::poll(&fd, 1, 0) <= 0) return true;
        char byte = 0;
        return ::recv(sock_, &byte, 1, MSG_PEEK | MSG_DONTWAIT) > 0;
    }

    ssize_t read(char* ptr, size_t size) override {
        if (!has_buffered()) {
            if (!wait_for_data()) return -1;
            ssize_t got = 0;
            do {
                got = ::recv(sock_, buffer_, sizeof buffer_, 0);
            } while (got < 0 && errno == EINTR);
            if (got <= 0) return got;
            offset_ = 0;
            size_ = static_cast<std::size_t>(got);
        }
        const std::size_t n = std::min(size, size_ - offset_);
        std::copy(buffer_ + offset_, buffer_ + offset_ + n, ptr);
        offset_ += n;
        return static_cast<ssize_t>(n);
    }

    ssize_t write(const char* ptr, size_t size) override {
        if (!wait(POLLOUT, Clock::now() + write_timeout_)) return -1;
        ssize_t sent = 0;
        do {
            sent = ::send(sock_, ptr, size, MSG_NOSIGNAL);
        } while (sent < 0 && errno == EINTR);
        return sent;
    }

    void get_remote_ip_and_port(std::string& ip, int& port) const override { ip = peer_address(sock_, port); }

    void get_local_ip_and_port(std::string& ip, int& port) const override {
        sockaddr_storage address{};
        socklen_t length = sizeof address;
        if (::getsockname(sock_, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
            ip.clear();
            port = 0;
            return;
        }
        ip = numeric_address(address, length, port);
    }

    socket_t socket() const override { return sock_; }

private:
    bool wait_for_data() const {
        if (wait(POLLIN, deadline_)) return true;
        if (Clock::now() >= deadline_) timed_out_ = true;
        return false;
    }

    socket_t sock_;
    const std::atomic<socket_t>& listening_;
    mutable bool timed_out_ = false;
    std::chrono::seconds write_timeout_;
    Clock::time_point deadline_ = Clock::now();
    char buffer_[4096] = {};
    std::size_t offset_ = 0;
    std::size_t size_ = 0;
};

// What a request handler may tell the connection it runs on (same thread).
struct ConnectionState {
    GuardedStream* stream = nullptr;
    std::chrono::seconds body_timeout{0};
    bool close_after_answer = false;
};
thread_local ConnectionState* current = nullptr;

// Answers a connection that is not admitted, without reading its request.
void refuse(socket_t sock, ClientQuota::Refusal why) {
    const bool client = why == ClientQuota::Refusal::client_full;
    const std::string body =
        client
            ? R"({"error":{"code":"studio.too-many-connections","message":"this client holds too many open connections to the studio; close some and retry"}})"
            : R"({"error":{"code":"studio.busy","message":"the studio serves as many connections as it can; retry in a moment"}})";
    const std::string response =
        std::string("HTTP/1.1 ") + (client ? "429 Too Many Requests" : "503 Service Unavailable") +
        "\r\nContent-Type: application/json; charset=utf-8\r\nContent-Length: " +
        std::to_string(body.size()) + "\r\nRetry-After: 5\r\nConnection: close\r\n\r\n" + body;
    (void)::send(sock, response.data(), response.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
    // Read what the client already sent so closing does not reset the answer away.
    ::shutdown(sock, SHUT_WR);
    pollfd fd{sock, POLLIN, 0};
    char sink[4096];
    for (int i = 0; i < 4 && ::poll(&fd, 1, 25) > 0; ++i) {
        if (::recv(sock, sink, sizeof sink, MSG_DONTWAIT) <= 0) break;
    }
}

}  // namespace

void GuardedServer::raise_backlog(int backlog) {
    const socket_t sock = svr_sock_;
    if (sock != INVALID_SOCKET) ::listen(sock, backlog);  // on a listening socket: a new backlog
}

void GuardedServer::headers_read() {
    if (current != nullptr && current->stream != nullptr) {
        current->stream->set_deadline(Clock::now() + current->body_timeout);
    }
}

bool GuardedServer::request_timed_out() {
    return current != nullptr && current->stream != nullptr && current->stream->timed_out();
}

void GuardedServer::close_after_answer() {
    if (current != nullptr) current->close_after_answer = true;
}

bool GuardedServer::skip_body(std::size_t length) {
    if (current == nullptr || current->stream == nullptr) return false;
    char buffer[4096];
    while (length > 0) {
        const ssize_t n = current->stream->read(buffer, std::min(length, sizeof buffer));
        if (n <= 0) {
            current->close_after_answer = true;
            return false;
        }
        length -= static_cast<std::size_t>(n);
    }
    return true;
}

bool GuardedServer::process_and_close_socket(socket_t sock) {
    int port = 0;
    const std::string client = peer_address(sock, port);
    ClientQuota::Refusal refusal = ClientQuota::Refusal::none;
    const auto share = connections_.acquire(client, refusal);
    if (!share) {
        refuse(sock, refusal);
        ::close(sock);
        return false;
    }
    GuardedStream stream(sock, svr_sock_, limits_.write_timeout);
    ConnectionState state{&stream, limits_.body_timeout, false};
    current = &state;
    bool ok = true;
    std::size_t answered = 0;
    while (ok && answered < keep_alive_max_count_ &&
           (stream.has_buffered() || stream.wait(POLLIN, Clock::now() + limits_.keep_alive_timeout))) {
        stream.set_deadline(Clock::now() + limits_.header_timeout);
        state.close_after_answer = false;
        bool closed = false;
        ok = process_request(stream, answered + 1 == keep_alive_max_count_, closed, nullptr);
        ++answered;
        if (closed || state.close_after_answer || stream.timed_out()) break;
    }
    current = nullptr;
    ::shutdown(sock, SHUT_RDWR);
    ::close(sock);
    return ok;
}

}  // namespace optio::server
