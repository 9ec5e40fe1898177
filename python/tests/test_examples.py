"""The examples in python/examples: the UR3e pick-and-place loop runs as a user runs it and does its
job; the ROS 2 node needs ROS (not installed here) and is only compiled."""
import subprocess
import sys

from conftest import ROOT

EXAMPLES = ROOT / "python" / "examples"


def test_the_ur3e_pick_and_place_loop_picks_and_places_every_item():
    r = subprocess.run([sys.executable, str(EXAMPLES / "ur3e_pick_and_place.py"), "--seconds", "12"], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    lines = r.stdout.splitlines()
    assert sum("picked" in line for line in lines) == 2 and sum("dropped in the bin" in line for line in lines) == 2
    assert lines[-1].startswith("placed 2 items in 12 s")


def test_the_ros2_node_example_compiles():
    # Not run: it needs rclpy and a ROS 2 installation (see its docstring).
    compile((EXAMPLES / "ros2_node.py").read_text(), "ros2_node.py", "exec")
