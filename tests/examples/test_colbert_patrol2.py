"""The interruptible Colbert patrol (examples/colbert_patrol2.py): interrupt, suspend, resume."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import pytest

from examples.colbert_patrol2 import (
    INTERRUPT_KEY,
    NAME,
    RESUME_KEY,
    patrol2,
    supervised_patrol2,
)
from frob_spec import Evaluator, Step, run
from frob_spec.kinematic import KinematicRobot
from frob_spec.primitives import POSITION_TOL

SUSPEND_TICKS = 300


@dataclass
class Trace:
    steps: list[Step] = field(default_factory=list)
    states: list[dict[str, Any]] = field(default_factory=list)
    positions: list[tuple[float, float]] = field(default_factory=list)
    interrupted_at: int = -1
    resumed_at: int = -1
    goal_at_interrupt: tuple[float, float] | None = None


def leaves(s: Step) -> list[str]:
    return [a.task for a in s.active]


def drive(n: int, interrupt_when: Callable[[Step, dict[str, Any], KinematicRobot], bool],
          max_ticks: int = 12000) -> Trace:
    """Run the supervised patrol on the kinematic robot; press the interrupt key at the first
    tick ``interrupt_when`` holds (seen on the previous step), the resume key
    SUSPEND_TICKS ticks after the patrol has become suspended."""
    robot = KinematicRobot()
    ev = Evaluator(supervised_patrol2(n), dt=0.01)
    tr = Trace()
    inputs = robot.inputs()
    suspended_at = -1
    for k in range(max_ticks):
        key = None
        if tr.interrupted_at < 0 and tr.steps and \
                interrupt_when(tr.steps[-1], tr.states[-1], robot):
            key = INTERRUPT_KEY
            tr.interrupted_at = k
            tr.goal_at_interrupt = tr.states[-1]["goal"]
        elif suspended_at >= 0 and tr.resumed_at < 0 and k == suspended_at + SUSPEND_TICKS:
            key = RESUME_KEY
            tr.resumed_at = k
        s = ev.step({**inputs, "key": key} if key else inputs)
        tr.steps.append(s)
        tr.states.append(dict(ev.ctx.state))
        tr.positions.append((robot.x, robot.y))
        if suspended_at < 0 and NAME in leaves(s):
            suspended_at = k
        if ev.done:
            break
        inputs = robot(s)
    return tr


def runs_of(steps: list[Step], name: str) -> int:
    """How many times the primitive ``name`` was started in ``steps``."""
    count, prev = 0, False
    for s in steps:
        now = name in leaves(s)
        count += now and not prev
        prev = now
    return count


def in_move_of_patrol(p: int, n: int) -> Callable[[Step, dict[str, Any], KinematicRobot], bool]:
    """Half-way through the first move of patrol number ``p`` (1-based) of ``n``."""
    def cond(s: Step, st: dict[str, Any], robot: KinematicRobot) -> bool:
        return st["n"] == n - p and "move(1)" in leaves(s) and robot.x < -0.4
    return cond


@pytest.mark.parametrize("n,k", [(3, 1), (3, 2), (3, 3), (2, 2)])
def test_interrupted_with_k_patrols_left_it_makes_k_after_resume(n: int, k: int) -> None:
    tr = drive(n, in_move_of_patrol(n - k + 1, n))
    assert tr.interrupted_at > 0 and tr.resumed_at > tr.interrupted_at
    before = tr.steps[:tr.interrupted_at]
    after = tr.steps[tr.resumed_at:]
    # whole patrols: those finished before the interrupt, and exactly k after the resume
    assert tr.states[tr.interrupted_at - 1]["completed"] == n - k
    assert tr.states[-1]["completed"] == n
    assert runs_of(after, "move(1)") == 2 * k
    assert runs_of(after, "turn_to(180)") == k and runs_of(after, "turn_to(0)") == k
    # the interrupted patrol was under way (one leg started) when the key came
    assert runs_of(before, "move(1)") == 2 * (n - k) + 1
    last = tr.steps[-1]
    assert last.status == "done" and last.result == "succeeded"


def test_on_interrupt_finishes_the_forward_move_then_suspends_and_stands_still() -> None:
    tr = drive(3, in_move_of_patrol(2, 3))
    i, r = tr.interrupted_at, tr.resumed_at
    goal = tr.goal_at_interrupt
    assert goal is not None
    # the handler drives the rest of the move: a move shorter than 1 m, at once
    handler = leaves(tr.steps[i])
    assert any(t.startswith("move(0.") for t in handler), handler
    suspended = next(j for j in range(i, r) if NAME in leaves(tr.steps[j]))
    x, y = tr.positions[suspended]
    assert math.hypot(x - goal[0], y - goal[1]) <= POSITION_TOL + 0.01
    # suspended: the patrol drives nothing and the robot does not move until the resume
    for j in range(suspended + 1, r):
        assert tr.steps[j].outputs == {}
        assert tr.positions[j] == tr.positions[suspended]
    # resumed: it starts again from Colbert's 'start' label, with the first turn
    assert leaves(tr.steps[r])[0] == "turn_to(180)"


def test_interrupt_during_a_turn_suspends_at_once() -> None:
    def in_turn(s: Step, st: dict[str, Any], robot: KinematicRobot) -> bool:
        return st["n"] == 1 and "turn_to(0)" in leaves(s)

    tr = drive(3, in_turn)
    i = tr.interrupted_at
    assert tr.goal_at_interrupt is None
    assert NAME in leaves(tr.steps[i])  # no forward motion to wait for
    assert tr.steps[i].outputs == {}
    # two patrols were left including the current one: two after the resume
    assert runs_of(tr.steps[tr.resumed_at:], "move(1)") == 4
    assert tr.states[-1]["completed"] == 3


def test_resume_without_interrupt_and_unknown_keys_change_nothing() -> None:
    robot = KinematicRobot()
    script = [None] * 50 + [RESUME_KEY] + [None] * 50 + ["x"]
    steps = run(supervised_patrol2(1), ticks=3000, plant=robot, plant_inputs=robot.inputs(),
                key=script)
    assert steps[-1].status == "done"
    assert runs_of(steps, "move(1)") == 2
    assert all(NAME not in leaves(s) for s in steps)


def test_patrol2_alone_makes_n_patrols() -> None:
    robot = KinematicRobot()
    steps = run(patrol2(2), ticks=3000, plant=robot, plant_inputs=robot.inputs())
    assert steps[-1].status == "done" and steps[-1].result == "succeeded"
    assert runs_of(steps, "move(1)") == 4
    assert math.hypot(robot.x, robot.y) < 0.1
