#include "robot/ice/ice_link.h"

#include <cctype>
#include <stdexcept>

#if OPTIO_HAVE_ICE
#include <algorithm>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "robot/ice/ice_support.h"
#include "robot/wire/protocol.h"
#endif

namespace optio::robot::ice {
namespace {

Diagnostic ice_error(std::string code, std::string message) {
    Diagnostic diagnostic;
    diagnostic.code = std::move(code);
    diagnostic.span.file = "<robot link>";
    diagnostic.message = std::move(message);
    return diagnostic;
}

bool all_digits(std::string_view text) {
    return !text.empty() &&
           std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

}  // namespace

Result<IceSettings> parse_ice_spec(std::string_view spec) {
    if (spec.substr(0, 4) == "ice:") spec.remove_prefix(4);
    if (!ice_available())
        return ice_error("robot.ice.unavailable",
                         "this Optio was built without ZeroC Ice, so the ice: link is unavailable "
                         "(install libzeroc-ice-dev and zeroc-ice-compilers, then rebuild)");
    IceSettings settings;
    const auto colon = spec.rfind(':');
    const bool host_port = spec.find(' ') == std::string_view::npos && colon != std::string_view::npos &&
                           spec.find(':') == colon;
    if (host_port) {
        const std::string_view host = spec.substr(0, colon);
        const std::string_view port = spec.substr(colon + 1);
        if (host.empty())
            return ice_error("robot.ice.bad-spec", "bad Ice link 'ice:" + std::string(spec) +
                                                       "': missing host (expected ice:HOST:PORT)");
        if (!all_digits(port) || port.size() > 5 || std::stoi(std::string(port)) < 1 ||
            std::stoi(std::string(port)) > 65535)
            return ice_error("robot.ice.bad-spec", "bad Ice link 'ice:" + std::string(spec) + "': port '" +
                                                       std::string(port) +
                                                       "' is not a number between 1 and 65535");
        settings.proxy =
            std::string(AGENT_IDENTITY) + ":tcp -h " + std::string(host) + " -p " + std::string(port);
        return settings;
    }
    if (colon == std::string_view::npos || spec.find(' ') == std::string_view::npos)
        return ice_error("robot.ice.bad-spec",
                         "bad Ice link 'ice:" + std::string(spec) +
                             "': expected ice:HOST:PORT or ice:IDENTITY:ENDPOINTS, e.g. "
                             "ice:lowlevelagent:tcp -h 127.0.0.1 -p 10000");
    settings.proxy = std::string(spec);
    return settings;
}

#if OPTIO_HAVE_ICE

bool ice_available() {
    return true;
}

namespace {

constexpr std::size_t REMEMBERED_RESULTS = 10000;
constexpr Millis RECONNECT_MIN{100};
constexpr Millis RECONNECT_MAX{2000};

}  // namespace

// Everything Ice-typed; shared with the callback servant, which outlives no
// communicator (the communicator is destroyed before the Impl).
class IceLink::Impl : public std::enable_shared_from_this<IceLink::Impl> {
public:
    explicit Impl(IceSettings settings) : settings_(std::move(settings)) {}

    void set_handler(std::function<void(const RobotEvent&)> handler) {
        std::lock_guard lock(mutex_);
        handler_ = std::move(handler);
    }

    void connect();
    void send(const LowCommand& command);
    void stop();
    void disconnect();
    [[nodiscard]] std::size_t pending() const {
        std::lock_guard lock(mutex_);
        return pending_.size();
    }
    [[nodiscard]] bool connected() const {
        std::lock_guard lock(mutex_);
        return connected_;
    }

    // From the callback servant (one Ice thread, in the agent's order).
    void on_result(CommandResult result);
    void on_variable(VariableUpdate update);
    void on_status(const RoboCompOptio::Status& status);
    void on_not_understood(std::string raw, std::string reason) {
        emit(MalformedMessage{wire::clip_raw(raw), std::move(reason)});
    }

private:
    void open_session();  // throws std::runtime_error
    void connection_lost(const std::string& reason);
    void reconnect_loop();  // while the link is open: reach the agent again after a loss
    void emit(const RobotEvent& event);
    void forget(const std::string& id);  // under mutex_
    [[nodiscard]] std::shared_ptr<RoboCompOptio::LowLevelAgentPrx> agent() const {
        std::lock_guard lock(mutex_);
        return agent_;
    }

    IceSettings settings_;
    std::shared_ptr<Ice::Communicator> communicator_;
    std::shared_ptr<Ice::ObjectAdapter> adapter_;
    std::shared_ptr<RoboCompOptio::PlannerCallbackPrx> callback_;
    std::mutex session_mutex_;  // one open_session at a time (send and the reconnector)
    std::thread reconnector_;

    mutable std::mutex mutex_;
    std::condition_variable wake_;  // connection lost, or closing
    std::function<void(const RobotEvent&)> handler_;
    std::shared_ptr<RoboCompOptio::LowLevelAgentPrx> agent_;
    std::shared_ptr<Ice::Connection> connection_;
    bool connected_ = false;
    bool closing_ = false;
    std::map<std::string, LowCommand> pending_;
    std::set<std::string> accepted_;
    std::set<std::string> finished_;  // recent ids, to drop duplicate results
    std::deque<std::string> finished_order_;
    std::map<std::string, std::pair<std::string, std::int64_t>> last_value_;
    std::optional<RobotStatus> last_status_;
};

namespace {

class CallbackServant final : public RoboCompOptio::PlannerCallback {
public:
    explicit CallbackServant(std::weak_ptr<IceLink::Impl> link) : link_(std::move(link)) {}

    void commandResult(std::string id, RoboCompOptio::Outcome outcome, std::string reason,
                       const Ice::Current&) override {
        if (auto link = link_.lock())
            link->on_result(CommandResult{std::move(id), detail::from_slice(outcome), std::move(reason)});
    }
    void variableChanged(RoboCompOptio::Variable update, const Ice::Current&) override {
        if (auto link = link_.lock()) link->on_variable(detail::from_slice(update));
    }
    void statusChanged(RoboCompOptio::Status status, const Ice::Current&) override {
        if (auto link = link_.lock()) link->on_status(status);
    }
    void notUnderstood(std::string raw, std::string reason, const Ice::Current&) override {
        if (auto link = link_.lock()) link->on_not_understood(std::move(raw), std::move(reason));
    }

private:
    std::weak_ptr<IceLink::Impl> link_;
};

}  // namespace

void IceLink::Impl::connect() {
    {
        std::lock_guard lock(mutex_);
        if (communicator_) return;
        closing_ = false;
    }
    Ice::InitializationData init;
    init.properties = Ice::createProperties();
    init.properties->setProperty("Ice.Override.ConnectTimeout",
                                 std::to_string(settings_.connect_timeout.count()));
    // One client thread: replies and callbacks are handled in the agent's order.
    init.properties->setProperty("Ice.ThreadPool.Client.Size", "1");
    // Keep the connection (and the callback riding on it) open while commands run for minutes.
    init.properties->setProperty("Ice.ACM.Client.Heartbeat", "3");  // always
    init.properties->setProperty("Ice.ACM.Client.Close", "0");      // never close idle
    init.properties->setProperty("Ice.Warn.Connections", "0");      // we report losses ourselves
    communicator_ = Ice::initialize(init);
    try {
        adapter_ = communicator_->createObjectAdapter("");
        callback_ = Ice::uncheckedCast<RoboCompOptio::PlannerCallbackPrx>(
            adapter_->addWithUUID(std::make_shared<CallbackServant>(weak_from_this())));
        adapter_->activate();
        open_session();
        reconnector_ = std::thread([this] { reconnect_loop(); });
    } catch (...) {
        communicator_->destroy();
        communicator_.reset();
        adapter_.reset();
        callback_.reset();
        throw;
    }
}

void IceLink::Impl::open_session() {
    std::lock_guard session(session_mutex_);
    std::shared_ptr<Ice::Communicator> communicator;
    {
        std::lock_guard lock(mutex_);
        if (connected_ || closing_) return;
        communicator = communicator_;
    }
    if (!communicator) throw std::runtime_error("the Ice link is closed");
    std::shared_ptr<RoboCompOptio::LowLevelAgentPrx> agent;
    std::shared_ptr<Ice::Connection> connection;
    try {
        auto base = communicator->stringToProxy(settings_.proxy);
        base = base->ice_invocationTimeout(static_cast<int>(settings_.invocation_timeout.count()));
        agent = Ice::checkedCast<RoboCompOptio::LowLevelAgentPrx>(base);
        if (!agent)
            throw std::runtime_error("cannot use Ice agent " + settings_.proxy +
                                     ": the object there is not a RoboCompOptio::LowLevelAgent");
        connection = agent->ice_getConnection();
        connection->setAdapter(adapter_);  // callbacks come back over this very connection
        connection->setCloseCallback(
            [self = weak_from_this()](const std::shared_ptr<Ice::Connection>& closed) {
                if (auto link = self.lock()) link->connection_lost(detail::close_reason(closed));
            });
        {
            std::lock_guard lock(mutex_);
            agent_ = agent;
            connection_ = connection;
            connected_ = true;
        }
        agent->subscribe(callback_);
    } catch (const Ice::ProxyParseException& error) {
        throw std::runtime_error("bad Ice proxy '" + settings_.proxy + "': " + detail::describe(error));
    } catch (const Ice::EndpointParseException& error) {
        throw std::runtime_error("bad Ice proxy '" + settings_.proxy + "': " + detail::describe(error));
    } catch (const Ice::Exception& error) {
        {
            std::lock_guard lock(mutex_);
            connected_ = false;
            agent_.reset();
        }
        throw std::runtime_error("cannot reach Ice agent " + settings_.proxy + ": " +
                                 detail::describe(error));
    }
}

void IceLink::Impl::connection_lost(const std::string& reason) {
    std::vector<std::string> failed;
    {
        std::lock_guard lock(mutex_);
        if (closing_ || !connected_) return;
        connected_ = false;
        agent_.reset();
        connection_.reset();
        last_status_ = RobotStatus{RobotState::offline, "connection lost"};
        for (const auto& [id, command] : pending_) failed.push_back(id);
        for (const auto& id : failed) forget(id);
    }
    wake_.notify_all();  // the reconnector starts trying
    const std::string why = "connection to the Ice agent lost (" + reason + ")";
    emit(RobotStatus{RobotState::offline, why});
    for (const auto& id : failed) emit(CommandResult{id, CommandOutcome::failed, why});
}

void IceLink::Impl::reconnect_loop() {
    std::unique_lock lock(mutex_);
    Millis backoff = RECONNECT_MIN;
    while (!closing_) {
        wake_.wait(lock, [this] { return closing_ || !connected_; });
        if (closing_) break;
        wake_.wait_for(lock, backoff, [this] { return closing_ || connected_; });
        if (closing_) break;
        if (connected_) {
            backoff = RECONNECT_MIN;
            continue;
        }
        lock.unlock();
        bool reached = true;
        try {
            open_session();  // on success the agent's status (online) reaches the executor
        } catch (const std::runtime_error&) {
            reached = false;
        }
        lock.lock();
        backoff = reached ? RECONNECT_MIN : std::min(backoff * 2, RECONNECT_MAX);
    }
}

void IceLink::Impl::send(const LowCommand& command) {
    auto current = agent();
    if (!current) {
        // The agent went away: try once to reach it again (it may have been restarted).
        bool reopen = false;
        {
            std::lock_guard lock(mutex_);
            reopen = communicator_ && !closing_;
        }
        if (reopen) {
            try {
                open_session();
                current = agent();
            } catch (const std::runtime_error& error) {
                emit(CommandResult{command.id, CommandOutcome::failed, error.what()});
                return;
            }
        }
        if (!current) {
            emit(CommandResult{command.id, CommandOutcome::failed, "the Ice link is not connected"});
            return;
        }
    }
    {
        std::lock_guard lock(mutex_);
        pending_.emplace(command.id, command);
    }
    std::string failure;
    try {
        current->runCommand(detail::to_slice(command));
        return;
    } catch (const RoboCompOptio::InvalidCommand& invalid) {
        failure = invalid.reason + " [" + invalid.code + "]";
    } catch (const Ice::Exception& error) {
        failure = "cannot send to Ice agent " + settings_.proxy + ": " + detail::describe(error);
    }
    bool still_pending = false;
    {
        std::lock_guard lock(mutex_);
        still_pending = pending_.count(command.id) != 0;
        if (still_pending) forget(command.id);
    }
    if (still_pending) emit(CommandResult{command.id, CommandOutcome::failed, failure});
}

void IceLink::Impl::stop() {
    auto current = agent();
    if (!current) return;
    try {
        current->stop();
    } catch (const Ice::Exception&) {
        // A lost connection is reported by the close callback; nothing else to stop.
    }
}

void IceLink::Impl::disconnect() {
    std::shared_ptr<RoboCompOptio::LowLevelAgentPrx> current;
    std::shared_ptr<Ice::Communicator> communicator;
    {
        std::lock_guard lock(mutex_);
        closing_ = true;
        current = agent_;
        communicator = communicator_;
        agent_.reset();
        connection_.reset();
        connected_ = false;
    }
    wake_.notify_all();
    if (!communicator) return;
    if (current) {
        try {
            current->unsubscribe(callback_);
        } catch (const Ice::Exception&) {
            // Leaving anyway; the agent also drops subscribers whose connection closes.
        }
    }
    communicator->destroy();  // also ends a reconnection attempt in progress
    if (reconnector_.joinable()) reconnector_.join();
    std::lock_guard lock(mutex_);
    communicator_.reset();
    adapter_.reset();
    callback_.reset();
}

void IceLink::Impl::emit(const RobotEvent& event) {
    std::function<void(const RobotEvent&)> handler;
    {
        std::lock_guard lock(mutex_);
        handler = handler_;
    }
    if (handler) handler(event);
}

void IceLink::Impl::forget(const std::string& id) {
    pending_.erase(id);
    accepted_.erase(id);
    if (finished_.insert(id).second) finished_order_.push_back(id);
    while (finished_order_.size() > REMEMBERED_RESULTS) {
        finished_.erase(finished_order_.front());
        finished_order_.pop_front();
    }
}

void IceLink::Impl::on_result(CommandResult result) {
    bool deliver = false;
    bool unknown = false;
    {
        std::lock_guard lock(mutex_);
        if (!pending_.count(result.id)) {
            unknown = !finished_.count(result.id);
        } else if (result.outcome == CommandOutcome::accepted) {
            deliver = accepted_.insert(result.id).second;
        } else {
            forget(result.id);
            deliver = true;
        }
    }
    if (unknown)
        emit(MalformedMessage{"commandResult(" + result.id + ")",
                              "result for unknown command id '" + result.id + "' [robot.wire.unknown-id]"});
    if (deliver) emit(result);
}

void IceLink::Impl::on_variable(VariableUpdate update) {
    {
        std::lock_guard lock(mutex_);
        auto& last = last_value_[update.name];
        // A resync repeats the latest values: the same (value, timestamp) is one update.
        if (update.timestamp_ms != 0 && last.first == update.value && last.second == update.timestamp_ms)
            return;
        last = {update.value, update.timestamp_ms};
    }
    emit(checked_update(std::move(update)));
}

void IceLink::Impl::on_status(const RoboCompOptio::Status& status) {
    const RobotStatus now{detail::from_slice(status.state), status.detail};
    {
        // Heartbeats repeat the status: pass on changes only, so a run's trace is not flooded.
        std::lock_guard lock(mutex_);
        if (last_status_ && last_status_->state == now.state && last_status_->detail == now.detail) return;
        last_status_ = now;
    }
    emit(now);
}

IceLink::IceLink(IceSettings settings)
    : settings_(std::move(settings)), impl_(std::make_shared<Impl>(settings_)) {}

IceLink::~IceLink() {
    impl_->disconnect();
}

void IceLink::set_event_handler(std::function<void(const RobotEvent&)> handler) {
    impl_->set_handler(std::move(handler));
}

void IceLink::connect() {
    impl_->connect();
}

void IceLink::send(const LowCommand& command) {
    impl_->send(command);
}

void IceLink::stop() {
    impl_->stop();
}

void IceLink::disconnect() {
    impl_->disconnect();
}

std::size_t IceLink::pending() const {
    return impl_->pending();
}

bool IceLink::connected() const {
    return impl_->connected();
}

#else  // built without ZeroC Ice: the link exists but says why it cannot work

bool ice_available() {
    return false;
}

class IceLink::Impl {};

IceLink::IceLink(IceSettings settings) : settings_(std::move(settings)) {}
IceLink::~IceLink() = default;
void IceLink::set_event_handler(std::function<void(const RobotEvent&)>) {}
void IceLink::connect() {
    throw std::runtime_error(
        "this Optio was built without ZeroC Ice (install libzeroc-ice-dev and "
        "zeroc-ice-compilers, then rebuild)");
}
void IceLink::send(const LowCommand&) {
    throw std::logic_error("IceLink::send without Ice");
}
void IceLink::stop() {}
void IceLink::disconnect() {}
std::size_t IceLink::pending() const {
    return 0;
}
bool IceLink::connected() const {
    return false;
}

#endif

}  // namespace optio::robot::ice
