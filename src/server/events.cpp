#include "server/events.h"

#include <algorithm>

namespace optio::server {

std::string format_sse(const Event& event) {
    return "event: " + event.type + "\nid: " + std::to_string(event.id) + "\ndata: " + event.data + "\n\n";
}

std::optional<Event> EventHub::Subscription::next(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    ready_.wait_for(lock, timeout, [this] { return closed_ || !queue_.empty(); });
    if (queue_.empty()) return std::nullopt;
    Event event = std::move(queue_.front());
    queue_.pop_front();
    return event;
}

bool EventHub::Subscription::closed() const {
    std::lock_guard lock(mutex_);
    return closed_;
}

void EventHub::publish(std::string type, std::string data) {
    std::lock_guard lock(mutex_);
    const Event event{next_id_++, std::move(type), std::move(data)};
    for (const auto& subscription : subscriptions_) {
        std::lock_guard inner(subscription->mutex_);
        // A tab that stopped reading must not grow memory without bound.
        if (subscription->queue_.size() < 1000) subscription->queue_.push_back(event);
        subscription->ready_.notify_all();
    }
}

std::shared_ptr<EventHub::Subscription> EventHub::subscribe() {
    auto subscription = std::make_shared<Subscription>();
    std::lock_guard lock(mutex_);
    if (closed_) subscription->closed_ = true;
    subscriptions_.push_back(subscription);
    return subscription;
}

void EventHub::unsubscribe(const std::shared_ptr<Subscription>& subscription) {
    std::lock_guard lock(mutex_);
    subscriptions_.erase(std::remove(subscriptions_.begin(), subscriptions_.end(), subscription),
                         subscriptions_.end());
}

void EventHub::close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
    for (const auto& subscription : subscriptions_) {
        std::lock_guard inner(subscription->mutex_);
        subscription->closed_ = true;
        subscription->ready_.notify_all();
    }
}

std::size_t EventHub::subscriber_count() const {
    std::lock_guard lock(mutex_);
    return subscriptions_.size();
}

}  // namespace optio::server
