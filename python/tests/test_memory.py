"""Memory stays flat over 100 000 solves (nothing kept per solve: inputs, States, errors)."""
import resource

import brio

ARM = """<robot name="arm">
  <link name="base"/><link name="upper"/><link name="fore"/><link name="hand"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="2" effort="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/><limit lower="-2.5" upper="2.5" velocity="2" effort="1"/></joint>
  <joint name="wrist" type="revolute"><parent link="fore"/><child link="hand"/><origin xyz="0 0 0.25"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="2" effort="1"/></joint>
</robot>"""


def rss_kib():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * resource.getpagesize() // 1024


def test_memory_is_flat_over_100k_solves():
    solver = brio.Solver(urdf=ARM, objectives=[brio.PositionMatch(name="reach", link="hand", weight=1.0)], options=brio.Options(max_iterations=2, max_retries=0))
    goal = {"reach": brio.Translation(0.2, 0.1, 0.5)}
    def batch(start, n):
        for i in range(start, start + n):
            state = solver.solve(i * 1e-3, goals=goal)
            state.frames["hand"].world.translation
            if i % 1000 == 0:
                try:
                    solver.solve(0.0)  # refused (time goes back): the error is freed too
                except brio.InvalidNumber:
                    pass
    batch(0, 10_000)  # allocator and caches settle
    before = rss_kib()
    batch(10_000, 90_000)
    grown = rss_kib() - before
    assert grown < 2048, f"resident memory grew {grown} KiB over 90 000 solves"
