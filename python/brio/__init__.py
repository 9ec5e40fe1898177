"""Brio's motion solver for Python (the paper's Develop level).

The same Rust solver as the studio and the JS/wasm package: a `Solver` built from URDF text and
weighted objectives (Behavior Properties) solves the robot's pose once per frame. Objectives, goals,
shapes and options are given as the JS API's dicts (a config file serves both) or as the typed
classes here (`PositionMatch(...)`, `Translation(x, y, z)`, `Box(...)`, …). Errors are raised as
one class per kind under `BrioError`, with the JS errors' messages; a failed call changes nothing.

    import brio
    solver = brio.Solver(urdf=text, objectives=[brio.PositionMatch(name="reach", link="tool0", weight=50)])
    state = solver.solve(time=0.0, goals={"reach": brio.Translation(0.3, 0.1, 0.4)})
    state.joint_values, state.frames["tool0"].world.translation
"""
from ._brio import (
    BrioError,
    DuplicateObjective,
    EmptyRobot,
    InvalidInput,
    InvalidNumber,
    InvalidUrdf,
    LinkFrame,
    ObjectiveCost,
    Proximity,
    Solver,
    State,
    TooLarge,
    Transform,
    UnknownJoint,
    UnknownLink,
    UnknownObjective,
    UnsupportedJoint,
    WrongGoalType,
    __version__,
    inspect_urdf,
    limits,
)
from .goals import Ellipse, Goal, Rotation, RotationRange, Scalar, ScalarRange, Size, Translation
from .objectives import (
    OBJECTIVE_CLASSES,
    CenterOfMass,
    CollisionAvoidance,
    DistanceMatch,
    Gravity,
    JointAccelerationMinimization,
    JointBounding,
    JointJerkMinimization,
    JointLimits,
    JointLiveliness,
    JointMatch,
    JointMirroring,
    JointVelocityMinimization,
    Objective,
    OrientationBounding,
    OrientationLiveliness,
    OrientationMatch,
    OrientationMirroring,
    OriginAccelerationMinimization,
    OriginJerkMinimization,
    OriginVelocityMinimization,
    PositionBounding,
    PositionLiveliness,
    PositionMatch,
    PositionMirroring,
    RelativeMotionLiveliness,
    SmoothnessMacro,
)
from .shapes import (
    AddShape,
    Box,
    Capsule,
    CollisionSettings,
    ConvexHull,
    Cylinder,
    DeleteShape,
    MoveShape,
    Options,
    RootBound,
    Shape,
    Sphere,
)

ERROR_CLASSES = (
    InvalidUrdf, UnsupportedJoint, EmptyRobot, UnknownLink, UnknownJoint, UnknownObjective, DuplicateObjective,
    WrongGoalType, InvalidNumber, InvalidInput, TooLarge,
)
"""Every error class, one per kind (`cls.kind`: the JS error's `name`)."""

__all__ = [
    "Solver", "State", "Transform", "LinkFrame", "Proximity", "ObjectiveCost", "inspect_urdf", "limits", "__version__",
    "BrioError", "InvalidUrdf", "UnsupportedJoint", "EmptyRobot", "UnknownLink", "UnknownJoint", "UnknownObjective",
    "DuplicateObjective", "WrongGoalType", "InvalidNumber", "InvalidInput", "TooLarge", "ERROR_CLASSES",
    "Goal", "Translation", "Rotation", "Scalar", "Size", "Ellipse", "RotationRange", "ScalarRange",
    "Objective", "OBJECTIVE_CLASSES", "CollisionAvoidance", "JointLimits", "JointVelocityMinimization",
    "JointAccelerationMinimization", "JointJerkMinimization", "OriginVelocityMinimization", "OriginAccelerationMinimization",
    "OriginJerkMinimization", "SmoothnessMacro", "PositionBounding", "OrientationBounding", "JointBounding", "PositionMatch",
    "OrientationMatch", "JointMatch", "DistanceMatch", "PositionMirroring", "OrientationMirroring", "JointMirroring",
    "PositionLiveliness", "OrientationLiveliness", "JointLiveliness", "RelativeMotionLiveliness", "Gravity", "CenterOfMass",
    "Shape", "Box", "Sphere", "Cylinder", "Capsule", "ConvexHull", "AddShape", "MoveShape", "DeleteShape",
    "RootBound", "CollisionSettings", "Options",
]
