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

bool VirtualClock::advance(Millis deadline) {
    std::function<void()> callback;
    {
        std::lock_guard lock(mutex_);
        if (timers_.empty() || timers_.begin()->first.first > deadline) {
            if (deadline > now_) now_ = deadline;
            return false;
        }
        auto first = timers_.begin();
        now_ = std::max(now_, first->first.first);
        callback = std::move(first->second);
        timers_.erase(first);
    }
    // Outside the lock: the callback may schedule more timers.
    callback();
    return true;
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
