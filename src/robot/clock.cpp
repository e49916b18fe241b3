#include "robot/clock.h"

#include <utility>

namespace optio::robot {

Millis VirtualClock::now() const {
    std::lock_guard lock(mutex_);
    return now_;
}

TimerId VirtualClock::call_at(Millis when, std::function<void()> callback) {
    std::lock_guard lock(mutex_);
    const TimerId id = next_id_++;
    timers_.emplace(std::make_pair(std::max(when, now_), id), std::move(callback));
    return id;
}

void VirtualClock::cancel(TimerId id) {
    std::lock_guard lock(mutex_);
    for (auto it = timers_.begin(); it != timers_.end(); ++it) {
        if (it->first.second == id) {
            timers_.erase(it);
            return;
        }
    }
}

bool VirtualClock::settle_followers(Millis now, std::optional<Millis>& next) {
    bool published = false;
    for (ClockFollower* follower : followers_) {
        const auto settled = follower->follow(now);
        published = published || settled.published;
        // A time not after `now` would stall the clock: a follower fires what is due before answering.
        if (settled.next && *settled.next > now && (!next || *settled.next < *next)) next = settled.next;
    }
    return published;
}

bool VirtualClock::advance(Millis deadline) {
    // Followers first: whatever they sent at this instant is delivered before time moves on.
    std::optional<Millis> remote_next;
    if (!followers_.empty() && settle_followers(now(), remote_next)) return true;
    std::function<void()> callback;
    {
        std::unique_lock lock(mutex_);
        const bool local_due = !timers_.empty() && timers_.begin()->first.first <= deadline &&
                               (!remote_next || timers_.begin()->first.first <= *remote_next);
        if (!local_due) {
            // A follower's timer may come first; else time goes to the deadline, and so do the followers.
            const Millis to =
                remote_next && *remote_next <= deadline ? std::max(now_, *remote_next) : deadline;
            if (to > now_) now_ = to;
            const Millis at = now_;
            lock.unlock();
            if (followers_.empty()) return false;
            std::optional<Millis> ignored;
            return settle_followers(at, ignored) || (remote_next && *remote_next <= deadline);
        }
        auto first = timers_.begin();
        now_ = std::max(now_, first->first.first);
        callback = std::move(first->second);
        timers_.erase(first);
    }
    // Followers reach this instant before anything here happens at it.
    if (!followers_.empty()) {
        std::optional<Millis> ignored;
        settle_followers(now(), ignored);
    }
    // Outside the lock: the callback may schedule more timers.
    callback();
    return true;
}

std::optional<Millis> VirtualClock::next_due() const {
    std::lock_guard lock(mutex_);
    if (timers_.empty()) return std::nullopt;
    return timers_.begin()->first.first;
}

void VirtualClock::add_follower(ClockFollower& follower) {
    followers_.push_back(&follower);
}

void VirtualClock::run_until(Millis until) {
    while (advance(until)) {
    }
}

bool VirtualClock::has_pending() const {
    std::lock_guard lock(mutex_);
    return !timers_.empty();
}

SystemClock::SystemClock() : start_(std::chrono::steady_clock::now()), thread_([this] { run(); }) {}

SystemClock::~SystemClock() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    changed_.notify_all();
    thread_.join();
}

Millis SystemClock::now() const {
    return std::chrono::duration_cast<Millis>(std::chrono::steady_clock::now() - start_);
}

TimerId SystemClock::call_at(Millis when, std::function<void()> callback) {
    TimerId id = 0;
    {
        std::lock_guard lock(mutex_);
        id = next_id_++;
        timers_.emplace(std::make_pair(when, id), std::move(callback));
    }
    changed_.notify_all();
    return id;
}

void SystemClock::cancel(TimerId id) {
    std::unique_lock lock(mutex_);
    for (auto it = timers_.begin(); it != timers_.end(); ++it) {
        if (it->first.second == id) {
            timers_.erase(it);
            return;
        }
    }
    if (std::this_thread::get_id() != thread_.get_id()) idle_.wait(lock, [&] { return running_ != id; });
}

void SystemClock::run() {
    std::unique_lock lock(mutex_);
    while (!stopping_) {
        if (timers_.empty()) {
            changed_.wait(lock);
            continue;
        }
        const auto due = start_ + timers_.begin()->first.first;
        if (std::chrono::steady_clock::now() < due) {
            changed_.wait_until(lock, due);
            continue;
        }
        auto callback = std::move(timers_.begin()->second);
        running_ = timers_.begin()->first.second;
        timers_.erase(timers_.begin());
        lock.unlock();
        callback();
        lock.lock();
        running_ = 0;
        idle_.notify_all();
    }
}

}  // namespace optio::robot
