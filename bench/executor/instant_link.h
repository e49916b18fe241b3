// A robot link for the executor benchmarks that answers every command at
// once, so only the executor's own work is timed.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "robot/robot_link.h"

namespace optio::bench {

// Answers every command at once (done); before the result, sends the updates
// `updates_for(command, index)` returns (index counts the commands of the run).
class InstantLink final : public robot::RobotLink {
public:
    std::function<std::vector<robot::VariableUpdate>(const robot::LowCommand&, int)> updates_for;
    void set_event_handler(std::function<void(const robot::RobotEvent&)> handler) override {
        handler_ = std::move(handler);
    }
    void connect() override { sent_ = 0; }
    void send(const robot::LowCommand& command) override {
        for (auto& update : updates_for(command, sent_)) handler_(update);
        ++sent_;
        handler_(robot::CommandResult{command.id, robot::CommandOutcome::done, {}});
    }
    void stop() override {}
    void disconnect() override {}
    [[nodiscard]] std::string describe() const override { return "instant bench link"; }

private:
    std::function<void(const robot::RobotEvent&)> handler_;
    int sent_ = 0;
};

}  // namespace optio::bench
