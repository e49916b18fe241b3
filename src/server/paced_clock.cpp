#include "server/paced_clock.h"

#include <algorithm>
#include <utility>

namespace optio::server {

using robot::Millis;

Millis PacedClock::now() const {
    std::lock_guard lock(mutex_);
    return now_locked();
}

Millis PacedClock::now_locked() const {
    if (!pacing_ || paused_ || speed_ <= 0) return now_;
    const auto wall = std::chrono::duration_cast<Millis>(Wall::now() - wall_base_);
    return std::min(pace_target_, now_ + wall * speed_);
}

void PacedClock::rebase_locked() {
    now_ = now_locked();
    wall_base_ = Wall::now();
}

void PacedClock::changed_locked() {
    ++generation_;
    changed_.notify_all();
}

robot::TimerId PacedClock::call_at(Millis when, std::function<void()> callback) {
    std::lock_guard lock(mutex_);
    const robot::TimerId id = next_id_++;
    timers_.emplace(std::make_pair(std::max(when, now_locked()), id), std::move(callback));
    changed_locked();
    return id;
}

void PacedClock::cancel(robot::TimerId id) {
    std::lock_guard lock(mutex_);
    for (auto it = timers_.begin(); it != timers_.end(); ++it) {
        if (it->first.second == id) {
            timers_.erase(it);
            changed_locked();
            return;
        }
    }
}

bool PacedClock::advance(Millis deadline) {
    std::unique_lock lock(mutex_);
    while (true) {
        if (interrupted_) {
            interrupted_ = false;
            return true;
        }
        if (paused_ && !released_) {
            const auto seen = generation_;
            changed_.wait(lock, [&] { return generation_ != seen; });
            continue;
        }
        const auto first = timers_.begin();
        const bool timer_due = first != timers_.end() && first->first.first <= deadline;
        const Millis target = std::max(now_, timer_due ? first->first.first : deadline);
        if (target > now_ && speed_ > 0 && !released_) {
            // Wait in wall time for (target - now) / speed, unless something changes first.
            pacing_ = true;
            pace_target_ = target;
            wall_base_ = Wall::now();
            const auto wall_end = wall_base_ + std::chrono::duration<double, std::milli>(
                                                   static_cast<double>((target - now_).count()) / speed_);
            const auto seen = generation_;
            changed_.wait_until(lock, std::chrono::time_point_cast<Wall::duration>(wall_end),
                                [&] { return generation_ != seen; });
            const bool woken = generation_ != seen;
            now_ = woken ? now_locked() : target;
            pacing_ = false;
            continue;
        }
        now_ = target;
        if (!timer_due) return false;
        auto callback = std::move(first->second);
        timers_.erase(first);
        lock.unlock();
        // Outside the lock: the callback may schedule more timers.
        callback();
        return true;
    }
}

void PacedClock::pause() {
    std::lock_guard lock(mutex_);
    rebase_locked();
    paused_ = true;
    changed_locked();
}

void PacedClock::resume() {
    std::lock_guard lock(mutex_);
    paused_ = false;
    wall_base_ = Wall::now();
    changed_locked();
}

void PacedClock::set_speed(int speed) {
    std::lock_guard lock(mutex_);
    rebase_locked();
    speed_ = std::max(0, speed);
    changed_locked();
}

void PacedClock::interrupt() {
    std::lock_guard lock(mutex_);
    rebase_locked();
    interrupted_ = true;
    changed_locked();
}

void PacedClock::release() {
    std::lock_guard lock(mutex_);
    rebase_locked();
    released_ = true;
    changed_locked();
}

bool PacedClock::paused() const {
    std::lock_guard lock(mutex_);
    return paused_;
}

int PacedClock::speed() const {
    std::lock_guard lock(mutex_);
    return speed_;
}

}  // namespace optio::server
