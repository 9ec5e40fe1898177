"""What brio's typed classes share: each reads as the plain dict the JS API takes."""
from __future__ import annotations

from typing import Any


def plain(value: Any) -> Any:
    """`value.to_dict()` for brio's classes (and `Transform`), the value itself otherwise."""
    to_dict = getattr(value, "to_dict", None)
    return to_dict() if callable(to_dict) else value


def vector(value: Any) -> Any:
    """A vector given as a tuple or list, or as a goal class (`Translation(...)`): its list."""
    if hasattr(value, "to_dict"):
        return value.to_dict()["value"]
    return list(value) if isinstance(value, (tuple, list)) else value
