// How the studio's HTTP server holds its connections (used by server.cpp
// only; it includes cpp-httplib). cpp-httplib runs each accepted connection
// as one task of a TaskQueue; here
//   - ConnectionThreads gives every connection a thread of its own, started on
//     demand up to a cap, so event streams and slow clients never take the
//     thread another request needs;
//   - GuardedServer replaces cpp-httplib's connection loop: it admits the
//     connection through a ClientQuota per remote address and in all (a JSON 429/503 and close when over a
//     limit), gives the request's headers and then its body a deadline each,
//     and closes the connection after an answer that left a body unread.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <httplib.h>

#include "server/client_quota.h"

namespace optio::server {

class ConnectionThreads final : public httplib::TaskQueue {
public:
    // `ready` threads start now; more start while every thread is busy, up to `most`.
    ConnectionThreads(std::size_t ready, std::size_t most);
    ~ConnectionThreads() override;
    void enqueue(std::function<void()> task) override;
    void shutdown() override;
    [[nodiscard]] std::size_t started() const;

private:
    void work();
    void start_thread();  // mutex_ held

    std::size_t most_;
    mutable std::mutex mutex_;
    std::condition_variable ready_;
    std::deque<std::function<void()>> tasks_;
    std::vector<std::thread> threads_;
    std::size_t idle_ = 0;
    bool shutdown_ = false;
};

struct ConnectionLimits {
    std::size_t per_client = 64;
    std::size_t total = 512;
    std::chrono::seconds header_timeout{10};
    std::chrono::seconds body_timeout{30};
    std::chrono::seconds keep_alive_timeout{5};
    std::chrono::seconds write_timeout{5};
};

class GuardedServer final : public httplib::Server {
public:
    explicit GuardedServer(ConnectionLimits limits)
        : limits_(limits), connections_(limits.per_client, limits.total) {}

    // After bind: cpp-httplib listens with a backlog of 5, so a burst of
    // connections waits a second for SYN retransmission; this raises it.
    void raise_backlog(int backlog);

    // Called from a request handler, on the connection's own thread:
    // the headers are in, the body (if any) now has body_timeout to arrive.
    static void headers_read();
    // ... or the answer leaves a body unread: close after it.
    static void close_after_answer();
    // Reads and drops a refused request's body of `length` bytes (within the
    // body deadline), so a client that only reads once it has sent everything
    // still gets the answer; false if it could not (the connection is closed then).
    static bool skip_body(std::size_t length);
    // Whether the request being answered on this thread missed its deadline
    // (its headers or body did not arrive in time): answered 408, then closed.
    static bool request_timed_out();

private:
    bool process_and_close_socket(socket_t sock) override;

    ConnectionLimits limits_;
    ClientQuota connections_;
};

}  // namespace optio::server
