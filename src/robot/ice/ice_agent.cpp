#include "robot/ice/ice_agent.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "robot/ice/ice_link.h"

#if OPTIO_HAVE_ICE
#include <condition_variable>
#include <deque>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "robot/ice/ice_support.h"
#include "robot/wire/protocol.h"
#endif

namespace optio::robot::ice {

Result<std::string> parse_ice_endpoint(std::string_view text) {
    auto bad = [&](const std::string& why) {
        Diagnostic diagnostic;
        diagnostic.code = "robot.ice.bad-endpoint";
        diagnostic.span.file = "<command line>";
        diagnostic.message = "bad Ice endpoint '" + std::string(text) + "': " + why;
        return Result<std::string>(diagnostic);
    };
    if (text.empty()) return bad("expected HOST:PORT or Ice endpoints such as \"tcp -h 127.0.0.1 -p 10000\"");
    if (text.find(' ') != std::string_view::npos) return std::string(text);
    const auto colon = text.rfind(':');
    if (colon == std::string_view::npos || text.find(':') != colon)
        return bad("expected HOST:PORT or Ice endpoints such as \"tcp -h 127.0.0.1 -p 10000\"");
    const std::string host(text.substr(0, colon));
    const std::string port(text.substr(colon + 1));
    if (host.empty()) return bad("missing host");
    const bool digits =
        !port.empty() && port.size() <= 5 &&
        std::all_of(port.begin(), port.end(), [](unsigned char c) { return std::isdigit(c); });
    if (!digits || std::stoi(port) > 65535)
        return bad("port '" + port + "' is not a number between 0 and 65535");
    return "tcp -h " + host + " -p " + port;
}

#if OPTIO_HAVE_ICE

class IceAgent::Impl {
public:
    Impl(AgentOptions options, RobotLink& robot);

    void set_log(LogSink sink) {
        std::lock_guard lock(mutex_);
        log_sink_ = std::move(sink);
    }
    void start();
    void stop();
    [[nodiscard]] std::string proxy() const;
    [[nodiscard]] std::vector<LowCommand> executed() const {
        std::lock_guard lock(mutex_);
        return executed_;
    }
    [[nodiscard]] std::size_t duplicates() const {
        std::lock_guard lock(mutex_);
        return duplicates_;
    }
    [[nodiscard]] std::size_t subscribers() const {
        std::lock_guard lock(mutex_);
        return subscribers_.size();
    }

    // The servant's operations.
    void subscribe(std::shared_ptr<RoboCompOptio::PlannerCallbackPrx> callback, const Ice::Current& current);
    void unsubscribe(const std::shared_ptr<RoboCompOptio::PlannerCallbackPrx>& callback,
                     const Ice::Current& current);
    void run_command(const RoboCompOptio::Command& command);
    void stop_robot() {
        log("stop requested");
        robot_.stop();
    }
    void sync();
    [[nodiscard]] RoboCompOptio::Status status() const;
    [[nodiscard]] RoboCompOptio::Variables variables() const;

private:
    using Callback = std::shared_ptr<RoboCompOptio::PlannerCallbackPrx>;
    void handle_robot(const RobotEvent& event);
    [[nodiscard]] RoboCompOptio::Status status_locked() const;
    // Calls `call` on every subscriber (or on `only`), in order; drops those that fail.
    void broadcast(const std::function<void(const Callback&)>& call, const Callback& only = nullptr);
    void answer(const CommandResult& result);
    void publish_status() {
        const auto current = status();
        broadcast([&](const Callback& callback) { callback->statusChanged(current); });
    }
    void log(const std::string& line);
    void heartbeat_loop();

    AgentOptions options_;
    RobotLink& robot_;
    std::shared_ptr<Ice::Communicator> communicator_;
    std::shared_ptr<Ice::ObjectAdapter> adapter_;

    mutable std::mutex mutex_;
    std::mutex send_mutex_;  // one broadcast at a time, so every subscriber sees the same order
    LogSink log_sink_;
    std::ofstream log_file_;
    std::vector<std::pair<Callback, std::shared_ptr<Ice::Connection>>> subscribers_;
    std::map<std::string, std::optional<CommandResult>> seen_;  // id -> final result once known
    std::deque<std::string> seen_order_;
    std::vector<LowCommand> executed_;
    std::size_t duplicates_ = 0;
    std::map<std::string, VariableUpdate> variables_;
    std::optional<LowCommand> current_;
    RobotState state_ = RobotState::online;
    std::string detail_;
    std::int64_t session_ = 0;
    bool running_ = false;
    std::condition_variable heartbeat_wake_;
    std::thread heartbeat_;
};

namespace {

class AgentServant final : public RoboCompOptio::LowLevelAgent {
public:
    explicit AgentServant(IceAgent::Impl& agent) : agent_(agent) {}
    void subscribe(std::shared_ptr<RoboCompOptio::PlannerCallbackPrx> callback,
                   const Ice::Current& current) override {
        agent_.subscribe(std::move(callback), current);
    }
    void unsubscribe(std::shared_ptr<RoboCompOptio::PlannerCallbackPrx> callback,
                     const Ice::Current& current) override {
        agent_.unsubscribe(callback, current);
    }
    void runCommand(RoboCompOptio::Command command, const Ice::Current&) override {
        agent_.run_command(command);
    }
    void stop(const Ice::Current&) override { agent_.stop_robot(); }
    void sync(const Ice::Current&) override { agent_.sync(); }
    RoboCompOptio::Status getStatus(const Ice::Current&) override { return agent_.status(); }
    RoboCompOptio::Variables getVariables(const Ice::Current&) override { return agent_.variables(); }

private:
    IceAgent::Impl& agent_;
};

}  // namespace

IceAgent::Impl::Impl(AgentOptions options, RobotLink& robot) : options_(std::move(options)), robot_(robot) {
    if (options_.endpoints.empty()) throw std::invalid_argument("an Ice agent needs endpoints");
    if (!options_.log_file.empty()) {
        log_file_.open(options_.log_file, std::ios::app);
        if (!log_file_) throw std::runtime_error("cannot write the command log '" + options_.log_file + "'");
    }
}

void IceAgent::Impl::log(const std::string& line) {
    LogSink sink;
    {
        std::lock_guard lock(mutex_);
        sink = log_sink_;
    }
    if (sink) sink(line);
}

void IceAgent::Impl::start() {
    robot_.set_event_handler([this](const RobotEvent& event) { handle_robot(event); });
    Ice::InitializationData init;
    init.properties = Ice::createProperties();
    // One dispatch thread: commands are taken in the order the planner sent them.
    init.properties->setProperty("Ice.ThreadPool.Server.Size", "1");
    init.properties->setProperty("Ice.ACM.Server.Heartbeat", "3");  // always
    init.properties->setProperty("Ice.ACM.Server.Close", "0");      // never drop a quiet planner
    init.properties->setProperty("Ice.Warn.Connections", "0");
    communicator_ = Ice::initialize(init);
    try {
        adapter_ = communicator_->createObjectAdapterWithEndpoints("LowLevelAgent", options_.endpoints);
        adapter_->add(std::make_shared<AgentServant>(*this), Ice::stringToIdentity(AGENT_IDENTITY));
    } catch (const Ice::Exception& error) {
        communicator_->destroy();
        communicator_.reset();
        adapter_.reset();
        throw std::runtime_error("cannot serve the Ice agent on '" + options_.endpoints +
                                 "': " + detail::describe(error));
    }
    {
        std::lock_guard lock(mutex_);
        session_ = wire::now_ms();
        running_ = true;
    }
    robot_.connect();
    adapter_->activate();
    heartbeat_ = std::thread([this] { heartbeat_loop(); });
    log("serving robot '" + options_.robot + "' over Ice at " + proxy());
}

void IceAgent::Impl::stop() {
    {
        std::lock_guard lock(mutex_);
        if (!running_) return;
        running_ = false;
        state_ = RobotState::offline;
        detail_ = "stopped";
        current_.reset();
    }
    heartbeat_wake_.notify_all();
    if (heartbeat_.joinable()) heartbeat_.join();
    publish_status();
    robot_.disconnect();
    // Oneway calls already queued still go out: destroy() flushes before closing.
    communicator_->destroy();
    std::lock_guard lock(mutex_);
    subscribers_.clear();
}

std::string IceAgent::Impl::proxy() const {
    if (!adapter_) return "";
    std::string text = AGENT_IDENTITY;
    for (const auto& endpoint : adapter_->getPublishedEndpoints()) text += ":" + endpoint->toString();
    return text;
}

void IceAgent::Impl::heartbeat_loop() {
    std::unique_lock lock(mutex_);
    while (running_) {
        if (heartbeat_wake_.wait_for(lock, options_.heartbeat, [this] { return !running_; })) break;
        lock.unlock();
        publish_status();
        lock.lock();
    }
}

RoboCompOptio::Status IceAgent::Impl::status_locked() const {
    RoboCompOptio::Status status;
    status.robot = options_.robot;
    status.state = detail::to_slice(state_);
    status.detail = detail_;
    status.busy = current_.has_value();
    if (current_) status.current = detail::to_slice(*current_);
    status.session = session_;
    status.timestampMs = wire::now_ms();
    return status;
}

RoboCompOptio::Status IceAgent::Impl::status() const {
    std::lock_guard lock(mutex_);
    return status_locked();
}

RoboCompOptio::Variables IceAgent::Impl::variables() const {
    std::lock_guard lock(mutex_);
    RoboCompOptio::Variables out;
    for (const auto& [name, update] : variables_) out.push_back(detail::to_slice(update));
    return out;
}

void IceAgent::Impl::broadcast(const std::function<void(const Callback&)>& call, const Callback& only) {
    std::vector<std::pair<Callback, std::shared_ptr<Ice::Connection>>> targets;
    {
        std::lock_guard lock(mutex_);
        targets = subscribers_;
    }
    std::vector<Callback> gone;
    {
        std::lock_guard order(send_mutex_);
        for (const auto& [callback, connection] : targets) {
            if (only && callback != only) continue;
            try {
                call(callback);
            } catch (const Ice::Exception& error) {
                gone.push_back(callback);
                log("dropped a planner: " + detail::describe(error));
            }
        }
    }
    if (gone.empty()) return;
    std::lock_guard lock(mutex_);
    std::erase_if(subscribers_, [&](const auto& subscriber) {
        return std::find(gone.begin(), gone.end(), subscriber.first) != gone.end();
    });
}

void IceAgent::Impl::subscribe(Callback callback, const Ice::Current& current) {
    if (!callback) return;
    // A proxy without endpoints is reached back over the caller's own connection.
    if (callback->ice_getEndpoints().empty() && current.con) callback = callback->ice_fixed(current.con);
    callback = callback->ice_oneway();
    {
        std::lock_guard lock(mutex_);
        subscribers_.emplace_back(callback, current.con);
    }
    if (current.con) {
        current.con->setCloseCallback([this](const std::shared_ptr<Ice::Connection>& closed) {
            std::lock_guard lock(mutex_);
            std::erase_if(subscribers_, [&](const auto& subscriber) { return subscriber.second == closed; });
        });
    }
    log("planner subscribed");
    const auto now = status();
    const auto values = variables();
    broadcast(
        [&](const Callback& target) {
            target->statusChanged(now);
            for (const auto& value : values) target->variableChanged(value);
        },
        callback);
}

void IceAgent::Impl::unsubscribe(const Callback& callback, const Ice::Current& current) {
    if (!callback) return;
    const auto identity = callback->ice_getIdentity();
    std::lock_guard lock(mutex_);
    std::erase_if(subscribers_, [&](const auto& subscriber) {
        return subscriber.first->ice_getIdentity() == identity && subscriber.second == current.con;
    });
}

void IceAgent::Impl::sync() {
    const auto now = status();
    const auto values = variables();
    broadcast([&](const Callback& target) {
        target->statusChanged(now);
        for (const auto& value : values) target->variableChanged(value);
    });
}

void IceAgent::Impl::answer(const CommandResult& result) {
    broadcast([&](const Callback& callback) {
        callback->commandResult(result.id, detail::to_slice(result.outcome), result.reason);
    });
}

void IceAgent::Impl::run_command(const RoboCompOptio::Command& slice_command) {
    if (slice_command.id.empty())
        throw RoboCompOptio::InvalidCommand("robot.wire.missing-field",
                                            "command: field 'id' must not be empty");
    const LowCommand command = detail::from_slice(slice_command);
    std::optional<CommandResult> refusal;
    if (command.name.empty())
        refusal = CommandResult{command.id, CommandOutcome::failed,
                                "malformed command: command: field 'name' must not be empty "
                                "[robot.wire.missing-field]"};
    else if (options_.check) {
        if (std::string why = options_.check(command); !why.empty())
            refusal = CommandResult{command.id, CommandOutcome::failed, why};
    }
    std::optional<CommandResult> again;
    bool duplicate = false;
    {
        std::lock_guard lock(mutex_);
        if (const auto it = seen_.find(command.id); it != seen_.end()) {
            duplicate = true;
            ++duplicates_;
            again = it->second;
        } else {
            seen_.emplace(command.id, refusal);
            seen_order_.push_back(command.id);
            while (seen_order_.size() > options_.remembered_ids) {
                seen_.erase(seen_order_.front());
                seen_order_.pop_front();
            }
            if (!refusal) {
                executed_.push_back(command);
                current_ = command;
                if (log_file_) log_file_ << wire::encode(command) << '\n' << std::flush;
            }
        }
    }
    if (duplicate) {
        // The planner missed the answer or resent: answer again, run nothing.
        log("duplicate command " + command.id + " not run again");
        if (again) answer(*again);
        return;
    }
    if (refusal) {
        log("refused command " + command.id + ": " + refusal->reason);
        answer(*refusal);
        return;
    }
    publish_status();
    robot_.send(command);
}

void IceAgent::Impl::handle_robot(const RobotEvent& event) {
    {
        std::lock_guard lock(mutex_);
        if (!running_) return;
    }
    if (const auto* result = std::get_if<CommandResult>(&event)) {
        const bool final = result->outcome != CommandOutcome::accepted;
        if (final) {
            std::lock_guard lock(mutex_);
            if (auto it = seen_.find(result->id); it != seen_.end()) it->second = *result;
            if (current_ && current_->id == result->id) current_.reset();
        }
        answer(*result);
        if (final) publish_status();
        return;
    }
    if (const auto* update = std::get_if<VariableUpdate>(&event)) {
        VariableUpdate stamped = *update;
        // The protocol speaks epoch milliseconds; a robot clock counting from its start is re-stamped.
        if (stamped.timestamp_ms < 1000000000000) stamped.timestamp_ms = wire::now_ms();
        {
            std::lock_guard lock(mutex_);
            variables_[stamped.name] = stamped;
        }
        const auto value = detail::to_slice(stamped);
        broadcast([&](const Callback& callback) { callback->variableChanged(value); });
        return;
    }
    if (const auto* status = std::get_if<RobotStatus>(&event)) {
        {
            std::lock_guard lock(mutex_);
            state_ = status->state;
            detail_ = status->detail;
        }
        publish_status();
        return;
    }
    const auto& malformed = std::get<MalformedMessage>(event);
    broadcast([&](const Callback& callback) { callback->notUnderstood(malformed.raw, malformed.reason); });
}

IceAgent::IceAgent(AgentOptions options, RobotLink& robot)
    : impl_(std::make_shared<Impl>(std::move(options), robot)) {}

IceAgent::~IceAgent() {
    impl_->stop();
}

void IceAgent::set_log(LogSink sink) {
    impl_->set_log(std::move(sink));
}

void IceAgent::start() {
    impl_->start();
}

void IceAgent::stop() {
    impl_->stop();
}

std::string IceAgent::proxy() const {
    return impl_->proxy();
}

std::vector<LowCommand> IceAgent::executed() const {
    return impl_->executed();
}

std::size_t IceAgent::duplicates() const {
    return impl_->duplicates();
}

std::size_t IceAgent::subscribers() const {
    return impl_->subscribers();
}

#else  // built without ZeroC Ice

class IceAgent::Impl {};

IceAgent::IceAgent(AgentOptions, RobotLink&) {}
IceAgent::~IceAgent() = default;
void IceAgent::set_log(LogSink) {}
void IceAgent::start() {
    throw std::runtime_error(
        "this Optio was built without ZeroC Ice (install libzeroc-ice-dev and "
        "zeroc-ice-compilers, then rebuild)");
}
void IceAgent::stop() {}
std::string IceAgent::proxy() const {
    return "";
}
std::vector<LowCommand> IceAgent::executed() const {
    return {};
}
std::size_t IceAgent::duplicates() const {
    return 0;
}
std::size_t IceAgent::subscribers() const {
    return 0;
}

#endif

}  // namespace optio::robot::ice
