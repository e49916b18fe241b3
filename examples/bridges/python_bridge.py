#!/usr/bin/python3
"""Example MQTT robot bridge for Optio (protocol: docs/robot-protocol.md).

It connects a robot to Optio through an MQTT broker without touching Optio's
code. Replace RobotApi with calls into your robot's own SDK; the rest is the
protocol: commands arrive on optio/<robot>/cmd, results go to /result,
variables to /vars, and a retained status (with a last will) to /status.

    sudo apt-get install python3-paho-mqtt
    python3 examples/bridges/python_bridge.py --host 127.0.0.1 --port 1883 --robot clarc1
    optio run examples/usecases/announcer.yaml --robot mqtt://127.0.0.1:1883/clarc1
"""
import argparse
import json
import sys
import threading
import time

import paho.mqtt.client as mqtt

PROTOCOL_VERSION = 1


def now_ms():
    return int(time.time() * 1000)


class RobotApi:
    """Stand-in for a robot SDK. Each method is what the real robot would do."""

    def __init__(self, publish_variable):
        self.publish_variable = publish_variable
        self.position = "charging_base"
        self.battery = 100

    def navigate(self, place):
        print(f"[robot] navigating from {self.position} to {place}", flush=True)
        time.sleep(0.05)
        self.position = place
        self.battery -= 1
        self.publish_variable("battery_level", self.battery)

    def speak(self, text):
        print(f"[robot] saying: {text}", flush=True)

    def screen(self, text):
        print(f"[robot] screen shows: {text}", flush=True)

    def sound(self):
        print("[robot] beep", flush=True)


class Bridge:
    def __init__(self, args):
        self.robot = args.robot
        self.topic = lambda leaf: f"optio/{self.robot}/{leaf}"
        self.session = 0
        self.current = None
        self.seen = {}        # command id -> final result (or None while running): run each id once
        self.variables = {}   # name -> last update, for sync requests
        self.lock = threading.Lock()
        self.work = []
        self.work_ready = threading.Condition(self.lock)
        self.api = RobotApi(self.publish_variable)

        self.client = mqtt.Client(client_id=f"bridge-{self.robot}", clean_session=True)
        if args.username:
            self.client.username_pw_set(args.username, args.password)
        if args.cafile:
            self.client.tls_set(ca_certs=args.cafile)
        # If the bridge dies, the broker tells everyone the robot is offline.
        self.client.will_set(self.topic("status"), self.status_payload("offline", "connection lost"), qos=1,
                             retain=True)
        self.client.on_connect = self.on_connect
        self.client.on_message = self.on_message
        self.client.reconnect_delay_set(min_delay=1, max_delay=10)

    # --- the protocol -------------------------------------------------------------------------
    def status_payload(self, state, detail=""):
        current = None
        if self.current:
            current = {"id": self.current["id"], "name": self.current["name"], "args": self.current["args"]}
        return json.dumps({"v": PROTOCOL_VERSION, "type": "status", "robot": self.robot, "state": state,
                           "detail": detail, "current": current, "session": self.session,
                           "timestamp_ms": now_ms()})

    def publish(self, leaf, message, retain=False):
        message["v"] = PROTOCOL_VERSION
        self.client.publish(self.topic(leaf), json.dumps(message), qos=1, retain=retain)

    def publish_status(self):
        self.client.publish(self.topic("status"), self.status_payload("online"), qos=1, retain=True)

    def publish_variable(self, name, value):
        update = {"type": "variable", "name": name, "value": str(value), "timestamp_ms": now_ms()}
        with self.lock:
            self.variables[name] = update
        self.publish("vars", dict(update))

    def on_connect(self, client, userdata, flags, rc):
        if rc != 0:
            print(f"broker refused the connection: {mqtt.connack_string(rc)}", file=sys.stderr)
            return
        self.session = max(now_ms(), self.session + 1)  # a new session: the controller resends
        client.subscribe(self.topic("cmd"), qos=1)
        self.publish_status()

    def on_message(self, client, userdata, msg):
        try:
            message = json.loads(msg.payload)
            if not isinstance(message, dict) or message.get("v") != PROTOCOL_VERSION:
                raise ValueError(f"not a version {PROTOCOL_VERSION} message")
        except ValueError as error:
            print(f"rejected message ({error}): {msg.payload!r}", file=sys.stderr)
            return
        kind = message.get("type")
        if kind == "command":
            command_id = message.get("id")
            with self.lock:
                if command_id in self.seen:  # a resent or redelivered command: never run twice
                    final = self.seen[command_id]
                    if final:
                        self.publish("result", dict(final))
                    return
                self.seen[command_id] = None
                self.work.append(message)
                self.work_ready.notify()
        elif kind == "stop":
            print("[robot] stop requested", flush=True)
        elif kind == "sync":
            self.publish_status()
            with self.lock:
                updates = list(self.variables.values())
            for update in updates:
                self.publish("vars", dict(update))
        else:
            print(f"rejected message (unknown type {kind!r})", file=sys.stderr)

    # --- Optio's low-level actions mapped onto the robot's API --------------------------------
    def run(self, name, args):
        if name == "move" and len(args) == 1:
            self.api.navigate(args[0])
        elif name in ("say", "speak"):
            self.api.speak(" ".join(args))
        elif name in ("print", "show_subtitles"):
            self.api.screen(" ".join(args))
        elif name in ("play_sound", "playSound"):
            self.api.sound()
        else:
            raise ValueError(f"this robot has no low-level action {name}/{len(args)}")

    def worker(self):
        while True:
            with self.lock:
                while not self.work:
                    self.work_ready.wait()
                command = self.work.pop(0)
                self.current = command
            self.publish_status()
            self.publish("result", {"type": "result", "id": command["id"], "outcome": "accepted"})
            try:
                self.run(command.get("name"), command.get("args", []))
                final = {"type": "result", "id": command["id"], "outcome": "done"}
            except Exception as error:  # the robot's own failure becomes the protocol's reason
                final = {"type": "result", "id": command["id"], "outcome": "failed", "reason": str(error)}
            with self.lock:
                self.seen[command["id"]] = final
                self.current = None
            self.publish("result", dict(final))
            self.publish_status()

    def heartbeat(self, period):
        while True:
            time.sleep(period)
            self.publish_status()

    def serve(self, host, port, heartbeat):
        try:
            self.client.connect(host, port, keepalive=10)
        except OSError as error:
            print(f"cannot reach MQTT broker {host}:{port}: {error}", file=sys.stderr)
            return 31
        threading.Thread(target=self.worker, daemon=True).start()
        threading.Thread(target=self.heartbeat, args=(heartbeat,), daemon=True).start()
        print(f"serving robot '{self.robot}' on mqtt://{host}:{port}", file=sys.stderr, flush=True)
        try:
            self.client.loop_forever(retry_first_connection=True)
        except KeyboardInterrupt:
            pass
        return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--host", default="127.0.0.1")
    parser.add_argument("--port", type=int, default=1883)
    parser.add_argument("--robot", default="demo")
    parser.add_argument("--username")
    parser.add_argument("--password")
    parser.add_argument("--cafile", help="CA bundle for TLS")
    parser.add_argument("--heartbeat", type=float, default=5.0, help="seconds between status heartbeats")
    args = parser.parse_args()
    return Bridge(args).serve(args.host, args.port, args.heartbeat)


if __name__ == "__main__":
    sys.exit(main())
