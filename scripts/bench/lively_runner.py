"""Runs one benchmark scenario (JSON file, the solver's config format) through lively-tk 1.1.0
and prints one JSON object: per-frame times (ms), end-effector positions, min box distance."""
import json
import os
import sys
import time

import lively as L


def objective(spec):
    kind, name, w = spec["kind"], spec["name"], float(spec.get("weight", 1.0))
    if kind == "PositionMatch":
        return L.PositionMatchObjective(name=name, weight=w, link=spec["link"])
    if kind == "OrientationMatch":
        return L.OrientationMatchObjective(name=name, weight=w, link=spec["link"])
    if kind == "SmoothnessMacro":
        return L.SmoothnessMacroObjective(name=name, weight=w, joints=spec.get("joints", True), origin=spec.get("origin", True), links=spec.get("links", True))
    if kind == "JointLimits":
        return L.JointLimitsObjective(name=name, weight=w)
    if kind == "CollisionAvoidance":
        return L.CollisionAvoidanceObjective(name=name, weight=w)
    if kind == "PositionLiveliness":
        return L.PositionLivelinessObjective(name=name, weight=w, link=spec["link"], frequency=float(spec["frequency"]))
    if kind == "JointLiveliness":
        return L.JointLivelinessObjective(name=name, weight=w, joint=spec["joint"], frequency=float(spec["frequency"]))
    raise ValueError(f"no lively mapping for {kind}")


def goal(g):
    t = g["type"]
    if t == "Translation":
        x, y, z = g["value"]
        return L.Translation(x=x, y=y, z=z)
    if t == "Rotation":
        x, y, z, w = g["value"]
        return L.Rotation(x=x, y=y, z=z, w=w)
    if t == "Size":
        x, y, z = g["value"]
        return L.Size(x=x, y=y, z=z)
    if t == "Scalar":
        return float(g["value"])
    raise ValueError(f"no lively mapping for goal {t}")


def box(s):
    x, y, z = s["pose"]["translation"]
    qx, qy, qz, qw = s["pose"]["rotation"]
    sx, sy, sz = s["size"]
    return L.BoxShape(name=s["name"], frame=s["frame"], physical=True, x=sx, y=sy, z=sz,
                      translation=L.Translation(x=x, y=y, z=z), rotation=L.Rotation(x=qx, y=qy, z=qz, w=qw))


def main():
    row = json.load(open(sys.argv[1]))
    cfg = row["config"]
    objectives = {o["name"]: objective(o) for o in cfg["objectives"]}
    initial_goals = {o["name"]: goal(o["goal"]) for o in cfg["objectives"] if o.get("goal")}
    shapes = [box(s) for s in cfg.get("shapes", [])]
    # lively prints the parsed robot on construction: keep it off our stdout.
    saved = os.dup(1)
    os.dup2(os.open(os.devnull, os.O_WRONLY), 1)
    origin = L.Transform(translation=L.Translation(x=0.0, y=0.0, z=0.0), rotation=L.Rotation(x=0.0, y=0.0, z=0.0, w=1.0))
    initial = L.State(origin=origin, joints={k: float(v) for k, v in cfg.get("initialJoints", {}).items()})
    solver = L.Solver(urdf=cfg["urdf"], objectives=objectives, shapes=shapes, initial_state=initial)
    times, positions, min_box = [], [], []
    ee = row["endEffector"]
    for i, f in enumerate(row["frames"]):
        goals = dict(initial_goals) if i == 0 else {}
        x, y, z = f["target"]
        goals["position"] = L.Translation(x=x, y=y, z=z)
        t0 = time.perf_counter()
        state = solver.solve(goals=goals, weights={}, time=f["time"])
        times.append((time.perf_counter() - t0) * 1e3)
        p = state.frames[ee].world_transform.translation
        positions.append([p.x, p.y, p.z])
        d = [q.distance for q in state.proximity if q.shape2.startswith("box") or q.shape1.startswith("box")]
        min_box.append(min(d) if d else None)
    os.dup2(saved, 1)
    print(json.dumps({"timesMs": times, "positions": positions, "minBoxDistance": min_box}))


main()
