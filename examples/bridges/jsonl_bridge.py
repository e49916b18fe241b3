#!/usr/bin/python3
"""A minimal robot bridge for Optio's process link (docs/robot-protocol.md).

Optio starts this program and talks to it in JSON lines: commands arrive on
stdin, results, variable updates and status go to stdout, one JSON object per
line. Anything for humans goes to stderr. Run it by hand to see the protocol:

    $ python3 examples/bridges/jsonl_bridge.py
    {"v":1,"type":"status","robot":"demo","state":"online",...}
    {"v":1,"type":"command","id":"c1","name":"move","args":["hall01"]}
    {"v":1,"type":"result","id":"c1","outcome":"accepted"}
    {"v":1,"type":"result","id":"c1","outcome":"done"}

Use it from Optio with: optio run ... --robot "process:python3 examples/bridges/jsonl_bridge.py"
Replace DemoRobotApi with calls into your robot's own API.
"""
import json
import sys
import time

PROTOCOL_VERSION = 1


class DemoRobotApi:
    """Stands in for a real robot SDK; each method would call the hardware."""

    def __init__(self):
        self.position = "charging_base"
        self.battery = 100

    def go_to(self, place):
        log(f"driving from {self.position} to {place}")
        self.position = place
        self.battery -= 1

    def speak(self, text):
        log(f"saying: {text}")

    def show_text(self, text):
        log(f"screen shows: {text}")

    def beep(self):
        log("beep")


def log(text):
    print(f"[jsonl_bridge] {text}", file=sys.stderr, flush=True)


def send(message):
    message["v"] = PROTOCOL_VERSION
    sys.stdout.write(json.dumps(message) + "\n")
    sys.stdout.flush()


def now_ms():
    return int(time.time() * 1000)


# Optio's low-level actions (the robot profile's LowActions.csv) mapped onto the API.
def run_command(api, name, args):
    if name == "move" and len(args) == 1:
        api.go_to(args[0])
    elif name in ("say", "speak") and len(args) >= 1:
        api.speak(" ".join(args))
    elif name in ("print", "show_subtitles") and len(args) >= 1:
        api.show_text(" ".join(args))
    elif name in ("play_sound", "playSound"):
        api.beep()
    else:
        raise ValueError(f"this robot has no low-level action {name}/{len(args)}")


def main():
    api = DemoRobotApi()
    robot = sys.argv[1] if len(sys.argv) > 1 else "demo"
    send({"type": "status", "robot": robot, "state": "online", "timestamp_ms": now_ms()})
    send({"type": "variable", "name": "battery_level", "value": str(api.battery), "timestamp_ms": now_ms()})
    seen = {}  # command id -> final result, so a resent command runs once
    for line in sys.stdin:
        line = line.strip()
        if not line:
            continue
        try:
            message = json.loads(line)
        except json.JSONDecodeError as error:
            log(f"rejected message (not JSON: {error}): {line}")
            continue
        if not isinstance(message, dict) or message.get("v") != PROTOCOL_VERSION:
            log(f"rejected message (not a version {PROTOCOL_VERSION} object): {line}")
            continue
        kind = message.get("type")
        if kind == "stop":
            log("stop requested")
        elif kind == "sync":
            send({"type": "status", "robot": robot, "state": "online", "timestamp_ms": now_ms()})
            send({"type": "variable", "name": "battery_level", "value": str(api.battery),
                  "timestamp_ms": now_ms()})
        elif kind == "command":
            command_id = message.get("id")
            if command_id in seen:
                send(seen[command_id])
                continue
            send({"type": "result", "id": command_id, "outcome": "accepted"})
            try:
                run_command(api, message.get("name"), message.get("args", []))
                result = {"type": "result", "id": command_id, "outcome": "done"}
            except ValueError as error:
                result = {"type": "result", "id": command_id, "outcome": "failed", "reason": str(error)}
            seen[command_id] = result
            send(result)
            if message.get("name") == "move":
                send({"type": "variable", "name": "battery_level", "value": str(api.battery),
                      "timestamp_ms": now_ms()})
        else:
            log(f"rejected message (unknown type {kind!r}): {line}")
    log("stdin closed, bye")


if __name__ == "__main__":
    main()
