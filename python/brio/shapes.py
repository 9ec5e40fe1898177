"""Collision shapes, shape updates, root bounds and solver options as typed classes. Each reads as
the JS dict: `Box(name="table", size=(0.6, 1, 0.04), pose=Transform((0.5, 0, 0.2)))` as `{"name":
"table", "frame": "world", "pose": {...}, "type": "Box", "size": [0.6, 1, 0.04]}`."""
from __future__ import annotations

from dataclasses import dataclass, field, fields
from typing import Any, Dict, Optional, Sequence, Tuple, Union

from ._brio import Transform
from ._plain import plain

Vec3 = Tuple[float, float, float]
Pose = Union[Transform, Dict[str, Any]]

_PLACEMENT = ("name", "frame", "pose")


@dataclass(frozen=True, kw_only=True)
class Shape:
    """A named shape attached to the world (`frame="world"`, the default) or to a link (`frame=
    <link>`, then it counts as part of that link), placed by `pose` in that frame. Cylinders and
    capsules run along their local Z. The class name is the JS `type`."""

    name: str
    frame: str = "world"
    pose: Pose = field(default_factory=Transform)

    def to_dict(self) -> Dict[str, Any]:
        d: Dict[str, Any] = {"name": self.name, "frame": self.frame, "pose": plain(self.pose), "type": type(self).__name__}
        d.update((f.name, getattr(self, f.name)) for f in fields(self) if f.name not in _PLACEMENT)
        return d


@dataclass(frozen=True, kw_only=True)
class Box(Shape):
    """`size`: full edge lengths (m)."""

    size: Vec3


@dataclass(frozen=True, kw_only=True)
class Sphere(Shape):
    radius: float


@dataclass(frozen=True, kw_only=True)
class Cylinder(Shape):
    """`length`: full height along Z (m)."""

    radius: float
    length: float


@dataclass(frozen=True, kw_only=True)
class Capsule(Shape):
    """`length`: the straight part along Z between the two hemispheres (m)."""

    radius: float
    length: float


@dataclass(frozen=True, kw_only=True)
class ConvexHull(Shape):
    """The convex hull of `points` (shape frame): at least 4, not all in one plane."""

    points: Sequence[Vec3]


@dataclass(frozen=True)
class AddShape:
    """Adds `shape` on this solve."""

    shape: Union[Shape, Dict[str, Any]]

    def to_dict(self) -> Dict[str, Any]:
        return {"op": "add", "shape": plain(self.shape)}


@dataclass(frozen=True)
class MoveShape:
    """Moves the shape `name` to `pose` (in its frame) on this solve."""

    name: str
    pose: Pose

    def to_dict(self) -> Dict[str, Any]:
        return {"op": "move", "name": self.name, "pose": plain(self.pose)}


@dataclass(frozen=True)
class DeleteShape:
    """Deletes the shape `name` on this solve."""

    name: str

    def to_dict(self) -> Dict[str, Any]:
        return {"op": "delete", "name": self.name}


@dataclass(frozen=True)
class RootBound:
    """One root degree of freedom: it may move within `value ± delta` (metres or radians).
    `root_bounds` takes six, in order x, y, z, roll, pitch, yaw; absent, the base is fixed."""

    value: float = 0.0
    delta: float = 0.0

    def to_dict(self) -> Dict[str, Any]:
        return {"value": self.value, "delta": self.delta}


def _present(pairs: Sequence[Tuple[str, Any]]) -> Dict[str, Any]:
    """The options that were given (None: the solver's default)."""
    return {k: plain(v) for k, v in pairs if v is not None}


@dataclass(frozen=True, kw_only=True)
class CollisionSettings:
    """Distances in metres; None keeps the solver's default. `margin`: link–shape pairs closer than
    this are pushed apart; `self_margin`: link–link pairs; `report_distance`: pairs closer than
    this are listed in `State.proximity`."""

    margin: Optional[float] = None
    self_margin: Optional[float] = None
    report_distance: Optional[float] = None

    def to_dict(self) -> Dict[str, Any]:
        return _present([("margin", self.margin), ("selfMargin", self.self_margin), ("reportDistance", self.report_distance)])


@dataclass(frozen=True, kw_only=True)
class Options:
    """Solver options; None keeps the solver's default. `max_iterations` per solve, `tolerance` of
    the projected gradient, `seed` of every noise and random source (same inputs and seed give the
    same output), `max_retries` of a stuck frame's escape search (0 disables it), `collision`."""

    max_iterations: Optional[int] = None
    tolerance: Optional[float] = None
    seed: Optional[int] = None
    max_retries: Optional[int] = None
    collision: Optional[Union[CollisionSettings, Dict[str, Any]]] = None

    def to_dict(self) -> Dict[str, Any]:
        return _present([
            ("maxIterations", self.max_iterations), ("tolerance", self.tolerance), ("seed", self.seed),
            ("maxRetries", self.max_retries), ("collision", self.collision),
        ])
