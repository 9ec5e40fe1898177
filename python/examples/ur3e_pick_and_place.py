"""The paper's UR3e pick-and-place scenario as a plain Python control loop: no ROS needed.

Items ride a conveyor past the arm (scripted poses). For each, the arm moves above it, follows it
down, picks it, lifts it, carries it to a bin, drops it and comes back. A camera collider (a box)
rides on the last link, so Collision Avoidance keeps the camera clear of the conveyor and the bin as
well as the arm. Position Liveliness on the forearm keeps the arm looking alive while it moves and
waits; it is faded out (weight 0) while the arm picks and drops, where precision matters.

The gripper is not modelled: `tool0` stops GRIPPER metres above the item's top.
Run from the repository root (the set-up installs the robots): python python/examples/ur3e_pick_and_place.py
"""
import argparse
import math
import sys
from pathlib import Path

import brio

ROOT = Path(__file__).resolve().parents[2]
RATE = 60  # solves per second
CYCLE = 6.0  # seconds per item
GRIPPER = 0.06  # m from tool0 to the fingertips
ITEM = 0.04  # m, the items' edge
CONVEYOR_X, CONVEYOR_SPEED, ITEM_START_Y = 0.32, 0.02, -0.12  # m, m/s, m
BIN_DROP = (-0.05, 0.32, 0.22)
HOME = (0.22, 0.0, 0.3)
DOWN = brio.Rotation(1, 0, 0, 0)  # tool0's z axis pointing down
LIVELY_WEIGHT = 15.0

# The cycle: (phase, start, end) in seconds from the cycle's start; the arm is lively outside PRECISE.
PHASES = [("approach", 0.0, 1.6), ("descend", 1.6, 2.4), ("grasp", 2.4, 2.6), ("lift", 2.6, 3.2),
          ("carry", 3.2, 4.6), ("drop", 4.6, 5.0), ("return", 5.0, CYCLE)]
PRECISE = {"descend", "grasp", "lift", "drop"}
WORLD_SHAPES = {"table", "conveyor", "bin"}


def item_on_conveyor(t_in_cycle):
    """Where this cycle's item is while it rides the conveyor (centre of its top face)."""
    return (CONVEYOR_X, ITEM_START_Y + CONVEYOR_SPEED * t_in_cycle, ITEM)


def lerp(a, b, s):
    s = min(max(s, 0.0), 1.0)
    s = s * s * (3 - 2 * s)  # smoothstep: no jump in velocity at either end
    return tuple(x + (y - x) * s for x, y in zip(a, b))


def above(point, height):
    return (point[0], point[1], point[2] + height)


def target(phase, t, start, end):
    """The fingertip target of `phase` at `t` (seconds into the cycle)."""
    s = (t - start) / (end - start)
    item = item_on_conveyor(t)
    grasp_at = item_on_conveyor(PHASES[2][1])
    return {
        "approach": lambda: lerp(HOME, above(item, 0.1), s),
        "descend": lambda: lerp(above(item, 0.1), item, s),
        "grasp": lambda: item,
        "lift": lambda: lerp(grasp_at, above(grasp_at, 0.12), s),
        "carry": lambda: lerp(above(grasp_at, 0.12), BIN_DROP, s),
        "drop": lambda: BIN_DROP,
        "return": lambda: lerp(BIN_DROP, HOME, s),
    }[phase]()


def build_solver(urdf):
    box = lambda name, size, at: brio.Box(name=name, size=size, pose=brio.Transform(at))  # noqa: E731
    return brio.Solver(
        urdf=urdf,
        objectives=[
            brio.PositionMatch(name="reach", link="tool0", weight=50, goal=brio.Translation(*above(HOME, GRIPPER))),
            brio.OrientationMatch(name="point down", link="tool0", weight=25, goal=DOWN),
            brio.PositionLiveliness(name="forearm alive", link="forearm_link", frequency=0.4, weight=LIVELY_WEIGHT, goal=brio.Size(0.03, 0.03, 0.03)),
            brio.SmoothnessMacro(name="smooth", weight=8),
            brio.JointLimits(name="limits", weight=10),
            brio.CollisionAvoidance(name="avoid", weight=20),
        ],
        initial_joints={"shoulder_lift_joint": -1.6, "elbow_joint": 1.6, "wrist_1_joint": -1.57, "wrist_2_joint": -1.57},
        shapes=[
            box("table", (1.2, 1.2, 0.04), (0.0, 0.0, -0.1)),
            box("conveyor", (0.16, 0.8, 0.02), (CONVEYOR_X, 0.0, -0.01)),
            box("bin", (0.14, 0.14, 0.1), (BIN_DROP[0], BIN_DROP[1], -0.03)),
            # The wrist camera, on the last link: it moves with the wrist and is avoided like a link.
            brio.Box(name="camera", frame="wrist_3_link", size=(0.05, 0.03, 0.03), pose=brio.Transform((0.0, -0.055, 0.02))),
        ],
        options=brio.Options(seed=3, collision=brio.CollisionSettings(margin=0.02, report_distance=0.15)),
    )


def run(urdf, seconds, report=print):
    """Runs the loop for `seconds` and returns (items placed, worst fingertip error at a grasp, m)."""
    solver = build_solver(urdf)
    lively = LIVELY_WEIGHT
    placed, worst_grasp, closest = 0, 0.0, math.inf
    previous = None  # (phase, t, fingertips) of the last frame
    per_cycle = round(CYCLE * RATE)
    for frame in range(round(seconds * RATE) + 1):
        time, item, t = frame / RATE, frame // per_cycle + 1, (frame % per_cycle) / RATE
        phase, start, end = next(p for p in PHASES if p[1] <= t < p[2])
        # A phase just ended: how close was the last frame of a grasp or a drop?
        if previous and previous[0] != phase and previous[0] in ("grasp", "drop"):
            was, at, tip = previous
            if was == "grasp":
                error = math.dist(tip, item_on_conveyor(at))
                worst_grasp = max(worst_grasp, error)
                report(f"item {item}: picked at {time:.2f} s, fingertips {error * 1000:.1f} mm from the item")
            else:
                placed += 1
                report(f"item {item}: dropped in the bin at {time:.2f} s, {math.dist(tip, BIN_DROP) * 1000:.1f} mm from the drop point")
        if frame == round(seconds * RATE):
            break
        goal = target(phase, t, start, end)
        # The liveliness fades in and out over a quarter second instead of jumping.
        wanted = 0.0 if phase in PRECISE else LIVELY_WEIGHT
        step = LIVELY_WEIGHT * 4 / RATE
        lively += max(-step, min(step, wanted - lively))
        state = solver.solve(time, goals={"reach": brio.Translation(*above(goal, GRIPPER))}, weights={"forearm alive": lively}, proximity=True)
        tip = above(state.frames["tool0"].world.translation, -GRIPPER)
        # A link-attached shape counts as part of its link: the camera's pairs are the wrist's.
        closest = min([closest, *(p.distance for p in state.proximity if {p.shape1, p.shape2} & {"wrist_3_link"} and {p.shape1, p.shape2} & WORLD_SHAPES)])
        previous = (phase, t, tip)
    near = "more than 15 cm" if closest == math.inf else f"{closest * 1000:.0f} mm"
    report(f"placed {placed} items in {seconds:.0f} s; worst grasp error {worst_grasp * 1000:.1f} mm; "
           f"closest the wrist and its camera came to the conveyor, bin or table: {near}")
    return placed, worst_grasp


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=3 * CYCLE, help="how long to run (default: three items)")
    parser.add_argument("--urdf", type=Path, default=ROOT / "robots" / "ur3e" / "ur3e.urdf", help="the UR3e URDF")
    args = parser.parse_args(argv)
    placed, worst = run(args.urdf.read_text(), args.seconds)
    # A grasp more than 1 cm off would miss a 4 cm item.
    return 0 if placed >= int(args.seconds // CYCLE) and worst < 0.01 else 1


if __name__ == "__main__":
    sys.exit(main())
