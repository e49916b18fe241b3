// Clock: the time source shared by the executor (command timeouts) and the
// simulated robot (command durations). Two implementations:
//  - SystemClock: wall time, timers fired by a background thread;
//  - VirtualClock: time advances only when the waiting side asks for the next
//    timer, so tests and benchmarks run instantly and deterministically.
// Times are milliseconds since the clock was created.
// A VirtualClock can also lead robots in other processes (ClockFollower):
// docs/robot-protocol.md, "Virtual time".
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace optio::robot {

using Millis = std::chrono::milliseconds;
using TimerId = std::uint64_t;

class Clock {
public:
    virtual ~Clock() = default;
    [[nodiscard]] virtual Millis now() const = 0;
    // Calls `callback` once at `when` (or soon after); returns an id for cancel().
    virtual TimerId call_at(Millis when, std::function<void()> callback) = 0;
    // After cancel() returns the callback will not run and is not running
    // (unless cancel is called from inside that very callback).
    virtual void cancel(TimerId id) = 0;
    // Virtual clocks only: fire the earliest timer due at or before `deadline`
    // (advancing time to it) and return true; if none is due, advance to
    // `deadline` and return false. Wall clocks return false at once: their
    // timers fire on their own thread.
    virtual bool advance(Millis deadline) = 0;
    [[nodiscard]] virtual bool is_virtual() const = 0;
};

// A robot in another process that keeps its own virtual time and follows a
// leading VirtualClock (an MQTT link to `optio robot sim --virtual-clock`).
class ClockFollower {
public:
    struct Settled {
        std::optional<Millis> next;  // the follower's earliest pending timer
        bool published = false;      // it sent something since the previous call (now delivered)
    };
    virtual ~ClockFollower() = default;
    // Brings the follower to `to`: it first handles everything sent to it
    // before, fires its timers due by then, and answers after every message
    // it sent on the way, so those are delivered when this returns. A
    // follower that does not answer reports nothing (its commands then time
    // out in virtual time, as a dead robot's would). Never throws.
    virtual Settled follow(Millis to) = 0;
};

class VirtualClock final : public Clock {
public:
    [[nodiscard]] Millis now() const override;
    TimerId call_at(Millis when, std::function<void()> callback) override;
    void cancel(TimerId id) override;
    bool advance(Millis deadline) override;
    [[nodiscard]] bool is_virtual() const override { return true; }
    // Fires every timer up to `until`, then sets the time to `until`.
    void run_until(Millis until);
    [[nodiscard]] bool has_pending() const;
    [[nodiscard]] std::optional<Millis> next_due() const;  // the earliest pending timer
    // With followers, advance() first brings them to now (what they send is
    // delivered before anything else happens), and the next time is the
    // earliest timer here or at any follower. Add them before advancing.
    void add_follower(ClockFollower& follower);

private:
    // Followers to `now`; true if any of them delivered something. `next` gets their earliest timer.
    bool settle_followers(Millis now, std::optional<Millis>& next);

    std::vector<ClockFollower*> followers_;
    mutable std::mutex mutex_;
    Millis now_{0};
    TimerId next_id_ = 1;
    // Ordered by (time, id): timers due at the same instant fire in creation order.
    std::map<std::pair<Millis, TimerId>, std::function<void()>> timers_;
};

class SystemClock final : public Clock {
public:
    SystemClock();
    ~SystemClock() override;
    SystemClock(const SystemClock&) = delete;
    SystemClock& operator=(const SystemClock&) = delete;
    [[nodiscard]] Millis now() const override;
    TimerId call_at(Millis when, std::function<void()> callback) override;
    void cancel(TimerId id) override;
    bool advance(Millis /*deadline*/) override { return false; }
    [[nodiscard]] bool is_virtual() const override { return false; }

private:
    void run();
    std::chrono::steady_clock::time_point start_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::condition_variable idle_;
    bool stopping_ = false;
    TimerId next_id_ = 1;
    TimerId running_ = 0;  // the timer whose callback runs now; cancel() waits for it
    std::map<std::pair<Millis, TimerId>, std::function<void()>> timers_;
    std::thread thread_;
};

}  // namespace optio::robot
