"""The FSA of fig. 6 (sec. 4.1): every path, both forms, and findObject -> goto."""

from __future__ import annotations

import importlib
import itertools
import math
import sys
from pathlib import Path
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from frob_spec import TIMED_OUT, Step, run, time_limit
from frob_spec.kinematic import KinematicRobot
from frob_spec.loader import load_path

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
if str(EXAMPLES) not in sys.path:
    sys.path.insert(0, str(EXAMPLES))
F = importlib.import_module("fsa")

DT = 0.01
TICKS = 400


def visited(steps: list[Step]) -> list[str]:
    """The nodes the automaton went through, read off the active configuration."""
    out: list[str] = []
    for s in steps:
        for a in s.active:
            if a.task in F.NODES and (not out or out[-1] != a.task):
                out.append(a.task)
    return out


def scenario(task: Any, stuck_at: tuple[int, ...] = (), targets_from: float | None = 0.0,
             front: float = 2.0, ticks: int = TICKS) -> list[Step]:
    stuck: list[Any] = [None] * ticks
    for k in stuck_at:
        stuck[k] = ()

    def targets(t: float) -> tuple[Any, ...]:
        return ((1.0, 0.0),) if targets_from is not None and t >= targets_from - 1e-9 else ()

    return run(task, ticks=ticks, dt=DT, stuck=stuck, targets=targets, front=front)


# t1 runs ticks 0-5, t2 5-25, t3 from 25 (to 45 at most) on the first pass
@pytest.mark.parametrize(("kw", "path"), [
    (dict(), ["t1", "t2", "t3", "t6"]),
    (dict(targets_from=0.5), ["t1", "t2", "t3", "t1", "t2", "t3", "t6"]),  # x == 0: t again
    (dict(stuck_at=(12,)), ["t1", "t2", "t4", "t5", "t1", "t2", "t3", "t6"]),  # y: t again
    (dict(stuck_at=(12,), front=0.2), ["t1", "t2", "t4", "t5", "t6"]),  # not y: t6
    (dict(stuck_at=(30,), targets_from=None, front=0.2), ["t1", "t2", "t3", "t4", "t5", "t6"]),
    # stuck at the very tick t2 ends: the outer termination wins, t3 never starts
    (dict(stuck_at=(25,), front=0.2), ["t1", "t2", "t4", "t5", "t6"]),
    # stuck at t2's start tick does not count for it
    (dict(stuck_at=(5,)), ["t1", "t2", "t3", "t6"]),
])
@pytest.mark.parametrize("form", ["t", "t_alt"])
def test_each_path_of_the_automaton(form: str, kw: dict[str, Any], path: list[str]) -> None:
    steps = scenario(getattr(F, form)(), **kw)
    assert visited(steps) == path
    assert steps[-1].status == "done" and steps[-1].result == "finished"


def test_the_scan_result_drives_the_branch() -> None:
    steps = scenario(F.t(), targets_from=0.5)
    t3_ends = [s.tick for prev, s in itertools.pairwise(steps)
               if any(a.task == "t3" for a in prev.active)
               and not any(a.task == "t3" for a in s.active)]
    # the first scan times out after 0.2 s (x == 0), the second sees a target at once
    assert t3_ends == [45, 71]


def test_the_loop_runs_in_constant_depth() -> None:
    steps = scenario(F.t(), targets_from=None, ticks=3000)
    assert steps[-1].status == "running"
    assert visited(steps)[:6] == ["t1", "t2", "t3", "t1", "t2", "t3"]
    assert {len(a.path.split("/")) for s in steps for a in s.active} == {2}


def test_a_time_limit_on_the_composite_node() -> None:
    steps = scenario(time_limit(2.0, F.t()), targets_from=None)
    assert steps[-1].status == "done" and steps[-1].result is TIMED_OUT
    assert steps[-1].tick == 200


def _signature(steps: list[Step]) -> tuple[Any, ...]:
    return (visited(steps), [s.outputs for s in steps], steps[-1].status, steps[-1].result,
            len(steps))


@settings(max_examples=40, deadline=None)
@given(stuck_at=st.lists(st.integers(0, 250), max_size=4, unique=True),
       targets_from=st.one_of(st.none(), st.floats(0.0, 2.5)),
       front=st.sampled_from([0.2, 2.0]))
def test_both_forms_behave_identically(stuck_at: list[int], targets_from: float | None,
                                       front: float) -> None:
    a = scenario(F.t(), tuple(stuck_at), targets_from, front, ticks=300)
    b = scenario(F.t_alt(), tuple(stuck_at), targets_from, front, ticks=300)
    assert _signature(a) == _signature(b)


def test_find_object_then_goto_it() -> None:
    robot = KinematicRobot(x=0.0, y=0.0, heading=180.0, dt=DT, objects=[(2.0, 1.0), (-1.0, 3.0)])
    steps = run(F.find_and_go(), ticks=3000, dt=DT, plant=robot, plant_inputs=robot.inputs())
    assert steps[-1].status == "done"
    labels = [a.task for s in steps for a in s.active]
    assert labels[0] == "find_object"
    assert any(lbl.startswith("goto_point(") for lbl in labels)
    # turning left (counter-clockwise) from 180 degrees, (2, 1) comes into view before
    # (-1, 3): the robot goes to the object it found, not to the other one
    assert math.hypot(robot.x - 2.0, robot.y - 1.0) < 0.06


def test_specs_are_listed() -> None:
    mod = load_path(EXAMPLES / "fsa.py")
    assert [s.name for s in mod.specs] == ["fsa", "fsa_alt", "fsa_time_limited", "find_goto"]
