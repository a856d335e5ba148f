"""Benchmark of the physics runtime (never part of the tests).

One robot with 8 sonars in ``worlds/bench_room.toml`` (10 x 10 m, 20 obstacles) at
dt = 0.01 s. Prints, in one run:

(a) the floor: the plant alone (pymunk stepping and the sensor queries), replaying the
    commands a run gave, so it does exactly the physics work of that run: us/tick, ticks/s;
(b) the executor running Colbert's patrol and the subsumption example: ticks/s, real-time
    factor and the ratio to the floor, without a trace and with the trace streamed to disk;
(c) the executor's per-tick cost with 1,000 tasks not yet started against 10 (ratio);
(d) py_trees 2.6 ticking an equivalent tree (a Parallel of a repeated Sequence of turn /
    move leaves and a monitor) doing the same leaf work on the same plant, against the
    executor running the same patrol with the same monitor (``till``);
(e) memory over a 1-hour simulated run with the trace streamed (run first, in a fresh
    process): the resident size at 5, 15 and 60 simulated minutes, and, at each mark,
    tracemalloc's count of the bytes a window of 1,000 ticks leaves allocated and its
    peak (flat: nothing is kept per tick). tracemalloc runs only in those windows, since
    it slows the loop about five times and the hour would not fit the time budget.

Run with ``make bench`` or ``.venv/bin/python bench/bench_runtime.py``.
"""

from __future__ import annotations

import os
import sys
import tempfile
import time
import tracemalloc
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_evaluator import active_then_many  # noqa: E402

from frob_spec import RangeDetection, Robot, holds, spec  # noqa: E402
from frob_spec.loader import find_spec, load_path  # noqa: E402
from frob_spec.primitives import HEADING_TOL, POSITION_TOL, SPEED, TURN_RATE, angle_diff  # noqa: E402
from runtime import PhysicsPlant, load_world, run  # noqa: E402

DT = 0.01
WORLD = load_world(ROOT / "worlds" / "bench_room.toml")
TICKS = 20_000  # 200 simulated seconds per measured run
MONITOR_RANGE = 0.05  # m: the monitor's threshold; nothing comes that close in the patrol


def example(file: str, name: str | None = None) -> Any:
    m = load_path(ROOT / "examples" / file)
    return m.specs[0] if name is None else find_spec(m, name)


def best_of(n: int, f: Callable[[], float]) -> float:
    """The best (highest) of ``n`` measurements, the usual way to see past other load."""
    return max(f() for _ in range(n))


# ---------------------------------------------------------------------------
# (a) the floor


def recorded_outputs(target: Any, ticks: int) -> list[dict[str, Any]]:
    """The effector commands of each tick of a run of ``target``."""
    r = run(target, WORLD, dt=DT, duration=ticks * DT)
    assert r.steps is not None
    return [dict(s.outputs) for s in r.steps]


def floor_rate(outputs: list[dict[str, Any]]) -> float:
    """Ticks/s of the plant alone: read the sensors, take the commands, step."""
    plant = PhysicsPlant(WORLD, dt=DT)
    inputs, apply, advance = plant.inputs, plant.apply, plant.advance
    t0 = time.perf_counter()
    for out in outputs:
        inputs()
        apply(out)
        advance()
    return len(outputs) / (time.perf_counter() - t0)


# ---------------------------------------------------------------------------
# (b), (c) the executor


def executor_rate(target: Any, ticks: int, trace: bool) -> float:
    def once() -> float:
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "t.jsonl") if trace else None
            r = run(target, WORLD, dt=DT, duration=ticks * DT, trace=path, keep_steps=False)
            return r.ticks / r.wall_seconds

    return best_of(2, once)


# ---------------------------------------------------------------------------
# (d) py_trees on the same plant


def py_trees_patrol_rate(ticks: int) -> float | None:
    """Ticks/s of py_trees ticking patrol-forever with a monitor, on the physics plant."""
    try:
        import py_trees
    except ImportError:
        return None
    from frob_spec.primitives import distance

    Status = py_trees.common.Status
    io: dict[str, Any] = {"inputs": {}, "outputs": {}}

    class TurnTo(py_trees.behaviour.Behaviour):  # type: ignore[misc]
        """turn_to: heading loop to ``target``, speed 0, done within HEADING_TOL."""

        def __init__(self, target: float) -> None:
            super().__init__(f"turn_to({target:g})")
            self.target = target

        def update(self) -> Any:
            if abs(angle_diff(self.target, io["inputs"]["heading"])) < HEADING_TOL:
                return Status.SUCCESS
            io["outputs"]["heading"] = (self.target, TURN_RATE)
            io["outputs"]["speed"] = 0.0
            return Status.RUNNING

    class Move(py_trees.behaviour.Behaviour):  # type: ignore[misc]
        """move: hold the start heading, slow down near the end, done within POSITION_TOL."""

        def __init__(self, dist: float) -> None:
            super().__init__(f"move({dist:g})")
            self.goal = dist

        def initialise(self) -> None:
            self.p0 = io["inputs"]["position"]
            self.h0 = io["inputs"]["heading"]

        def update(self) -> Any:
            done = distance(io["inputs"]["position"], self.p0)
            if done >= self.goal - POSITION_TOL:
                return Status.SUCCESS
            io["outputs"]["heading"] = (self.h0, TURN_RATE)
            io["outputs"]["speed"] = max(0.05, min(SPEED, 2.0 * (self.goal - done)))
            return Status.RUNNING

    class Monitor(py_trees.behaviour.Behaviour):  # type: ignore[misc]
        """Fails (ending the parallel) when something is in front closer than the range."""

        def update(self) -> Any:
            return Status.FAILURE if io["inputs"]["front"] < MONITOR_RANGE else Status.RUNNING

    leg = py_trees.composites.Sequence("leg", memory=True,
                                       children=[TurnTo(180), Move(1.0), TurnTo(0), Move(1.0)])
    root = py_trees.composites.Parallel(
        "patrol", policy=py_trees.common.ParallelPolicy.SuccessOnOne(),
        children=[py_trees.decorators.Repeat("forever", leg, num_success=-1),
                  Monitor("front clear")])
    tree = py_trees.trees.BehaviourTree(root)
    plant = PhysicsPlant(WORLD, dt=DT)
    t0 = time.perf_counter()
    for _ in range(ticks):
        io["inputs"] = plant.inputs()
        io["outputs"] = {}
        tree.tick()
        plant.apply(io["outputs"])
        plant.advance()
    return ticks / (time.perf_counter() - t0)


def frob_patrol_with_monitor() -> Any:
    from colbert_patrol import patrol  # type: ignore[import-not-found]

    task = patrol(-1).till(holds(RangeDetection.front < MONITOR_RANGE))
    return spec(task, name="patrol_monitored",
                robot=Robot("pioneer", ["Odometry", "HeadingControl", "RangeDetection"]))


# ---------------------------------------------------------------------------
# (e) memory over a long run


def _rss_mb() -> float:
    """The resident set size now, MB (Linux /proc; 0 where it is not available)."""
    try:
        with open("/proc/self/statm") as f:
            pages = int(f.read().split()[1])
        return pages * os.sysconf("SC_PAGE_SIZE") / 1e6
    except (OSError, ValueError, IndexError):
        return 0.0


def memory_over_an_hour() -> list[tuple[int, float, float, float, int]]:
    """(minute, RSS MB, bytes a 1,000-tick window left allocated, its tracemalloc peak,
    trace bytes so far) at 5, 15 and 60 simulated minutes of a streamed patrol."""
    marks = {int(m * 60 / DT): m for m in (5, 15, 60)}
    window = 1000
    rows: list[tuple[int, float, float, float, int]] = []
    state: dict[str, Any] = {}
    target = example("colbert_patrol.py", "patrol_forever")

    def watch(step: Any, snapshot: Mapping[str, Any]) -> None:
        k = step.tick + 1  # ticks done
        if k + window in marks:
            tracemalloc.start()
            state["start"] = tracemalloc.get_traced_memory()[0]
        elif k in marks:
            current, peak = tracemalloc.get_traced_memory()
            tracemalloc.stop()
            rows.append((marks[k], _rss_mb(), current - state["start"], peak,
                         os.path.getsize(state["part"]) if "part" in state else 0))

    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "hour.jsonl")

        def find_part(step: Any, snapshot: Mapping[str, Any]) -> None:
            if "part" not in state:
                parts = [p for p in os.listdir(folder) if p.endswith(".part")]
                state["part"] = os.path.join(folder, parts[0])
            watch(step, snapshot)

        run(target, WORLD, dt=DT, duration=3600.0, trace=path, live=find_part)
    return rows


# ---------------------------------------------------------------------------


def main() -> int:
    started = time.perf_counter()
    sys.path.insert(0, str(ROOT / "examples"))
    print(f"frob runtime, {WORLD.name}: 10 x 10 m, {len(WORLD.obstacles)} obstacles, "
          f"{len(WORLD.robot.sonar_angles)} sonars, dt = {DT} s, {TICKS:,} ticks a run\n")
    # the long run first, so the resident size is this run's, not what earlier parts left
    memory = memory_over_an_hour()
    patrol = example("colbert_patrol.py", "patrol_forever")
    subsumption = example("subsumption.py")
    rows = []
    for name, target in (("patrol", patrol), ("subsumption", subsumption)):
        outputs = recorded_outputs(target, TICKS)
        floor = max(floor_rate(outputs) for _ in range(2))
        bare = executor_rate(target, len(outputs), trace=False)
        traced = executor_rate(target, len(outputs), trace=True)
        rows.append((name, len(outputs), floor, bare, traced))

    print("(a) floor: the plant alone (pymunk stepping + sensor queries), same commands")
    print(f"{'run':<14}{'ticks':>8}{'us/tick':>10}{'ticks/s':>10}")
    for name, n, floor, _, _ in rows:
        print(f"{name:<14}{n:>8,}{1e6 / floor:>10.1f}{floor:>10,.0f}")

    print("\n(b) the executor (evaluator + plant), ratio = floor rate / executor rate")
    print(f"{'run':<14}{'trace':<8}{'ticks/s':>10}{'x real time':>13}{'ratio':>8}"
          f"{'us/tick over floor':>20}")
    for name, _, floor, bare, traced in rows:
        for label, rate in (("none", bare), ("stream", traced)):
            print(f"{name:<14}{label:<8}{rate:>10,.0f}{rate * DT:>13,.0f}{floor / rate:>8.2f}"
                  f"{1e6 / rate - 1e6 / floor:>20.1f}")
    print("    targets: ratio <= 1.3, >= 30,000 ticks/s, >= 100x real time")

    print("\n(c) per-tick cost, one active task then N tasks not yet started (executor + plant)")
    cost = {}
    for n in (10, 1000):
        t = active_then_many(n)
        cost[n] = 1e6 / executor_rate(t, 5000, trace=False)
        print(f"    N = {n:<6}{cost[n]:>8.1f} us/tick")
    print(f"    ratio 1000/10: {cost[1000] / cost[10]:.2f} (target <= 1.5)")

    print("\n(d) patrol forever with a monitor, on the same plant")
    monitored = frob_patrol_with_monitor()
    frob_rate = executor_rate(monitored, TICKS, trace=False)
    pt = py_trees_patrol_rate(TICKS)
    floor = rows[0][2]
    print(f"{'engine':<28}{'ticks/s':>10}{'us/tick':>10}{'us/tick over floor':>20}")
    print(f"{'frob executor (till)':<28}{frob_rate:>10,.0f}{1e6 / frob_rate:>10.1f}"
          f"{1e6 / frob_rate - 1e6 / floor:>20.1f}")
    if pt is None:
        print("    py_trees is not installed (pip install -e '.[bench]')")
    else:
        print(f"{'py_trees 2.6 (Parallel)':<28}{pt:>10,.0f}{1e6 / pt:>10.1f}"
              f"{1e6 / pt - 1e6 / floor:>20.1f}")

    print("\n(e) memory over a 1-hour simulated run of patrol, trace streamed to disk")
    print(f"{'minute':>7}{'RSS MB':>9}{'left by 1,000 ticks':>21}{'window peak':>13}"
          f"{'trace MB':>10}")
    for minute, rss, left, peak, size in memory:
        print(f"{minute:>7}{rss:>9.1f}{left / 1e3:>18.1f} kB{peak / 1e3:>10.1f} kB"
              f"{size / 1e6:>10.1f}")
    print(f"\ntotal bench time {time.perf_counter() - started:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
