"""The Python API: typed classes read as the JS dicts, the State's attributes, the questions a
solver answers without solving."""
import math
import re

import numpy as np
import pytest

import brio
from conftest import PANDA_READY


def objectives():
    return [
        brio.PositionMatch(name="reach", link="panda_hand", weight=50),
        brio.OrientationMatch(name="down", link="panda_hand", weight=30, goal=brio.Rotation(1, 0, 0, 0)),
        brio.SmoothnessMacro(name="smooth", weight=10, origin=False),
        brio.JointLimits(name="limits", weight=10),
        brio.CollisionAvoidance(name="avoid", weight=20),
        brio.JointLiveliness(name="sway", joint="panda_joint1", frequency=0.5, weight=5, goal=brio.Scalar(0.1)),
    ]


def typed_solver(urdf):
    return brio.Solver(
        urdf=urdf,
        objectives=objectives(),
        initial_joints=PANDA_READY,
        shapes=[brio.Box(name="table", size=(0.6, 1.0, 0.04), pose=brio.Transform((0.5, 0, 0.2)))],
        root_bounds=[brio.RootBound()] * 6,
        options=brio.Options(seed=3, max_iterations=60, collision=brio.CollisionSettings(report_distance=0.2)),
    )


def dict_solver(urdf):
    return brio.Solver.from_config({
        "urdf": urdf,
        "objectives": [
            {"name": "reach", "kind": "PositionMatch", "link": "panda_hand", "weight": 50},
            {"name": "down", "kind": "OrientationMatch", "link": "panda_hand", "weight": 30, "goal": {"type": "Rotation", "value": [1, 0, 0, 0]}},
            {"name": "smooth", "kind": "SmoothnessMacro", "weight": 10, "origin": False},
            {"name": "limits", "kind": "JointLimits", "weight": 10},
            {"name": "avoid", "kind": "CollisionAvoidance", "weight": 20},
            {"name": "sway", "kind": "JointLiveliness", "joint": "panda_joint1", "frequency": 0.5, "weight": 5, "goal": {"type": "Scalar", "value": 0.1}},
        ],
        "initialJoints": PANDA_READY,
        "shapes": [{"name": "table", "frame": "world", "type": "Box", "size": [0.6, 1.0, 0.04], "pose": {"translation": [0.5, 0, 0.2], "rotation": [0, 0, 0, 1]}}],
        "rootBounds": [{"value": 0, "delta": 0}] * 6,
        "options": {"seed": 3, "maxIterations": 60, "collision": {"reportDistance": 0.2}},
    })


def test_typed_classes_and_js_dicts_solve_identically(panda_urdf):
    typed, plain = typed_solver(panda_urdf), dict_solver(panda_urdf)
    for frame in range(30):
        t = frame / 60
        post = brio.Cylinder(name="post", radius=0.03, length=0.5, pose=brio.Transform((0.3, -0.15, 0.45)))
        a = typed.solve(t, goals={"reach": brio.Translation(0.45, 0.1 * math.sin(frame / 5), 0.4)},
                        shape_updates=[brio.AddShape(post)] if frame == 10 else [brio.MoveShape("post", brio.Transform((0.3, -0.1, 0.45)))] if frame == 20 else None,
                        weights={"sway": 0.0} if frame == 15 else None, proximity=True)
        b = plain.solve(t, goals={"reach": {"type": "Translation", "value": [0.45, 0.1 * math.sin(frame / 5), 0.4]}},
                        shape_updates=[{"op": "add", "shape": post.to_dict()}] if frame == 10 else [{"op": "move", "name": "post", "pose": {"translation": [0.3, -0.1, 0.45], "rotation": [0, 0, 0, 1]}}] if frame == 20 else None,
                        weights={"sway": 0} if frame == 15 else None, proximity=True)
        assert a.to_dict() == b.to_dict()
    assert any(p.shape2 == "post" or p.shape1 == "post" for p in a.proximity)


def test_every_objective_kind_has_a_class(panda_urdf):
    # serde lists the kinds it knows when it meets an unknown one: the classes are exactly those.
    with pytest.raises(brio.InvalidInput) as e:
        brio.Solver(urdf=panda_urdf, objectives=[{"name": "x", "kind": "?"}])
    kinds = set(re.findall(r"`(\w+)`", str(e.value).split("expected one of", 1)[1]))
    assert kinds == {c.__name__ for c in brio.OBJECTIVE_CLASSES}


def test_every_objective_class_builds_on_a_real_robot(panda_urdf):
    link, joint = {"link": "panda_hand"}, {"joint": "panda_joint1"}
    params = {
        "link": link, "joint": joint, "link1": {"link1": "panda_link2", "link2": "panda_hand"},
        "joint1": {"joint1": "panda_joint1", "joint2": "panda_joint3"}, "frequency": {"frequency": 0.5},
    }
    built = []
    for cls in brio.OBJECTIVE_CLASSES:
        names = set(cls.__dataclass_fields__)
        kwargs = {}
        for key, value in params.items():
            if key in names:
                kwargs.update(value)
        built.append(cls(name=cls.__name__, weight=1.0, **kwargs))
    solver = brio.Solver(urdf=panda_urdf, objectives=built)
    assert solver.objective_names() == [c.__name__ for c in brio.OBJECTIVE_CLASSES]
    assert solver.solve(0.0).iterations >= 0


def test_state_attributes_are_typed(panda_urdf):
    solver = typed_solver(panda_urdf)
    state = solver.solve(0.0, goals={"reach": brio.Translation(0.4, 0.1, 0.5)}, proximity=True)
    d = state.to_dict()
    assert isinstance(state.joint_values, np.ndarray) and state.joint_values.dtype == np.float64
    assert state.joint_values.tolist() == d["jointValues"]
    assert list(state.joints) == [j["name"] for j in d["joints"]]
    assert list(state.frames) == [f["link"] for f in d["frames"]]
    hand = state.frames["panda_hand"]
    assert hand.link == "panda_hand" and list(hand.world.translation) == d["frames"][list(state.frames).index("panda_hand")]["world"]["translation"]
    m = hand.world.matrix()
    assert m.shape == (4, 4) and np.allclose(m[:3, 3], hand.world.translation) and np.allclose(m[:3, :3] @ m[:3, :3].T, np.eye(3))
    assert state.origin == brio.Transform()
    assert list(state.costs) == solver.objective_names()
    assert state.costs["reach"].weight == 50
    assert math.isclose(state.total_cost, sum(c.cost * c.weight for c in state.costs.values()), rel_tol=1e-9)
    assert len(state.center_of_mass) == 3 and isinstance(state.converged, bool) and state.iterations > 0
    assert any(p.shape2 == "table" for p in state.proximity)
    assert "State(time=0" in repr(state)


def test_questions_answered_without_solving(panda_urdf):
    solver = typed_solver(panda_urdf)
    info = solver.robot_info()
    assert info == brio.inspect_urdf(panda_urdf)
    assert info["jointNames"] == solver.joint_names()
    state = solver.solve(0.0, goals={"reach": brio.Translation(0.4, 0.1, 0.5)})
    frames = solver.forward(state.joint_values)
    assert frames["panda_hand"].world == state.frames["panda_hand"].world
    pairs = solver.collision_pairs()
    assert {"link1", "link2", "checked", "excluded"} <= set(pairs[0])
    assert brio.limits()["maxObjectives"] == 10_000
