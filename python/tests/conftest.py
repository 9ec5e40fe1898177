"""Shared paths and robots for the pytest suite (run by `npm test` in the project venv .venv)."""
import json
from functools import lru_cache
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
FIXTURES = ROOT / "tests" / "fixtures"
PANDA_READY = {"panda_joint2": -0.785, "panda_joint4": -2.356, "panda_joint6": 1.571, "panda_joint7": 0.785}


@lru_cache(maxsize=None)
def robot_urdf(robot_id: str) -> str:
    """A preset's URDF text (robots/catalog.json; the set-up installs the robots)."""
    catalog = json.loads((ROOT / "robots" / "catalog.json").read_text())
    robot = next(r for r in catalog["robots"] if r["id"] == robot_id)
    return (ROOT / "robots" / robot_id / robot["urdf"]).read_text()


@pytest.fixture(scope="session")
def panda_urdf() -> str:
    return robot_urdf("panda")


@pytest.fixture(scope="session")
def ur5_urdf() -> str:
    return robot_urdf("ur5")
