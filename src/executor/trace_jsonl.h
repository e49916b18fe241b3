// Trace as JSON lines: one object per RunEvent, flushed as it happens, so a
// run killed half-way still leaves a readable trace. Keys (empty ones are
// left out): seq, t_ms, event, message, action, step, command_id, command,
// plan, added, deleted, values, variable, value, reason, source.
// Also the readable terminal progress printer.
#pragma once

#include <fstream>
#include <memory>
#include <ostream>
#include <string>

#include "core/result.h"
#include "executor/events.h"

namespace optio::executor {

[[nodiscard]] std::string event_to_json(const RunEvent& event);

class TraceWriter {
public:
    // Truncates `path`. Errors: executor.trace-unwritable.
    [[nodiscard]] static Result<std::unique_ptr<TraceWriter>> open(const std::string& path);
    void write(const RunEvent& event);

private:
    explicit TraceWriter(std::ofstream out) : out_(std::move(out)) {}
    std::ofstream out_;
};

// One line per interesting event, indented by level: plans, actions, commands,
// observations, divergences, the end.
class ProgressPrinter {
public:
    explicit ProgressPrinter(std::ostream& out, bool verbose = false) : out_(out), verbose_(verbose) {}
    void print(const RunEvent& event);

private:
    std::ostream& out_;
    bool verbose_;
};

}  // namespace optio::executor
