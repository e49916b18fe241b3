// The Optio robot protocol, version 1 (docs/robot-protocol.md), as a generic
// Slice interface pair in the style of RoboComp components: the planner calls
// LowLevelAgent (run a low-level command, stop, read the robot's view), the
// robot answers through PlannerCallback (command accepted / done / failed,
// variable changed, status and heartbeat). One pair for every use case,
// instead of one interface per robot skill. How to implement the agent in a
// RoboComp component: docs/robot-ice.md.
#pragma once

module RoboCompOptio
{
    sequence<string> Arguments;

    // A low-level action of the robot profile's LowActions.csv: move("hall01").
    // `id` is unique for the run: an agent runs each id at most once.
    struct Command
    {
        string id;
        string name;
        Arguments args;
    }

    enum Outcome { Accepted, Done, Failed }

    enum RobotState { Online, Offline, Stuck }

    // A variable of Variables.csv; the value as text ("42", "true", "idle"),
    // the time in milliseconds since the Unix epoch (0: unknown).
    struct Variable
    {
        string name;
        string value;
        long timestampMs;
    }
    sequence<Variable> Variables;

    // Presence and heartbeat. `current` is meaningful only when `busy`.
    // `session` changes each time the agent (re)starts.
    struct Status
    {
        string robot;
        RobotState state;
        string detail;
        bool busy;
        Command current;
        long session;
        long timestampMs;
    }

    // A command the agent cannot even start (empty id or name). A command it
    // understands but cannot run (unknown action, wrong arity) is answered
    // commandResult(id, Failed, reason) instead.
    exception InvalidCommand
    {
        string code;
        string reason;
    }

    // Robot -> planner. The agent calls these as oneway invocations, in order.
    interface PlannerCallback
    {
        // Accepted (optional) then exactly one of Done or Failed (with a reason).
        void commandResult(string id, Outcome outcome, string reason);
        void variableChanged(Variable update);
        // On subscribe, whenever state or current command change, and every heartbeat.
        void statusChanged(Status status);
        // Something the robot produced that it could not express as the above.
        void notUnderstood(string raw, string reason);
    }

    // Planner -> robot. Identity "lowlevelagent", as RoboComp names servants.
    interface LowLevelAgent
    {
        // Registers the callback, then sends the status and every variable
        // (the protocol's sync). A proxy without endpoints is called back over
        // the caller's own connection (bidirectional: no port on the planner).
        void subscribe(PlannerCallback* callback);
        void unsubscribe(PlannerCallback* callback);
        // Starts the command and returns; the outcome arrives through the
        // callback. A known id is not run again: a finished one gets its final
        // result again, a running one is ignored.
        void runCommand(Command command) throws InvalidCommand;
        // Stops whatever runs; interrupted commands fail with reason "stopped".
        void stop();
        // Sends the status and every variable to the subscribers again.
        void sync();
        idempotent Status getStatus();
        idempotent Variables getVariables();
    }
}
