"""Errors: one class per kind under brio.BrioError, the JS messages, and a failed call changes
nothing. The cases shared with JS (same input, same kind and message) are in test_parity.py."""
import math

import pytest

import brio
from conftest import PANDA_READY


def solver(urdf, **extra):
    return brio.Solver(
        urdf=urdf,
        objectives=[brio.PositionMatch(name="reach", link="panda_hand", weight=50), brio.SmoothnessMacro(name="smooth", weight=10), brio.CollisionAvoidance(name="avoid", weight=20)],
        initial_joints=PANDA_READY,
        **extra,
    )


def raised(fn):
    with pytest.raises(brio.BrioError) as e:
        fn()
    return type(e.value), str(e.value)


def test_every_kind_has_its_class():
    kinds = {c.kind for c in brio.ERROR_CLASSES}
    assert kinds == {"invalidUrdf", "unsupportedJoint", "emptyRobot", "unknownLink", "unknownJoint", "unknownObjective",
                     "duplicateObjective", "wrongGoalType", "invalidNumber", "invalidInput", "tooLarge"}
    for cls in brio.ERROR_CLASSES:
        assert issubclass(cls, brio.BrioError) and issubclass(cls, ValueError)
        assert cls.__module__ == "brio" and cls.__name__[0].upper() + cls.kind[1:] == cls.__name__


def test_python_values_the_js_walk_also_refuses(panda_urdf):
    s = solver(panda_urdf)
    reach = lambda *v: {"reach": {"type": "Translation", "value": list(v)}}  # noqa: E731
    assert raised(lambda: s.solve(math.nan)) == (brio.InvalidNumber, "solve input: time is NaN, not a finite number")
    assert raised(lambda: s.solve(0, goals=reach(0.4, math.inf, 0.5))) == (brio.InvalidNumber, "solve input: goals.reach.value[1] is Infinity, not a finite number")
    assert raised(lambda: s.solve(0, weights={"reach": -math.inf})) == (brio.InvalidNumber, "solve input: weights.reach is -Infinity, not a finite number")
    cycle = {}
    cycle["self"] = cycle
    assert raised(lambda: s.solve(0, goals={"reach": cycle})) == (brio.InvalidInput, "solve input: goals.reach.self contains itself (a cycle)")
    deep = {}
    for _ in range(40):
        deep = {"d": deep}
    assert raised(lambda: s.solve(0, goals=deep))[0] is brio.TooLarge
    assert "is nested more than 32 levels deep" in raised(lambda: s.solve(0, goals=deep))[1]
    assert raised(lambda: s.solve(0, goals={"two words": {"type": "Translation", "value": [0, 0, math.nan]}}))[1] == (
        'solve input: goals["two words"].value[2] is NaN, not a finite number')
    # A mismatch serde finds is located by its field path, as in JS.
    assert raised(lambda: s.solve(0, goals={"reach": {"type": "Translation", "value": [0, 0, "x"]}})) == (
        brio.InvalidInput, 'solve input goals.reach.value[2]: invalid type: string "x", expected f64')


def test_python_only_values_are_refused_with_where_and_why(panda_urdf):
    s = solver(panda_urdf)
    assert raised(lambda: s.solve(0, goals={"reach": {"type": "Translation", "value": {1, 2, 3}}})) == (
        brio.InvalidInput, "solve input: goals.reach.value is a set; only plain data (dicts, lists, numbers, strings, booleans) is accepted")
    assert raised(lambda: s.solve(0, goals={1: None})) == (brio.InvalidInput, "solve input: goals has a key that is not a string")
    assert raised(lambda: s.solve(0, weights={"reach": 10**400})) == (brio.InvalidNumber, "solve input: weights.reach is an integer too large for a number")

    class Broken:
        def to_dict(self):
            raise RuntimeError("no goal here")

    assert raised(lambda: s.solve(0, goals={"reach": Broken()})) == (brio.InvalidInput, "solve input: goals.reach could not be read: RuntimeError: no goal here")
    assert raised(lambda: brio.Solver(urdf=42))[1].startswith("solver config urdf: invalid type: integer `42`, expected a string")


def test_numpy_values_are_read_as_plain_numbers(panda_urdf):
    import numpy as np
    a, b = solver(panda_urdf), solver(panda_urdf)
    x = a.solve(np.float32(0.5), goals={"reach": {"type": "Translation", "value": np.array([0.4, 0.1, 0.5])}}, weights={"reach": np.int64(40)})
    y = b.solve(0.5, goals={"reach": brio.Translation(0.4, 0.1, 0.5)}, weights={"reach": 40})
    assert x.to_dict() == y.to_dict()


def test_a_failed_call_changes_nothing(panda_urdf):
    post = brio.Sphere(name="ball", radius=0.05, pose=brio.Transform((0.4, 0.2, 0.5)))
    failing = [
        dict(goals={"reach": brio.Rotation(0, 0, 0, 1)}),  # wrong goal type
        dict(goals={"reach": brio.Translation(0.4, 0.1, 0.5), "rech": brio.Translation(0, 0, 0)}),  # unknown objective, after a valid goal
        dict(weights={"reach": 1.0, "smooth": -1.0}),  # a negative weight, after a valid one
        dict(shape_updates=[brio.AddShape(post), brio.MoveShape("nothing", brio.Transform())]),  # unknown shape, after a valid add
        dict(shape_updates=[brio.AddShape(brio.Sphere(name="bad", radius=-1))]),
    ]
    a, b = solver(panda_urdf), solver(panda_urdf)
    for frame in range(12):
        t = frame / 60
        goals = {"reach": brio.Translation(0.4, 0.1 + 0.01 * frame, 0.5)}
        if frame < len(failing):
            with pytest.raises(brio.BrioError):
                a.solve(t, **failing[frame])
            with pytest.raises(brio.InvalidNumber):
                a.solve(-1.0 if frame else math.nan, goals=goals)
        assert a.solve(t, goals=goals, proximity=True).to_dict() == b.solve(t, goals=goals, proximity=True).to_dict()
