"""PRS's goal, procedures, event-invoked procedures and maintain (examples/prs_goals.py), on
scripted runs with the kinematic robot."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from examples.prs_goals import (
    DOCK_DISTANCE,
    LIBRARY,
    LOW_BATTERY,
    GoalFailed,
    achieve,
    dock,
    on_key,
)
from frob_spec import Evaluator, Step, run
from frob_spec.kinematic import KinematicRobot
from frob_spec.loader import load_path

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
FULL = 1.0


def docking(robot: KinematicRobot, ticks: int = 4000, **streams: Any) -> tuple[list[Step],
                                                                                Evaluator]:
    ev = Evaluator(dock(), dt=0.01)
    streams.setdefault("battery", [FULL] * ticks)
    steps = run(ev.task, ticks=ticks, plant=robot, plant_inputs=robot.inputs(), evaluator=ev,
                **streams)
    return steps, ev


def procedures_tried(steps: list[Step]) -> list[str]:
    """The procedures of the goal whose motions ran, in order: ``around``'s are inside its
    side step, ``straight_in``'s is its one move."""
    out: list[str] = []
    for s in steps:
        for a in s.active:
            if "/achieve:" not in a.path or a.task == "wait":
                continue
            name = "around" if "/_side_step:" in a.path else "straight_in"
            if not out or out[-1] != name:
                out.append(name)
    return out


def test_a_clear_path_docks_straight_in() -> None:
    robot = KinematicRobot()
    steps, ev = docking(robot)
    assert steps[-1].status == "done" and steps[-1].result == "straight_in"
    assert ev.ctx.db["path_clear"] is True and ev.ctx.db["docked"] is True
    assert math.hypot(robot.x - DOCK_DISTANCE, robot.y) < 0.1


def test_something_ahead_makes_straight_in_not_apply_and_around_docks() -> None:
    robot = KinematicRobot(objects=[(1.2, 0.0)])
    steps, ev = docking(robot)
    assert steps[-1].result == "around" and ev.ctx.db["path_clear"] is False
    assert procedures_tried(steps) == ["around"]
    assert math.hypot(robot.x - DOCK_DISTANCE, robot.y) < 0.15


def test_a_bump_fails_straight_in_and_the_next_procedure_is_tried() -> None:
    robot = KinematicRobot()
    bumps = [None] * 4000
    bumps[100] = 0.0  # head-on, a second into the straight drive
    steps, ev = docking(robot, bumped=bumps)
    assert steps[-1].result == "around"
    assert procedures_tried(steps) == ["straight_in", "around"]
    assert ev.ctx.db["bumps"] == 1


def test_the_goal_fails_when_every_procedure_has() -> None:
    robot = KinematicRobot()
    bumps = [None] * 4000
    bumps[100] = bumps[600] = 0.0  # one in each procedure
    steps, _ = docking(robot, bumped=bumps)
    assert steps[-1].status == "failed" and isinstance(steps[-1].result, GoalFailed)


def test_maintain_freezes_the_goal_while_the_battery_is_low_and_then_goes_on() -> None:
    robot = KinematicRobot()
    level = [FULL] * 4000
    level[50:350] = [LOW_BATTERY / 2] * 300  # under the threshold for 3 s
    steps, _ = docking(robot, battery=level)
    assert steps[-1].result == "straight_in"
    frozen = steps[51:350]
    assert all("speed" not in s.outputs and "heading" not in s.outputs for s in frozen)
    assert any("buzzer" in s.outputs for s in frozen)
    plain, _ = docking(KinematicRobot())
    assert steps[-1].tick - plain[-1].tick >= 290  # the goal lost the time it was frozen


def test_a_key_press_is_answered_and_a_failing_answer_is_dropped() -> None:
    keys: list[Any] = [None] * 30
    keys[5], keys[15] = "x", "s"
    steps = run(on_key(), ticks=30, key=keys)
    said = [(s.tick, s.outputs["speaker"]) for s in steps if "speaker" in s.outputs]
    assert said == [(15, "docking")]
    assert all(s.status == "running" for s in steps)  # the failure at 5 did not end it


def test_achieve_gives_the_name_of_the_procedure_that_worked() -> None:
    robot = KinematicRobot()
    steps = run(achieve("docked", LIBRARY[1:]), ticks=4000, plant=robot,
                plant_inputs=robot.inputs())
    assert steps[-1].result == "around"


def test_the_specs_load() -> None:
    names = {s.name for s in load_path(EXAMPLES / "prs_goals.py").specs}
    assert names == {"docking", "docking_on_mains"}
