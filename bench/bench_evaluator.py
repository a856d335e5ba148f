"""Benchmark of the reference evaluator (never part of the tests).

Prints, in one run:

* ticks/s of the evaluator on patrol and on the subsumption example, replaying
  recorded sensor inputs through the scripted backend (the plant's cost is
  not counted);
* the per-tick cost of one active task followed by 10 vs 1,000 not-yet-started
  tasks, and the ratio (target <= 1.5);
* side by side, py_trees ticking trees with 10 and 1,000 leaves (if installed):
  a memory Sequence (the lazy equivalent) and a reactive Selector.

Run with ``make bench`` or ``.venv/bin/python bench/bench_evaluator.py``.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path
from typing import Any

from frob_spec import Evaluator, HeadingControl, after, lift_t, task, wait
from frob_spec.kinematic import KinematicRobot
from frob_spec.loader import find_spec, load_path

ROOT = Path(__file__).resolve().parent.parent
DT = 0.01


def example_task(file: str, name: str) -> Any:
    """The task of spec ``name`` in ``examples/<file>``."""
    return find_spec(load_path(ROOT / "examples" / file), name).task


def record_inputs(t: Any, robot: Any, ticks: int) -> list[dict[str, Any]]:
    """Close the loop once with the kinematic robot, keeping every tick's inputs."""
    ev = Evaluator(t, dt=DT)
    inputs = [robot.inputs()]
    for _ in range(ticks):
        s = ev.step(inputs[-1])
        if ev.done:
            break
        inputs.append(robot(s))
    return inputs


class _with_open_sonars:
    """The kinematic robot with a ring of 8 sonars that see open floor (5 m)."""

    def __init__(self, robot: KinematicRobot) -> None:
        self.robot = robot

    def inputs(self) -> dict[str, Any]:
        return {**self.robot.inputs(), "sonars": (5.0,) * 8}

    def __call__(self, step: Any) -> dict[str, Any]:
        self.robot(step)
        return self.inputs()


def replay(t: Any, inputs: list[dict[str, Any]], repeats: int = 3) -> float:
    """Best-of ticks/s of ``Evaluator.step`` over recorded inputs."""
    best = 0.0
    for _ in range(repeats):
        ev = Evaluator(t, dt=DT)
        step = ev.step
        t0 = time.perf_counter()
        for inp in inputs:
            step(inp)
        best = max(best, len(inputs) / (time.perf_counter() - t0))
    return best


@task
def active_then_many(n: int) -> Any:
    yield lift_t(HeadingControl.set_speed(0.5)).till(after(10_000))
    for _ in range(n):
        yield wait(after(1.0))


def per_tick_us(t: Any, ticks: int = 20_000) -> float:
    best = float("inf")
    for _ in range(3):
        ev = Evaluator(t, dt=DT)
        ev.step({})
        t0 = time.perf_counter()
        for _ in range(ticks):
            ev.step({})
        best = min(best, (time.perf_counter() - t0) / ticks * 1e6)
    return best


def py_trees_per_tick_us(leaves: int, kind: str, ticks: int = 2_000) -> float | None:
    try:
        import py_trees
    except ImportError:
        return None

    class Running(py_trees.behaviour.Behaviour):  # type: ignore[misc]
        def update(self) -> Any:
            return py_trees.common.Status.RUNNING

    class Failing(py_trees.behaviour.Behaviour):  # type: ignore[misc]
        def update(self) -> Any:
            return py_trees.common.Status.FAILURE

    if kind == "sequence":
        root = py_trees.composites.Sequence("seq", memory=True)
        root.add_children([Running("active")] + [Running(f"t{i}") for i in range(leaves - 1)])
    else:
        root = py_trees.composites.Selector("sel", memory=False)
        root.add_children([Failing(f"c{i}") for i in range(leaves - 1)] + [Running("active")])
    tree = py_trees.trees.BehaviourTree(root)
    tree.tick()
    t0 = time.perf_counter()
    for _ in range(ticks):
        tree.tick()
    return (time.perf_counter() - t0) / ticks * 1e6


def main() -> int:
    print("frob_spec reference evaluator, dt = 0.01 s, scripted backend (recorded inputs)\n")
    rows = []
    patrol = example_task("colbert_patrol.py", "patrol_forever")
    p_inputs = record_inputs(patrol, KinematicRobot(dt=DT), 60_000)
    rows.append(("patrol (Colbert, fig. 1)", replay(patrol, p_inputs), 50_000.0))
    sub = ROOT / "examples" / "subsumption.py"
    if sub.exists():
        s = load_path(sub).specs[0]
        robot = KinematicRobot(dt=DT)
        wheel_robot = _with_open_sonars(robot)
        s_inputs = record_inputs(s.task, wheel_robot, 60_000)
        rows.append((f"subsumption (sec. 4.3), {len(s_inputs)} ticks", replay(s.task, s_inputs),
                     None))
    print(f"{'spec':<34}{'ticks/s':>12}{'target':>12}")
    for name, rate, target in rows:
        tgt = f">= {target:,.0f}" if target else "-"
        print(f"{name:<34}{rate:>12,.0f}{tgt:>12}")

    print("\nper-tick cost with one active task and N tasks not yet started")
    c10 = per_tick_us(active_then_many(10))
    c1000 = per_tick_us(active_then_many(1000))
    print(f"{'N':<10}{'frob_spec us/tick':>20}{'py_trees Sequence':>20}{'py_trees Selector':>20}")
    pt = {(n, k): py_trees_per_tick_us(n, k) for n in (10, 1000) for k in ("sequence", "selector")}
    for n, c in ((10, c10), (1000, c1000)):
        cells = [f"{v:>20.2f}" if v is not None else f"{'n/a':>20}"
                 for v in (pt[(n, "sequence")], pt[(n, "selector")])]
        print(f"{n:<10}{c:>20.2f}{''.join(cells)}")
    ratio = c1000 / c10
    print(f"ratio 1000/10: frob_spec {ratio:.2f} (target <= 1.5)", end="")
    for k in ("sequence", "selector"):
        a, b = pt[(10, k)], pt[(1000, k)]
        if a and b:
            print(f", py_trees {k} {b / a:.1f}", end="")
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
