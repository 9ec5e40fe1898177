"""A stand-in robot for Brio's robot link, served by the Foxglove SDK's own WebSocket server.

It behaves like a ROS 2 robot behind foxglove_bridge: it advertises `/joint_states`
(sensor_msgs/msg/JointState, CDR) and `/brio/events` (std_msgs/msg/String, CDR), accepts client
publishing on `/joint_command` (JSON sensor_msgs/JointState), moves each joint toward its commanded
position with a first-order lag and publishes the result back. It answers parameter requests
(the client's round-trip probe) and broadcasts its clock (the Time capability).

Tests drive it through stdin, one command a line:
  event <label>   publish <label> on /brio/events
  states off|on   hold the joint states back, or resume them
  quit            stop the server and exit
and read what it received from `--record` (one JSON line per /joint_command message, with the wall
time it arrived). `--script "2:person approaches;9:shut down"` publishes events by itself, seconds
after the first command arrives. It prints one JSON line `{"ready": port}` once it serves.
"""

import argparse
import json
import math
import os
import stat
import struct
import sys
import threading
import time
import xml.etree.ElementTree as ET

import foxglove
from foxglove import Capability, Channel, Schema
from foxglove.websocket import Client, ClientChannel, Parameter

JOINT_STATE_DEF = """std_msgs/Header header
string[] name
float64[] position
float64[] velocity
float64[] effort
================================================================================
MSG: std_msgs/Header
builtin_interfaces/Time stamp
string frame_id
================================================================================
MSG: builtin_interfaces/Time
int32 sec
uint32 nanosec
"""
STRING_DEF = "string data\n"


class CdrWriter:
    """Little-endian XCDR1, as ROS 2 writes it: a 4-byte encapsulation header, alignment counted after it."""

    def __init__(self):
        self.buf = bytearray(b"\x00\x01\x00\x00")

    def align(self, size):
        pad = (-(len(self.buf) - 4)) % size
        self.buf += b"\x00" * pad

    def uint32(self, v):
        self.align(4)
        self.buf += struct.pack("<I", v)

    def int32(self, v):
        self.align(4)
        self.buf += struct.pack("<i", v)

    def string(self, s):
        data = s.encode("utf-8")
        self.uint32(len(data) + 1)
        self.buf += data + b"\x00"

    def float64_seq(self, values):
        self.uint32(len(values))
        if values:
            self.align(8)
            self.buf += struct.pack(f"<{len(values)}d", *values)


def joint_state_cdr(stamp, names, positions, velocities):
    w = CdrWriter()
    w.int32(int(stamp))
    w.uint32(int((stamp % 1) * 1e9))
    w.string("")
    w.uint32(len(names))
    for n in names:
        w.string(n)
    w.float64_seq(positions)
    w.float64_seq(velocities)
    w.float64_seq([])
    return bytes(w.buf)


def string_cdr(text):
    w = CdrWriter()
    w.string(text)
    return bytes(w.buf)


def movable_joints(urdf_path):
    """The URDF's driven joints, in file order: not fixed, not mimicking another."""
    root = ET.parse(urdf_path).getroot()
    return [
        j.get("name")
        for j in root.iter("joint")
        if j.get("type") not in ("fixed", "floating", "planar") and j.find("mimic") is None
    ]


class Robot:
    """Joint positions that follow the last command with a first-order lag (time constant `lag` s)."""

    def __init__(self, names, lag):
        self.names = names
        self.lag = lag
        self.position = [0.0] * len(names)
        self.velocity = [0.0] * len(names)
        self.target = {}
        self.lock = threading.Lock()

    def command(self, names, positions):
        with self.lock:
            for n, p in zip(names, positions):
                if n in self.names and isinstance(p, (int, float)) and math.isfinite(p):
                    self.target[n] = float(p)

    def advance(self, dt):
        k = 1 - math.exp(-dt / self.lag)
        with self.lock:
            for i, n in enumerate(self.names):
                goal = self.target.get(n, self.position[i])
                step = (goal - self.position[i]) * k
                self.position[i] += step
                self.velocity[i] = step / dt
            return list(self.position), list(self.velocity)


class Listener(foxglove.websocket.ServerListener):
    """Takes JSON JointState messages a client publishes on the command topic."""

    def __init__(self, robot, topic, record, on_first_command):
        self.robot = robot
        self.topic = topic
        self.record = record
        self.on_first_command = on_first_command
        self.channels = {}

    def on_client_advertise(self, client: Client, channel: ClientChannel):
        self.channels[(client.id, channel.id)] = channel
        log({"advertised": channel.topic, "encoding": channel.encoding, "schema": channel.schema_name})

    def on_client_unadvertise(self, client: Client, client_channel_id: int):
        self.channels.pop((client.id, client_channel_id), None)
        log({"unadvertised": client_channel_id})

    def on_message_data(self, client: Client, client_channel_id: int, data: bytes):
        arrived = time.time()
        channel = self.channels.get((client.id, client_channel_id))
        if channel is None or channel.topic != self.topic:
            return
        try:
            msg = json.loads(data)
            names, positions = msg["name"], msg["position"]
        except (ValueError, KeyError, TypeError) as e:
            log({"bad_command": str(e)})
            return
        self.robot.command(names, positions)
        if self.record:
            line = {"t": arrived, "name": names, "position": positions, "velocity": msg.get("velocity", []), "header": msg.get("header")}
            self.record.write(json.dumps(line) + "\n")
            self.record.flush()
        self.on_first_command()

    def on_get_parameters(self, client: Client, param_names: list, request_id=None) -> list:
        return [Parameter(n, value="stand-in") for n in param_names]


def log(obj):
    print(json.dumps(obj), flush=True)


def parse_script(text):
    out = []
    for part in filter(None, (p.strip() for p in (text or "").split(";"))):
        t, _, label = part.partition(":")
        out.append((float(t), label.strip()))
    return sorted(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--urdf", required=True, help="the robot whose movable joints it has")
    ap.add_argument("--port", type=int, default=8765)
    ap.add_argument("--host", default="127.0.0.1")
    ap.add_argument("--name", default="brio stand-in robot")
    ap.add_argument("--rate", type=float, default=100, help="joint_states per second")
    ap.add_argument("--lag", type=float, default=0.08, help="time constant of the joints (s)")
    ap.add_argument("--command-topic", default="/joint_command")
    ap.add_argument("--feedback-topic", default="/joint_states")
    ap.add_argument("--event-topic", default="/brio/events")
    ap.add_argument("--record", help="append every received command to this file (JSON lines)")
    ap.add_argument("--script", help='events after the first command, e.g. "2:person approaches;9:shut down"')
    args = ap.parse_args()

    robot = Robot(movable_joints(args.urdf), args.lag)
    record = open(args.record, "a", encoding="utf-8") if args.record else None
    states = Channel(args.feedback_topic, message_encoding="cdr", schema=Schema(name="sensor_msgs/msg/JointState", encoding="ros2msg", data=JOINT_STATE_DEF.encode()))
    events = Channel(args.event_topic, message_encoding="cdr", schema=Schema(name="std_msgs/msg/String", encoding="ros2msg", data=STRING_DEF.encode()))
    first_command = threading.Event()
    listener = Listener(robot, args.command_topic, record, first_command.set)
    server = foxglove.start_server(
        name=args.name,
        host=args.host,
        port=args.port,
        capabilities=[Capability.ClientPublish, Capability.Parameters, Capability.Time],
        supported_encodings=["json"],
        server_listener=listener,
    )
    stop = threading.Event()
    states_on = threading.Event()
    states_on.set()

    def publish_event(label):
        events.log(string_cdr(label))
        log({"event": label})

    def run_script():
        first_command.wait()
        start = time.monotonic()
        for t, label in parse_script(args.script):
            if stop.wait(max(0.0, start + t - time.monotonic())):
                return
            publish_event(label)

    def read_stdin():
        # readline, not `for line in sys.stdin`: that reads ahead and would hold a command back.
        for line in iter(sys.stdin.readline, ""):
            cmd, _, rest = line.strip().partition(" ")
            if cmd == "event" and rest:
                publish_event(rest)
            elif cmd == "states" and rest == "off":
                states_on.clear()
            elif cmd == "states":
                states_on.set()
            elif cmd == "quit":
                break
        stop.set()

    # A pipe that closes (the test that started it is gone) stops it; /dev/null does not.
    mode = os.fstat(sys.stdin.fileno()).st_mode
    if stat.S_ISFIFO(mode) or stat.S_ISSOCK(mode) or sys.stdin.isatty():
        threading.Thread(target=read_stdin, daemon=True).start()
    if args.script:
        threading.Thread(target=run_script, daemon=True).start()
    log({"ready": server.port, "joints": len(robot.names)})
    period = 1 / args.rate
    next_tick = time.monotonic()
    tick = 0
    while not stop.is_set():
        tick += 1
        next_tick += period
        positions, velocities = robot.advance(period)
        now = time.time()
        if states_on.is_set():
            states.log(joint_state_cdr(now, robot.names, positions, velocities))
        if tick % 10 == 0:
            server.broadcast_time(int(now * 1e9))
        stop.wait(max(0.0, next_tick - time.monotonic()))
    server.stop()
    if record:
        record.close()


if __name__ == "__main__":
    main()
