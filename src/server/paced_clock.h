// PacedClock: the virtual clock of a studio simulation. Like
// robot::VirtualClock, time moves only when the run waits (advance), so a
// run is as deterministic as `optio run --virtual-time`; but each step of
// virtual time is paced in wall time by the speed (1: real time, 10: ten
// times faster, 0: as fast as possible), and the clock can be paused.
// Between timers, now() moves on with the wall clock at the pace, so a value
// injected half-way through a 2 s command is stamped half-way.
//
// Threads: advance() runs on the run's thread; pause, resume, set_speed,
// interrupt and release from any thread. interrupt() makes a waiting
// advance() return at once (true: "something happened", the executor looks
// at its queue again), so an injection is seen without waiting for the next
// timer. release() ends pacing and pausing for good (a run being stopped
// must be able to finish).
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>

#include "robot/clock.h"

namespace optio::server {

class PacedClock final : public robot::Clock {
public:
    explicit PacedClock(int speed = 1, bool paused = false) : speed_(speed), paused_(paused) {}
    [[nodiscard]] robot::Millis now() const override;
    robot::TimerId call_at(robot::Millis when, std::function<void()> callback) override;
    void cancel(robot::TimerId id) override;
    bool advance(robot::Millis deadline) override;
    [[nodiscard]] bool is_virtual() const override { return true; }

    void pause();
    void resume();
    void set_speed(int speed);  // 0 = as fast as possible
    void interrupt();
    void release();
    [[nodiscard]] bool paused() const;
    [[nodiscard]] int speed() const;

private:
    using Wall = std::chrono::steady_clock;
    [[nodiscard]] robot::Millis now_locked() const;
    void rebase_locked();
    void changed_locked();

    mutable std::mutex mutex_;
    std::condition_variable changed_;
    robot::Millis now_{0};  // virtual time at wall_base_ (while pacing) or now
    Wall::time_point wall_base_{};
    bool pacing_ = false;  // advance() waits in wall time towards pace_target_
    robot::Millis pace_target_{0};
    int speed_;
    bool paused_;
    bool interrupted_ = false;
    bool released_ = false;
    std::uint64_t generation_ = 0;  // bumped on every change a waiting advance() must see
    robot::TimerId next_id_ = 1;
    std::map<std::pair<robot::Millis, robot::TimerId>, std::function<void()>> timers_;
};

}  // namespace optio::server
