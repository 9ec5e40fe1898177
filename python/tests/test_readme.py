"""Runs the README's Python example as written (section "Using the solver from Python")."""
import contextlib
import io
import math
import os
import re

from conftest import ROOT


def readme_example() -> str:
    readme = (ROOT / "README.md").read_text()
    section = readme[readme.index("## Using the solver from Python"):]
    match = re.search(r"```python\n(.*?)```", section, re.S)
    assert match, 'README has no python example in "Using the solver from Python"'
    return match.group(1)


def test_the_readme_example_runs_as_written_and_reaches_the_target():
    scope = {}
    out = io.StringIO()
    cwd = os.getcwd()
    os.chdir(ROOT)  # the example opens robots/… from the repository root
    try:
        with contextlib.redirect_stdout(out):
            exec(compile(readme_example(), "README.md", "exec"), scope)
    finally:
        os.chdir(cwd)
    state, hand, table = scope["state"], scope["hand"], scope["table"]
    assert state.converged or state.iterations > 0
    assert math.hypot(hand[0] - 0.45, hand[2] - 0.4) < 0.02
    assert table.distance > 0
    assert any(p.shape2 == "post" for p in state.proximity)
    assert out.getvalue().split()[0] == "wrongGoalType"
