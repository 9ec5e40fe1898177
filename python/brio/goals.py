"""Goal values as typed classes. Each reads as the JS goal dict, e.g. `Translation(0.4, 0, 0.5)` as
`{"type": "Translation", "value": [0.4, 0, 0.5]}`; a goal may be given either way."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Dict, Tuple, Union

from ._plain import vector

Vec3 = Tuple[float, float, float]
Quat = Tuple[float, float, float, float]


@dataclass(frozen=True)
class Translation:
    """A point in metres, robot base frame (Position Match, Position Mirroring offset, Center of Mass)."""

    x: float
    y: float
    z: float

    def to_dict(self) -> Dict[str, Any]:
        return {"type": "Translation", "value": [self.x, self.y, self.z]}


@dataclass(frozen=True)
class Rotation:
    """An orientation as an `(x, y, z, w)` quaternion (normalised by the solver; zero is an error)."""

    x: float
    y: float
    z: float
    w: float

    def to_dict(self) -> Dict[str, Any]:
        return {"type": "Rotation", "value": [self.x, self.y, self.z, self.w]}


@dataclass(frozen=True)
class Scalar:
    """A number: radians or metres (Joint Match, Distance Match) or an amplitude (Joint Liveliness)."""

    value: float

    def to_dict(self) -> Dict[str, Any]:
        return {"type": "Scalar", "value": self.value}


@dataclass(frozen=True)
class Size:
    """Per-axis extents, each ≥ 0: the amplitude of Position (m) or Orientation (rad) Liveliness."""

    x: float
    y: float
    z: float

    def to_dict(self) -> Dict[str, Any]:
        return {"type": "Size", "value": [self.x, self.y, self.z]}


@dataclass(frozen=True)
class Ellipse:
    """An ellipsoid region (Position Bounding): centre, orientation and semi-axes in metres.
    Each part is a tuple or the matching class (`Translation`, `Rotation`, `Size`)."""

    translation: Union[Vec3, Translation]
    rotation: Union[Quat, Rotation]
    size: Union[Vec3, Size]

    def to_dict(self) -> Dict[str, Any]:
        return {"type": "Ellipse", "translation": vector(self.translation), "rotation": vector(self.rotation), "size": vector(self.size)}


@dataclass(frozen=True)
class RotationRange:
    """Orientations within `delta` radians of `rotation` (Orientation Bounding)."""

    rotation: Union[Quat, Rotation]
    delta: float

    def to_dict(self) -> Dict[str, Any]:
        return {"type": "RotationRange", "rotation": vector(self.rotation), "delta": self.delta}


@dataclass(frozen=True)
class ScalarRange:
    """Values within `delta` of `value` (Joint Bounding)."""

    value: float
    delta: float

    def to_dict(self) -> Dict[str, Any]:
        return {"type": "ScalarRange", "value": self.value, "delta": self.delta}


Goal = Union[Translation, Rotation, Scalar, Size, Ellipse, RotationRange, ScalarRange, Dict[str, Any]]
"""A goal: one of the classes above or its JS dict."""
