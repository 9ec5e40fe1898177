"""The objectives (the paper's Behavior Properties) as typed classes. Each reads as the JS objective
dict: `PositionMatch(name="reach", link="panda_hand", weight=50)` as `{"name": "reach", "weight":
50, "kind": "PositionMatch", "link": "panda_hand"}`; an objective may be given either way. The
goal type each takes is in its docstring; `goal` sets its initial goal."""
from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any, Dict, Optional

from ._plain import plain
from .goals import Goal

_COMMON = ("name", "weight", "goal")


@dataclass(frozen=True, kw_only=True)
class Objective:
    """What every objective has: a unique `name` (goals and weights are keyed by it), a `weight`
    (≥ 0) and an optional initial `goal`. The class name is the JS `kind`."""

    name: str
    weight: float = 1.0
    goal: Optional[Goal] = None

    def to_dict(self) -> Dict[str, Any]:
        d: Dict[str, Any] = {"name": self.name, "weight": self.weight, "kind": type(self).__name__}
        d.update((f.name, getattr(self, f.name)) for f in fields(self) if f.name not in _COMMON)
        if self.goal is not None:
            d["goal"] = plain(self.goal)
        return d


# Basic: no goal.
@dataclass(frozen=True, kw_only=True)
class CollisionAvoidance(Objective):
    """Keeps links apart from each other and from the shapes. No goal."""


@dataclass(frozen=True, kw_only=True)
class JointLimits(Objective):
    """Keeps actuated joints away from their position limits. No goal."""


@dataclass(frozen=True, kw_only=True)
class JointVelocityMinimization(Objective):
    """Penalises joint velocity between frames. No goal."""


@dataclass(frozen=True, kw_only=True)
class JointAccelerationMinimization(Objective):
    """Penalises joint acceleration. No goal."""


@dataclass(frozen=True, kw_only=True)
class JointJerkMinimization(Objective):
    """Penalises joint jerk. No goal."""


@dataclass(frozen=True, kw_only=True)
class OriginVelocityMinimization(Objective):
    """Penalises root (origin) velocity. No goal."""


@dataclass(frozen=True, kw_only=True)
class OriginAccelerationMinimization(Objective):
    """Penalises root acceleration. No goal."""


@dataclass(frozen=True, kw_only=True)
class OriginJerkMinimization(Objective):
    """Penalises root jerk. No goal."""


@dataclass(frozen=True, kw_only=True)
class SmoothnessMacro(Objective):
    """Velocity + acceleration + jerk of the chosen parts (all by default). No goal."""

    joints: bool = True
    origin: bool = True
    links: bool = True


# Bounding.
@dataclass(frozen=True, kw_only=True)
class PositionBounding(Objective):
    """Keeps `link` inside a region. Goal: `Ellipse`."""

    link: str


@dataclass(frozen=True, kw_only=True)
class OrientationBounding(Objective):
    """Keeps `link`'s orientation within a range. Goal: `RotationRange`."""

    link: str


@dataclass(frozen=True, kw_only=True)
class JointBounding(Objective):
    """Keeps `joint` within a range. Goal: `ScalarRange`."""

    joint: str


# Matching.
@dataclass(frozen=True, kw_only=True)
class PositionMatch(Objective):
    """Moves `link` to a point. Goal: `Translation`."""

    link: str


@dataclass(frozen=True, kw_only=True)
class OrientationMatch(Objective):
    """Turns `link` to an orientation. Goal: `Rotation`."""

    link: str


@dataclass(frozen=True, kw_only=True)
class JointMatch(Objective):
    """Moves `joint` to a value (radians or metres). Goal: `Scalar`."""

    joint: str


@dataclass(frozen=True, kw_only=True)
class DistanceMatch(Objective):
    """Holds the distance between two link origins (metres). Goal: `Scalar`."""

    link1: str
    link2: str


# Mirroring.
@dataclass(frozen=True, kw_only=True)
class PositionMirroring(Objective):
    """Keeps `link2` at an offset from `link1`. Goal: `Translation` (the offset)."""

    link1: str
    link2: str


@dataclass(frozen=True, kw_only=True)
class OrientationMirroring(Objective):
    """Keeps `link2` turned by an offset from `link1`. Goal: `Rotation` (in link2's frame)."""

    link1: str
    link2: str


@dataclass(frozen=True, kw_only=True)
class JointMirroring(Objective):
    """Keeps `joint2` at an offset from `joint1`. Goal: `Scalar` (the offset)."""

    joint1: str
    joint2: str


# Liveliness: smooth seeded noise, `frequency` in cycles per second.
@dataclass(frozen=True, kw_only=True)
class PositionLiveliness(Objective):
    """Moves `link` around where the other objectives hold it. Goal: `Size` (amplitude, m)."""

    link: str
    frequency: float


@dataclass(frozen=True, kw_only=True)
class OrientationLiveliness(Objective):
    """Turns `link` around its held orientation. Goal: `Size` (amplitude, rad)."""

    link: str
    frequency: float


@dataclass(frozen=True, kw_only=True)
class JointLiveliness(Objective):
    """Moves `joint` around its held value. Goal: `Scalar` (amplitude)."""

    joint: str
    frequency: float


@dataclass(frozen=True, kw_only=True)
class RelativeMotionLiveliness(Objective):
    """Varies the distance between two links. Goal: `Scalar` (amplitude, m)."""

    link1: str
    link2: str
    frequency: float


# Force and the Extend-level example.
@dataclass(frozen=True, kw_only=True)
class Gravity(Objective):
    """`link` sags under gravity. No goal."""

    link: str


@dataclass(frozen=True, kw_only=True)
class CenterOfMass(Objective):
    """Moves the robot's centre of mass to a point. Goal: `Translation`."""


OBJECTIVE_CLASSES = (
    CollisionAvoidance, JointLimits, JointVelocityMinimization, JointAccelerationMinimization, JointJerkMinimization,
    OriginVelocityMinimization, OriginAccelerationMinimization, OriginJerkMinimization, SmoothnessMacro,
    PositionBounding, OrientationBounding, JointBounding, PositionMatch, OrientationMatch, JointMatch, DistanceMatch,
    PositionMirroring, OrientationMirroring, JointMirroring, PositionLiveliness, OrientationLiveliness,
    JointLiveliness, RelativeMotionLiveliness, Gravity, CenterOfMass,
)
"""Every objective class, one per JS `kind`."""
