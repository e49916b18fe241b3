// Live events for the studio's tabs (server-sent events on /api/events):
// "saved", "created", "renamed", "deleted" when a file of the project changes,
// so another tab can tell its copy is stale before it tries to save.
#pragma once

#include <chrono>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace optio::server {

struct Event {
    std::uint64_t id = 0;
    std::string type;  // SSE "event:" field
    std::string data;  // one-line JSON
};

// "event: saved\nid: 3\ndata: {...}\n\n"
[[nodiscard]] std::string format_sse(const Event& event);

class EventHub {
public:
    class Subscription {
    public:
        // Waits up to `timeout` for the next event; nullopt on time-out or when the hub closed.
        std::optional<Event> next(std::chrono::milliseconds timeout);
        [[nodiscard]] bool closed() const;

    private:
        friend class EventHub;
        mutable std::mutex mutex_;
        std::condition_variable ready_;
        std::deque<Event> queue_;
        bool closed_ = false;
    };

    void publish(std::string type, std::string data);
    std::shared_ptr<Subscription> subscribe();
    void unsubscribe(const std::shared_ptr<Subscription>& subscription);
    // Wakes every subscriber so streaming threads end (server shutdown).
    void close();
    [[nodiscard]] std::size_t subscriber_count() const;

private:
    mutable std::mutex mutex_;
    std::vector<std::shared_ptr<Subscription>> subscriptions_;
    std::uint64_t next_id_ = 1;
    bool closed_ = false;
};

}  // namespace optio::server
