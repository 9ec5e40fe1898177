"""Runs one benchmark scenario (JSON file, the solver's config format) through brio from Python (the
project venv's package) and prints one JSON object as lively_runner.py does: per-frame times (ms),
end-effector positions, min box distance; plus `quietMs`, the per-frame minimum over PASSES passes.

Timed per frame, as a control loop uses the solver: the `solve` call (the goal given as the dict
lively_runner.py builds its goal from) and reading the end effector's position from the State.
Like the wasm runner, the timed solves ask for no proximity report; rows with world boxes get their
clearance from a second, untimed solver fed the same inputs with `proximity=True`."""
import json
import sys
import time

import brio

PASSES = 3


def one_pass(row, probe):
    cfg, ee = row["config"], row["endEffector"]
    solver = brio.Solver.from_config(cfg)
    checker = brio.Solver.from_config(cfg) if probe else None
    times, positions, min_box = [], [], []
    for f in row["frames"]:
        goals = {"position": {"type": "Translation", "value": f["target"]}}
        t0 = time.perf_counter()
        state = solver.solve(f["time"], goals=goals)
        p = state.frames[ee].world.translation
        times.append((time.perf_counter() - t0) * 1e3)
        positions.append(list(p))
        if checker:
            d = [q.distance for q in checker.solve(f["time"], goals=goals, proximity=True).proximity if q.shape2.startswith("box")]
            min_box.append(min(d) if d else None)
        else:
            min_box.append(None)
    return times, positions, min_box


def main():
    row = json.load(open(sys.argv[1]))
    probe = any(s["frame"] == "world" for s in row["config"].get("shapes", []))
    times, positions, min_box = one_pass(row, probe)
    quiet = times
    for _ in range(PASSES - 1):
        again, same, _ = one_pass(row, False)
        if same != positions:
            raise SystemExit("brio from Python: passes differ (not deterministic)")
        quiet = [min(a, b) for a, b in zip(quiet, again)]
    print(json.dumps({"timesMs": times, "quietMs": quiet, "positions": positions, "minBoxDistance": min_box}))


main()
