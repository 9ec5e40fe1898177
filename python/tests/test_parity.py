"""Python and JS give the same results for the same inputs: the scenario of
tests/fixtures/parity.scenario.json (every preset robot; goal, weight and shape changes) must give
exactly the states of tests/fixtures/parity.expected.json, which tests/solverParity.test.ts holds
the wasm package to as well; and every error case the same kind and message as in JS."""
import json

import pytest

import brio
from conftest import FIXTURES, robot_urdf

SCENARIO = json.loads((FIXTURES / "parity.scenario.json").read_text())
EXPECTED = json.loads((FIXTURES / "parity.expected.json").read_text())


def solve(solver, frame):
    """One JS-shaped solve input, given as keyword arguments."""
    return solver.solve(frame["time"], goals=frame.get("goals"), weights=frame.get("weights"),
                        shape_updates=frame.get("shapeUpdates"), proximity=frame.get("proximity", False))


@pytest.mark.parametrize("case, expected", list(zip(SCENARIO["robots"], EXPECTED["robots"])), ids=[c["robot"] for c in SCENARIO["robots"]])
def test_states_are_identical_to_the_js_states(case, expected):
    solver = brio.Solver.from_config({"urdf": robot_urdf(case["robot"]), **case["config"]})
    states = [solve(solver, frame) for frame in case["frames"]]
    frames = [{"jointValues": s.joint_values.tolist(), "totalCost": s.total_cost, "iterations": s.iterations, "converged": s.converged} for s in states]
    # == on floats read from JSON: exact (JSON keeps every finite double but the sign of zero).
    assert frames == expected["frames"]
    assert states[-1].to_dict() == expected["last"]


@pytest.mark.parametrize("case, expected", list(zip(SCENARIO["errors"], EXPECTED["errors"])), ids=[c["name"] for c in SCENARIO["errors"]])
def test_errors_are_the_js_errors(case, expected):
    urdf = case.get("urdf") or robot_urdf(case["robot"])
    with pytest.raises(brio.BrioError) as e:
        solver = brio.Solver.from_config({"urdf": urdf, **case["config"]})
        for frame in case.get("solves", []):
            solve(solver, frame)
    assert (type(e.value).kind, str(e.value)) == (expected["kind"], expected["message"])
