"""Type stubs of the native extension `brio._brio` (solver-wasm/crates/brio-py)."""
from typing import Any, ClassVar, Dict, List, Literal, Mapping, Optional, Sequence, Tuple, TypedDict, Union, final

import numpy as np
import numpy.typing as npt

from .goals import Goal
from .objectives import Objective
from .shapes import AddShape, CollisionSettings, DeleteShape, MoveShape, Options, RootBound, Shape

__version__: str
__all__ = [
    "BrioError", "InvalidUrdf", "UnsupportedJoint", "EmptyRobot", "UnknownLink", "UnknownJoint", "UnknownObjective",
    "DuplicateObjective", "WrongGoalType", "InvalidNumber", "InvalidInput", "TooLarge",
    "Solver", "State", "Transform", "LinkFrame", "Proximity", "ObjectiveCost", "inspect_urdf", "limits", "__version__",
]

_Vec3 = Tuple[float, float, float]
_Quat = Tuple[float, float, float, float]

class BrioError(ValueError):
    """Base class of every error the solver raises."""

    kind: ClassVar[str]

class InvalidUrdf(BrioError): ...
class UnsupportedJoint(BrioError): ...
class EmptyRobot(BrioError): ...
class UnknownLink(BrioError): ...
class UnknownJoint(BrioError): ...
class UnknownObjective(BrioError): ...
class DuplicateObjective(BrioError): ...
class WrongGoalType(BrioError): ...
class InvalidNumber(BrioError): ...
class InvalidInput(BrioError): ...
class TooLarge(BrioError): ...

@final
class Transform:
    """A rigid transform: `translation` in metres, `rotation` an `(x, y, z, w)` unit quaternion."""

    def __new__(cls, translation: _Vec3 = ..., rotation: _Quat = ...) -> "Transform":
        """Defaults: no translation `(0, 0, 0)`, no rotation `(0, 0, 0, 1)`."""
    @property
    def translation(self) -> _Vec3: ...
    @property
    def rotation(self) -> _Quat: ...
    def matrix(self) -> npt.NDArray[np.float64]:
        """The 4×4 homogeneous matrix."""
    def to_dict(self) -> Dict[str, List[float]]:
        """`{"translation": [...], "rotation": [...]}`, the JS shape."""

@final
class LinkFrame:
    """One link's pose in the world and relative to its parent link."""

    @property
    def link(self) -> str: ...
    @property
    def world(self) -> Transform: ...
    @property
    def local(self) -> Transform: ...

@final
class Proximity:
    """The closest approach of two collision bodies: signed `distance` (m, negative when they
    overlap) and the closest `points` on each, world frame."""

    @property
    def shape1(self) -> str: ...
    @property
    def shape2(self) -> str: ...
    @property
    def distance(self) -> float: ...
    @property
    def points(self) -> Tuple[_Vec3, _Vec3]: ...

@final
class ObjectiveCost:
    """One objective's unweighted `cost` (0 = satisfied) and `weight` in the last solve."""

    @property
    def name(self) -> str: ...
    @property
    def cost(self) -> float: ...
    @property
    def weight(self) -> float: ...

@final
class State:
    """The result of one solve. Attributes are built when read (a new object per read)."""

    @property
    def time(self) -> float: ...
    @property
    def joint_values(self) -> npt.NDArray[np.float64]:
        """Actuated joint values in `Solver.joint_names()` order."""
    @property
    def joints(self) -> Dict[str, float]:
        """Every movable joint's value by name, mimic joints included."""
    @property
    def origin(self) -> Transform:
        """The root (base) pose."""
    @property
    def frames(self) -> Dict[str, LinkFrame]:
        """Every link's frame by link name, in the robot's link order."""
    @property
    def proximity(self) -> List[Proximity]:
        """Pairs within `reportDistance`, on solves with `proximity=True` only."""
    @property
    def center_of_mass(self) -> _Vec3: ...
    @property
    def costs(self) -> Dict[str, ObjectiveCost]:
        """Every objective's cost by name, in the solver's objective order."""
    @property
    def total_cost(self) -> float: ...
    @property
    def iterations(self) -> int: ...
    @property
    def converged(self) -> bool: ...
    def to_dict(self) -> Dict[str, Any]:
        """The State exactly as the JS `solve` returns it (camelCase keys, lists)."""

class _JointInfo(TypedDict):
    name: str
    kind: Literal["revolute", "continuous", "prismatic", "fixed"]
    parent: str
    child: str
    lower: Optional[float]
    upper: Optional[float]
    maxVelocity: Optional[float]
    actuated: bool
    mimics: Optional[str]

class _RobotInfo(TypedDict):
    name: str
    rootLink: str
    links: List[str]
    joints: List[_JointInfo]
    jointNames: List[str]

class _CollisionPair(TypedDict):
    link1: str
    link2: str
    checked: bool
    excluded: Optional[Literal["sameRigidBody", "adjacent", "closeAtHome", "alwaysTouching"]]

_ObjectiveInput = Union[Objective, Mapping[str, Any]]
_ShapeInput = Union[Shape, Mapping[str, Any]]
_ShapeUpdateInput = Union[AddShape, MoveShape, DeleteShape, Mapping[str, Any]]
_RootBoundInput = Union[RootBound, Mapping[str, float]]

@final
class Solver:
    """A solver for one robot and one set of objectives. Calls on one solver take turns; `solve`
    releases the GIL, so solvers in different threads solve in parallel."""

    def __new__(
        cls,
        urdf: str,
        *,
        objectives: Optional[Sequence[_ObjectiveInput]] = None,
        initial_joints: Optional[Mapping[str, float]] = None,
        shapes: Optional[Sequence[_ShapeInput]] = None,
        root_bounds: Optional[Sequence[_RootBoundInput]] = None,
        options: Optional[Union[Options, Mapping[str, Any]]] = None,
    ) -> "Solver": ...
    @staticmethod
    def from_config(config: Mapping[str, Any]) -> "Solver":
        """A solver from one JS-shaped config dict (`urdf`, `objectives`, `initialJoints`,
        `shapes`, `rootBounds`, `options`)."""
    def solve(
        self,
        time: float,
        *,
        goals: Optional[Mapping[str, Goal]] = None,
        weights: Optional[Mapping[str, float]] = None,
        shape_updates: Optional[Sequence[_ShapeUpdateInput]] = None,
        proximity: bool = False,
    ) -> State:
        """Solves the frame at `time` (seconds, never decreasing) after applying the goal, weight
        and shape changes (they persist). On any error nothing changes."""
    def joint_names(self) -> List[str]: ...
    def objective_names(self) -> List[str]: ...
    def robot_info(self) -> _RobotInfo: ...
    def forward(self, joints: Sequence[float]) -> Dict[str, LinkFrame]:
        """Link frames for these actuated joint values, without solving or changing anything."""
    def collision_pairs(self) -> List[_CollisionPair]: ...

def inspect_urdf(urdf: str) -> _RobotInfo:
    """Parses URDF text and describes the robot; raises `InvalidUrdf` (with its line) otherwise."""

def limits() -> Dict[str, Any]:
    """The solver's input limits, as the JS `limits()`."""
