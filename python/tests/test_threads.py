"""Threads: `solve` releases the GIL, so solvers in different threads solve in parallel and other
Python threads run meanwhile; calls on one shared solver take turns safely."""
import sys
import threading
import time

import brio
from conftest import PANDA_READY


def panda_solver(urdf):
    return brio.Solver(
        urdf=urdf,
        objectives=[brio.PositionMatch(name="reach", link="panda_hand", weight=50), brio.SmoothnessMacro(name="smooth", weight=10),
                    brio.JointLimits(name="limits", weight=10), brio.CollisionAvoidance(name="avoid", weight=20)],
        initial_joints=PANDA_READY,
    )


def run(solver, frames, offset=0.0):
    out = []
    for i in range(frames):
        state = solver.solve(i / 60, goals={"reach": brio.Translation(0.4, offset + 0.1 * (i % 30) / 30, 0.5)})
        out.append(state.joint_values.tolist())
    return out


def test_threads_solve_in_parallel_with_the_same_results(panda_urdf):
    expected = [run(panda_solver(panda_urdf), 60, k * 0.05) for k in range(4)]
    results = [None] * 4

    def work(k):
        results[k] = run(panda_solver(panda_urdf), 60, k * 0.05)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == expected


def test_other_threads_run_while_a_solve_runs(panda_urdf):
    # With a switch interval far longer than the test, a thread that held the GIL through its
    # solves would keep it for all of them: the ticker could only run once the solver finished.
    solver = panda_solver(panda_urdf)
    ticks, solving_done = [], threading.Event()

    def ticker():
        while not solving_done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0)

    def solving():
        run(solver, 200)
        solving_done.set()

    old = sys.getswitchinterval()
    sys.setswitchinterval(100.0)
    try:
        worker = threading.Thread(target=solving)
        tick = threading.Thread(target=ticker)
        worker.start()
        tick.start()
        start = time.perf_counter()
        worker.join()
        end = time.perf_counter()
        tick.join()
    finally:
        sys.setswitchinterval(old)
    during = [t for t in ticks if start < t < end]
    assert len(during) > 10, f"only {len(during)} ticks while 200 solves ran"


def test_one_solver_shared_by_threads_takes_turns(panda_urdf):
    solver = panda_solver(panda_urdf)
    times, lock, errors = iter(i / 600 for i in range(400)), threading.Lock(), []

    def work():
        for _ in range(100):
            with lock:
                t = next(times)
            try:
                solver.solve(t, goals={"reach": brio.Translation(0.4, 0.1, 0.5)})
            except brio.InvalidNumber:
                pass  # another thread's later time went first: refused, nothing changed
            except Exception as e:  # anything else is a failure
                errors.append(e)

    threads = [threading.Thread(target=work) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert errors == []
    assert solver.solve(1.0).time == 1.0
