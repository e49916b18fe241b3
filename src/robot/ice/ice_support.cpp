#if OPTIO_HAVE_ICE
#include "robot/ice/ice_support.h"

namespace optio::robot::ice::detail {

RoboCompOptio::Command to_slice(const LowCommand& command) {
    return RoboCompOptio::Command{command.id, command.name, command.args};
}

LowCommand from_slice(const RoboCompOptio::Command& command) {
    return LowCommand{command.id, command.name, command.args};
}

RoboCompOptio::Outcome to_slice(CommandOutcome outcome) {
    switch (outcome) {
        case CommandOutcome::accepted: return RoboCompOptio::Outcome::Accepted;
        case CommandOutcome::done: return RoboCompOptio::Outcome::Done;
        case CommandOutcome::failed: return RoboCompOptio::Outcome::Failed;
    }
    return RoboCompOptio::Outcome::Failed;
}

CommandOutcome from_slice(RoboCompOptio::Outcome outcome) {
    switch (outcome) {
        case RoboCompOptio::Outcome::Accepted: return CommandOutcome::accepted;
        case RoboCompOptio::Outcome::Done: return CommandOutcome::done;
        case RoboCompOptio::Outcome::Failed: return CommandOutcome::failed;
    }
    return CommandOutcome::failed;
}

RoboCompOptio::RobotState to_slice(RobotState state) {
    switch (state) {
        case RobotState::online: return RoboCompOptio::RobotState::Online;
        case RobotState::offline: return RoboCompOptio::RobotState::Offline;
        case RobotState::stuck: return RoboCompOptio::RobotState::Stuck;
    }
    return RoboCompOptio::RobotState::Offline;
}

RobotState from_slice(RoboCompOptio::RobotState state) {
    switch (state) {
        case RoboCompOptio::RobotState::Online: return RobotState::online;
        case RoboCompOptio::RobotState::Offline: return RobotState::offline;
        case RoboCompOptio::RobotState::Stuck: return RobotState::stuck;
    }
    return RobotState::offline;
}

RoboCompOptio::Variable to_slice(const VariableUpdate& update) {
    return RoboCompOptio::Variable{update.name, update.value, update.timestamp_ms};
}

VariableUpdate from_slice(const RoboCompOptio::Variable& variable) {
    return VariableUpdate{variable.name, variable.value, variable.timestampMs};
}

std::string describe(const Ice::Exception& error) {
    try {
        error.ice_throw();
    } catch (const Ice::ConnectionRefusedException&) {
        return "connection refused";
    } catch (const Ice::ConnectTimeoutException&) {
        return "connection timed out";
    } catch (const Ice::InvocationTimeoutException&) {
        return "no answer in time";
    } catch (const Ice::CloseConnectionException&) {
        return "the agent closed the connection";
    } catch (const Ice::ConnectionManuallyClosedException&) {
        return "connection closed";
    } catch (const Ice::ConnectionLostException&) {
        return "connection lost";
    } catch (const Ice::ObjectNotExistException& missing) {
        return "no Ice object '" + missing.id.name + "' there";
    } catch (const Ice::DNSException& dns) {
        return "unknown host '" + dns.host + "'";
    } catch (const Ice::CommunicatorDestroyedException&) {
        return "link closed";
    } catch (const Ice::Exception&) {
    }
    // Ice's own text is "file:line: ::Ice::Kind:\nmessage"; keep the message.
    const std::string text = error.what();
    const auto newline = text.rfind('\n');
    return newline == std::string::npos ? text : text.substr(newline + 1);
}

std::string close_reason(const std::shared_ptr<Ice::Connection>& connection) {
    try {
        connection->throwException();
    } catch (const Ice::Exception& error) {
        return describe(error);
    }
    return "connection closed";
}

}  // namespace optio::robot::ice::detail
#endif
