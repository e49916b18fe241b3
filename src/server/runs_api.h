// The studio's runs (docs/api.md, "Runs"): the project's run history
// (PROJECT/.optio/runs.sqlite) read for the list, the events and the trace of
// every run, wherever it was started; the simulations this studio runs
// (SimulationSession); and the event stream of one run (RunEventStream),
// which follows a simulation of this studio as its events happen and any
// other live run by reading the history every 50 ms.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "executor/run_history.h"
#include "server/http.h"
#include "server/simulation_session.h"

namespace optio::server {

inline constexpr const char* RUN_HISTORY_FILE = ".optio/runs.sqlite";
inline constexpr std::size_t MAX_LIVE_SIMULATIONS = 8;
// How often a stream following a run of another process reads the history.
inline constexpr std::chrono::milliseconds HISTORY_POLL{50};

class RunRegistry {
public:
    explicit RunRegistry(std::filesystem::path project_root);
    ~RunRegistry();  // stops this studio's simulations
    RunRegistry(const RunRegistry&) = delete;
    RunRegistry& operator=(const RunRegistry&) = delete;

    [[nodiscard]] const std::filesystem::path& history_path() const { return history_path_; }
    // The history, opened on first use (creating .optio/ if needed); throws ApiError 500 if it cannot.
    [[nodiscard]] executor::RunHistory& history();
    [[nodiscard]] std::shared_ptr<SimulationSession> session(std::int64_t id) const;
    // Throws ApiError 429 studio.too-many-runs beyond MAX_LIVE_SIMULATIONS live ones.
    void add(std::shared_ptr<SimulationSession> session);
    void check_room() const;

private:
    std::filesystem::path history_path_;
    mutable std::mutex mutex_;
    std::unique_ptr<executor::RunHistory> history_;
    std::map<std::int64_t, std::shared_ptr<SimulationSession>> sessions_;
};

// The summary of docs/api.md ("A run summary"), with the live state of a
// simulation of this studio when `session` is one.
[[nodiscard]] nlohmann::json run_summary(const executor::RunRecord& run, const SimulationSession* session);

// "id: 3\nevent: run\ndata: {...}\n\n"
[[nodiscard]] std::string run_event_chunk(std::int64_t seq, const std::string& json);

// The server-sent events of one run from seq `after` on (docs/api.md).
class RunEventStream final : public ChunkSource {
public:
    RunEventStream(std::shared_ptr<RunRegistry> registry, std::int64_t run, std::int64_t after);
    [[nodiscard]] std::optional<std::string> next(std::chrono::milliseconds timeout) override;

private:
    std::string follow_session(SimulationSession& session, std::chrono::milliseconds timeout);
    std::string follow_history(std::chrono::milliseconds timeout);
    std::string end_chunk(const std::string& status);

    std::shared_ptr<RunRegistry> registry_;
    std::int64_t run_;
    std::int64_t after_;
    std::shared_ptr<SimulationSession> session_;
    std::uint64_t control_generation_ = 0;
    bool hello_sent_ = false;
    bool ended_ = false;
};

}  // namespace optio::server
